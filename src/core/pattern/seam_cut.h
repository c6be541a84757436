// src/core/pattern/seam_cut.h — cuts a closed mesh along its seams into patches (paper: "2D
// Pattern Generation": the sewing lines segment the surface into the pieces that are flattened).
//
// Every seam path is inserted into a copy of the mesh exactly: between two consecutive anchors
// the seam follows the intersection of the surface with the plane through both anchors and their
// mean normal (a straight line seen along that normal, so it does not wander), with a new vertex
// wherever that plane crosses a mesh edge, so each seam becomes a chain of mesh edges. The cut
// mesh stays a closed 2-manifold (nothing is disconnected; the seam edges are only labelled), and
// the patches are its faces grouped into the connected regions that no seam edge crosses.
#pragma once
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "core/mesh/mesh.h"
#include "core/pattern/patch.h"
#include "core/pattern/seam.h"

namespace easytoy {

//! What a patch's topology allows. A disk (Euler characteristic V − E + F = 1, one boundary loop)
//! can be flattened; anything else needs more seams, and `message` says where.
struct DiskCheck {
    bool is_disk = false;
    int euler = 0;           //!< V − E + F of the patch's own triangle list
    int boundary_loops = 0;
    //! Empty for a disk, else e.g. "piece 2 (around x=12.0, y=-3.5, z=40.1 mm) is a tube: add a
    //! seam from one of its borders to the other" / "... is closed: add a seam".
    std::string message;
};

struct SeamCut {
    //! The cut mesh: the input with the seam vertices and edges inserted; closed, 2-manifold,
    //! compact (VertexId(i), FaceId(i) are index i). Its first vertices are the input's, in the
    //! input's iteration order.
    Mesh mesh;
    //! Per edge of `mesh` (EdgeId::idx()), the seam it lies on (index into the seam list), or -1.
    //! An edge on two seams (they run along each other) belongs to the later one.
    std::vector<int> edge_seam;
    //! Per seam, its chain of cut-mesh vertices in path order (a closed seam does not repeat its
    //! first vertex).
    std::vector<std::vector<std::uint32_t>> seam_vertices;
    //! Per face of `mesh`, the input face (FaceId::idx() of the input mesh) it is part of.
    std::vector<std::uint32_t> original_face;
    //! Per face of `mesh`, its patch (index into `patches`). An input face split by a seam lies
    //! in several patches: map it through `original_face` to ask which.
    std::vector<std::uint32_t> patch_of_face;
    std::vector<Patch> patches;
    //! Per patch, its topology check (disk_check()).
    std::vector<DiskCheck> topology;
    //! Sliver patches (under 1 % of the area, or 100 mm²) joined to a neighbour: their seam
    //! stretch is not cut.
    int slivers_merged = 0;
};

//! Cuts `mesh` along the paths of `seams` (anchors on `mesh`'s faces, object-local). Seams may
//! cross each other, share end anchors (equal anchors become one vertex, so loops close), and end
//! inside a patch (a slit or dart: its two sides are both on that patch's boundary, its interior
//! vertices duplicated, its tip not). A closed seam also joins its last anchor to its first.
//! No slivers on a seam: an anchor within 1e-4 of the mean edge length of an existing vertex or
//! edge lands on it; one within 5 % of its face's edge length of a vertex takes that vertex (a
//! free one moves onto the anchor; an anchor or seam vertex is used as it is), and one that close
//! to an edge splits it, the new vertex moved onto the anchor. The plane walk treats vertices
//! within 1e-10 of the plane as on it, and when it crosses an edge within 5 % of its length from
//! a vertex that no seam or anchor holds, it moves that vertex along the edge onto the crossing
//! (unless that would fold a face round it). Then every edge shorter than 20 % of the mesh's
//! mean edge is welded (a free vertex onto its other end, a seam vertex only along the seam;
//! never a seam's end, never turning a face over, never putting two seams on one edge): the
//! sliver triangles a seam leaves beside a vertex it passed close to became the flat pieces'
//! worst edges (the corpus bear: 1,687 % max strain at 5 %, 86 % at 20 %). A short edge the weld
//! must leave (it would turn a face over) has its free end (off the seams) moved to the centre of
//! its neighbours, in its tangent plane. Last, every cap (an angle over 160°: the exact union leaves
//! them where parts meet) has its long edge flipped when no seam runs along it (the merged teddy:
//! max edge strain 971 % → 81 %). Then a cone tip (angles summing to under 180°, a
//! cone ear's point) one triangle from a seam is put on it: the seam edge opposite it becomes two
//! edges through the tip (no vertex moves; the cat's ears: an edge 81 % off flat before). The surface moves by these fractions of an edge, along itself:
//! areas change by 1e-5 to 2e-4 relative.
//! Cost: O(n) to copy the mesh and build the patches, plus O(faces crossed × valence) for the
//! seams: the walk is local, never all-pairs (≈0.2 s CPU for 137k faces and 6 seams, nearly all
//! of it the O(n) copies in and out and the patch building; the walks take a few ms).
//! \pre  mesh is closed and 2-manifold
//! \throw InvalidInput for a seam without a path (or a closed one with fewer than 3 anchors, an
//!        open one with fewer than 2), an anchor whose face is out of range or whose barycentric
//!        weights are not finite or do not sum to 1, naming the seam and the anchor
//! \throw TopologyError if the mesh is open, or a seam segment cannot be followed on the surface
//!        (anchors on different parts, or too far apart for the plane to join them), naming it
//! `max_sliver_merges`: how many slivers are tried at most, each joined to a neighbour or given
//! up when no join keeps every piece a disk (each try assembles the whole cut again, O(n)). By
//! default every one (the patterns: a merged toy's soles and seam ends can leave a dozen);
//! suggest_seams' trial cuts stop at kSearchSliverMerges, so with more slivers than that the
//! pieces it scores are not quite those the patterns make.
SeamCut cut_along_seams(const Mesh& mesh, const std::vector<Seam>& seams,
                        std::size_t max_sliver_merges = std::numeric_limits<std::size_t>::max());

//! The slivers suggest_seams' search (and its step 6) joins in each trial cut, at most: the
//! search was tuned with it, and a trial that leaves more is not one it takes.
inline constexpr std::size_t kSearchSliverMerges = 8;

//! The 3D area of a patch, mm² (what the sliver rule measures).
double patch_area(const Patch& p);

//! An order-dependent hash of a patch (its positions' bits and its triangles): equal for the same
//! piece cut out again, to tell the pieces a change of seams left alone from those it made.
std::uint64_t patch_fingerprint(const Patch& p);

//! Topology of one patch from its own triangle list and boundary loops (pieces are refused by
//! pattern/flatten when !is_disk, with `message`). O(patch size).
DiskCheck disk_check(const Patch& patch);

}  // namespace easytoy
