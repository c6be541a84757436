// src/core/mesh/symmetry_plane.h — the plane a mesh is mirror-symmetric about, if it is one of its
// local axis planes: what symmetrize leaves (and a toy built symmetric), so that the pattern
// steps can keep mirrored pieces twins (auto_darts adds each dart with its mirror image).
//
// Contract: for each local axis, the candidate planes are perpendicular to it through the median,
// the mean and the middle of the vertices' coordinates along it, and through 0 (where symmetrize
// leaves an object it mirrored about the world's plane) when that is inside; the mesh counts as
// symmetric about one when at least `fraction` of a sample of its vertices (up to 500, evenly
// spread) have their mirror image within `tolerance_mm` of the surface: an edit on one side only
// (the bunny's bent ear, the cat's curled tail) leaves most of it symmetric. The plane with the
// most such vertices wins; none: nullopt. Cost: one AABB tree (O(F log F)) and up to 6,000
// closest-point queries. An empty mesh is not symmetric.
#pragma once
#include <optional>
#include <vector>

#include "core/mesh/mesh.h"

namespace easytoy {

struct SymmetryPlane {
    int axis = 0;        //!< 0, 1, 2: the plane is x, y or z = offset (object-local)
    double offset = 0;   //!< mm
    double fraction = 0; //!< of the sampled vertices whose mirror image is on the surface

    Vec3 mirror(Vec3 p) const {
        p[axis] = 2 * offset - p[axis];
        return p;
    }
    Vec3 mirror_direction(Vec3 d) const {
        d[axis] = -d[axis];
        return d;
    }
};

//! Every local axis plane the mesh is symmetric about (see the contract; the best offset on each
//! axis), most symmetric first: a sphere has three. `tolerance_mm` <= 0: half the mesh's mean
//! edge length.
std::vector<SymmetryPlane> find_symmetry_planes(const Mesh& mesh, double tolerance_mm = 0, double fraction = 0.8);

//! The first of find_symmetry_planes, if any.
std::optional<SymmetryPlane> find_symmetry_plane(const Mesh& mesh, double tolerance_mm = 0, double fraction = 0.8);

}  // namespace easytoy
