// src/core/pattern/suggest_seams.h — "Suggest seams" (issue 9): proposes seams for an object so
// that every piece, cut (pattern/seam_cut) and flattened (pattern/flatten_patches), has a mean
// edge strain at or under a target (PatternSettings::max_strain, 3 % by default), with few pieces.
//
// The algorithm, and why:
//  1. Creases first (pattern/crease_seams): a flat piece cannot fold over a sharp edge without
//     stretching, and a maker sews along it anyway (a cylinder's cap rims, a cube's edges, where a
//     limb was merged onto a body). A cylinder becomes two flat caps and a tube here.
//  2. Disks: a piece must be a topological disk to lie flat. A closed piece gets the classic
//     front/back split: its section by the plane through its centroid perpendicular to its
//     shortest principal axis (the plane it is thinnest across, so the loop runs round its
//     silhouette), the longest loop of it. A piece with several borders (a tube) gets the
//     shortest arc joining two of them among its sections by the planes through its centroid
//     perpendicular to its principal axes (a cylinder's side: a straight generator), else the
//     shortest path along its edges. A piece with a handle is refused (TopologyError).
//  3. Strain: the piece with the highest strain is cut by one seam, greedily, and the loop goes
//     on until every piece is under the target or `max_pieces` is reached. Candidates: a dart
//     (pattern/suggest_cut: from the border into the area of highest strain energy) and the
//     longest border-to-border arc of the piece's sections by the planes through its centroid
//     perpendicular to its longest and to its middle principal axes (halving it across its length
//     or its width). Each candidate is cut in and its new pieces flattened; the dart wins when it
//     alone brings the piece under the target (no extra piece to sew), else the split whose worse
//     half has the lower strain. Why planar sections through the centroid: they halve a piece
//     where it is longest, and a long piece is what strains (the strain of a piece of a surface
//     of curvature K and width w grows like K·w²: gores of a sphere halve their strain every time
//     their width is divided by √2), and they come out as smooth, straight-looking seams.
//     When neither the dart alone nor a split is enough, a piece with a part that could not be
//     laid flat at all (pattern/squashed_parts: a limb or a finger that is a closed sock inside
//     it, folded and collapsed by the flattening) gets the cuts along that part's length, through
//     it; and when none of those helps either but the dart does, the dart is taken (a hand whose
//     fingers are socks: 31 % → 13 %), and the next darts or splits go on from there. The
//     imported dinosaur: its side pieces at 58 % with limbs and fingers collapsed, 3.6 % after.
//     A piece whose candidates all fail (cannot be cut or do not lower its strain) is left as it
//     is and reported.
//     A piece bordering 3 of the search's darts gets splits only (the bunny's feet had a dozen).
//  4. The final pieces are flattened by flatten_patches (which ties the two sides of every seam
//     to the same length, raising the strain a little); a piece found over the target there goes
//     back into step 3.
//  5. Pieces that cannot be cut out. A piece whose flat outline crosses itself (layout_check)
//     loses the newest dart on it (step 4). If some piece still crosses at the end, the search is
//     run a second time, sending up to 2 crossing pieces back into step 3 to be cut again (a long
//     piece laid out in a spiral, the owl's front); the second result is kept only if it has fewer
//     crossing pieces and pieces with an edge over 50 % off, or as many and reaches the target or
//     has fewer pieces (the imported bear's re-cut pieces had edges 55 % off).
//     The second search is the first one until its first piece sent back for crossing: it goes on
//     from the first's state there (resume_second_search), not from the start.
//  6. A piece that still crosses itself loses the proposals that tangle it (pattern/untangle_seams:
//     its darts and slits together, else one seam on its border at a time), kept only if fewer
//     pieces cross and no other rule breaks: the bunny's foot, where three darts and four seams'
//     ends met round a saddle. Its pieces are then less relieved, and the result says what they
//     reach: a piece that can be cut out over the target is a pattern, one that overlaps itself
//     is not.
//
// Symmetry: a toy symmetric about a plane should get mirrored twin pieces (one pattern, "cut 2").
// When the object is (find_symmetry_plane), each seam added in steps 2 and 3 comes with its mirror
// image on the piece the plane maps the cut piece onto (found by mirroring samples of it), and
// both are judged together. A piece the plane halves is cut through the centroid moved onto the
// plane and along axes snapped to the plane (within 20°), so its section is its own image and it
// stays symmetric; a dart on it gets its image unless that comes within 3 mm (a dart along the
// plane). An image that cannot be anchored leaves the seam alone.
//
// Seams come out as Seam values like those the seam tool makes (surface-anchored paths,
// object-local; no drawn points), an anchor at every mesh edge the section crosses (so seam_cut
// follows the section exactly), ids "A", "B", … not used by `existing`. A seam that ends on
// another proposed seam has that point inserted into the other seam's path too (equal anchors:
// one vertex, so the pieces separate exactly); one that ends on an existing seam ends at that
// seam's nearest anchor. Existing seams are kept as they are.
// Resolution: the strain of a piece depends on its shape, not on how finely it is meshed, so
// steps 1–3 run on a copy of the mesh re-meshed isotropically to about `search_faces` faces
// (3,000: the teddy's body at 28,800 faces gives 8 pieces there in a quarter of the time). Their seams are carried
// back onto the mesh (pattern/seam_carry) (each anchor to its closest point; one ending on an existing seam ends on its
// anchor), and the search goes on from them on the mesh itself: step 4 there, and step 3 again
// for a piece found over the target. When the copy's search misses the target, or its seams do
// not cut the mesh into the same pieces (seams a hair apart cut slivers on one mesh and not on the
// other: a merged bird's 8 pieces became 17), the whole search runs on the mesh itself instead.
// Cost: per added seam, up to 8 candidates, each a cut of the whole mesh and the flattening of
// the pieces it makes (on every core at once: `threads`), plus one flatten_patches at the end: a
// few seconds for a 20k-face sphere (see bench/); more when a piece crosses itself (step 5: the
// second search from where it parts from the first; step 6: up to 4 trials, each a cut and a
// flatten_patches of the object).
#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "core/mesh/mesh.h"
#include "core/util/progress.h"
#include "core/pattern/seam.h"

