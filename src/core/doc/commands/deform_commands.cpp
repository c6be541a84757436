// src/core/doc/commands/deform_commands.cpp — deform_disk, deform_articulate, deform_box.
// Each factory does the whole deformation up front on a copy of the object's mesh (so a bad step
// leaves the document as it was) and returns a ReplaceObjectsCommand; undo swaps the old mesh
// back. A deformed object no longer follows its source curve (the deformation bakes it).
#include "core/doc/commands/deform_commands.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <limits>

#include "core/doc/command_registry.h"
#include "core/doc/commands/curve_commands.h"
#include "core/doc/commands/object_commands.h"
#include "core/mesh/pick.h"
#include "core/ops/deform_articulate.h"
#include "core/ops/deform_check.h"
#include "core/ops/deform_disk.h"
#include "core/ops/region.h"
#include "core/util/errors.h"

namespace easytoy {

std::optional<ScenePick> pick_surface(const Document& doc, Vec2 uv, const std::string& only) {
    const Ray ray = doc.camera().ray(uv);
    std::optional<ScenePick> best;
    double best_distance = std::numeric_limits<double>::infinity();
    for (const SceneObject& o : doc.objects()) {
        if (!o.visible || !o.mesh || o.mesh->empty()) continue;
        if (!only.empty() && o.id != only) continue;
        if (auto hit = first_hit(*o.mesh, o.transform, ray); hit && hit->distance < best_distance) {
            best_distance = hit->distance;
            best = ScenePick{o.id, hit->face, hit->point, o.transform.inverse().apply(hit->point)};
        }
    }
    return best;
}

Affine object_to_view(const SceneObject& object, const Camera& camera) {
    return view_plane_frame(camera).inverse().compose(object.transform);
}

BoxLattice object_box_lattice(const SceneObject& object, const Camera& camera, Vec2 axis_from, Vec2 axis_to, int nu,
                              int nv) {
    return make_box_lattice(*object.mesh, object_to_view(object, camera), axis_from, axis_to, nu, nv);
}

std::string self_intersection_warning(const std::string& object, std::size_t count) {
    if (count == 0) return {};
    return "the surface of \"" + object + "\" now intersects itself (" + (count >= 1000 ? "1000 or more" : std::to_string(count)) +
           (count == 1 ? " pair" : " pairs") + " of crossing faces): undo to go back, or deform less";
}

namespace {

std::string uv_text(Vec2 p) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "[%.4g, %.4g]", p.x, p.y);
    return buf;
}

ScenePick require_pick(const Document& doc, Vec2 uv, const char* what, const std::string& only = {}) {
    auto pick = pick_surface(doc, uv, only);
    if (!pick)
        throw InvalidInput(std::string(what) + " " + uv_text(uv) + " is not on " +
                           (only.empty() ? std::string("any visible object") : "object \"" + only + "\"") +
                           " in the current view");
    return *pick;
}

// Swaps the deformed mesh in, after telling whether the moved part now crosses the surface.
std::unique_ptr<Command> finish(const SceneObject& before, Mesh mesh, const std::vector<VertexId>& moved,
                                const StepArgs& a, const StepContext& ctx, std::string label) {
    ctx.poll(0.6);
    MovedCrossingOptions checking;
    checking.progress = [&ctx](double) { return !ctx.progress || ctx.progress(0.75); };
    const std::size_t crossings = count_moved_self_intersections(mesh, faces_around(mesh, moved), checking);
    const std::string w = self_intersection_warning(before.id, crossings);
    if (!w.empty()) ctx.warn(w);
    ctx.poll(0.9);
    SceneObject after = before;
    after.mesh = std::make_shared<const Mesh>(std::move(mesh));
    bake_curves(after);  // the deformation bakes the inflated shape
    std::vector<SceneObject> b{before}, c{std::move(after)};
    return std::make_unique<ReplaceObjectsCommand>(std::move(b), std::move(c), a.json(), std::move(label));
}

std::unique_ptr<Command> make_deform_disk_command(const StepArgs& a, const Document& doc, const StepContext& ctx) {
    a.allow_only({"center", "radius", "drag"});
    const Vec2 center = a.vec2("center");
    const double radius = a.number("radius");
    if (!(radius > 0)) throw InvalidInput("field \"radius\" must be a positive geodesic distance (mm)");
    const Vec2 drag = a.vec2("drag");
    ctx.poll(0);
    const ScenePick pick = require_pick(doc, center, "the disk's centre");
    ctx.poll(0.2);
    const SceneObject& before = doc.object(pick.object);
    const VertexId o = nearest_corner(*before.mesh, pick.face, pick.local);
    const DiskSelection disk(*before.mesh, o, radius, before.transform);
    ctx.poll(0.4);
    const Vec3 n = disk.normal_world();
    const Camera& cam = doc.camera();
    const double magnitude = disk_drag_magnitude(drag, {dot(n, cam.u_axis()), dot(n, cam.v_axis())});
    Mesh mesh = *before.mesh;
    disk.apply(mesh, magnitude);
    return finish(before, std::move(mesh), disk.vertices(), a, ctx,
                  std::string(magnitude >= 0 ? "Extrude " : "Intrude ") + before.id);
}

