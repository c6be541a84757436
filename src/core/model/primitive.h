// src/core/model/primitive.h — the primitives toolbar's closed shapes.
#pragma once
#include <string>

#include "core/mesh/mesh.h"
#include "core/util/progress.h"

namespace easytoy {

enum class PrimitiveShape { Sphere, Cylinder, Cube, Cone };

//! "sphere", "cylinder", "cube", "cone"; throws InvalidInput naming the text otherwise.
PrimitiveShape parse_primitive_shape(const std::string& name);
std::string to_string(PrimitiveShape shape);

struct PrimitiveOptions {
    //! Target edge length in mm; 0 means 1/40 of the largest size.
    double edge_mm = 0;
    //! Refuse shapes that would need more triangles than this (hostile sizes).
    std::size_t max_faces = 2'000'000;
    //! Polled all along (CGAL's remeshing and self-intersection test read the points through
    //! mesh/polling_points.h, a call every 64k reads: a few ms apart) with the fraction done;
    //! returning false cancels (OperationCancelled). May be empty.
    Progress progress = {};
};

//! A closed, outward-oriented 2-manifold with near-uniform triangles (isotropic remeshing to the
//! target edge; coefficient of variation of edge lengths ≲ 0.2), exactly on the analytic surface at
//! every vertex. `size` is the full extent along x, y, z (diameters for the round ones). Cylinder
//! and cone stand along y; the cone's apex is at the top. Cost: O(faces) with a remeshing
//! constant, about 0.1–0.3 s for 10k faces (a cube of the default edge, 28k faces: 0.4 s).
//! \throw InvalidInput for a non-positive or non-finite size or edge, or too many faces;
//!        OperationCancelled when options.progress says stop
Mesh make_primitive(PrimitiveShape shape, Vec3 center, Vec3 size, const PrimitiveOptions& options = {});

}  // namespace easytoy
