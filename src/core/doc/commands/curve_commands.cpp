#include "core/doc/commands/curve_commands.h"

#include <cmath>

#include "core/curve/fit.h"
#include "core/curve/knots.h"
#include "core/doc/command_registry.h"
#include "core/model/inflate.h"
#include "core/util/errors.h"

namespace easytoy {

EditCurveCommand::EditCurveCommand(SceneCurve before, SceneCurve after, std::vector<SceneObject> objects_before,
                                   std::vector<SceneObject> objects_after, nlohmann::json step, std::string label)
    : before_(std::move(before)),
      after_(std::move(after)),
      objects_(std::move(objects_before), std::move(objects_after), step, label),
      step_(std::move(step)),
      label_(std::move(label)) {}

void EditCurveCommand::apply(Document& doc) {
    objects_.apply(doc);
    doc.replace_curve(after_);
}

void EditCurveCommand::revert(Document& doc) {
    objects_.revert(doc);
    doc.replace_curve(before_);
}

Affine view_plane_frame(const Camera& view) {
    const Vec3 u = view.u_axis(), v = view.v_axis(), w = view.w_axis();
    Affine a;
    a.m = {u.x, v.x, w.x, u.y, v.y, w.y, u.z, v.z, w.z};
    a.t = view.target;
    return a;
}

namespace {

bool same_view_plane(const Camera& a, const Camera& b) {
    return norm(a.u_axis() - b.u_axis()) < 1e-12 && norm(a.v_axis() - b.v_axis()) < 1e-12 &&
           norm(a.target - b.target) < 1e-9;
}

std::vector<Vec2> outline_of(const SceneCurve& c) {
    if (!c.curve.is_closed())
        throw InvalidInput("curve \"" + c.id + "\" is open: only closed curves inflate (open strokes stay curves)");
    // Fine enough that the silhouette follows the curve far within 0.5%.
    const double tol = std::max(1e-3, 1e-4 * c.curve.bounds().size());
    return c.curve.polyline(tol);
}

}  // namespace

Mesh inflate_curves(const Document& doc, const std::string& outer, const std::vector<std::string>& holes,
                    double thickness, double edge_mm, const SceneCurve* replaced, bool draft) {
    auto get = [&](const std::string& id) -> const SceneCurve& {
        if (replaced && replaced->id == id) return *replaced;
        return doc.curve(id);
    };
    const SceneCurve& o = get(outer);
    InflateRegion region{outline_of(o), {}};
    for (const std::string& h : holes) {
        const SceneCurve& hc = get(h);
        if (!same_view_plane(hc.view, o.view))
            throw InvalidInput("hole \"" + h + "\" was drawn in another view than \"" + outer + "\"");
        region.holes.push_back(outline_of(hc));
    }
    InflateOptions options;
    options.thickness = thickness;
    options.edge_mm = edge_mm;
    options.draft = draft;
    return inflate(region, options);
}

namespace {

std::unique_ptr<Command> make_sketch_command(const StepArgs& a, const Document& doc, const StepContext&) {
    a.allow_only({"id", "points", "closed"});
    SceneCurve c;
    c.id = check_new_id(a, doc);
    c.curve = naming_field("points", [&] { return fit_stroke(a.points("points", 2, 100'000), a.boolean_or("closed", false)); });
    c.view = doc.camera();
    return std::make_unique<AddCurveCommand>(std::move(c), a.json());
}

std::unique_ptr<Command> make_curve_edit_command(const StepArgs& a, const Document& doc, const StepContext& ctx) {
    a.allow_only({"curve", "insert_at", "remove", "move", "to"});
    const SceneCurve& before = doc.curve(a.string("curve"));
    SceneCurve after = before;
    std::string label;
    const std::string what = a.one_of({"insert_at", "remove", "move"});
    if (what == "insert_at") {
        const double u = a.number("insert_at");
        if (u < 0 || u > 1) throw InvalidInput("field \"insert_at\" is a curve parameter from 0 to 1");
        insert_knot(after.curve, u);
        label = "Add control point";
    } else if (what == "remove") {
        const int i = static_cast<int>(a.integer_or("remove", 0, 1'000'000));
        const double deviation = remove_control_point(after.curve, i);
        char buf[128];
        std::snprintf(buf, sizeof buf, "removed control point %d: the curve moved by at most %.3g mm", i, deviation);
        ctx.warn(buf);
        label = "Delete control point";
    } else {
        const int i = static_cast<int>(a.integer_or("move", 0, 1'000'000));
        after.curve.move_control_point(i, a.vec2("to"));
        label = "Move control point";
    }
    // Regenerate what was inflated from this curve.
    std::vector<SceneObject> objects_before, objects_after;
    for (const SceneObject& o : doc.objects()) {
        const bool uses = o.source_curve == before.id ||
                          std::find(o.hole_curves.begin(), o.hole_curves.end(), before.id) != o.hole_curves.end();
        if (!uses) continue;
        SceneObject n = o;
        n.mesh = std::make_shared<const Mesh>(
            inflate_curves(doc, o.source_curve, o.hole_curves, o.thickness, o.edge_mm, &after));
        objects_before.push_back(o);
        objects_after.push_back(std::move(n));
    }
    return std::make_unique<EditCurveCommand>(before, std::move(after), std::move(objects_before),
                                              std::move(objects_after), a.json(), label);
}

std::unique_ptr<Command> make_inflate_command(const StepArgs& a, const Document& doc, const StepContext&) {
    a.allow_only({"id", "curve", "curves", "thickness", "edge_mm", "color"});
    SceneObject o;
    o.id = check_new_id(a, doc);
    const std::string key = a.one_of({"curve", "curves"});
    if (key == "curve") {
        o.source_curve = a.string("curve");
    } else {
        const auto& list = a.json()["curves"];
        if (!list.is_array() || list.empty() || list.size() > 1000)
            throw InvalidInput("field \"curves\" must be a list [outline, holes…] of curve names");
        for (const auto& c : list) {
            if (!c.is_string()) throw InvalidInput("field \"curves\" must list curve names");
            if (o.source_curve.empty()) o.source_curve = c.get<std::string>();
            else o.hole_curves.push_back(c.get<std::string>());
        }
    }
    o.thickness = a.number_or("thickness", 1.0);
    if (!(o.thickness > 0) || o.thickness > 100) throw InvalidInput("field \"thickness\" must be from 0 to 100 (1 is round)");
    o.edge_mm = a.number_or("edge_mm", 0.0);
    if (a.has("edge_mm") && !(o.edge_mm > 0)) throw InvalidInput("field \"edge_mm\" must be positive");
    if (a.has("color")) o.base_color = a.color("color");
    o.mesh = std::make_shared<const Mesh>(inflate_curves(doc, o.source_curve, o.hole_curves, o.thickness, o.edge_mm));
    o.transform = view_plane_frame(doc.curve(o.source_curve).view);
    std::string label = "Inflate " + o.source_curve;
    return std::make_unique<AddObjectCommand>(std::move(o), a.json(), std::move(label));
}

std::unique_ptr<Command> make_set_thickness_command(const StepArgs& a, const Document& doc, const StepContext&) {
    a.allow_only({"object", "thickness"});
    const SceneObject& before = doc.object(a.string("object"));
    if (before.source_curve.empty())
        throw InvalidInput("object \"" + before.id + "\" was not inflated from a curve (or has been merged, cut or deformed since)");
    const double r = a.number("thickness");
    if (!(r > 0) || r > 100) throw InvalidInput("field \"thickness\" must be from 0 to 100 (1 is round)");
    SceneObject after = before;
    Mesh m = *before.mesh;
    rescale_thickness(m, before.thickness, r);  // z = r·√h: no re-meshing needed
    after.mesh = std::make_shared<const Mesh>(std::move(m));
    after.thickness = r;
    std::vector<SceneObject> b{before}, c{std::move(after)};
    return std::make_unique<ReplaceObjectsCommand>(std::move(b), std::move(c), a.json(), "Thickness of " + before.id);
}

}  // namespace

void register_curve_commands(CommandRegistry& r) {
    r.add("sketch", make_sketch_command);
    r.add("curve_edit", make_curve_edit_command);
    r.add("inflate", make_inflate_command);
    r.add("set_thickness", make_set_thickness_command);
}

}  // namespace easytoy
