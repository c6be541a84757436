// src/core/doc/pattern_cache.cpp — see pattern_cache.h.
#include "core/doc/pattern_cache.h"

namespace easytoy {

namespace {

bool sewn(const SceneObject& o) { return o.visible && o.mesh && !o.seams.empty(); }

// The settings as far as they shape the pieces (the rest only matters when writing a file).
PatternSettings shaping(PatternSettings s) {
    const PatternSettings defaults;
    s.paper = defaults.paper;
    s.one_piece_per_page = defaults.one_piece_per_page;
    s.max_strain = defaults.max_strain;
    s.auto_darts = defaults.auto_darts;
    return s;
}

// What the paint field and the kit's appliqués read of a layer (the drawn points/curve only serve
// editing; the id names an appliqué piece).
bool same_paint(const PaintLayer& a, const PaintLayer& b) {
    return a.kind == b.kind && a.color == b.color && a.width_mm == b.width_mm && a.visible == b.visible &&
           a.kit == b.kit && a.id == b.id && a.path == b.path;
}

// What the seam cut and the piece names read of a seam.
bool same_seam(const Seam& a, const Seam& b) { return a.id == b.id && a.closed == b.closed && a.path == b.path; }

template <class T, class Eq>
bool same_list(const std::vector<T>& a, const std::vector<T>& b, Eq eq) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (!eq(a[i], b[i])) return false;
    return true;
}

}  // namespace

bool pattern_cache_matches(const PatternCache& cache, const std::vector<SceneObject>& objects,
                           const PatternSettings& settings) {
    if (!cache.set || !(cache.settings == shaping(settings))) return false;
    std::size_t k = 0;
    for (const SceneObject& o : objects) {
        if (!sewn(o)) continue;
        if (k >= cache.objects.size()) return false;
        const PatternCache::Object& c = cache.objects[k++];
        if (c.id != o.id || c.mesh != o.mesh || !(c.transform == o.transform) || !(c.base_color == o.base_color) ||
            !same_list(c.paint, o.paint, same_paint) || !same_list(c.seams, o.seams, same_seam) || !(c.opening == o.opening))
            return false;
    }
    return k == cache.objects.size();
}

std::shared_ptr<const PatternSet> cached_patterns(const Document& doc, const PatternSettings& settings,
                                                  const Progress& progress) {
    if (const auto& c = doc.pattern_cache(); c && pattern_cache_matches(*c, doc.objects(), settings)) return c->set;
    auto entry = std::make_shared<PatternCache>();
    entry->set = std::make_shared<const PatternSet>(build_patterns(doc.objects(), settings, progress));
    entry->settings = shaping(settings);
    for (const SceneObject& o : doc.objects())
        if (sewn(o)) entry->objects.push_back({o.id, o.mesh, o.transform, o.base_color, o.paint, o.seams, o.opening});
    doc.set_pattern_cache(entry);
    return entry->set;
}

std::shared_ptr<const PatternSet> cached_patterns(const Document& doc, const Progress& progress) {
    return cached_patterns(doc, doc.pattern_settings(), progress);
}

}  // namespace easytoy
