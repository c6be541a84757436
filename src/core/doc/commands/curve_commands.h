// src/core/doc/commands/curve_commands.h — sketching curves and inflating them: the ops sketch,
// curve_edit, inflate and set_thickness. An object inflated from curves remembers them and its
// thickness; editing a curve or the thickness regenerates it (one undoable step) until an
// operation that consumes the object clears source_curve.
#pragma once
#include <nlohmann/json.hpp>

#include "core/doc/command.h"
#include "core/doc/commands/object_commands.h"
#include "core/doc/document.h"

namespace easytoy {

//! Adds a sketched curve (the sketch op).
class AddCurveCommand : public Command {
public:
    AddCurveCommand(SceneCurve curve, nlohmann::json step) : curve_(std::move(curve)), step_(std::move(step)) {}
    std::string op() const override { return "sketch"; }
    std::string label() const override { return "Sketch " + curve_.id; }
    void apply(Document& doc) override { doc.insert_curve(curve_, doc.curves().size()); }
    void revert(Document& doc) override { doc.take_curve(curve_.id); }
    nlohmann::json to_json() const override { return step_; }
    std::size_t extra_bytes() const override { return 256 + 64 * static_cast<std::size_t>(curve_.curve.control_point_count()); }

private:
    SceneCurve curve_;
    nlohmann::json step_;
};

//! Changes a curve and regenerates the objects inflated from it, in one step.
class EditCurveCommand : public Command {
public:
    EditCurveCommand(SceneCurve before, SceneCurve after, std::vector<SceneObject> objects_before,
                     std::vector<SceneObject> objects_after, nlohmann::json step, std::string label);
    std::string op() const override { return "curve_edit"; }
    std::string label() const override { return label_; }
    void apply(Document& doc) override;
    void revert(Document& doc) override;
    nlohmann::json to_json() const override { return step_; }
    void held_meshes(std::vector<const Mesh*>& out) const override { objects_.held_meshes(out); }

private:
    SceneCurve before_, after_;
    ReplaceObjectsCommand objects_;
    nlohmann::json step_;
    std::string label_;
};

//! The mesh of an object inflated from `outer` (and `holes`) as they stand in `doc` — or as
//! given in `replaced` when a curve is being edited — in the outline's view-plane coordinates.
//! `draft`: InflateOptions::draft (a live preview while a curve is dragged).
//! \throw InvalidInput (curves missing, open, drawn in different views, or not inflatable)
Mesh inflate_curves(const Document& doc, const std::string& outer, const std::vector<std::string>& holes,
                    double thickness, double edge_mm, const SceneCurve* replaced = nullptr, bool draft = false);

//! Local → world map of a mesh in the view-plane coordinates of `view`.
Affine view_plane_frame(const Camera& view);

}  // namespace easytoy
