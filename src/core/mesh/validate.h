// src/core/mesh/validate.h — the validity report that every test calls after every mutation and
// that `easytoy-cli check` prints.
#pragma once
#include <nlohmann/json_fwd.hpp>

#include <cstddef>
#include <string>
#include <vector>

#include "core/mesh/mesh.h"
#include "core/util/progress.h"

namespace easytoy {

struct ValidateOptions {
    bool check_self_intersections = true;  //!< O(n log n) with an AABB tree; the slow part
    double degenerate_area_mm2 = 1e-12;    //!< faces at or below this area count as degenerate
    //! Polled (with 1.0) during the self-intersection test (mesh/polling_points.h); when it
    //! returns false, validate() throws OperationCancelled (util/progress.h). May be empty.
    Progress progress = {};
};

//! What validate() found. `ok` means: non-empty, closed, 2-manifold, every component
//! outward-oriented, no degenerate face, no component intersecting itself. Components are
//! separate solids (a multi-part export holds one per object): two components that cross each
//! other are reported in `overlapping_faces` and `notes`, and do not make the mesh invalid.
struct MeshReport {
    bool ok = false;
    bool closed = false;
    bool manifold = false;
    bool outward = false;
    std::size_t vertices = 0, edges = 0, faces = 0;
    std::size_t border_edges = 0;
    std::size_t boundary_loops = 0;
    std::size_t non_manifold_vertices = 0;
    std::size_t degenerate_faces = 0;
    std::size_t self_intersections = 0;  //!< pairs of crossing faces of one component (capped at 1000)
    std::size_t overlapping_faces = 0;   //!< pairs of crossing faces of two components (capped at 1000)
    std::size_t components = 0;
    int genus = 0;  //!< total genus, from Euler's formula
    double area = 0;
    double volume = 0;  //!< signed, by the divergence theorem; meaningful when closed
    std::vector<std::string> problems;  //!< one sentence per failed check
    std::vector<std::string> notes;     //!< facts worth telling that are not problems

    nlohmann::json to_json() const;
};

//! Checks a mesh. O(n) plus O(n log n) for self-intersections. Never throws on a bad mesh: the
//! report says what is wrong. \throw OperationCancelled only through options.progress
MeshReport validate(const Mesh& mesh, const ValidateOptions& options = {});

}  // namespace easytoy
