// src/core/mesh/canonical_order.h — renumbers a mesh so that its bytes depend on its shape only,
// not on the order in which an algorithm happened to create its elements.
//
// CGAL's corefinement (merge, cut) reports the pairs of intersecting triangles in an order that
// breaks ties by the boxes' memory addresses, so the same two parts give the same union with its
// vertices and faces numbered differently from run to run (ASLR); everything after it that walks
// the mesh in index order (the blend's remeshing and fairing) then gives different triangles.
// Renumbering right after the corefinement makes a replay give the same bytes.
//
// Vertices are sorted by position (x, then y, then z; ties keep their old order), faces by their
// corner triple (new indices, rotated to start at the smallest, orientation kept); the result is
// the mesh Mesh::from_soup builds from that sorted soup, index for index. Cost: O(n log n), about
// 35 ms for 240k faces (the sorts; a closed mesh is then built straight from the old
// connectivity, any other through from_soup). Removed elements (garbage) are skipped, so the
// input need not be collected first. Property maps are not carried over: the caller re-marks what
// it needs through the returned maps. The mesh must be a valid triangle mesh.
#pragma once
#include <cstdint>
#include <optional>
#include <vector>

#include "core/mesh/mesh.h"

namespace easytoy {

struct Renumbering {
    std::vector<std::uint32_t> vertex;  //!< old vertex index -> new (UINT32_MAX: removed)
    std::vector<std::uint32_t> face;    //!< old face index -> new (UINT32_MAX: removed)
};

//! Renumbers `mesh` in place (garbage collected) and says where every element went.
Renumbering canonical_order(Mesh& mesh);

//! The mesh canonical_order(Mesh::from_soup(soup)) gives, built straight from the soup when it
//! is a closed 2-manifold (merge's union of the near faces, issue 25); nullopt otherwise (a
//! border, an edge of three triangles or twice in one direction, a pinched vertex, an unused
//! vertex, two vertices at one point: their order would not follow from the shape). Cost: the sorts and O(n), no per-face search beyond the few edges at a vertex.
//! `vertex_index`, if given, receives each soup vertex's index in the mesh.
std::optional<Mesh> canonical_mesh(const TriangleSoup& soup, std::vector<std::uint32_t>* vertex_index = nullptr);

}  // namespace easytoy
