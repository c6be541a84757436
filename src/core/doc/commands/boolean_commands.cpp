#include "core/doc/commands/boolean_commands.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "core/doc/command_registry.h"
#include "core/doc/commands/curve_commands.h"
#include "core/doc/commands/object_commands.h"
#include "core/doc/commands/surface_carry.h"
#include "core/mesh/faces_under.h"
#include "core/ops/boolean.h"
#include "core/ops/cut.h"
#include "core/util/errors.h"
#include "core/util/limits.h"
#include "core/util/text.h"

namespace easytoy {

std::optional<ObjectHit> pick_object(const Document& doc, Vec2 uv) {
    const Ray ray = doc.camera().ray(uv);
    std::optional<ObjectHit> best;
    for (const SceneObject& o : doc.objects()) {
        if (!o.visible || !o.mesh) continue;
        if (auto hit = first_hit(*o.mesh, o.transform, ray); hit && (!best || hit->distance < best->hit.distance))
            best = ObjectHit{o.id, *hit};
    }
    return best;
}

std::optional<std::string> object_under_stroke(const Document& doc, const std::vector<Vec2>& stroke) {
    if (stroke.empty()) return std::nullopt;
    // Points spread evenly along the stroke's length.
    std::vector<double> at{0};
    for (std::size_t i = 1; i < stroke.size(); ++i) at.push_back(at.back() + norm(stroke[i] - stroke[i - 1]));
    std::vector<Vec2> samples;
    const int n = 64;
    for (int k = 0; k < n; ++k) {
        const double s = at.back() * k / (n - 1);
        std::size_t i = static_cast<std::size_t>(std::upper_bound(at.begin(), at.end(), s) - at.begin());
        i = std::clamp<std::size_t>(i, 1, stroke.size() - 1);
        if (stroke.size() == 1) {
            samples.push_back(stroke[0]);
            continue;
        }
        const double len = at[i] - at[i - 1];
        const double t = len > 0 ? (s - at[i - 1]) / len : 0;
        samples.push_back(stroke[i - 1] + t * (stroke[i] - stroke[i - 1]));
    }
    const Camera& cam = doc.camera();
    std::map<std::string, int> votes;
    // One picker per object, over the faces under the stroke only (a sample lies on it, inside
    // its points' bounding box), then the nearest hit per sample.
    std::vector<std::pair<std::string, MeshPicker>> pickers;
    for (const SceneObject& o : doc.objects())
        if (o.visible && o.mesh)
            pickers.emplace_back(o.id, MeshPicker(*o.mesh, faces_under_points(*o.mesh, o.transform, cam, stroke, 1e-3), o.transform));
    for (Vec2 p : samples) {
        const Ray ray = cam.ray(p);
        const std::string* best = nullptr;
        double best_d = 0;
        for (const auto& [id, picker] : pickers)
            if (auto hit = picker.first_hit(ray); hit && (!best || hit->distance < best_d)) {
                best = &id;
                best_d = hit->distance;
            }
        if (best) ++votes[*best];
    }
    if (votes.empty()) return std::nullopt;
    auto it = std::max_element(votes.begin(), votes.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
    return it->first;
}

MirrorPlane mirror_plane_from_view(const Camera& camera, Vec2 a, Vec2 b, Vec2 keep) {
    const Vec2 d = b - a;
    const double len = norm(d);
    if (!(len > 1e-6)) throw InvalidInput("the mirror line's two points are the same: click two different points");
    Vec2 n{-d.y / len, d.x / len};
    const double side = dot(n, keep - a);
    if (!(std::abs(side) > 1e-9)) throw InvalidInput("the point for the side to keep lies on the mirror line: click beside it");
    if (side < 0) n = -1.0 * n;
    return MirrorPlane{camera.to_world(a), n.x * camera.u_axis() + n.y * camera.v_axis()};
}

namespace {

// An edited object no longer follows the curve it was inflated from.
SceneObject baked(const SceneObject& o, Mesh mesh) {
    SceneObject n = o;
    n.mesh = std::make_shared<const Mesh>(std::move(mesh));
    bake_curves(n);
    return n;
}

std::unique_ptr<Command> make_merge_command(const StepArgs& a, const Document& doc, const StepContext& ctx) {
    a.allow_only({"stroke", "blend", "blend_radius_mm"});
    const std::vector<Vec2> stroke = a.points("stroke", 2, 100'000);
    // Each pick tests every triangle of every object (tens of ms for 500k faces): the cancel is
    // looked at between them.
    const auto first = pick_object(doc, stroke.front());
    ctx.poll(0);
    const auto last = pick_object(doc, stroke.back());
    ctx.poll(0);
    if (!first)
        throw InvalidInput("the stroke's first end is not on any object — start it on one of the two parts to merge");
    if (!last)
        throw InvalidInput("the stroke's second end is not on any object — end it on the other part to merge");
    if (first->id == last->id)
        throw InvalidInput("both ends of the stroke are on " + in_quotes(first->id) +
                           " — end it on the other part, near where they meet");
    const SceneObject& keep = doc.object(first->id);
    const SceneObject& other = doc.object(last->id);
    // The other part in the kept one's local coordinates, so the kept mesh is not moved at all.
    const Affine other_to_keep = keep.transform.inverse().compose(other.transform);
    Mesh b = *other.mesh;
    b.transform(other_to_keep);
    MergeOptions options;
    options.blend = a.boolean_or("blend", true);
    options.blend_radius_mm = a.number_or("blend_radius_mm", 0.0);
    // Under half a millimetre the fillet's re-meshing (at half the radius) would make millions of
    // triangles along the seam; over the largest part it is the whole part.
    if (a.has("blend_radius_mm") && !(options.blend_radius_mm >= kMinBlendRadiusMm && options.blend_radius_mm <= kMaxPartSizeMm))
        throw InvalidInput("field \"blend_radius_mm\" must be from " + format_mm(kMinBlendRadiusMm) + " to " +
                           format_mm(kMaxPartSizeMm));
    options.names = {in_quotes(keep.id), in_quotes(other.id)};
    options.progress = [&ctx](double f) { return !ctx.progress || ctx.progress(0.9 * f); };
    MergeResult r = merge(*keep.mesh, b, options);
    ctx.poll(0.9);
    for (const std::string& note : r.notes) ctx.warn(note);
    std::vector<SceneObject> before{keep, other}, after{baked(keep, std::move(r.mesh))};
    // The other part's sketch is inside the merged one now too.
    SceneObject other_baked = other;
    bake_curves(other_baked);
    std::vector<std::string>& drawn_from = after.front().drawn_from;
    for (const std::string& id : other_baked.drawn_from)
        if (std::find(drawn_from.begin(), drawn_from.end(), id) == drawn_from.end()) drawn_from.push_back(id);
    carry_merged(keep, other, other_to_keep, after.front());
    if (const std::size_t lost = add_merge_joins(after.front(), r.curves, r.blend_radius_mm))
        ctx.warn(std::to_string(lost) + " of the " + std::to_string(r.curves.size()) + " places where " + other.id + " meets " +
                 keep.id + " could not be kept as a join (the fillet moved the surface too far from it): Seams where parts "
                 "join will not sew there");
    ctx.poll(1.0);
    return std::make_unique<ReplaceObjectsCommand>(std::move(before), std::move(after), a.json(),
                                                   "Merge " + other.id + " into " + keep.id, false);
}

std::unique_ptr<Command> make_cut_command(const StepArgs& a, const Document& doc, const StepContext& ctx) {
    a.allow_only({"stroke", "keep", "object", "id"});
    const std::vector<Vec2> stroke = a.points("stroke", 2, 100'000);
    const CutKeep keep = parse_cut_keep(a.string_or("keep", "right"));
    std::string id;
    if (a.has("object")) {
        id = a.string("object");
    } else {
        auto under = object_under_stroke(doc, stroke);
        if (!under) throw InvalidInput("the cut stroke does not cross any object — draw it across the object's outline");
        id = *under;
    }
    const SceneObject& o = doc.object(id);
    std::string other_id;
    if (a.has("id")) {
        if (keep != CutKeep::Both) throw InvalidInput("field \"id\" names the second part: it needs \"keep\": \"both\"");
        other_id = check_new_id(a, doc);
    } else if (keep == CutKeep::Both) {
        other_id = doc.unique_id(o.id + "_cut");
    }
    const Affine to_view = view_plane_frame(doc.camera()).inverse().compose(o.transform);
    CutOptions options;
    options.name = in_quotes(o.id);
    options.progress = [&ctx](double f) { return !ctx.progress || ctx.progress(0.9 * f); };
    CutResult r = cut(*o.mesh, to_view, stroke, options);
    ctx.poll(0.9);
    std::vector<SceneObject> after;
    std::string label = "Cut " + o.id;
    switch (keep) {
        case CutKeep::Right: after.push_back(baked(o, std::move(r.right))); break;
        case CutKeep::Left: after.push_back(baked(o, std::move(r.left))); break;
        case CutKeep::Larger:
            after.push_back(baked(o, r.volume_right >= r.volume_left ? std::move(r.right) : std::move(r.left)));
            break;
        case CutKeep::Both: {
            after.push_back(baked(o, std::move(r.right)));
            SceneObject second = baked(o, std::move(r.left));
            second.id = other_id;
            after.push_back(std::move(second));
            label = "Cut " + o.id + " in two";
            break;
        }
    }
    for (SceneObject& part : after) carry_surface(o, part);
    ctx.poll(1.0);
    std::vector<SceneObject> before{o};
    return std::make_unique<ReplaceObjectsCommand>(std::move(before), std::move(after), a.json(), label, false);
}

std::unique_ptr<Command> make_symmetrize_command(const StepArgs& a, const Document& doc, const StepContext& ctx) {
    a.allow_only({"line", "keep", "object", "smooth_seam"});
    if (!a.has("keep")) throw InvalidInput("missing field \"keep\": a point [u, v] on the side to keep (or \"left\"/\"right\")");
    std::string id;
    MirrorPlane plane;
    if (a.json()["keep"].is_string()) {
        // The one-click form: about the object's centre plane in the front view (x = centre).
        const std::string side = a.string("keep");
        if (side != "left" && side != "right")
            throw InvalidInput("field \"keep\" is a point [u, v], or \"left\" / \"right\" (of the front view)");
        if (a.has("line")) throw InvalidInput("field \"line\" goes with a point \"keep\" [u, v], not with \"" + side + "\"");
        id = a.string("object");
        auto [lo, hi] = doc.object(id).world_mesh().bounds();
        plane = {0.5 * (lo + hi), side == "left" ? Vec3{-1, 0, 0} : Vec3{1, 0, 0}};
    } else {
        const std::vector<Vec2> line = a.points("line", 2, 2);
        const Vec2 keep = a.vec2("keep");
        plane = mirror_plane_from_view(doc.camera(), line[0], line[1], keep);
        if (a.has("object")) {
            id = a.string("object");
        } else if (auto hit = pick_object(doc, keep)) {
            id = hit->id;
        } else if (auto crossed = object_under_stroke(doc, line)) {
            id = *crossed;
        } else {
            throw InvalidInput("there is no object under the point to keep or along the mirror line");
        }
    }
    const SceneObject& o = doc.object(id);
    SymmetrizeOptions options;
    options.name = in_quotes(o.id);
    options.smooth_seam = a.boolean_or("smooth_seam", true);
    options.progress = [&ctx](double f) { return !ctx.progress || ctx.progress(0.8 * f); };
    ctx.poll(0);
    SymmetrizeResult r = symmetrize(o.world_mesh(), plane, options);
    ctx.poll(0.8);
    for (const std::string& note : r.notes) ctx.warn(note);
    // Back into the object's local coordinates: its placement (and so its handles) stays.
    const Affine to_local = o.transform.inverse();
    r.mesh.transform(to_local);
    std::vector<SceneObject> before{o}, after{baked(o, std::move(r.mesh))};
    // The plane in local coordinates: a point on it and its normal (inverse transpose).
    const Vec3 p_local = to_local.apply(plane.point);
    // Normals map to local coordinates with the inverse transpose of to_local, i.e. M^T.
    const Affine& m = o.transform;
    const Vec3 n = plane.normal;
    const Vec3 n_local{m.m[0] * n.x + m.m[3] * n.y + m.m[6] * n.z, m.m[1] * n.x + m.m[4] * n.y + m.m[7] * n.z,
                       m.m[2] * n.x + m.m[5] * n.y + m.m[8] * n.z};
    if (const std::size_t lost = carry_mirrored(o, p_local, n_local, after.front()))
        ctx.warn(std::to_string(lost) + (lost == 1 ? " join" : " joins") + " of " + o.id +
                 " (where parts were merged) could not be mirrored and went: it crossed the mirror plane more than twice "
                 "or was cut away; Seams where parts join will not sew there");
    ctx.poll(1.0);
    return std::make_unique<ReplaceObjectsCommand>(std::move(before), std::move(after), a.json(), "Symmetrize " + o.id,
                                                   false);
}

}  // namespace

void register_boolean_commands(CommandRegistry& r) {
    r.add("merge", make_merge_command);
    r.add("cut", make_cut_command);
    r.add("symmetrize", make_symmetrize_command);
}

}  // namespace easytoy
