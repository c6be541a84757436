// src/core/doc/commands/pattern_commands.cpp — the patterns op: sets how the sewing patterns are
// made and printed (seam allowance, paper, strain target…) and checks at once that every object
// with seams can be cut into flat pieces, so a seam layout that cannot be flattened is refused
// here with the place a seam is missing, not later when exporting.
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <limits>

#include "core/doc/command_registry.h"
#include "core/doc/commands/object_commands.h"
#include "core/doc/pattern_build.h"
#include "core/mesh/pick.h"
#include "core/pattern/suggest_cut.h"
#include "core/doc/surface_json.h"
#include "core/util/errors.h"

namespace easytoy {

namespace {

class SetPatternSettingsCommand : public Command {
public:
    SetPatternSettingsCommand(PatternSettings before, PatternSettings after, nlohmann::json step)
        : before_(std::move(before)), after_(std::move(after)), step_(std::move(step)) {}
    std::string op() const override { return "patterns"; }
    std::string label() const override { return "Pattern settings"; }
    void apply(Document& doc) override { doc.set_pattern_settings(after_); }
    void revert(Document& doc) override { doc.set_pattern_settings(before_); }
    nlohmann::json to_json() const override { return step_; }

private:
    PatternSettings before_, after_;
    nlohmann::json step_;
};

std::unique_ptr<Command> make_patterns(const StepArgs& a, const Document& doc, const StepContext& ctx) {
    a.allow_only({"seam_allowance_mm", "seam_allowance_by_seam", "seam_allowance_by_piece", "paper", "max_strain",
                  "auto_darts", "fabric_width_mm", "one_piece_per_page"});
    nlohmann::json merged = pattern_settings_to_json(doc.pattern_settings());
    for (const auto& [k, v] : a.json().items())
        if (k != "op") merged[k] = v;
    const PatternSettings after = pattern_settings_from_json(merged);
    if (after.auto_darts)
        throw NotImplemented("\"auto_darts\": true is not built yet: use the Suggest cut tool on a piece instead");
    // Whether the seams cut the surface into flat pieces does not depend on the settings: the
    // document as it is answers it. The pieces are rebuilt from the seams whenever exported.
    const PatternSet set = build_patterns(doc, ctx.progress);
    // What the maker needs to hear: which pieces will not lie as the model does (how many to cut
    // is printed on each piece).
    for (std::size_t i = 0; i < set.pieces.size(); ++i) {
        const PatternPiece& p = set.pieces[i];
        const auto [object, patch] = set.piece_source[i];
        const double strain = set.objects[object].flats[patch].mean_edge_strain;
        if (p.duplicate_of >= 0 || !(strain > after.max_strain)) continue;
        char buf[64];
        std::snprintf(buf, sizeof buf, "mean strain %.1f %% exceeds the %.1f %% target", 100 * strain,
                      100 * after.max_strain);
        ctx.warn(p.name + ": " + buf + ": add darts or seams (Suggest cut in the Patterns dock)");
    }
    return std::make_unique<SetPatternSettingsCommand>(doc.pattern_settings(), after, a.json());
}

std::string in_quotes(const std::string& s) { return "\"" + s + "\""; }

// A free seam label (A, B, … Z, AA, …) on the object.
std::string free_seam_label(const SceneObject& o) {
    for (std::size_t i = 0;; ++i) {
        std::string id;
        for (std::size_t n = i + 1; n > 0; n = (n - 1) / 26) id.insert(id.begin(), static_cast<char>('A' + (n - 1) % 26));
        if (std::none_of(o.seams.begin(), o.seams.end(), [&](const Seam& sm) { return sm.id == id; })) return id;
    }
}

// suggest_cut {object, [piece]}: the dart "Suggest cut" proposes for a piece (pattern/
// suggest_cut.h; default: the object's piece with the highest mean strain), added as an open
// seam from the piece's border to the tip. The path is anchored on the object's own mesh by
// closest point; its border end is joined onto the nearest anchor of the seam it starts from,
// so that the dart and that seam share a vertex when the surface is cut (a T-junction, not a
// slit a hair away from the border).
std::unique_ptr<Command> make_suggest_cut(const StepArgs& a, const Document& doc, const StepContext& ctx) {
    a.allow_only({"object", "piece", "id"});
    const SceneObject& o = doc.object(a.string("object"));
    if (o.seams.empty())
        throw InvalidInput("suggest_cut: object " + in_quotes(o.id) + " has no seams: a dart starts on a piece's border "
                           "(add a seam first, e.g. {\"op\": \"seam\", \"outline\": " + in_quotes(o.id) + "})");
    const PatternSet set = build_patterns(std::vector<SceneObject>{o}, doc.pattern_settings(), ctx.progress);
    const ObjectPattern& op = set.objects.at(0);
    std::size_t piece = 0;
    if (a.has("piece")) {
        const long long k = a.integer_or("piece", 1);
        if (k < 1 || static_cast<std::size_t>(k) > op.cut.patches.size())
            throw InvalidInput("suggest_cut: object " + in_quotes(o.id) + " has pieces 1 to " +
                               std::to_string(op.cut.patches.size()) + ", not " + std::to_string(k));
        piece = static_cast<std::size_t>(k - 1);
    } else {
        for (std::size_t i = 1; i < op.flats.size(); ++i)
            if (op.flats[i].mean_edge_strain > op.flats[piece].mean_edge_strain) piece = i;
    }
    const SuggestedCut cut = suggest_cut(op.cut.patches[piece], op.flats[piece]);
    if (cut.path.size() < 2)
        throw InvalidInput("suggest_cut: piece " + std::to_string(piece + 1) + " of " + in_quotes(o.id) +
                           " has no dart to suggest");
    const MeshPicker picker(*o.mesh);
    Seam dart;
    dart.id = a.has("id") ? a.string("id") : free_seam_label(o);
    if (std::any_of(o.seams.begin(), o.seams.end(), [&](const Seam& sm) { return sm.id == dart.id; }))
        throw InvalidInput("suggest_cut: object " + in_quotes(o.id) + " already has a seam named " + in_quotes(dart.id));
    dart.view = doc.camera();
    for (const CutPoint& c : cut.path) {
        const SurfaceHit h = picker.closest_point(c.position);
        const auto cn = o.mesh->corners(h.face);
        const Vec3 p0 = o.mesh->position(cn[0]), p1 = o.mesh->position(cn[1]), p2 = o.mesh->position(cn[2]);
        SurfaceAnchor s{static_cast<std::uint32_t>(h.face.idx()), h.barycentric, h.point, normalized(cross(p1 - p0, p2 - p0))};
        // Points closer than a tenth of a mm add nothing but slivers.
        if (!dart.path.empty() && norm(dart.path.back().point - s.point) < 0.1) continue;
        dart.path.push_back(s);
    }
    // The border end onto the nearest anchor of the seams it starts from.
    const SurfaceAnchor* best = nullptr;
    double best_d = std::numeric_limits<double>::infinity();
    for (const Seam& sm : o.seams)
        for (const SurfaceAnchor& q : sm.path)
            if (const double d = norm(q.point - dart.path.front().point); d < best_d) best_d = d, best = &q;
    if (best) {
        if (dart.path.size() > 1 && norm(dart.path[1].point - best->point) < norm(dart.path[1].point - dart.path[0].point))
            dart.path.front() = *best;
        else
            dart.path.insert(dart.path.begin(), *best);
    }
    if (dart.path.size() < 2)
        throw InvalidInput("suggest_cut: the dart of piece " + std::to_string(piece + 1) + " of " + in_quotes(o.id) +
                           " is shorter than 0.1 mm");
    char buf[128];
    std::snprintf(buf, sizeof buf, "dart %s on %s %zu: %.1f mm into the strain peak", dart.id.c_str(), o.id.c_str(),
                  piece + 1, cut.length);
    ctx.warn(buf);
    SceneObject after = o;
    const std::string label = "Dart " + dart.id + " on " + o.id;
    after.seams.push_back(std::move(dart));
    std::vector<SceneObject> b{o}, c{std::move(after)};
    return std::make_unique<ReplaceObjectsCommand>(std::move(b), std::move(c), a.json(), label);
}

}  // namespace

void register_pattern_commands(CommandRegistry& r) {
    r.add("patterns", make_patterns);
    r.add("suggest_cut", make_suggest_cut);
}

}  // namespace easytoy
