#include "core/paint/paint_field.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <iterator>

#include "core/util/errors.h"
#include "core/util/parallel.h"

namespace easytoy {
namespace {

// Below this the face looks away from the path: the far side of a thin part.
constexpr double kMinNormalDot = -0.3;

}  // namespace

bool path_is_closed(const PaintLayer& layer) {
    return layer.kind == PaintKind::Fill || (layer.kind == PaintKind::Curve && !layer.curve.empty() && layer.curve.is_closed());
}

PaintField::PaintField(const Mesh& mesh, Color base, const std::vector<PaintLayer>& layers, double texel_mm,
                       std::uint32_t indexed_segments)
    : table_(mesh), base_(base), texel_(texel_mm), indexed_segments_(indexed_segments) {
    if (!(texel_mm > 0) || !std::isfinite(texel_mm)) throw InvalidInput("paint: the texel size must be a positive number of mm");
    per_face_.resize(table_.size());
    layers_.resize(layers.size());
    // The layers are worked out at once (split over the cores, each job with its own grid
    // stamps), then published in stack order on this thread: the same field whatever the thread
    // count. Checked first, so that a bad stack names the same (lowest) layer every time.
    for (const PaintLayer& layer : layers) check_layer(layer);
    std::vector<Worked> worked(layers.size());
    parallel_for(layers.size(), [&](std::size_t i) {
        FaceTable::Visits visits;
        worked[i] = work_out_layer(i, layers[i], &visits);
    });
    for (std::size_t i = 0; i < layers.size(); ++i) publish_layer(i, std::move(worked[i]));
}

void PaintField::check_layer(const PaintLayer& layer) {
    if (layer.kind != PaintKind::Fill && !(layer.width_mm > 0))
        throw InvalidInput("paint layer '" + layer.id + "': the width must be positive");
}

void PaintField::remove_entries(std::size_t i) {
    for (std::uint32_t f : layers_[i].touched) {
        auto& v = per_face_[f];
        v.erase(std::remove_if(v.begin(), v.end(), [&](const Entry& e) { return e.layer == i; }), v.end());
    }
}

std::vector<std::uint32_t> PaintField::faces_near(std::span<const SurfaceAnchor> path, bool closed, double radius) const {
    std::vector<std::uint32_t> out;
    const std::size_t n = path.size();
    if (n == 0) return out;
    const std::size_t segs = n == 1 ? 1 : (closed ? n : n - 1);
    for (std::size_t s = 0; s < segs; ++s) table_.faces_near_segment(path[s].point, path[(s + 1) % n].point, radius, out);
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
}

void PaintField::index_segments(LayerData& d, Entry& e) const {
    if (e.cover == Cover::Full || e.count <= indexed_segments_) return;
    std::vector<SegmentIndex::Segment> segments;
    segments.reserve(e.count);
    for (std::uint32_t k = e.first; k < e.first + e.count; ++k) {
        const std::uint32_t s = d.face_segments[k];
        segments.push_back({s, d.segments[s].a, d.segments[s].b});
    }
    e.index = static_cast<std::uint32_t>(d.indexes.size());
    d.indexes.emplace_back(std::move(segments));
}

double PaintField::signed_distance(const LayerData& d, const Entry& e, Vec3 p, Vec3 n) const {
    if (e.index != kNoIndex) {
        // The same nearest segment as the scans below (face_segments run in ascending segment
        // order, and both keep the first of equally near ones).
        const SegmentIndex::Nearest near = d.indexes[e.index].nearest(p);
        if (d.kind != PaintKind::Fill) return d.half_width - near.distance;
        if (!(near.distance < 1e300)) return -1e300;
        const Segment& s = d.segments[near.id];
        const Vec3 left = cross(s.normal, s.b - s.a);
        const Vec3 q = s.a + near.t * (s.b - s.a);
        return (dot(p - q, left) >= 0 ? 1 : -1) * near.distance;
    }
    if (d.kind == PaintKind::Fill) {
        double best = 1e300, sign = -1;
        for (std::uint32_t k = e.first; k < e.first + e.count; ++k) {
            const Segment& s = d.segments[d.face_segments[k]];
            double t = 0;
            const double dist = point_segment_distance(p, s.a, s.b, &t);
            if (dist < best) {
                best = dist;
                // Inside is on the left of the path seen from outside: cross(normal, direction).
                const Vec3 left = cross(s.normal, s.b - s.a);
                const Vec3 q = s.a + t * (s.b - s.a);
                sign = dot(p - q, left) >= 0 ? 1 : -1;
            }
        }
        return sign * best;
    }
    double best = 1e300;
    for (std::uint32_t k = e.first; k < e.first + e.count; ++k) {
        const Segment& s = d.segments[d.face_segments[k]];
        if (dot(n, s.normal) < kMinNormalDot) continue;
        best = std::min(best, point_segment_distance(p, s.a, s.b));
    }
    return d.half_width - best;
}

int PaintField::fill_side(const LayerData& d, Vec3 p) const {
    // The side of the loop's nearest point; where that is a corner shared by two segments (a
    // square's corner seen from outside), the side of the corner's bisector: the two segments'
    // left normals summed. One segment's own line would call points beyond a convex corner
    // inside, and the flood would leak from there.
    const std::size_t m = d.segments.size();
    if (m == 0) return -1;
    double best = 1e300, best_t = 0;
    std::size_t best_k = 0;
    if (d.loop_index.size() == m) {
        // The same nearest segment, parameter and tie (the lowest k) as the scan (segment_index.h).
        const SegmentIndex::Nearest near = d.loop_index.nearest(p);
        best = near.distance, best_t = near.t, best_k = near.id;
    } else {
        for (std::size_t k = 0; k < m; ++k) {
            double t = 0;
            const double dist = point_segment_distance(p, d.segments[k].a, d.segments[k].b, &t);
            if (dist < best) best = dist, best_t = t, best_k = k;
        }
    }
    auto left = [&](std::size_t k) {
        const Segment& s = d.segments[k];
        return normalized(cross(s.normal, s.b - s.a));
    };
    const Segment& s = d.segments[best_k];
    Vec3 q = s.a + best_t * (s.b - s.a), n = left(best_k);
    if (best_t <= 1e-9) n = n + left((best_k + m - 1) % m), q = s.a;
    else if (best_t >= 1 - 1e-9) n = n + left((best_k + 1) % m), q = s.b;
    return dot(p - q, n) >= 0 ? 1 : -1;
}

void PaintField::build_layer(std::size_t i, const PaintLayer& layer) {
    check_layer(layer);
    publish_layer(i, work_out_layer(i, layer, nullptr));
}

PaintField::Worked PaintField::work_out_layer(std::size_t i, const PaintLayer& layer, FaceTable::Visits* visits) const {
    Worked w;
    LayerData& d = w.d;
    d.kind = layer.kind;
    d.color = layer.color;
    d.half_width = layer.kind == PaintKind::Fill ? 0 : 0.5 * layer.width_mm;
    const bool closed = path_is_closed(layer);
    const std::size_t n = layer.path.size();
    if (layer.visible && n >= (closed ? 3u : 1u)) {
        const std::size_t segs = n == 1 ? 1 : (closed ? n : n - 1);
        std::vector<double> lengths;
        for (std::size_t s = 0; s < segs; ++s) lengths.push_back(norm(layer.path[(s + 1) % n].point - layer.path[s].point));
        std::vector<double> sorted = lengths;
        std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(segs / 2), sorted.end());
        const double gap = 8 * std::max(sorted[segs / 2], 1e-9);
        for (std::size_t s = 0; s < segs; ++s) {
            const SurfaceAnchor &a = layer.path[s], &b = layer.path[(s + 1) % n];
            // An open stroke that left the silhouette and came back has a jump there: do not
            // paint the chord through the air (fills keep it: their loop must stay closed).
            if (d.kind != PaintKind::Fill && lengths[s] > gap) continue;
            d.segments.push_back({a.point, b.point, normalized(a.normal + b.normal)});
        }
    }
    const double reach = d.kind == PaintKind::Fill ? texel_ : d.half_width + texel_;
    // (face, segment) pairs within reach.
    std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
    std::vector<std::uint32_t> near;
    for (std::uint32_t s = 0; s < d.segments.size(); ++s) {
        near.clear();
        const Segment& seg = d.segments[s];
        if (visits) table_.faces_near_segment(seg.a, seg.b, reach, near, *visits);
        else table_.faces_near_segment(seg.a, seg.b, reach, near);
        for (std::uint32_t f : near) {
            if (d.kind != PaintKind::Fill && dot(table_.normal(f), seg.normal) < kMinNormalDot) continue;
            const auto& c = table_.corners(f);
            if (segment_triangle_distance(seg.a, seg.b, c[0], c[1], c[2]) > reach) continue;
            pairs.emplace_back(f, s);
        }
    }
    std::sort(pairs.begin(), pairs.end());
    std::vector<Entry>& entries = w.entries;  // in face order
    std::vector<std::uint32_t>& entry_face = w.entry_face;
    const double half_texel = 0.5 * texel_;
    for (std::size_t k = 0; k < pairs.size();) {
        const std::uint32_t f = pairs[k].first;
        Entry e{static_cast<std::uint32_t>(i), Cover::Partial, static_cast<std::uint32_t>(d.face_segments.size()), 0};
        for (; k < pairs.size() && pairs[k].first == f; ++k) d.face_segments.push_back(pairs[k].second);
        e.count = static_cast<std::uint32_t>(d.face_segments.size()) - e.first;
        const auto& c = table_.corners(f);
        if (d.kind == PaintKind::Fill) {
            double closest = 1e300;
            for (std::uint32_t j = e.first; j < e.first + e.count; ++j) {
                const Segment& s = d.segments[d.face_segments[j]];
                closest = std::min(closest, segment_triangle_distance(s.a, s.b, c[0], c[1], c[2]));
            }
            if (closest >= half_texel) {
                // The path stays clear of the face: one side only.
                if (signed_distance(d, e, table_.centre(f), table_.normal(f)) < 0) {
                    entries.push_back({e.layer, Cover::Partial, e.first, 0});  // marks a barrier face outside
                    entry_face.push_back(f);
                    entries.back().count = 0xffffffffu;  // outside: dropped below
                    continue;
                }
                e.cover = Cover::Full;
            }
        } else {
            // Full when one segment holds all three corners within width/2 − texel/2 (distance to
            // a segment is convex, so the whole triangle is then covered).
            for (std::uint32_t j = e.first; j < e.first + e.count && e.cover == Cover::Partial; ++j) {
                const Segment& s = d.segments[d.face_segments[j]];
                if (dot(table_.normal(f), s.normal) < kMinNormalDot) continue;
                bool all = true;
                for (const Vec3& p : c) all = all && point_segment_distance(p, s.a, s.b) <= d.half_width - half_texel;
                if (all) e.cover = Cover::Full;
            }
        }
        entries.push_back(e);
        entry_face.push_back(f);
    }
    // Fill: flood from the neighbours of the faces the path crosses, inside and outside at once
    // (breadth first, each face taking the side that reaches it first). With a closed barrier the
    // outside front never enters; where the barrier has a gap (a loop closed through the air
    // after running off the silhouette) the two fronts meet half way instead of the fill
    // leaking over the whole object.
    std::vector<std::uint32_t>& inside = w.inside;
    if (d.kind == PaintKind::Fill && !entries.empty()) {
        // The seeds' sides (fill_side: the nearest of all the loop's segments) from a tree over
        // the loop when it is long: O(log m) a seed instead of O(m).
        if (d.segments.size() > indexed_segments_) {
            std::vector<SegmentIndex::Segment> all;
            all.reserve(d.segments.size());
            for (std::uint32_t k = 0; k < d.segments.size(); ++k) all.push_back({k, d.segments[k].a, d.segments[k].b});
            d.loop_index = SegmentIndex(std::move(all));
        }
        std::vector<char> state(table_.size(), 0);  // 1 barrier, 2 inside, 3 outside
        for (std::uint32_t f : entry_face) state[f] = 1;
        std::deque<std::uint32_t> queue;
        for (std::size_t k = 0; k < entries.size(); ++k) {
            const std::uint32_t f = entry_face[k];
            Entry probe = entries[k];
            if (probe.count == 0xffffffffu) continue;
            for (int j = 0; j < 3; ++j) {
                const std::uint32_t g = table_.adjacent(f, j);
                if (g == FaceTable::kNone || state[g] != 0) continue;
                state[g] = fill_side(d, table_.centre(g)) > 0 ? 2 : 3;
                queue.push_back(g);
            }
        }
        while (!queue.empty()) {
            const std::uint32_t f = queue.front();
            queue.pop_front();
            if (state[f] == 2) inside.push_back(f);
            for (int j = 0; j < 3; ++j) {
                const std::uint32_t g = table_.adjacent(f, j);
                if (g == FaceTable::kNone || state[g] != 0) continue;
                state[g] = state[f];
                queue.push_back(g);
            }
        }
    }
    // The crossed faces' entries, without the outside markers, their many segments indexed.
    std::size_t kept = 0;
    for (std::size_t k = 0; k < entries.size(); ++k) {
        if (entries[k].count == 0xffffffffu) continue;
        index_segments(d, entries[k]);
        entries[kept] = entries[k];
        entry_face[kept++] = entry_face[k];
    }
    entries.resize(kept);
    entry_face.resize(kept);
    std::sort(inside.begin(), inside.end());  // here rather than in publish_layer: off the one thread
    return w;
}

