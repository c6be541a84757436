// src/core/doc/commands/boolean_commands.h — the ops merge, cut and symmetrize (the paper's
// "Boolean Operations" and "Symmetrization"). Each factory does the geometry when the command is
// made and wraps the result in a ReplaceObjectsCommand, so a refusal (a TopologyError or
// InvalidInput thrown by the factory) leaves the Document exactly as it was, and undo restores the
// parts. The GUI tools build the same steps as JSON, so a session replays as a recipe.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "core/doc/document.h"
#include "core/mesh/pick.h"
#include "core/ops/symmetrize.h"

namespace easytoy {

struct ObjectHit {
    std::string id;
    SurfaceHit hit;
};

//! The nearest visible object surface under view-plane point `uv` of the document's camera.
//! Tests every triangle of every visible object (O(n), no tree); the GUI keeps its own cached
//! pickers for the many rays of a drag.
std::optional<ObjectHit> pick_object(const Document& doc, Vec2 uv);

//! The object a cut stroke crosses: the one hit first at most of 64 points spread along the
//! stroke (none when it crosses no object).
std::optional<std::string> object_under_stroke(const Document& doc, const std::vector<Vec2>& stroke);

//! The mirror plane of a symmetrize step in world coordinates: through the view-plane `line`,
//! perpendicular to the screen, its normal towards `keep`.
//! \throw InvalidInput for a line shorter than 1e-6 mm or a keep point on the line
MirrorPlane mirror_plane_from_view(const Camera& camera, Vec2 line_a, Vec2 line_b, Vec2 keep);

}  // namespace easytoy
