// src/core/doc/commands/pattern_commands.cpp — the patterns op: sets how the sewing patterns are
// made and printed (seam allowance, paper, strain target…) and checks at once that every object
// with seams can be cut into flat pieces, so a seam layout that cannot be flattened is refused
// here with the place a seam is missing, not later when exporting.
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/doc/command_registry.h"
#include "core/doc/commands/object_commands.h"
#include "core/doc/pattern_build.h"
#include "core/doc/pattern_cache.h"
#include "core/mesh/pick.h"
#include "core/mesh/symmetry_plane.h"
#include "core/pattern/pattern_check.h"
#include "core/pattern/sim_mesh.h"
#include "core/pattern/suggest_cut.h"
#include "core/doc/surface_json.h"
#include "core/util/errors.h"
#include "core/util/text.h"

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

// An open seam named `id` through `points` (object-local, border end first): anchored on the
// object's own mesh by closest point, its border end joined onto the nearest anchor of the seams
// it starts from, so that the dart and that seam share a vertex when the surface is cut (a
// T-junction, not a slit a hair away from the border).
// \throw InvalidInput when it is shorter than 0.1 mm
Seam anchored_dart(const SceneObject& o, const MeshPicker& picker, const std::vector<Vec3>& points, std::string id,
                   const Camera& view) {
    Seam dart;
    dart.id = std::move(id);
    dart.view = view;
    for (const Vec3& q : points) {
        const SurfaceHit h = picker.closest_point(q);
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
    if (dart.path.size() < 2) throw InvalidInput("suggest_cut: the dart " + dart.id + " is shorter than 0.1 mm");
    return dart;
}

// The dart Suggest cut proposes for piece `piece` of `o` (built as `op`), as anchored_dart.
// \throw InvalidInput when the piece has no dart to suggest or it is shorter than 0.1 mm
Seam dart_seam(const SceneObject& o, const ObjectPattern& op, std::size_t piece, std::string id, const Camera& view,
               double* length = nullptr) {
    const SuggestedCut cut = suggest_cut(op.cut.patches[piece], op.flats[piece]);
    if (cut.path.size() < 2)
        throw InvalidInput("suggest_cut: piece " + std::to_string(piece + 1) + " of " + in_quotes(o.id) +
                           " has no dart to suggest");
    if (length) *length = cut.length;
    std::vector<Vec3> points;
    for (const CutPoint& c : cut.path) points.push_back(c.position);
    return anchored_dart(o, MeshPicker(*o.mesh), points, std::move(id), view);
}

// `dart` mirrored across `plane` (an open seam named `id`, anchored as anchored_dart). On the
// same piece (`same_piece`: one the plane halves), nullopt when the image comes within
// kMirrorGapMm of the dart anywhere: a dart along the plane is its own mirror, and one whose tip
// reaches the plane (a hemisphere's, to its pole) would meet its image there and cut the piece in
// two. On the twin piece the two may share their border end (a seam on the plane).
std::optional<Seam> mirrored_dart(const SceneObject& o, const Seam& dart, const SymmetryPlane& plane, bool same_piece,
                                  std::string id, const Camera& view) {
    constexpr double kMirrorGapMm = 3.0;
    std::vector<Vec3> points;
    for (const SurfaceAnchor& a : dart.path) points.push_back(plane.mirror(a.point));
    if (same_piece)
        for (const Vec3& q : points)
            for (const SurfaceAnchor& a : dart.path)
                if (norm(q - a.point) < kMirrorGapMm) return std::nullopt;
    return anchored_dart(o, MeshPicker(*o.mesh), points, std::move(id), view);
}

// A point well inside patch `i` (the centroid of the sampled triangle farthest from its
// outline): it tells which patch of a rebuilt cut is that piece, since a dart slits a piece but
// does not move faces to another one, and the patch order of a new cut is not promised.
Vec3 inner_point(const Patch& p) {
    Vec3 best{0, 0, 0};
    double best_d = -1;
    const std::size_t step = std::max<std::size_t>(1, p.triangles.size() / 400);
    for (std::size_t t = 0; t < p.triangles.size(); t += step) {
        const auto& tri = p.triangles[t];
        const Vec3 c = (1.0 / 3) * (p.positions[tri[0]] + p.positions[tri[1]] + p.positions[tri[2]]);
        double d = std::numeric_limits<double>::infinity();
        for (const auto& loop : p.boundary_loops)
            for (std::uint32_t v : loop) d = std::min(d, norm(p.positions[v] - c));
        if (d > best_d) best_d = d, best = c;
    }
    return best;
}

// The patch of `op` with the triangle centroid nearest to `q`.
std::size_t patch_at(const ObjectPattern& op, const Vec3& q) {
    std::size_t best = 0;
    double best_d = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < op.cut.patches.size(); ++i) {
        const Patch& p = op.cut.patches[i];
        for (const auto& tri : p.triangles) {
            const Vec3 c = (1.0 / 3) * (p.positions[tri[0]] + p.positions[tri[1]] + p.positions[tri[2]]);
            if (const double d = norm(c - q); d < best_d) best_d = d, best = i;
        }
    }
    return best;
}

