// src/core/doc/preview_build.h — the stuffed-toy preview (issue "Stuffed-toy preview"): the flat
// pieces of the document's patterns sewn back together at their seams and inflated by the
// stuffing (pattern/simulate), and how far the result is from the design.
#pragma once
#include <nlohmann/json_fwd.hpp>

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "core/doc/pattern_build.h"
#include "core/pattern/simulate.h"

namespace easytoy {

//! One sewn object's shell: the cut mesh's vertices (seams joined: both sides of a seam are the
//! same vertex) and faces, each face's rest shape its flattened triangle.
SewnShell sewn_shell(const ObjectPattern& pattern);

struct ObjectPreview {
    std::string object;
    Affine transform;  //!< the object's placement (the shell is object-local)
    //! The simulation mesh: the pieces re-meshed at the preview's resolution (pattern/sim_mesh),
    //! or, when that cannot be made, the cut mesh itself (sewn_shell), said in `mesh_note`.
    SewnShell shell;
    std::string mesh_note;
    SimulationResult result;
};

struct StuffedPreview {
    std::string fabric;
    double firmness = 0;
    std::vector<ObjectPreview> objects;
};

//! The simulation mesh's size: about this many triangles an object (pattern/sim_mesh).
inline constexpr double kPreviewTriangles = 2500;
//! A first, rough preview the window shows while the full one is solved.
inline constexpr double kRoughPreviewTriangles = 400;

//! Sews and stuffs every object of the pattern set, each on a simulation mesh of about
//! `triangles` triangles. The objects are solved on all cores at once (one thread each, up to
//! std::thread::hardware_concurrency), each exactly as it would be alone. `progress` 0..1, called
//! from any of those threads but never two at a time, never goes back; false cancels every
//! object (OperationCancelled). `solver`: the Newton steps' linear solver (the default is the
//! fastest measured, docs/performance.md).
//! \throw InvalidInput for an unknown fabric or a firmness outside 0..1
StuffedPreview build_preview(const PatternSet& patterns, const std::string& fabric, double firmness,
                             const Progress& progress = {}, double triangles = kPreviewTriangles,
                             LinearSolver solver = SimulateOptions{}.solver);

//! Bounds [lo, hi] grown to hold `points` moved by `transform` (object-local points to world),
//! for place_name. Default-constructed: empty. O(points).
struct WorldBounds {
    Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
    WorldBounds& add(const std::vector<Vec3>& points, const Affine& transform);
};
//! Where a point lies on a toy whose bounds are [lo, hi] (world, y up, z towards the viewer), in
//! words: "top front", "bottom left", "middle" (each axis thirds; the viewer's left and right).
std::string place_name(Vec3 point, Vec3 lo, Vec3 hi);
//! The suggestion for the largest deviation of one object, naming the place on the model and how
//! far the stuffed toy is off there, in words, not coordinates: "the toy bulges out 8.0 mm at the
//! top front: add a dart there to take it in" (or, sinking in, "… add a seam there …"); for a part
//! that stays slack and flat (under half its volume, no strain over 1 %), that the fabric is too
//! stiff to round a part that small.
std::string deviation_suggestion(const ObjectPreview& preview);
//! Empty for a converged solve; else why the shape shown is not final: "not converged: stopped
//! after 300 steps with the forces out of balance by 2.1 % of the stuffing's push on a point
//! (the shape is close, not final)", or "… the solver stalled after 41 steps …".
std::string convergence_note(const SimulationResult& result, const SimulateOptions& options = {});

//! The simulated toy as a mesh file (.obj/.glb/.stl/.ply), world millimetres.
void write_preview_shape(const StuffedPreview& preview, const std::filesystem::path& path);
//! The deviation report: per object hausdorff_mm, volume_ratio, iterations, converged, and where
//! the deviation is largest (with the suggestion: a dart where it bulges out, a seam where it
//! sinks in); overall the largest hausdorff_mm and the volume ratio of all objects together.
nlohmann::json preview_report(const StuffedPreview& preview);

}  // namespace easytoy
