// src/core/pattern/suggest_seams_phases.h — the phases of the seam search (suggest_seams.h), one
// function each, so a test can run one and check what it promises. Internal: only
// suggest_seams.cpp and the tests include it.
//
// suggest_seams() runs the search (on a coarse copy first when the mesh is large, see
// "Resolution"), each search being, in order:
//   1. creases_in     the crease seams kept, and the first cut
//   2. open_to_disks  a seam for each piece that is not a disk
//   3, 4. lower_strain  the worst piece cut until every piece is under the target, the pieces
//                     verified by flatten_patches (and sent back to step 3 when they are not)
//   named_proposals   the proposals named "A", "B", …
#pragma once
#include <cstddef>
#include <memory>
#include <vector>

#include "core/mesh/mesh.h"
#include "core/pattern/seam.h"
#include "core/pattern/seam_cut.h"
#include "core/pattern/suggest_seams.h"

namespace easytoy::suggest_seams_detail {

//! One search on `mesh` itself (no coarse copy), its steps run one at a time, in order.
class SeamSearch {
public:
    //! As suggest_seams sets a search up: the crease seams (pattern/crease_seams) when
    //! options.creases, the mirror plane (mesh/symmetry_plane) when options.symmetric. Keeps a
    //! reference to `mesh`, which must outlive this. The mesh must be closed (suggest_seams checks).
    SeamSearch(const Mesh& mesh, const std::vector<Seam>& existing, const SuggestSeamsOptions& options);
    ~SeamSearch();
    SeamSearch(const SeamSearch&) = delete;
    SeamSearch& operator=(const SeamSearch&) = delete;

    //! Step 1. The creases the mesh can be cut along are added to the seams (open crease arcs that
    //! only slit a closed part are dropped again), and the mesh is cut by all of them. O(one cut
    //! per try). \throw as cut_along_seams for bad existing seams
    SeamCut creases_in();
    //! Step 2. While a piece of `cut` is not a disk, the seam disk_candidate proposes for it
    //! (a closed piece: its front/back section through its centroid; a tube: the shortest arc
    //! joining two of its borders) is added with its mirror image and the mesh cut again.
    //! \post every piece of `cut` is a disk
    //! \throw TopologyError when no planar seam opens a piece (a handle), naming where
    SeamCut& open_to_disks(SeamCut& cut);
    //! Steps 3 and 4 from `cut` (every piece a disk): the result, all but its `seams` and
    //! `darts` (named_proposals names them). Cost: see suggest_seams.h.
    SuggestSeamsResult lower_strain(SeamCut& cut);
    //! The seams so far: the existing ones, then the proposals in the order they were added.
    const std::vector<Seam>& seams() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

//! The proposals `seams[n_user..]`, named with seam_label(0), seam_label(1), … skipping the ids
//! of `seams[0..n_user)`, with no drawn points and not an outline. O(seams · log).
std::vector<Seam> named_proposals(const std::vector<Seam>& seams, std::size_t n_user);

}  // namespace easytoy::suggest_seams_detail