void PaintField::publish_layer(std::size_t i, Worked&& w) {
    // Merge crossed faces and inside faces into per_face_ (kept in ascending layer order).
    LayerData& d = w.d;
    auto insert = [&](std::uint32_t f, const Entry& e) {
        auto& v = per_face_[f];
        auto it = std::lower_bound(v.begin(), v.end(), e.layer, [](const Entry& a, std::uint32_t l) { return a.layer < l; });
        v.insert(it, e);
    };
    for (std::size_t k = 0; k < w.entries.size(); ++k) insert(w.entry_face[k], w.entries[k]);
    for (std::uint32_t f : w.inside) insert(f, Entry{static_cast<std::uint32_t>(i), Cover::Full, 0, 0});
    // Both ascending and disjoint (the crossed faces are the flood's barrier).
    d.touched.clear();
    d.touched.reserve(w.entry_face.size() + w.inside.size());
    std::merge(w.entry_face.begin(), w.entry_face.end(), w.inside.begin(), w.inside.end(), std::back_inserter(d.touched));
    layers_[i] = std::move(d);
}

std::vector<std::uint32_t> PaintField::set_layer(std::size_t i, const PaintLayer& layer) {
    if (i >= layers_.size()) throw InvalidInput("paint: no layer " + std::to_string(i));
    std::vector<std::uint32_t> before = layers_[i].touched;
    remove_entries(i);
    build_layer(i, layer);
    std::vector<std::uint32_t> out;
    std::set_union(before.begin(), before.end(), layers_[i].touched.begin(), layers_[i].touched.end(),
                   std::back_inserter(out));
    return out;
}

