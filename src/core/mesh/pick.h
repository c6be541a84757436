// src/core/mesh/pick.h — ray picking: the nearest visible surface point along the view direction.
#pragma once
#include <memory>
#include <optional>

#include "core/mesh/mesh.h"
#include "core/view/camera.h"

namespace easytoy {

struct SurfaceHit {
    FaceId face;
    Vec3 point;        //!< world coordinates
    Vec3 barycentric;  //!< weights of the face's corners (Mesh::corners order); sum 1
    double distance;   //!< along the ray from its origin
};

//! An AABB tree over a mesh placed in the world by `to_world`. Building is O(n log n); each
//! query O(log n). The picker copies the triangles, so the mesh may change or die afterwards
//! (the hits then refer to the old faces).
//! The first surface point of `mesh` (placed by `to_world`) that `ray` meets, by testing every
//! triangle: O(F) with no set-up, so for one ray it is far cheaper than building a MeshPicker
//! (10 ms against ~1 s for 500k faces). A ray through an edge or a vertex hits (the faces there
//! are tested with a tolerance of 1e-9 of their barycentric range); one in a face's plane does not.
std::optional<SurfaceHit> first_hit(const Mesh& mesh, const Affine& to_world, const Ray& ray);

class MeshPicker {
public:
    explicit MeshPicker(const Mesh& mesh, const Affine& to_world = {});
    //! Over only `faces` of the mesh (e.g. those near what is looked for: mesh/near_faces.h).
    MeshPicker(const Mesh& mesh, const std::vector<FaceId>& faces, const Affine& to_world = {});
    ~MeshPicker();
    MeshPicker(MeshPicker&&) noexcept;
    MeshPicker& operator=(MeshPicker&&) noexcept;

    //! The first surface point the ray meets (the nearest to its origin), if any.
    std::optional<SurfaceHit> first_hit(const Ray& ray) const;
    //! The closest surface point to p (for re-anchoring paint and seams).
    SurfaceHit closest_point(Vec3 p) const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace easytoy
