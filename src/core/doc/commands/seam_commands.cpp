// src/core/doc/commands/seam_commands.cpp — sewing lines as commands (issue "2D sewing
// patterns"): seam draws one on the surface (or takes an object's silhouette as the classic
// front/back split, or the loops where parts were merged into it), seam_edit removes one (and a saved opening it leaves stale). Seams snap to the ends of existing seams
// so loops close; the surface path is projected when the command is made.
#include <nlohmann/json.hpp>

#include <algorithm>

#include "core/doc/command_registry.h"
#include "core/doc/commands/boolean_commands.h"
#include "core/doc/commands/object_commands.h"
#include "core/doc/pattern_build.h"
#include "core/util/progress.h"
#include "core/pattern/seam_project.h"
#include "core/util/errors.h"
#include "core/util/text.h"

namespace easytoy {

namespace {

constexpr double kSeamSpacingMm = 1.0;
// A seam end this close (view-plane mm at zoom 1, about 6 px on a 900 px high view) snaps.
constexpr double kSnapMm = 2.0;

// The step's `id`, or the first label free in the whole scene (Document::free_seam_label).
std::string new_seam_id(const StepArgs& a, const SceneObject& o, const Document& doc) {
    if (a.has("id")) {
        const std::string id = a.string("id");
        if (id.empty()) throw InvalidInput("field \"id\" is empty");
        if (std::any_of(o.seams.begin(), o.seams.end(), [&](const Seam& s) { return s.id == id; }))
            throw InvalidInput("object " + in_quotes(o.id) + " already has a seam named " + in_quotes(id));
        return id;
    }
    return doc.free_seam_label(o);
}

// An end of a new open seam that lands near any existing seam (not only its ends: a dart starts
// on the piece's border) is joined onto that seam's nearest anchor, so the two share a vertex
// when the surface is cut. Distances are on the view plane.
void join_ends_to_seams(std::vector<SurfaceAnchor>& path, const SeamEndSnap& snapped, const std::vector<Seam>& seams,
                        const Camera& view, const Affine& to_world, double snap_mm) {
    if (path.size() < 2) return;
    auto join = [&](bool front) {
        const SurfaceAnchor& end = front ? path.front() : path.back();
        const Vec2 at = view.to_view(to_world.apply(end.point));
        const SurfaceAnchor* best = nullptr;
        double best_d = snap_mm;
        for (const Seam& sm : seams)
            for (const SurfaceAnchor& q : sm.path) {
                const double d = norm(view.to_view(to_world.apply(q.point)) - at);
                if (d < best_d) best_d = d, best = &q;
            }
        if (!best) return;
        if (norm(best->point - end.point) < 1e-9) return;
        // Replace the end when it is that close anyway, else add the joint beyond it.
        if (best_d < 0.25 * kSeamSpacingMm) {
            (front ? path.front() : path.back()) = *best;
        } else if (front) {
            path.insert(path.begin(), *best);
        } else {
            path.push_back(*best);
        }
    };
    if (!snapped.start) join(true);
    if (!snapped.end) join(false);
}

// `{"op": "seam", "joins": OBJECT}`: a closed seam along every join of the object (where parts
// were merged into it) that is not one already, so each limb, ear or head is its own piece.
std::unique_ptr<Command> make_join_seams(const StepArgs& a, const Document& doc) {
    a.allow_only({"joins"});
    const SceneObject& o = doc.object(a.string("joins"));
    if (o.joins.empty())
        throw InvalidInput("object " + in_quotes(o.id) +
                           " has no joins: only parts merged into it, and not cut or merged over since, have them");
    SceneObject after = o;
    std::string labels;
    // A join is a seam already when a closed seam runs through the same points (the two are
    // anchored apart, so their faces may differ where a point is on an edge).
    auto same_points = [](const Seam& s, const Seam& j) {
        if (!s.closed || s.path.size() != j.path.size()) return false;
        for (std::size_t i = 0; i < j.path.size(); ++i)
            if (norm(s.path[i].point - j.path[i].point) > 1e-3) return false;
        return true;
    };
    for (const Seam& j : o.joins) {
        if (std::any_of(after.seams.begin(), after.seams.end(), [&](const Seam& s) { return same_points(s, j); })) continue;
        Seam s;
        s.closed = true;
        s.view = doc.camera();
        s.path = j.path;
        s.id = doc.free_seam_label(after);
        labels += (labels.empty() ? "" : ", ") + s.id;
        after.seams.push_back(std::move(s));
    }
    if (labels.empty()) throw InvalidInput("every join of " + in_quotes(o.id) + " is a seam already");
    std::vector<SceneObject> b{o}, c{std::move(after)};
    return std::make_unique<ReplaceObjectsCommand>(std::move(b), std::move(c), a.json(),
                                                   "Seams " + labels + " where parts join on " + o.id);
}

std::unique_ptr<Command> make_seam(const StepArgs& a, const Document& doc, const StepContext& ctx) {
    if (a.has("joins")) return make_join_seams(a, doc);
    a.allow_only({"points", "closed", "outline", "object", "id"});
    ctx.poll(0);
    Seam s;
    s.view = doc.camera();
    const SceneObject* o = nullptr;
    if (a.has("outline")) {
        if (a.has("points")) throw InvalidInput("a seam has either \"points\" or \"outline\", not both");
        o = &doc.object(a.string("outline"));
        s.outline = true;
        s.closed = true;
        s.path = outline_seam(*o->mesh, o->transform, s.view);
    } else {
        std::vector<Vec2> pts = a.points("points", 2, 100'000);
        s.closed = a.boolean_or("closed", false);
        if (s.closed && pts.size() < 3) throw InvalidInput("a closed seam needs at least 3 points");
        if (a.has("object")) {
            o = &doc.object(a.string("object"));
        } else {
            auto id = object_under_stroke(doc, pts);
            if (!id) throw InvalidInput("the seam does not touch any object: draw it on the surface");
            o = &doc.object(*id);
        }
        ctx.poll(0.3);
        SeamEndSnap snap;
        if (!s.closed) snap = snap_to_seam_ends(pts, o->seams, s.view, o->transform, kSnapMm / s.view.zoom);
        s.points = pts;
        try {
            s.path = project_seam(*o->mesh, o->transform, s.view, pts, s.closed, kSeamSpacingMm);
            attach_snapped_ends(s.path, snap);
            if (!s.closed) join_ends_to_seams(s.path, snap, o->seams, s.view, o->transform, kSnapMm / s.view.zoom);
        } catch (const InvalidInput& e) {
            throw InvalidInput(std::string("field \"points\": ") + e.what() + " (object " + in_quotes(o->id) + ")");
        }
    }
    ctx.poll(0.9);
    s.id = new_seam_id(a, *o, doc);
    SceneObject after = *o;
    const std::string label = "Seam " + s.id + " on " + o->id;
    after.seams.push_back(std::move(s));
    std::vector<SceneObject> b{*o}, c{std::move(after)};
    return std::make_unique<ReplaceObjectsCommand>(std::move(b), std::move(c), a.json(), label);
}

// A saved opening (the `opening` op) that the seam edit leaves stale is dropped, with a warning,
// so that the default rule places the object's opening again: one on the removed seam, or one
// the object's pieces no longer hold (its seam now a dart, or shorter than the opening: what
// place_opening refuses). A build that fails for another reason (a piece no longer a disk) is
// left for the patterns step to report, the opening kept.
void drop_stale_opening(SceneObject& after, const std::string& removed, const Document& doc, const StepContext& ctx) {
    if (after.opening.seam.empty()) return;
    const std::string was = "the opening saved on seam " + after.opening.seam + " of " + after.id;
    if (after.opening.seam == removed) {
        after.opening = {};
        ctx.warn(was + " went with the seam: the default rule places the opening now");
        return;
    }
    if (after.seams.empty()) return;
    try {
        build_patterns(std::vector<SceneObject>{after}, doc.pattern_settings(), ctx.progress);
    } catch (const InvalidInput& e) {
        SceneObject without = after;
        without.opening = {};
        try {
            build_patterns(std::vector<SceneObject>{without}, doc.pattern_settings(), ctx.progress);
        } catch (const OperationCancelled&) {
            throw;
        } catch (const Error&) {
            return;  // not the opening's fault
        }
        after.opening = {};
        ctx.warn(was + " no longer fits (" + e.what() + "): the default rule places the opening now");
    } catch (const OperationCancelled&) {
        throw;
    } catch (const Error&) {
        // A cut that is not into disks: the patterns step says where a seam is needed.
    }
}

std::unique_ptr<Command> make_seam_edit(const StepArgs& a, const Document& doc, const StepContext& ctx) {
    a.allow_only({"object", "seam", "remove"});
    const SceneObject& o = doc.object(a.string("object"));
    const std::string id = a.string("seam");
    auto it = std::find_if(o.seams.begin(), o.seams.end(), [&](const Seam& s) { return s.id == id; });
    if (it == o.seams.end()) {
        std::string names;
        for (const Seam& s : o.seams) names += (names.empty() ? "" : ", ") + s.id;
        throw InvalidInput("object " + in_quotes(o.id) + " has no seam named " + in_quotes(id) +
                           (names.empty() ? " (it has no seams)" : " (it has: " + names + ")"));
    }
    if (!a.boolean_or("remove", false)) throw InvalidInput("seam_edit needs \"remove\": true");
    SceneObject after = o;
    after.seams.erase(after.seams.begin() + (it - o.seams.begin()));
    drop_stale_opening(after, id, doc, ctx);
    std::vector<SceneObject> b{o}, c{std::move(after)};
    return std::make_unique<ReplaceObjectsCommand>(std::move(b), std::move(c), a.json(), "Remove seam " + id);
}

}  // namespace

void register_seam_commands(CommandRegistry& r) {
    r.add("seam", make_seam);
    r.add("seam_edit", make_seam_edit);
}

}  // namespace easytoy