constexpr int kMaxAutoDartsPerPiece = 3;
// auto_darts mirrors a piece's darts onto its mirror image only if their areas agree this well.
constexpr double kTwinAreaTolerance = 0.02;

// The problems the stage checks find in a built pattern set, at most kMaxProblemsPerObject an
// object (then how many more), pieces named as printed.
std::vector<std::string> pattern_problems(const PatternSet& set) {
    constexpr std::size_t kMaxProblemsPerObject = 4;
    std::vector<std::string> out;
    auto add = [&](const StageCheck& c, std::size_t& shown, std::size_t& more) {
        for (const std::string& p : c.problems) {
            if (shown == kMaxProblemsPerObject) {
                ++more;
                continue;
            }
            ++shown;
            out.push_back(p);
        }
    };
    for (const ObjectPattern& op : set.objects) {
        std::size_t shown = 0, more = 0;
        add(check_patches(op.cut.patches, {}, op.object), shown, more);
        add(check_flats(op.cut.patches, op.flats, {}, op.object), shown, more);
        add(check_pairs(op.cut.patches, op.flats, {}, op.object, op.options.seam_names), shown, more);
        if (more) out.push_back(op.object + ": and " + std::to_string(more) + " more problem" + (more == 1 ? "" : "s"));
    }
    std::size_t shown = 0, more = 0;
    add(check_sheets(set.pieces, set.layout), shown, more);
    if (more) out.push_back("layout: and " + std::to_string(more) + " more problem" + (more == 1 ? "" : "s"));
    return out;
}

// The mean strain of the pieces a dart on piece `darted` affects (an index into `inner`, the
// pieces' inner points: the patch order of a new cut is not promised), before and after it: the
// darted one and every piece whose strain it changed by more than 0.01 %. Pieces it leaves alone
// do not count. The mean, not the worst: a dart that relaxes its piece ties the seam it shares to
// a shorter length, so the piece sewn to it gets a little tighter until its own dart (the next
// round) relaxes it too; judged by the worst, a sphere's two halves never got their first dart.
std::pair<double, double> mean_affected(const ObjectPattern& before, const ObjectPattern& after,
                                        const std::vector<Vec3>& inner, std::size_t darted) {
    double sum_before = 0, sum_after = 0;
    int n = 0;
    for (std::size_t j = 0; j < inner.size(); ++j) {
        const double b = before.flats.at(patch_at(before, inner[j])).mean_edge_strain;
        const double a = after.flats.at(patch_at(after, inner[j])).mean_edge_strain;
        if (j != darted && std::abs(a - b) <= 1e-4) continue;
        sum_before += b;
        sum_after += a;
        ++n;
    }
    return {sum_before / std::max(n, 1), sum_after / std::max(n, 1)};
}