std::vector<std::uint32_t> PaintField::add_layer(const PaintLayer& layer) {
    layers_.emplace_back();
    try {
        build_layer(layers_.size() - 1, layer);
    } catch (...) {
        layers_.pop_back();
        throw;
    }
    return layers_.back().touched;
}

std::vector<std::uint32_t> PaintField::remove_layer(std::size_t i) {
    if (i >= layers_.size()) throw InvalidInput("paint: no layer " + std::to_string(i));
    std::vector<std::uint32_t> touched = layers_[i].touched;
    remove_entries(i);
    layers_.erase(layers_.begin() + static_cast<std::ptrdiff_t>(i));
    // The layers above move down one: their entries are on the faces they touch.
    for (std::size_t j = i; j < layers_.size(); ++j)
        for (std::uint32_t f : layers_[j].touched)
            for (Entry& e : per_face_[f])
                if (e.layer == j + 1) e.layer = static_cast<std::uint32_t>(j);
    return touched;
}

Color PaintField::color_at(std::uint32_t face, Vec3 w) const {
    const auto& v = per_face_.at(face);
    std::size_t start = 0;
    for (std::size_t k = v.size(); k-- > 0;)
        if (v[k].cover == Cover::Full) {
            start = k;
            break;
        }
    double r = base_.r, g = base_.g, b = base_.b;
    if (v.empty()) return base_;
    const Vec3 p = table_.point(face, w), n = table_.normal(face);
    for (std::size_t k = start; k < v.size(); ++k) {
        const Entry& e = v[k];
        const LayerData& d = layers_[e.layer];
        double cov = 1;
        if (e.cover != Cover::Full) cov = std::clamp(signed_distance(d, e, p, n) / texel_ + 0.5, 0.0, 1.0);
        r += cov * (d.color.r - r);
        g += cov * (d.color.g - g);
        b += cov * (d.color.b - b);
    }
    auto q = [](double x) { return static_cast<std::uint8_t>(std::clamp(std::lround(x), 0L, 255L)); };
    return {q(r), q(g), q(b)};
}

bool PaintField::uniform(std::uint32_t face, Color& color) const {
    const auto& v = per_face_.at(face);
    if (v.empty()) {
        color = base_;
        return true;
    }
    // A full cover on top hides everything below it; a partial one on top shows its edge.
    if (v.back().cover != Cover::Full) return false;
    color = layers_[v.back().layer].color;
    return true;
}

}  // namespace easytoy
