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
class MeshPicker {
public:
    explicit MeshPicker(const Mesh& mesh, const Affine& to_world = {});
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
