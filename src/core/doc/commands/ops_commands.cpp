// src/core/doc/commands/ops_commands.cpp — the smoothness operations as commands and recipe ops:
// simplify, smooth and refine, on a whole object or on a region lassoed on its surface.
//
// Each command computes the new mesh when it is made (ReplaceObjectsCommand swaps it in), keeps
// the object's other data (transform, colour, name, place in the scene) and bakes an inflated
// object: it no longer follows its source curve, since regenerating it would undo the edit.
// The result is validated; a result that is not a valid closed solid is refused with the reason,
// and the document stays as it was.
#include <nlohmann/json.hpp>

#include <cstdio>

#include "core/doc/command_registry.h"
#include "core/doc/commands/object_commands.h"
#include "core/mesh/validate.h"
#include "core/ops/refine.h"
#include "core/ops/region.h"
#include "core/ops/simplify.h"
#include "core/ops/smooth.h"
#include "core/util/errors.h"

namespace easytoy {

namespace {

// The step's region (a closed lasso in the current view) on the object's mesh, or the whole mesh.
Region step_region(const StepArgs& a, const Document& doc, const SceneObject& object, const Mesh& mesh) {
    if (!a.has("region")) {
        if (a.has("through")) throw InvalidInput("field \"through\" needs a \"region\"");
        return {};
    }
    RegionOptions options;
    options.through = a.boolean_or("through", false);
    try {
        return select_region(mesh, object.transform, doc.camera(), a.points("region", 3, 100'000), options);
    } catch (const InvalidInput& e) {
        throw InvalidInput(std::string(e.what()) + " (object \"" + object.id + "\", field \"region\")");
    }
}

// A copy of the object's mesh, compact so that face indices are the region's.
Mesh working_copy(const SceneObject& o) {
    if (!o.mesh || o.mesh->empty()) throw InvalidInput("object \"" + o.id + "\" has no surface");
    Mesh m = *o.mesh;
    if (m.surface().has_garbage()) m.compact();
    return m;
}

void check_result(const Mesh& m, const SceneObject& o, const std::string& what, const StepContext& ctx,
                  bool self_intersections = true) {
    ValidateOptions options;
    options.check_self_intersections = self_intersections;
    options.progress = ctx.progress;
    const MeshReport r = validate(m, options);
    if (r.ok) return;
    std::string why = r.problems.empty() ? "it is not a valid solid" : r.problems.front();
    throw TopologyError(what + " \"" + o.id + "\" would leave an invalid surface: " + why);
}

std::unique_ptr<Command> replace_mesh(const SceneObject& before, Mesh mesh, const StepArgs& a, std::string label) {
    SceneObject after = before;
    after.mesh = std::make_shared<const Mesh>(std::move(mesh));
    bake_curves(after);  // baked: a curve edit must not regenerate the edited shape
    std::vector<SceneObject> b{before}, c{std::move(after)};
    return std::make_unique<ReplaceObjectsCommand>(std::move(b), std::move(c), a.json(), std::move(label));
}

std::unique_ptr<Command> make_simplify_command(const StepArgs& a, const Document& doc, const StepContext& ctx) {
    a.allow_only({"object", "target_faces", "ratio", "region", "through", "max_normal_turn_deg"});
    const SceneObject& before = doc.object(a.string("object"));
    Mesh m = working_copy(before);
    const Region region = step_region(a, doc, before, m);
    SimplifyOptions o;
    if (a.one_of({"target_faces", "ratio"}) == "target_faces") {
        o.target_faces = static_cast<std::size_t>(a.integer_or("target_faces", 0, 100'000'000));
        if (o.target_faces < 4) throw InvalidInput("field \"target_faces\" must be at least 4");
        if (o.target_faces > m.num_faces())
            throw InvalidInput("field \"target_faces\" (" + std::to_string(o.target_faces) + ") is more than the " +
                               std::to_string(m.num_faces()) + " faces object \"" + before.id + "\" has");
    } else {
        o.ratio = a.number("ratio");
        if (!(o.ratio > 0) || o.ratio > 1) throw InvalidInput("field \"ratio\" must be in (0, 1]");
    }
    o.max_normal_turn_deg = a.number_or("max_normal_turn_deg", o.max_normal_turn_deg);
    if (!(o.max_normal_turn_deg > 0) || o.max_normal_turn_deg > 180)
        throw InvalidInput("field \"max_normal_turn_deg\" must be in (0, 180]");
    o.progress = ctx.progress;
    const SimplifyResult r = simplify(m, region, o);
    if (!r.reached_target) {
        char buf[200];
        std::snprintf(buf, sizeof buf, "simplify stopped at %zu faces: no further collapse keeps \"%s\" a valid surface",
                      r.faces, before.id.c_str());
        ctx.warn(buf);
    }
    ctx.poll(1.0);
    check_result(m, before, "simplifying", ctx);
    ctx.poll(1.0);
    return replace_mesh(before, std::move(m), a, "Simplify " + before.id);
}

std::unique_ptr<Command> make_smooth_command(const StepArgs& a, const Document& doc, const StepContext& ctx) {
    a.allow_only({"object", "iterations", "region", "through", "strength", "tangential", "preserve_volume",
                  "fade_rings"});
    const SceneObject& before = doc.object(a.string("object"));
    Mesh m = working_copy(before);
    const Region region = step_region(a, doc, before, m);
    SmoothOptions o;
    o.iterations = static_cast<int>(a.integer_or("iterations", o.iterations, 10'000));
    if (o.iterations < 1) throw InvalidInput("field \"iterations\" must be from 1 to 10000");
    o.strength = a.number_or("strength", o.strength);
    if (!(o.strength > 0) || o.strength > 1) throw InvalidInput("field \"strength\" must be in (0, 1]");
    o.tangential = a.boolean_or("tangential", o.tangential);
    o.preserve_volume = a.boolean_or("preserve_volume", o.preserve_volume);
    o.fade_rings = static_cast<int>(a.integer_or("fade_rings", o.fade_rings, 1000));
    o.progress = ctx.progress;
    smooth(m, region, o);
    ctx.poll(1.0);
    check_result(m, before, "smoothing", ctx);
    ctx.poll(1.0);
    return replace_mesh(before, std::move(m), a, "Smooth " + before.id);
}

std::unique_ptr<Command> make_refine_command(const StepArgs& a, const Document& doc, const StepContext& ctx) {
    a.allow_only({"object", "region", "through", "loop"});
    const SceneObject& before = doc.object(a.string("object"));
    Mesh m = working_copy(before);
    const Region region = step_region(a, doc, before, m);
    if (m.num_faces() > 4'000'000)
        throw InvalidInput("object \"" + before.id + "\" has " + std::to_string(m.num_faces()) +
                           " faces; refining more than 4 million is refused");
    RefineOptions o;
    o.loop_positions = a.boolean_or("loop", false);
    o.progress = ctx.progress;
    refine(m, region, o);
    // Midpoint splitting leaves the surface where it was, so it cannot make it cross itself: only
    // Loop positions need the (costly, O(n log n)) intersection test.
    ctx.poll(1.0);
    check_result(m, before, "refining", ctx, o.loop_positions);
    ctx.poll(1.0);
    return replace_mesh(before, std::move(m), a, "Refine " + before.id);
}

}  // namespace

void register_ops_commands(CommandRegistry& r) {
    r.add("simplify", make_simplify_command);
    r.add("smooth", make_smooth_command);
    r.add("refine", make_refine_command);
}

}  // namespace easytoy