// auto_darts: every piece of `o` over the strain target gets the dart Suggest cut proposes, the
// object's patterns are rebuilt and the dart is kept only if that piece's mean strain went down;
// up to kMaxAutoDartsPerPiece darts a piece. Returns the object with the kept darts (its seams
// are ordinary seams); says per piece what was reached.
SceneObject add_auto_darts(const SceneObject& o, const Document& doc, const std::vector<SceneObject>& pending,
                           const PatternSettings& settings, const Camera& view, const StepContext& ctx) {
    SceneObject cur = o;
    PatternSet set = build_patterns(std::vector<SceneObject>{cur}, settings, ctx.progress);
    const std::size_t n = set.objects.at(0).cut.patches.size();
    std::vector<Vec3> inner;
    std::vector<double> start;
    for (std::size_t i = 0; i < n; ++i) {
        inner.push_back(inner_point(set.objects[0].cut.patches[i]));
        start.push_back(set.objects[0].flats[i].mean_edge_strain);
    }
    std::vector<std::string> kept(n), why_stopped(n);
    std::vector<int> darts(n, 0);
    // A mirror-symmetric toy keeps mirrored pieces twins: every dart comes with its mirror image,
    // on the same piece (one that the plane halves) or on the piece's twin, whose own search is
    // then skipped (twin_of: the piece whose darts it got).
    // Of the planes the toy is symmetric about (a sphere has three), the one that pairs the most
    // pieces into twins of the same size (a front and a back half), else the most symmetric.
    const auto& patches = set.objects[0].cut.patches;
    std::vector<double> area(n);
    std::vector<std::size_t> piece_at(n);
    for (std::size_t i = 0; i < n; ++i) {
        piece_at[i] = patch_at(set.objects[0], inner[i]);
        area[i] = fabric_area_mm2({patches[piece_at[i]]});
    }
    // The piece (index into inner) the mirror image of piece i lies on, n if none.
    auto image_of = [&](const SymmetryPlane& plane, std::size_t i) {
        const std::size_t at = patch_at(set.objects[0], plane.mirror(inner[i]));
        for (std::size_t j = 0; j < n; ++j)
            if (piece_at[j] == at) return j;
        return n;
    };
    auto twins = [&](std::size_t i, std::size_t j) {
        return j < n && j != i && std::abs(area[i] - area[j]) <= kTwinAreaTolerance * std::max(area[i], area[j]);
    };
    std::optional<SymmetryPlane> mirror;
    int most = -1;
    for (const SymmetryPlane& plane : find_symmetry_planes(*o.mesh)) {
        int pairs = 0;
        for (std::size_t i = 0; i < n; ++i) pairs += twins(i, image_of(plane, i));
        if (pairs > most) most = pairs, mirror = plane;
    }
    std::vector<std::size_t> twin_of(n, n);  // n: none
    for (std::size_t i = 0; i < n; ++i) {
        if (twin_of[i] < n) {
            why_stopped[i] = "its darts mirror those of " + o.id + " " + std::to_string(twin_of[i] + 1);
            continue;
        }
        std::size_t at = patch_at(set.objects[0], inner[i]);
        // The piece the mirror image of this one is: itself, or its twin (n: none). A twin is
        // one only if it is the same size: the cat's halves are not, its curled tail is on one of
        // them (then each gets its own darts, as without a mirror).
        std::size_t twin = mirror ? image_of(*mirror, i) : n;
        if (twin != i && !twins(i, twin)) twin = n;
        if (twin < n && twin != i) twin_of[twin] = i;  // it gets this piece's darts, mirrored, or none
        // Now, after the darts of the pieces before (they share seams, so their flattening moves).
        double strain = set.objects[0].flats[at].mean_edge_strain;
        for (int k = 0; k < kMaxAutoDartsPerPiece && strain > settings.max_strain; ++k) {
            ctx.poll((i + k / double(kMaxAutoDartsPerPiece)) / double(n));
            SceneObject candidate = cur;
            int added = 1;
            try {
                candidate.seams.push_back(dart_seam(cur, set.objects[0], at, doc.free_seam_label(cur, pending), view));
                if (twin < n)
                    if (std::optional<Seam> m = mirrored_dart(cur, candidate.seams.back(), *mirror, twin == i,
                                                              doc.free_seam_label(candidate, pending), view)) {
                        candidate.seams.push_back(std::move(*m));
                        ++added;
                    }
            } catch (const InvalidInput&) {
                why_stopped[i] = "no further dart to suggest";
                break;
            }
            PatternSet next;
            try {
                next = build_patterns(std::vector<SceneObject>{candidate}, settings, ctx.progress);
            } catch (const OperationCancelled&) {
                throw;
            } catch (const std::exception&) {  // the dart made a piece that cannot be laid flat
                why_stopped[i] = "the next dart would not cut cleanly";
                break;
            }
            if (next.objects.at(0).cut.patches.size() != n) {
                why_stopped[i] = "the next dart would split the piece";
                break;
            }
            const std::size_t next_at = patch_at(next.objects[0], inner[i]);
            const double s = next.objects[0].flats[next_at].mean_edge_strain;
            // Judged by every piece the dart moves, not the darted one alone: the pieces sewn to
            // it are flattened with it (flatten_patches ties the sides of their common seams),
            // so a dart that relaxes its piece can strain a neighbour more than it gains.
            const auto [mean_before, mean_after] = mean_affected(set.objects[0], next.objects[0], inner, i);
            if (!(mean_after < mean_before)) {
                why_stopped[i] = s < strain ? "the next dart would strain the pieces sewn to it more than it relieves"
                                            : "the next dart would not lower the strain";
                break;
            }
            const std::size_t first = candidate.seams.size() - static_cast<std::size_t>(added);
            if (added == 2 && twin != i) {
                // The mirror image went onto the twin piece.
                kept[i] += (kept[i].empty() ? "" : ", ") + candidate.seams[first].id;
                kept[twin] += (kept[twin].empty() ? "" : ", ") + candidate.seams[first + 1].id;
                ++darts[i];
                ++darts[twin];
            } else {
                for (std::size_t d = first; d < candidate.seams.size(); ++d)
                    kept[i] += (kept[i].empty() ? "" : ", ") + candidate.seams[d].id;
                darts[i] += added;
            }
            strain = s;
            cur = std::move(candidate);
            set = std::move(next);
            at = next_at;
        }
    }
    // What was reached, from the final build: a later piece's darts move the pieces it shares seams with.
    for (std::size_t i = 0; i < n; ++i) {
        if (!(start[i] > settings.max_strain)) continue;
        const double strain = set.objects[0].flats[patch_at(set.objects[0], inner[i])].mean_edge_strain;
        char buf[160];
        std::snprintf(buf, sizeof buf, "auto_darts: %s %zu: mean strain %.1f %% -> %.1f %% with %d dart%s", o.id.c_str(),
                      i + 1, 100 * start[i], 100 * strain, darts[i], darts[i] == 1 ? "" : "s");
        std::string msg = buf;
        if (darts[i]) msg += " (" + kept[i] + ")";
        if (strain > settings.max_strain) {
            std::snprintf(buf, sizeof buf, ", still over the %.1f %% target", 100 * settings.max_strain);
            msg += buf;
            msg += ": " + (!why_stopped[i].empty()                ? why_stopped[i]
                           : darts[i] == kMaxAutoDartsPerPiece ? std::to_string(kMaxAutoDartsPerPiece) + " darts is the most added"
                                                               : std::string("the darts of a piece beside it moved it"));
        }
        ctx.warn(msg);
    }
    return cur;
}

