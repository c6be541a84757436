// src/core/mesh/mesh.h — the triangle mesh every EasyToy object is made of.
//
// A Mesh is a CGAL::Surface_mesh (Epick kernel) of triangles in millimetres, local to its object
// (the object's transform places it in the world). Typed properties live on vertices and faces
// under string names and are carried along by copies. Meshes are shared between the Document and
// the undo history as std::shared_ptr<const Mesh> (copy-on-write): an operation copies, edits the
// copy and swaps it in, so an unchanged mesh is never duplicated.
#pragma once
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <array>
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/util/geometry.h"

namespace easytoy {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point3 = Kernel::Point_3;
using Vector3 = Kernel::Vector_3;
using SurfaceMesh = CGAL::Surface_mesh<Point3>;
using VertexId = SurfaceMesh::Vertex_index;
using FaceId = SurfaceMesh::Face_index;
using EdgeId = SurfaceMesh::Edge_index;
using HalfedgeId = SurfaceMesh::Halfedge_index;

template <typename T>
using VertexProperty = SurfaceMesh::Property_map<VertexId, T>;
template <typename T>
using FaceProperty = SurfaceMesh::Property_map<FaceId, T>;

inline Vec3 to_vec3(const Point3& p) { return {p.x(), p.y(), p.z()}; }
inline Vec3 to_vec3(const Vector3& v) { return {v.x(), v.y(), v.z()}; }
inline Point3 to_point(Vec3 p) { return {p.x, p.y, p.z}; }

//! An indexed triangle list: the exchange form for files and the GPU.
struct TriangleSoup {
    std::vector<Vec3> vertices;
    std::vector<std::array<std::uint32_t, 3>> triangles;
};

class Mesh {
public:
    Mesh() = default;

    SurfaceMesh& surface() { return sm_; }
    const SurfaceMesh& surface() const { return sm_; }

    std::size_t num_vertices() const { return sm_.number_of_vertices(); }
    std::size_t num_faces() const { return sm_.number_of_faces(); }
    std::size_t num_edges() const { return sm_.number_of_edges(); }
    bool empty() const { return sm_.number_of_faces() == 0; }

    Vec3 position(VertexId v) const { return to_vec3(sm_.point(v)); }
    void set_position(VertexId v, Vec3 p) { sm_.point(v) = to_point(p); }
    //! The three corners of a triangle, in order.
    std::array<VertexId, 3> corners(FaceId f) const;

    //! Gets the vertex property `name`, adding it with `init` when absent.
    template <typename T>
    VertexProperty<T> vertex_property(const std::string& name, const T& init = T()) {
        return sm_.add_property_map<VertexId, T>("v:" + name, init).first;
    }
    template <typename T>
    std::optional<VertexProperty<T>> find_vertex_property(const std::string& name) const {
        auto r = sm_.property_map<VertexId, T>("v:" + name);
        if (!r) return std::nullopt;
        return *r;
    }
    //! Gets the face property `name`, adding it with `init` when absent.
    template <typename T>
    FaceProperty<T> face_property(const std::string& name, const T& init = T()) {
        return sm_.add_property_map<FaceId, T>("f:" + name, init).first;
    }
    template <typename T>
    std::optional<FaceProperty<T>> find_face_property(const std::string& name) const {
        auto r = sm_.property_map<FaceId, T>("f:" + name);
        if (!r) return std::nullopt;
        return *r;
    }

    //! Builds a mesh from triangles. Throws TopologyError if the triangles do not form an oriented
    //! 2-manifold (an edge used by more than two triangles, or twice in the same direction, or an
    //! index out of range); the readers repair soups before calling this.
    static Mesh from_soup(const TriangleSoup& soup);
    //! Vertices in index order (garbage skipped) and triangles referring to them.
    TriangleSoup to_soup() const;

    //! Axis-aligned bounds of the vertices; {0,0,0},{0,0,0} for an empty mesh.
    std::pair<Vec3, Vec3> bounds() const;
    //! Applies `a` to every vertex; a map with negative determinant also flips every face so the
    //! mesh stays outward-oriented.
    void transform(const Affine& a);
    //! Removes deleted elements so indices are dense (CGAL's collect_garbage).
    void compact() { sm_.collect_garbage(); }
    //! Approximate heap size, for the undo history's memory budget.
    std::size_t memory_bytes() const;

private:
    SurfaceMesh sm_;
};

using MeshPtr = std::shared_ptr<const Mesh>;

}  // namespace easytoy
