// src/core/ops/deform_check.h — what the deformation tools check after a drag: does the part that
// moved now cut through the surface? Not a refusal (the paper lets the user undo); a warning.
#pragma once
#include <cstddef>
#include <vector>

#include "core/mesh/mesh.h"
#include "core/util/progress.h"

namespace easytoy {

//! The faces around the given vertices (each once).
std::vector<FaceId> faces_around(const Mesh& mesh, const std::vector<VertexId>& vertices);

struct MovedCrossingOptions {
    std::size_t cap = 1000;  //!< stop counting here
    //! Polled with 1.0 every few thousand pairs of boxes; false cancels (OperationCancelled).
    Progress progress = {};
};

//! The number of pairs of faces of `mesh` that cross each other with at least one face in
//! `moved` (faces sharing an edge or a vertex only count when they overlap beyond it, as in
//! CGAL's self_intersections), counted up to `options.cap`. Only the moved faces are tested
//! against the whole mesh (box intersection), so a small deformation of a large mesh is checked
//! quickly. Cost: O((n + k) log n) for n faces and k moved ones (seconds when half of a
//! 500k-face mesh moved).
//! \throw OperationCancelled when options.progress returns false
std::size_t count_moved_self_intersections(const Mesh& mesh, const std::vector<FaceId>& moved,
                                           const MovedCrossingOptions& options = {});

}  // namespace easytoy