namespace easytoy {

struct SuggestSeamsOptions {
    double max_strain = 0.03;   //!< target mean edge strain of every piece (fraction)
    int max_pieces = 24;        //!< stop adding pieces here (the result says the target was missed)
    bool creases = true;        //!< step 1
    double crease_angle_deg = 40;
    bool darts = true;          //!< darts as candidates in step 3
    //! On an object symmetric about one of its local axis planes (mesh/symmetry_plane.h: what
    //! symmetrize leaves), every proposal comes with its mirror image: see "Symmetry" above.
    bool symmetric = true;
    //! Search on a copy re-meshed to about this many faces (ops/band), when the mesh has more
    //! than twice as many: see "Resolution" above. 0: always on the mesh itself.
    std::size_t search_faces = 3000;
    //! Step 3's candidates are cut and measured on this many threads at once (0: every core,
    //! util/parallel.h). The seams do not depend on it: they are chosen as one after the other.
    std::size_t threads = 0;
    //! Step 5's second search goes on from where it parts from the first (the first piece the
    //! first search left crossing itself) instead of starting again: the same seams, bit for bit,
    //! without searching what the two share twice (the imported bear: 24 → 15 s). false: from the
    //! start, the reference the tests compare with.
    bool resume_second_search = true;
    //! Called with the fraction done (see suggest_seams); false cancels (OperationCancelled).
    Progress progress = {};
};

struct SuggestSeamsResult {
    std::vector<Seam> seams;           //!< the proposals only, in the order they were added
    std::vector<double> piece_strain;  //!< per piece of existing + proposed seams (flatten_patches)
    int pieces = 0;
    int darts = 0;                     //!< how many proposals are darts (open seams ending inside)
    double worst_strain = 0;           //!< max of piece_strain
    bool reached = false;              //!< every piece at or under max_strain
    int searches = 1;                  //!< 2 when step 5 searched again (a piece crossed itself)
    std::size_t searched_faces = 0;    //!< faces of the mesh the seams were found on: the coarse
                                       //!< copy (see "Resolution"), or the mesh itself
    std::string message;               //!< what was reached, e.g. "6 pieces, worst mean strain 2.4 %
                                       //!< (target 3 %)", or why it stopped short
};

//! See the contract above. `options.progress` gets 0..1 (an estimate: how many pieces are still
//! over the target is not known in advance); returning false throws OperationCancelled.
//! \throw InvalidInput for an empty mesh, a target outside (0, 1) or max_pieces < 2; as
//!        cut_along_seams for bad existing seams
//! \throw TopologyError for an open or non-manifold mesh (naming an edge) or a piece with a
//!        handle that no planar seam can open (naming where)
SuggestSeamsResult suggest_seams(const Mesh& mesh, const std::vector<Seam>& existing,
                                 const SuggestSeamsOptions& options = {});

}  // namespace easytoy
