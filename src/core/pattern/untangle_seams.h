// src/core/pattern/untangle_seams.h — step 6 of suggest_seams: proposed seams taken out again
// where the pieces they leave cannot be cut out.
//
// A piece whose flat outline crosses itself (layout_check) cannot be cut out of fabric, whatever
// its strain. On a merged toy the search can leave one where several of its darts and splits end
// on each other round a saddle (the bunny's feet, where a sphere meets the body: three darts and
// four seams' ends in one 1,500 mm² piece); step 4 takes out one dart at a time, and no single
// one is enough there. This step takes out, for each such piece, first every proposal that
// borders that piece alone (its darts and slits) at once, then, if that does not part it, each
// proposal on its border, newest first (a removal already tried is not tried again). A proposal
// goes with its mirror image about `plane` (the proposal of the same length whose ends and middle
// are the mirror of its own, a loop's centroid for a loop, within max(1.5 mm, 2 % of its
// length)), so mirrored twins stay twins.
//
// A trial is the whole object cut (cut_along_seams) and flattened (flatten_patches) again, and
// is kept when fewer pieces cross themselves, every piece is a disk, no more slivers are merged
// and no more pieces have an edge over 50 % off (pattern_check's limit). A trial whose new pieces
// (those the cut before did not have) cross themselves laid flat alone (pattern/flatten) is
// refused before the whole object is flattened. The pieces are then less
// relieved: the caller reports the strain they reach. Strain is never traded back: a piece
// that can be cut out at 3.4 % is a pattern, one at 2.9 % that overlaps itself is not.
//
// Inputs: `mesh` closed (the one the seams are anchored on), `existing` the user's seams (never
// taken out), `proposals` the search's seams in the order they were added, and `cut`/`flats`
// their cut and flatten_patches layout (of existing + proposals, as suggest_seams' final step
// made them). Cost: per trial one cut, a flatten of its new pieces and, unless they cross, one
// flatten_patches of the object (0.6 s on the corpus's 31k-face bunny), at most `max_trials`;
// nothing when no piece crosses itself.
// Deterministic (the trials are in a fixed order). `flat_options.progress` gets 0..1 over the
// max_trials (trial k from k / max_trials); returning false throws OperationCancelled. A trial
// that fails to cut or flatten is skipped.
#pragma once
#include <cstddef>
#include <optional>
#include <vector>

#include "core/mesh/mesh.h"
#include "core/mesh/symmetry_plane.h"
#include "core/pattern/flatten.h"
#include "core/pattern/patch.h"
#include "core/pattern/seam.h"
#include "core/pattern/seam_cut.h"

namespace easytoy {

struct UntangleResult {
    std::vector<Seam> proposals;        //!< the proposals kept, in their order (ids as given)
    std::vector<std::size_t> removed;   //!< indices into the input proposals taken out, ascending
    //! When some were taken out: the open proposals kept that border one piece only (darts and
    //! slits, counted again because a seam that ended on one taken out now ends inside); else 0.
    int darts_left = 0;
    SeamCut cut;                        //!< of existing + proposals (kept)
    std::vector<FlatPatch> flats;       //!< flatten_patches of cut.patches
    int crossing_before = 0;            //!< pieces whose outline crossed itself, given
    int crossing_after = 0;             //!< and left
};

UntangleResult untangle_seams(const Mesh& mesh, const std::vector<Seam>& existing, std::vector<Seam> proposals,
                              SeamCut cut, std::vector<FlatPatch> flats, const std::optional<SymmetryPlane>& plane,
                              const FlattenOptions& flat_options, int max_trials = 4);

}  // namespace easytoy
