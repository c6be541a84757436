// src/core/pattern/seam_cut_phases.h — the phases of cut_along_seams() (seam_cut.h), one function
// each, so a test can run one and check what it promises. Internal: only seam_cut.cpp and the
// tests include it; the cutter's arrays stay inside seam_cut.cpp.
//
// cut_along_seams() is, in order:
//   0. checked_input     check the seams' paths and anchors, number the input's faces
//   1. CutMesh           the input as arrays that split in O(1)
//   2. anchor_vertices   every anchor made a vertex (or snapped onto one)
//   3. trace_seams       each seam inserted as a chain of edges between its anchors
//   4. tidy_seams        short edges welded or relaxed, caps flipped, cone tips put on the seams
//   5. assemble          the cut mesh, its edge labels, the patches and their boundary loops
//   6. merge_slivers     sliver patches joined to a neighbour (when every patch is a disk)
#pragma once
#include <cstdint>
#include <memory>
#include <limits>
#include <vector>

#include "core/mesh/mesh.h"
#include "core/pattern/seam.h"
#include "core/pattern/seam_cut.h"

namespace easytoy::seam_cut_detail {

//! The input's faces numbered 0..F-1 in its iteration order (the array layout of to_arrays).
struct InputFaces {
    //! Per input face slot (FaceId::idx(), removed ones included), its array index, or
    //! UINT32_MAX for a removed face.
    std::vector<std::uint32_t> index;
    //! Per array index, the input face (FaceId::idx()).
    std::vector<std::uint32_t> id;
};

//! Phase 0. Checks every seam (a path of at least 2 anchors, 3 when closed) and anchor (its face
//! in the mesh, barycentric weights finite, summing to 1 within 1e-6 and none under −1e-6), in
//! seam order, and numbers the faces. O(faces + anchors).
//! \throw InvalidInput naming the first seam and anchor that is wrong (seam_cut.h)
InputFaces checked_input(const Mesh& mesh, const std::vector<Seam>& seams);

//! Phase 1. The mesh being cut: positions, triangles, opposite halfedges and a seam label per
//! halfedge, as arrays that split an edge or a face in O(1). Built from a closed 2-manifold
//! mesh; the tolerances are fractions of its mean edge length (seam_cut.h). Copyable (the sliver
//! merge tries a change on a copy).
class CutMesh {
public:
    //! O(n). \throw TopologyError naming an open or non-manifold edge
    explicit CutMesh(const Mesh& mesh);
    ~CutMesh();
    CutMesh(const CutMesh& other);
    CutMesh& operator=(const CutMesh& other);

    std::size_t num_vertices() const;
    std::size_t num_faces() const;
    Vec3 position(std::uint32_t v) const;
    //! The mean length of the input's edges, mm (each edge counted from both sides).
    double mean_edge() const;
    //! The seam label of the edge from vertex a to vertex b (−1: on no seam); −2 when no edge
    //! joins them.
    int edge_label(std::uint32_t a, std::uint32_t b) const;

    struct Arrays;  //!< seam_cut.cpp's cutter
    Arrays& arrays() { return *arrays_; }
    const Arrays& arrays() const { return *arrays_; }

private:
    std::unique_ptr<Arrays> arrays_;
};

//! Phase 2. Per seam, per anchor, the vertex of `cut` at the anchor's point (computed on the
//! input face before any face is split): an anchor within the snap distance of a vertex or edge
//! lands on it, one within 5 % of its face's edges of a vertex takes that vertex (seam_cut.h),
//! else the face is split there. Anchor vertices are pinned: later phases do not move them.
//! Needs checked_input's faces for `seams`. O(anchors · pieces of a face).
std::vector<std::vector<std::uint32_t>> anchor_vertices(CutMesh& cut, const std::vector<Seam>& seams,
                                                        const InputFaces& faces);

//! Phase 3. Per seam, its chain of vertices in path order: between consecutive anchors the
//! intersection of the surface with the plane through both and their mean normal, a vertex
//! inserted at every edge it crosses and every edge labelled with the seam's index; a closed seam
//! also joins its last anchor to its first, and its chain does not repeat its first vertex.
//! O(faces crossed · valence).
//! \throw InvalidInput when two anchors lie along their normals; TopologyError when a segment
//!        cannot be followed (seam_cut.h)
std::vector<std::vector<std::uint32_t>> trace_seams(CutMesh& cut, const std::vector<Seam>& seams,
                                                    const std::vector<std::vector<std::uint32_t>>& anchors);

//! Phase 4. Edges under 20 % of the mean edge welded (or, when a weld would turn a face over, their
//! free end relaxed), caps (an angle over 160°) off the seams flipped, and cone tips one triangle
//! from a seam put on it (seam_cut.h); `chains` are updated to the vertices that remain. A seam
//! vertex moves only along its seam, an anchor never. O(n).
void tidy_seams(CutMesh& cut, const std::vector<Seam>& seams, std::vector<std::vector<std::uint32_t>>& chains);

//! Phase 5. The cut mesh (SeamCut::mesh, compact, its first vertices the input's), its edge
//! labels, the patches (faces joined across unlabelled edges) with their boundary loops, and each
//! patch's disk_check. `face_id` is checked_input's InputFaces::id. O(n).
SeamCut assemble(const CutMesh& cut, const std::vector<std::vector<std::uint32_t>>& chains,
                 const std::vector<std::uint32_t>& face_id);

//! Phase 6. When every patch of `result` is a disk: each patch under 1 % of the total area (or
//! under 100 mm² and a tenth of it) is joined to the neighbour it shares the longest seam with —
//! its whole border uncut, else only that stretch, else only that stretch's longest seam — as long
//! as every patch stays a disk; `cut`'s labels and `result` are updated and
//! result.slivers_merged counts the joins. At most max_merges passes (each joins one sliver or
//! gives one up), each one assemble().
void merge_slivers(CutMesh& cut, SeamCut& result, const std::vector<std::uint32_t>& face_id,
                   std::size_t max_merges = std::numeric_limits<std::size_t>::max());

}  // namespace easytoy::seam_cut_detail