// The patterns step: the settings and, with auto_darts, the darts it added, as one undo step.
class PatternsCommand : public Command {
public:
    PatternsCommand(PatternSettings before, PatternSettings after, nlohmann::json step,
                    std::vector<SceneObject> objects_before, std::vector<SceneObject> objects_after)
        : settings_(std::move(before), std::move(after), step), step_(step) {
        if (!objects_after.empty())
            darts_ = std::make_unique<ReplaceObjectsCommand>(std::move(objects_before), std::move(objects_after), step,
                                                             "Pattern settings");
    }
    std::string op() const override { return "patterns"; }
    std::string label() const override { return darts_ ? "Pattern settings and darts" : "Pattern settings"; }
    void apply(Document& doc) override {
        if (darts_) darts_->apply(doc);
        try {
            settings_.apply(doc);
        } catch (...) {
            if (darts_) darts_->revert(doc);
            throw;
        }
    }
    void revert(Document& doc) override {
        settings_.revert(doc);
        try {
            if (darts_) darts_->revert(doc);
        } catch (...) {
            settings_.apply(doc);
            throw;
        }
    }
    nlohmann::json to_json() const override { return step_; }
    void held_meshes(std::vector<const Mesh*>& out) const override {
        if (darts_) darts_->held_meshes(out);
    }
    std::size_t extra_bytes() const override { return 256 + (darts_ ? darts_->extra_bytes() : 0); }

private:
    SetPatternSettingsCommand settings_;
    std::unique_ptr<ReplaceObjectsCommand> darts_;
    nlohmann::json step_;
};

