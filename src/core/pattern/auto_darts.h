// src/core/pattern/auto_darts.h — darts added until the pieces of an object lie flat enough: the
// search behind the patterns op's `auto_darts` (docs/recipes.md), and the darts of Suggest cut
// as seams on the surface.
//
// Contract of auto_darts(mesh, seams, options): the object is cut along `seams` and flattened as
// the patterns are (pattern/seam_cut, pattern/flatten_patches). Piece by piece, every piece whose
// mean edge strain is over options.max_strain gets the dart pattern/suggest_cut proposes; the
// object is cut and flattened again and the dart is kept only if the mean strain of the pieces
// it affects (the darted one and every piece whose strain it changed by more than 0.01 %: their
// common seams are flattened together) went down; up to max_darts_per_piece a piece. It stops
// early at the target, when there is no dart to suggest, or when the next one would not lower the
// strain, would strain the pieces sewn to it more than it relieves, would split the piece or
// would not cut cleanly (each piece's `why_stopped`). A dart after which its piece's (or the
// twin's) flat outline crosses itself cannot be cut out: it is cut back from its tip to 70 %,
// then 45 % of its length (cut_back_dart), and left out if it still crosses.
// Symmetry: on a mesh symmetric about one of its local axis planes (mesh/symmetry_plane.h), the
// plane that pairs the most pieces into twins of the same area (within twin_area_tolerance) is
// used: every dart comes with its mirror image, on the twin piece (whose own search is then
// skipped) or on the same piece when the plane halves it, unless the image would come within
// 3 mm of the dart (a dart along the plane is its own mirror). Kept or dropped together.
// Output: the seams with the kept darts appended in the order they were kept (ids empty: the
// caller names them), and per piece (in the order of the first cut) what was reached.
// Cost: per dart tried, one cut and one flatten_patches of the whole object: seconds on a
// 30k-face toy. Deterministic. Errors: as cut_along_seams and flatten_patches for the first build
// (a later failure only stops that piece); OperationCancelled when `options.progress` returns false.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "core/mesh/mesh.h"
#include "core/mesh/symmetry_plane.h"
#include "core/util/progress.h"
#include "core/pattern/patch.h"
#include "core/pattern/seam.h"

namespace easytoy {

class MeshPicker;

struct AutoDartsOptions {
    double max_strain = 0.03;          //!< target mean edge strain of every piece (fraction)
    int max_darts_per_piece = 3;       //!< (a mirrored pair on one piece counts as two)
    double twin_area_tolerance = 0.02; //!< pieces this close in area are twins for the mirroring
    Progress progress = {};            //!< the fraction done; false cancels (OperationCancelled)
};

struct AutoDartsPiece {
    double strain_before = 0;        //!< mean edge strain before any dart
    double strain_after = 0;         //!< after all of them (a later piece's darts move it too)
    std::vector<std::size_t> darts;  //!< indices into AutoDartsResult::seams of its darts
    //! Why its search stopped short of the target, if it did ("the next dart would split the
    //! piece"); empty when it reached it, used every dart, or was moved over it by a neighbour's.
    std::string why_stopped;
    int mirrors = -1;  //!< the piece whose darts it got, mirrored (its own search skipped); -1: none
};

struct AutoDartsResult {
    std::vector<Seam> seams;  //!< the input seams, then the kept darts (ids empty)
    std::vector<AutoDartsPiece> pieces;
};

AutoDartsResult auto_darts(const Mesh& mesh, const std::vector<Seam>& seams, const AutoDartsOptions& options = {});

//! An open seam through `points` (mesh coordinates, border end first), anchored on `mesh` by
//! closest point (points closer than 0.1 mm to the one before are skipped), its border end joined
//! onto the nearest anchor of `seams` (a T-junction with the seam it starts from, not a slit a hair
//! away). Id empty. \throw InvalidInput when it is shorter than 0.1 mm.
Seam dart_on_surface(const Mesh& mesh, const MeshPicker& picker, const std::vector<Seam>& seams,
                     const std::vector<Vec3>& points);

//! `dart` (its border end first, its free end last) cut back to `keep` (0..1) of its length from
//! the border end: its anchors up to there kept as they are (an anchor it shares with a seam it
//! crosses stays shared), and a new free end anchored on `mesh` by closest point. Id kept.
//! \throw InvalidInput when what is left is shorter than 0.1 mm.
Seam cut_back_dart(const Mesh& mesh, const MeshPicker& picker, const Seam& dart, double keep);

//! The dart pattern/suggest_cut proposes for `patch` (of the cut of `mesh` along `seams`, laid flat
//! as `flat`), as dart_on_surface; its length in mm in `length`.
//! \throw InvalidInput when the piece has no dart to suggest (the message names no piece: the
//!        caller knows it) or it is shorter than 0.1 mm
Seam suggested_dart(const Mesh& mesh, const std::vector<Seam>& seams, const Patch& patch, const FlatPatch& flat,
                    double* length = nullptr);

//! Whether the mirror image of `dart` across `plane` comes within 3 mm of the dart anywhere: a
//! dart along the plane is its own mirror, and one whose tip reaches it would meet its image
//! there and cut its piece in two. (auto_darts and suggest_seams mirror a dart on the piece the
//! plane halves only when it does not.)
bool near_own_image(const Seam& dart, const SymmetryPlane& plane);

//! `dart` mirrored across `plane`, as dart_on_surface. On the same piece (`same_piece`: one the
//! plane halves), nullopt when the image comes within 3 mm of the dart anywhere: a dart along the
//! plane is its own mirror, and one whose tip reaches it would meet its image and cut the piece in
//! two. On the twin piece the two may share their border end (a seam on the plane).
std::optional<Seam> mirrored_dart(const Mesh& mesh, const std::vector<Seam>& seams, const Seam& dart,
                                  const SymmetryPlane& plane, bool same_piece);

}  // namespace easytoy