std::unique_ptr<Command> make_deform_articulate_command(const StepArgs& a, const Document& doc, const StepContext& ctx) {
    a.allow_only({"joint", "bone_end", "to", "region", "through", "band"});
    if (a.has("through") && !a.has("region")) throw InvalidInput("field \"through\" needs a \"region\"");
    const Vec2 joint = a.vec2("joint"), bone_end = a.vec2("bone_end"), to = a.vec2("to");
    if (!(norm(bone_end - joint) > 1e-6)) throw InvalidInput("field \"bone_end\" must be away from the joint");
    if (!(norm(to - joint) > 1e-6)) throw InvalidInput("field \"to\" must be away from the joint");
    ArticulateOptions options;
    options.band_mm = a.number_or("band", 0.0);
    if (a.has("band") && !(options.band_mm > 0)) throw InvalidInput("field \"band\" must be a positive width (mm)");
    ctx.poll(0);
    const ScenePick pick = require_pick(doc, joint, "the joint");
    ctx.poll(0.1);
    const SceneObject& before = doc.object(pick.object);
    std::optional<VertexId> seed;
    if (auto end = pick_surface(doc, bone_end, before.id)) seed = nearest_corner(*before.mesh, end->face, end->local);
    // A region (a lasso in the current view) names the part that turns instead of the joint's
    // half-plane: its faces' vertices.
    std::vector<VertexId> region_vertices;
    if (a.has("region")) {
        RegionOptions ro;
        ro.through = a.boolean_or("through", false);
        Region region;
        try {
            region = select_region(*before.mesh, before.transform, doc.camera(), a.points("region", 3, 100'000), ro);
        } catch (const InvalidInput& e) {
            throw InvalidInput(std::string(e.what()) + " (object \"" + before.id + "\", field \"region\")");
        }
        std::vector<char> taken(before.mesh->surface().num_vertices(), 0);
        for (std::uint32_t f : region.faces)
            for (VertexId v : before.mesh->corners(FaceId(f)))
                if (!taken[v.idx()]) taken[v.idx()] = 1, region_vertices.push_back(v);
    }
    const ArticulateSelection part(*before.mesh, object_to_view(before, doc.camera()), joint, bone_end, seed,
                                   region_vertices.empty() ? nullptr : &region_vertices, options);
    ctx.poll(0.4);
    Mesh mesh = *before.mesh;
    part.apply(mesh, articulate_angle(joint, bone_end, to));
    return finish(before, std::move(mesh), part.vertices(), a, ctx, "Bend " + before.id);
}

int grid_count(const nlohmann::json& v, int index) {
    if (!v.is_number_integer() || v.get<long long>() < 2 || v.get<long long>() > BoxLattice::kMaxPoints)
        throw InvalidInput("field \"grid\"[" + std::to_string(index) + "] must be a whole number from 2 to " +
                           std::to_string(BoxLattice::kMaxPoints));
    return static_cast<int>(v.get<long long>());
}

std::string lattice_points_text(const BoxLattice& l) {
    std::string s;
    for (int i = 0; i < l.nu(); ++i)
        for (int j = 0; j < l.nv(); ++j) s += (s.empty() ? "" : ", ") + uv_text(l.point(i, j));
    return s;
}

std::unique_ptr<Command> make_deform_box_command(const StepArgs& a, const Document& doc, const StepContext& ctx) {
    a.allow_only({"object", "axis", "drags", "grid"});
    const SceneObject& before = doc.object(a.string("object"));
    const std::vector<Vec2> axis = a.points("axis", 2, 2);
    if (!(norm(axis[1] - axis[0]) > 1e-6)) throw InvalidInput("field \"axis\" needs two different points");
    int nu = 0, nv = 0;
    if (a.has("grid")) {
        const auto& g = a.json()["grid"];
        if (!g.is_array() || g.size() != 2) throw InvalidInput("field \"grid\" must be [nu, nv]: control points along and across the axis");
        nu = grid_count(g[0], 0), nv = grid_count(g[1], 1);
    }
    const Affine to_view = object_to_view(before, doc.camera());
    ctx.poll(0);
    BoxLattice lattice = make_box_lattice(*before.mesh, to_view, axis[0], axis[1], nu, nv);
    const BoxSelection box(*before.mesh, to_view, lattice);
    ctx.poll(0.4);
    const auto& drags = a.json().contains("drags") ? a.json()["drags"] : nlohmann::json::array();
    if (!a.has("drags")) throw InvalidInput("missing field \"drags\" (a list of {\"from\": [u,v], \"to\": [u,v]})");
    if (!drags.is_array() || drags.size() > 1000) throw InvalidInput("field \"drags\" must be a list of {\"from\": [u,v], \"to\": [u,v]}");
    for (std::size_t k = 0; k < drags.size(); ++k) {
        const std::string what = "field \"drags\", drag " + std::to_string(k);
        if (!drags[k].is_object()) throw InvalidInput(what + " must be {\"from\": [u,v], \"to\": [u,v]}");
        const StepArgs d(drags[k]);
        d.allow_only({"from", "to"});
        Vec2 from, to;
        try {
            from = d.vec2("from"), to = d.vec2("to");
        } catch (const InvalidInput& e) {
            throw InvalidInput(what + ": " + e.what());
        }
        const auto [index, distance] = lattice.nearest(from);
        if (distance > 0.5 * lattice.spacing())
            throw InvalidInput(what + ": no control point of the box near " + uv_text(from) +
                               "; the control points are at " + lattice_points_text(lattice));
        lattice.set_point(index / lattice.nv(), index % lattice.nv(), to);
    }
    Mesh mesh = *before.mesh;
    box.apply(mesh, lattice);
    return finish(before, std::move(mesh), lattice.moved() ? box.vertices() : std::vector<VertexId>{}, a, ctx,
                  "Box deform " + before.id);
}

}  // namespace

void register_deform_commands(CommandRegistry& r) {
    r.add("deform_disk", make_deform_disk_command);
    r.add("deform_articulate", make_deform_articulate_command);
    r.add("deform_box", make_deform_box_command);
}

}  // namespace easytoy
