// src/core/doc/commands/paint_commands.cpp — paint layers as commands (paper: "3D Painting"):
// paint_curve, paint_stroke and fill add a layer to the object under the stroke; paint_layer
// edits one (colour, width, visibility, order, removal, the curve's control points). Each layer
// keeps what was drawn and the camera it was drawn with; its surface path is projected when the
// command is made, so the command is exact to replay and undo.
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/curve/fit.h"
#include "core/curve/knots.h"
#include "core/doc/command_registry.h"
#include "core/doc/commands/boolean_commands.h"
#include "core/doc/commands/object_commands.h"
#include "core/paint/anchor.h"
#include "core/util/errors.h"
#include "core/util/text.h"

namespace easytoy {

namespace {

Color step_color(const StepArgs& a, const Document& doc) {
    if (a.has("color") && a.json()["color"].is_string() && a.string("color") == "picked") {
        if (!doc.picked_color())
            throw InvalidInput("\"color\": \"picked\" needs a pick_color step (the eyedropper) before it");
        return *doc.picked_color();
    }
    return a.color("color");
}

// The object named by "object", or the one the stroke lies on.
const SceneObject& painted_object(const StepArgs& a, const Document& doc, const std::vector<Vec2>& stroke,
                                  const char* what) {
    if (a.has("object")) return doc.object(a.string("object"));
    auto id = object_under_stroke(doc, stroke);
    if (!id) throw InvalidInput(std::string("the ") + what + " does not touch any object: draw it on the surface");
    return doc.object(*id);
}

std::string new_layer_id(const StepArgs& a, const SceneObject& o) {
    auto taken = [&](const std::string& id) {
        return std::any_of(o.paint.begin(), o.paint.end(), [&](const PaintLayer& l) { return l.id == id; });
    };
    if (a.has("id")) {
        const std::string id = a.string("id");
        if (id.empty()) throw InvalidInput("field \"id\" is empty");
        if (taken(id)) throw InvalidInput("object " + in_quotes(o.id) + " already has a paint layer named " + in_quotes(id));
        return id;
    }
    for (int i = 1;; ++i)
        if (!taken("paint_" + std::to_string(i))) return "paint_" + std::to_string(i);
}

// Anchors close enough that the path follows the surface between them (a third of the width,
// 0.25 to 1 mm).
double paint_spacing_mm(const PaintLayer& l) {
    if (l.kind == PaintKind::Fill) return 0.75;
    return std::clamp(l.width_mm / 3, 0.25, 1.0);
}

double width_of(const StepArgs& a) {
    const double w = a.number_or("width", 3.0);
    if (!(w > 0) || w > 200) throw InvalidInput("field \"width\" must be from 0 to 200 mm");
    return w;
}

std::unique_ptr<Command> add_layer(const StepArgs& a, const SceneObject& o, PaintLayer layer, const std::string& what,
                                   const StepContext& ctx) {
    if (!o.mesh || o.mesh->empty()) throw InvalidInput("object " + in_quotes(o.id) + " has no surface to paint");
    ctx.poll(0.3);
    try {
        rebuild_path(layer, *o.mesh, o.transform, paint_spacing_mm(layer));
    } catch (const InvalidInput& e) {
        throw InvalidInput(std::string(e.what()) + " (object " + in_quotes(o.id) + ")");
    }
    ctx.poll(0.9);
    SceneObject after = o;
    const std::string label = what + " on " + o.id;
    after.paint.push_back(std::move(layer));
    std::vector<SceneObject> b{o}, c{std::move(after)};
    return std::make_unique<ReplaceObjectsCommand>(std::move(b), std::move(c), a.json(), label);
}

std::unique_ptr<Command> make_paint_curve(const StepArgs& a, const Document& doc, const StepContext& ctx) {
    ctx.poll(0);
    a.allow_only({"points", "color", "width", "object", "id"});
    const std::vector<Vec2> pts = a.points("points", 2, 100'000);
    const SceneObject& o = painted_object(a, doc, pts, "paint curve");
    PaintLayer l;
    l.id = new_layer_id(a, o);
    l.kind = PaintKind::Curve;
    l.color = step_color(a, doc);
    l.width_mm = width_of(a);
    l.view = doc.camera();
    return naming_field("points", [&] {
        l.curve = fit_stroke(pts, false);
        return add_layer(a, o, std::move(l), "Paint curve", ctx);
    });
}

std::unique_ptr<Command> make_paint_stroke(const StepArgs& a, const Document& doc, const StepContext& ctx) {
    ctx.poll(0);
    a.allow_only({"points", "color", "width", "object", "id"});
    const std::vector<Vec2> pts = a.points("points", 2, 100'000);
    const SceneObject& o = painted_object(a, doc, pts, "paint stroke");
    PaintLayer l;
    l.id = new_layer_id(a, o);
    l.kind = PaintKind::Stroke;
    l.color = step_color(a, doc);
    l.width_mm = width_of(a);
    l.view = doc.camera();
    l.points = pts;
    return naming_field("points", [&] { return add_layer(a, o, std::move(l), "Paint stroke", ctx); });
}

std::unique_ptr<Command> make_fill(const StepArgs& a, const Document& doc, const StepContext& ctx) {
    ctx.poll(0);
    a.allow_only({"region", "color", "object", "id"});
    const std::vector<Vec2> pts = a.points("region", 3, 100'000);
    const SceneObject& o = painted_object(a, doc, pts, "fill outline");
    PaintLayer l;
    l.id = new_layer_id(a, o);
    l.kind = PaintKind::Fill;
    l.color = step_color(a, doc);
    l.view = doc.camera();
    l.points = pts;
    return naming_field("region", [&] { return add_layer(a, o, std::move(l), "Fill", ctx); });
}

// "applique": true or "felt" (no allowance), "fabric" (3 mm turned under), false (printed again).
KitUse applique_use(const StepArgs& a, const PaintLayer& l, const SceneObject& o) {
    const nlohmann::json& v = a.json()["applique"];
    KitUse use = KitUse::Print;
    if (v.is_boolean()) use = v.get<bool>() ? KitUse::AppliqueFelt : KitUse::Print;
    else if (v.is_string() && v.get<std::string>() == "felt") use = KitUse::AppliqueFelt;
    else if (v.is_string() && v.get<std::string>() == "fabric") use = KitUse::AppliqueFabric;
    else throw InvalidInput("must be true, false, \"felt\" or \"fabric\"");
    if (use == KitUse::Print) return l.kit == KitUse::Embroidery ? l.kit : KitUse::Print;
    if (l.kind != PaintKind::Fill)
        throw InvalidInput("layer " + in_quotes(l.id) + " is not a fill: only a filled region can be cut as an appliqué");
    if (l.path.size() < 3)
        throw InvalidInput("layer " + in_quotes(l.id) + " of object " + in_quotes(o.id) +
                           " is empty (no painted region on the surface): there is nothing to cut");
    return use;
}

KitUse embroidery_use(const StepArgs& a, const PaintLayer& l, const SceneObject& o) {
    const nlohmann::json& v = a.json()["embroidery"];
    if (!v.is_boolean()) throw InvalidInput("must be true or false");
    if (!v.get<bool>()) return l.kit == KitUse::Embroidery ? KitUse::Print : l.kit;
    if (l.kind == PaintKind::Fill)
        throw InvalidInput("layer " + in_quotes(l.id) + " is a fill: only a paint curve or stroke can be embroidered");
    if (l.path.size() < 2)
        throw InvalidInput("layer " + in_quotes(l.id) + " of object " + in_quotes(o.id) +
                           " is empty (no painted line on the surface): there is nothing to stitch");
    return KitUse::Embroidery;
}

std::unique_ptr<Command> make_paint_layer(const StepArgs& a, const Document& doc, const StepContext& ctx) {
    a.allow_only({"object", "layer", "remove", "visible", "color", "width", "move_to", "move_point", "to",
                  "insert_at", "remove_point", "applique", "embroidery"});
    const SceneObject& o = doc.object(a.string("object"));
    const std::string id = a.string("layer");
    auto it = std::find_if(o.paint.begin(), o.paint.end(), [&](const PaintLayer& l) { return l.id == id; });
    if (it == o.paint.end()) {
        std::string names;
        for (const PaintLayer& l : o.paint) names += (names.empty() ? "" : ", ") + l.id;
        throw InvalidInput("object " + in_quotes(o.id) + " has no paint layer named " + in_quotes(id) +
                           (names.empty() ? " (it has no paint)" : " (it has: " + names + ")"));
    }
    const std::size_t index = static_cast<std::size_t>(it - o.paint.begin());
    SceneObject after = o;
    PaintLayer& l = after.paint[index];
    std::string label;
    bool reproject = false;
    if (a.boolean_or("remove", false)) {
        after.paint.erase(after.paint.begin() + static_cast<std::ptrdiff_t>(index));
        label = "Erase " + id;
    } else {
        int edits = 0;
        if (a.has("visible")) {
            l.visible = a.boolean_or("visible", true);
            label = l.visible ? "Show " + id : "Hide " + id;
            ++edits;
        }
        if (a.has("color")) {
            l.color = step_color(a, doc);
            label = "Colour of " + id;
            ++edits;
        }
        if (a.has("applique")) {
            l.kit = naming_field("applique", [&] { return applique_use(a, l, o); });
            label = is_applique(l.kit) ? "Appliqué " + id : "Print " + id;
            ++edits;
        }
        if (a.has("embroidery")) {
            l.kit = naming_field("embroidery", [&] { return embroidery_use(a, l, o); });
            label = l.kit == KitUse::Embroidery ? "Embroider " + id : "Print " + id;
            ++edits;
        }
        if (a.has("width")) {
            if (l.kind == PaintKind::Fill) throw InvalidInput("layer " + in_quotes(id) + " is a fill: it has no width");
            l.width_mm = width_of(a);
            label = "Width of " + id;
            ++edits;
        }
        if (a.has("move_to")) {
            const auto to = static_cast<std::size_t>(a.integer_or("move_to", 0, 1'000'000));
            if (to >= after.paint.size())
                throw InvalidInput("field \"move_to\" must be a layer position from 0 to " +
                                   std::to_string(after.paint.size() - 1));
            PaintLayer moved = std::move(l);
            after.paint.erase(after.paint.begin() + static_cast<std::ptrdiff_t>(index));
            after.paint.insert(after.paint.begin() + static_cast<std::ptrdiff_t>(to), std::move(moved));
            label = "Reorder " + id;
            ++edits;
        }
        const bool point_edit = a.has("move_point") || a.has("insert_at") || a.has("remove_point");
        if (point_edit) {
            if (edits) throw InvalidInput("a control-point edit goes alone in its step");
            if (l.kind != PaintKind::Curve || l.curve.empty())
                throw InvalidInput("layer " + in_quotes(id) + " is not a paint curve: it has no control points");
            const std::string what = a.one_of({"move_point", "insert_at", "remove_point"});
            if (what == "move_point") {
                const int i = static_cast<int>(a.integer_or("move_point", 0, 1'000'000));
                l.curve.move_control_point(i, a.vec2("to"));
                label = "Move paint control point";
            } else if (what == "insert_at") {
                const double u = a.number("insert_at");
                if (!(u >= 0 && u <= 1)) throw InvalidInput("field \"insert_at\" is a curve parameter from 0 to 1");
                insert_knot(l.curve, u);
                label = "Add paint control point";
            } else {
                const int i = static_cast<int>(a.integer_or("remove_point", 0, 1'000'000));
                const double deviation = remove_control_point(l.curve, i);
                char buf[128];
                std::snprintf(buf, sizeof buf, "removed control point %d: the curve moved by at most %.3g mm", i, deviation);
                ctx.warn(buf);
                label = "Delete paint control point";
            }
            reproject = true;
            ++edits;
        }
        if (!edits)
            throw InvalidInput("paint_layer needs one of \"remove\", \"visible\", \"color\", \"width\", \"move_to\", "
                               "\"move_point\", \"insert_at\", \"remove_point\", \"applique\", \"embroidery\"");
        if (reproject) {
            try {
                rebuild_path(l, *o.mesh, o.transform, paint_spacing_mm(l));
            } catch (const InvalidInput& e) {
                throw InvalidInput(std::string(e.what()) + " (layer " + in_quotes(id) + " of object " + in_quotes(o.id) + ")");
            }
        }
    }
    std::vector<SceneObject> b{o}, c{std::move(after)};
    return std::make_unique<ReplaceObjectsCommand>(std::move(b), std::move(c), a.json(), label);
}

}  // namespace

void register_paint_commands(CommandRegistry& r) {
    r.add("paint_curve", make_paint_curve);
    r.add("paint_stroke", make_paint_stroke);
    r.add("fill", make_fill);
    r.add("paint_layer", make_paint_layer);
}

}  // namespace easytoy