std::unique_ptr<Command> make_patterns(const StepArgs& a, const Document& doc, const StepContext& ctx) {
    a.allow_only({"seam_allowance_mm", "seam_allowance_by_seam", "seam_allowance_by_piece", "paper", "max_strain",
                  "auto_darts", "fabric_width_mm", "one_piece_per_page", "print_texture"});
    nlohmann::json merged = pattern_settings_to_json(doc.pattern_settings());
    for (const auto& [k, v] : a.json().items())
        if (k != "op") merged[k] = v;
    const PatternSettings after = pattern_settings_from_json(merged);
    // auto_darts runs when this step asks for it (not on every later settings change, which would
    // add darts each time): the darts it keeps are ordinary seams of this undo step.
    std::vector<SceneObject> objects_before, objects_after;
    const bool add_darts = a.has("auto_darts") && after.auto_darts;
    if (add_darts) {
        for (const SceneObject& o : doc.objects()) {
            if (!o.visible || !o.mesh || o.seams.empty()) continue;
            SceneObject darted = add_auto_darts(o, doc, objects_after, after, doc.camera(), ctx);
            if (darted.seams.size() == o.seams.size()) continue;
            objects_before.push_back(o);
            objects_after.push_back(std::move(darted));
        }
    }
    // Built with the new settings, so that the exports that follow find them in the document's
    // pattern cache (pattern_cache.h) and do not build them again; a refusal (a patch that is
    // not a disk) comes here, with the place a seam is missing. With new darts the scene this
    // step leaves is built (the exports after it build it again once: the cache holds the
    // document as it is now).
    std::shared_ptr<const PatternSet> set;
    if (objects_after.empty()) {
        set = cached_patterns(doc, after, ctx.progress);
    } else {
        std::vector<SceneObject> scene = doc.objects();
        for (SceneObject& o : scene)
            for (const SceneObject& d : objects_after)
                if (d.id == o.id) o = d;
        set = std::make_shared<const PatternSet>(build_patterns(scene, after, ctx.progress));
    }
    // What the maker needs to hear: which pieces will not lie as the model does (how many to cut
    // is printed on each piece).
    for (std::size_t i = 0; i < set->pieces.size(); ++i) {
        const PatternPiece& p = set->pieces[i];
        const auto [object, patch] = set->piece_source[i];
        const double strain = set->objects[object].flats[patch].mean_edge_strain;
        if (p.duplicate_of >= 0 || !(strain > after.max_strain)) continue;
        char buf[64];
        std::snprintf(buf, sizeof buf, "mean strain %.1f %% exceeds the %.1f %% target", 100 * strain,
                      100 * after.max_strain);
        ctx.warn(p.name + ": " + buf + ": add darts or seams (Suggest cut in the Patterns dock)");
    }
    // And what would make a piece hard to cut or sew: each stage's check (pattern_check.h).
    for (const std::string& problem : pattern_problems(*set)) ctx.warn(problem);
    return std::make_unique<PatternsCommand>(doc.pattern_settings(), after, a.json(), std::move(objects_before),
                                             std::move(objects_after));
}

// suggest_cut {object, [piece]}: the dart "Suggest cut" proposes for a piece (pattern/
// suggest_cut.h; default: the object's piece with the highest mean strain), added as an open
// seam from the piece's border to the tip (dart_seam).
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
    const std::string id = a.has("id") ? a.string("id") : doc.free_seam_label(o);
    if (std::any_of(o.seams.begin(), o.seams.end(), [&](const Seam& sm) { return sm.id == id; }))
        throw InvalidInput("suggest_cut: object " + in_quotes(o.id) + " already has a seam named " + in_quotes(id));
    double length = 0;
    Seam dart = dart_seam(o, op, piece, id, doc.camera(), &length);
    char buf[128];
    std::snprintf(buf, sizeof buf, "dart %s on %s %zu: %.1f mm into the strain peak", dart.id.c_str(), o.id.c_str(),
                  piece + 1, length);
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
