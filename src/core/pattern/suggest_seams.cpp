// src/core/pattern/suggest_seams.cpp — see suggest_seams.h.
#include "core/pattern/suggest_seams.h"

#include "core/pattern/suggest_seams_phases.h"

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <tuple>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <map>
#include <numbers>
#include <optional>
#include <queue>
#include <set>
#include <mutex>
#include <unordered_map>

#include "core/mesh/normals.h"
#include "core/mesh/pick.h"
#include "core/mesh/symmetry_plane.h"
#include "core/ops/band.h"
#include "core/ops/mesh_arrays.h"
#include "core/pattern/auto_darts.h"
#include "core/pattern/crease_seams.h"
#include "core/pattern/flatten.h"
#include "core/pattern/flatten_patches.h"
#include "core/pattern/pattern_check.h"
#include "core/pattern/plane_section.h"
#include "core/pattern/seam_anchor.h"
#include "core/pattern/seam_carry.h"
#include "core/pattern/layout_check.h"
#include "core/pattern/seam_cut.h"
#include "core/pattern/squashed_parts.h"
#include "core/pattern/suggest_cut.h"
#include "core/pattern/untangle_seams.h"
#include "core/util/errors.h"
#include "core/util/parallel.h"

namespace easytoy {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Step 4 may send pieces back to step 3 this many times (each is one flatten_patches of them all).
constexpr int kMaxVerifications = 8;
// Darts step 4 may take out again (drop_crossing_dart), at most.
constexpr int kMaxUndoneDarts = 8;
// Pieces step 4 may send back to step 3 because their outline crosses itself, at most: one more
// seam opens a piece laid out in a spiral (the owl's front), but sent back every time, the
// pieces that still crossed were cut again and again (the elephant reached 26 pieces, a sliver
// among them, and 8 of the 15 corpus toys failed).
constexpr int kMaxCrossingRecuts = 2;
// Darts of this search one piece may border before it is split instead (a mirrored pair counts
// two), as auto_darts' max_darts_per_piece: the bunny's feet got a dozen darts each, one after
// another as each verification round found the piece a little over the target again.
constexpr int kMaxDartsPerPiece = 3;
// Anchors of a proposal closer than this (in mean edge lengths) are one (drop_close_anchors).
constexpr double kMinAnchorGap = 0.1;
// A seam ending this close to an anchor of the proposal it ends on joins it there (in mean edge
// lengths): the mirror images of two arcs ending on the plane's seam meet it at one point instead
// of two a fraction of a millimetre apart (which left stretches of 0.2 mm between pieces).
constexpr double kJoinGap = 0.15;
// A piece with an edge more than this far off its 3D length (pattern_check's limit) goes back too.
constexpr double kMaxEdgeStrain = 0.5;

// Centroid and principal axes of a patch's surface (area-weighted triangle centroids), axes by
// increasing spread: axis[0] the one it is thinnest along, axis[2] the one it is longest along.
struct Frame {
    Vec3 centroid;
    std::array<Vec3, 3> axis;
};

// The principal axes of the piece's surface (each triangle weighted by its area, times
// `weight[t]` when given), smallest spread first.
Frame principal_frame(const Patch& p, const std::vector<double>* weight = nullptr) {
    double area = 0;
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
    for (std::size_t i = 0; i < p.triangles.size(); ++i) {
        const auto& t = p.triangles[i];
        const Vec3 a = p.positions[t[0]], b = p.positions[t[1]], q = p.positions[t[2]];
        const double w = 0.5 * norm(cross(b - a, q - a)) * (weight ? (*weight)[i] : 1.0);
        const Vec3 g = (1.0 / 3) * (a + b + q);
        const Eigen::Vector3d e(g.x, g.y, g.z);
        area += w;
        c += w * e;
        m += w * e * e.transpose();
    }
    Frame f;
    if (!(area > 0)) return f;
    c /= area;
    m = m / area - c * c.transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(m);
    f.centroid = {c.x(), c.y(), c.z()};
    for (int k = 0; k < 3; ++k) f.axis[k] = {es.eigenvectors()(0, k), es.eigenvectors()(1, k), es.eigenvectors()(2, k)};
    return f;
}

// The frame of a piece the mirror plane maps onto itself, made exactly symmetric: the centroid on
// the plane, and an axis within 20° of the plane's normal made the normal, one within 20° of the
// plane put in it. A section by such a plane is its own mirror image, so cutting along it keeps
// the piece symmetric (plain principal axes are off by the mesh's noise and would not).
Frame symmetric_frame(Frame f, const SymmetryPlane& plane) {
    const double near = std::cos(20 * std::numbers::pi / 180), far = std::sin(20 * std::numbers::pi / 180);
    f.centroid[plane.axis] = plane.offset;
    for (Vec3& a : f.axis) {
        const double c = a[plane.axis];
        if (std::abs(c) > near) {
            a = Vec3{0, 0, 0};
            a[plane.axis] = c > 0 ? 1 : -1;
        } else if (std::abs(c) < far) {
            a[plane.axis] = 0;
            a = normalized(a);
        }
    }
    return f;
}

// Anchors closer than `gap` to the one kept before them add nothing but a stretch of seam too
// short to sew (a mirrored dart had one of 0.6 µm, its two sides "8 % apart"): dropped, keeping
// the first and the last (a dart's border end and its tip).
void drop_close_anchors(Seam& s, double gap) {
    if (s.path.size() < 3) return;
    std::vector<SurfaceAnchor> kept{s.path.front()};
    for (std::size_t i = 1; i + 1 < s.path.size(); ++i)
        if (norm(s.path[i].point - kept.back().point) >= gap) kept.push_back(s.path[i]);
    if (kept.size() > 1 && norm(s.path.back().point - kept.back().point) < gap) kept.pop_back();
    kept.push_back(s.path.back());
    s.path = std::move(kept);
}

// Whether every anchor of `a` lies within `gap` of the polyline of `b`: a mirror image that runs
// along its original (a section lying in the mirror plane, on a piece the plane does not halve)
// would cut a sliver between the two, or nothing at all.
bool runs_along(const Seam& a, const Seam& b, double gap) {
    if (b.path.empty()) return false;
    const std::size_t n = b.path.size(), segments = b.closed ? n : n - 1;
    for (const SurfaceAnchor& q : a.path) {
        double d = norm(q.point - b.path.front().point);
        for (std::size_t i = 0; i < segments && d >= gap; ++i) {
            const Vec3 o = b.path[i].point, e = b.path[(i + 1) % n].point - o;
            const double t = std::clamp(dot(q.point - o, e) / std::max(dot(e, e), 1e-300), 0.0, 1.0);
            d = std::min(d, norm(o + t * e - q.point));
        }
        if (d >= gap) return false;
    }
    return true;
}

// Cuts still needed to make a patch a disk: 2g + b − 1 with b borders, 1 for a closed sphere.
int cuts_needed(const DiskCheck& t) {
    const int genus = std::max(0, (2 - t.boundary_loops - t.euler) / 2);
    return t.boundary_loops == 0 ? std::max(1, 2 * genus) : 2 * genus + t.boundary_loops - 1;
}

// A patch whose every border is sewn to itself (slits only, no edge sewn to another piece): a
// closed part opened by a few open seams, like a merged bird's crease arcs. Laid flat whole it
// strains like a closed surface (the bird: 100 %), and no split across it ends on two borders.
bool slits_only(const Patch& p) {
    std::set<std::uint64_t> sides;
    auto key = [&p](std::uint32_t a, std::uint32_t b) {
        return (std::uint64_t{p.source_vertex[a]} << 32) | p.source_vertex[b];
    };
    for (const auto& loop : p.boundary_loops)
        for (std::size_t k = 0; k < loop.size(); ++k) sides.insert(key(loop[k], loop[(k + 1) % loop.size()]));
    if (sides.empty()) return false;
    for (std::uint64_t e : sides)
        if (!sides.count((e << 32) | (e >> 32))) return false;
    return true;
}

struct Candidate {
    std::vector<Seam> seams;
    bool dart = false;
};

class Suggester {
public:
    //! `creases`: the crease seams to try in step 1 (none: skipped); `plane`: the object's mirror
    //! plane (none: no mirroring).
    Suggester(const Mesh& mesh, const std::vector<Seam>& existing, std::vector<Seam> creases,
              std::optional<SymmetryPlane> plane, const SuggestSeamsOptions& options, const Progress* progress)
        : mesh_(mesh), options_(options), progress_(progress && *progress ? *progress : Progress{}),
          n_user_(existing.size()), seams_(existing),
          creases_(std::move(creases)), plane_(plane) {
        normals_ = vertex_normals(mesh);
        edge_ = mean_edge_length(mesh);
        for (FaceId f : mesh.surface().faces()) area_ += face_area(mesh, f);
        if (plane_) picker_ = std::make_unique<MeshPicker>(mesh);
    }

    //! The whole search: steps 1 to 4 and the proposals named (suggest_seams.h).
    SuggestSeamsResult run();
    //! Step 1: the creases kept (those the mesh can be cut along; open arcs that only slit a
    //! closed part dropped), and the cut by the existing seams and them.
    SeamCut creases_in();
    //! Step 2: a seam added for each piece that is not a disk, until all are.
    void open_to_disks(SeamCut& cut);
    //! Steps 3 and 4 from `cut` (every piece a disk): the result but for the proposals' names.
    SuggestSeamsResult lower_strain(SeamCut& cut);
    //! The seams so far: the existing ones, then the proposals.
    const std::vector<Seam>& seams() const { return seams_; }
    //! Step 4 sends up to kMaxCrossingRecuts pieces whose outline crosses itself back to step 3
    //! to be cut again (off by default: suggest_seams tries it when the plain search crosses).
    Suggester& recut_crossing(bool on) {
        max_crossing_recuts_ = on ? kMaxCrossingRecuts : 0;
        return *this;
    }
    //! After run(): the pieces of the result as step 4 cut and laid them out (empty when
    //! flatten_patches failed there), to rank a second search against.
    SeamCut& final_cut() { return final_cut_; }
    std::vector<FlatPatch>& final_flats() { return final_flats_; }
    //! The existing seams are a coarse search's carried back: step 4 first.
    Suggester& continue_from_coarse() {
        verify_first_ = true;
        return *this;
    }
    //! run() keeps the search's state where a search with recut_crossing(true) would part from
    //! it (step 4's first piece it would send back because its outline crosses), for
    //! rerun_recutting().
    Suggester& record_fork() {
        record_fork_ = true;
        return *this;
    }
    //! After run() with record_fork() and recut_crossing off: what a search with
    //! recut_crossing(true) run from the start returns (the same seams, bit for bit: every step
    //! before the fork is the same, and the flattenings measured since are a cache of pure
    //! results), but from the fork, with progress now to `progress`. nullopt when the two never
    //! part: the search with recut_crossing(true) returns what run() did. Once only.
    std::optional<SuggestSeamsResult> rerun_recutting(const Progress* progress);
    bool has_fork() const { return fork_.has_value(); }

private:
    //! What steps 3 and 4 keep from one round to the next.
    struct StrainRounds {
        std::set<std::uint64_t> stuck;  // pieces no candidate helped
        std::unordered_map<std::uint64_t, double> verified;  // flatten_patches' strain, where higher
        // Pieces flatten_patches last found under the target (and not overstretched anywhere): not
        // measured again by plain ARAP, which could only say they are fine. A neighbour's new seam
        // can still push one over (its seams' ratios change): step 4 then finds it, and it is
        // measured. Seams carried back from a coarse search start with every piece unknown
        // (all_unknown): step 4 first.
        std::set<std::uint64_t> passed;
        bool all_unknown = false;
        int verifications = 0;
        double done = 0.1;  // progress
    };
    //! Step 3's measure of the pieces: plain ARAP's strain (0 where unmeasured: passed, or all
    //! unknown), the worst piece over the target and not stuck (patches.size() for none), and
    //! whether max_pieces is reached.
    struct PieceStrains {
        std::vector<double> strain;
        std::vector<char> unmeasured;
        std::size_t worst = 0;
        bool full = false;
    };
    //! Steps 3 and 4 from `cut` and `rounds`; `pending`: step 4 first, with these strains.
    SuggestSeamsResult lower_strain(SeamCut& cut, StrainRounds& rounds, const PieceStrains* pending);
    //! The result's proposals named and its darts counted: the end of run().
    SuggestSeamsResult& named(SuggestSeamsResult& result) const;
    //! verify()'s note that a search recutting crossing pieces parts from this one here: the
    //! state verify() was called with (`rounds` as it came in).
    void note_fork(const SeamCut& cut, const PieceStrains& m, const StrainRounds& rounds);
    //! Where a search with recut_crossing(true) parts from this one (record_fork()).
    struct Fork {
        SeamCut cut;
        PieceStrains m;
        StrainRounds rounds;
        std::vector<Seam> seams;
        std::vector<char> is_dart;
        std::vector<int> group;
        int next_group = 0;
        int undone_darts = 0;
        std::set<std::uint64_t> no_darts;
    };
    PieceStrains measure_pieces(const SeamCut& cut, StrainRounds& rounds);
    //! Step 4: the pieces flattened by flatten_patches; true when the search ends there (`result`
    //! filled, final_cut() and final_flats() set), false when pieces go back to step 3.
    bool verify(SeamCut& cut, const PieceStrains& m, StrainRounds& rounds, SuggestSeamsResult& result);
    //! Step 4's message: the pieces and the worst strain against the target, then why the target
    //! was missed (the flattening failed, a piece strains far more than plain ARAP said,
    //! max_pieces, the rounds of verification used up, no seam helped) and the darts taken out.
    std::string summary(const SuggestSeamsResult& result, const std::string& failure, int blown, bool full, bool again,
                        int verifications) const;
    //! Step 3's candidates for piece `worst`: a dart, the splits across its axes, through its
    //! strain and along the strained region's axes, and for a piece whose outline crossed, the cut
    //! between the two places that land on each other.
    std::vector<std::optional<Candidate>> candidates_for(const SeamCut& cut, std::size_t worst, double done);
    //! Step 3: the candidates tried and the best taken into `cut` and the seams, or the piece
    //! marked stuck.
    void cut_worst(SeamCut& cut, const PieceStrains& m, StrainRounds& rounds);

    // Progress from step 3's candidates, which run on every core (util/parallel.h): only the
    // thread that runs the search calls the callback (progress.h's contract); the others only
    // learn from it that the search was cancelled.
    bool tell(double f) const { return relay_(f); }
    void report(double f) const {
        if (!tell(f)) throw OperationCancelled();
    }
    Progress window(double lo, double hi) const {
        return [this, lo, hi](double f) { return tell(lo + (hi - lo) * f); };
    }
    SurfaceAnchor anchor(const SeamCut& cut, const Patch& p, std::uint32_t triangle, Vec3 point) const {
        return anchor_on_face(mesh_, normals_, FaceId(cut.original_face[p.source_face[triangle]]), point);
    }
    std::optional<SurfaceAnchor> attach(std::vector<Seam>& seams, int seam, const SurfaceAnchor& at) const;
    //! A candidate of `base` plus the seam through `pts` on patch `p`.
    std::optional<Candidate> from_points(const SeamCut& cut, const Patch& p, const std::vector<SectionPoint>& pts,
                                         bool closed, std::array<int, 2> end_seam, const std::vector<Seam>& base) const;
    std::optional<Candidate> shortest_path_between_borders(const SeamCut& cut, const Patch& p) const;
    std::optional<Candidate> disk_candidate(const SeamCut& cut, std::size_t piece, const DiskCheck& t) const;
    std::optional<Candidate> dart_candidate(const SeamCut& cut, std::size_t piece, const FlatPatch& flat) const;
    //! The longest border-to-border arc of the section across `axis` through the piece's centroid,
    //! or (`flat` given) through the centroid of its strain (where it strains most). `local`: the
    //! axes are those of the strain too (the principal axes of the strained region: a curled tail
    //! that collapsed flat is opened along its own length, not cut across the piece's).
    std::optional<Candidate> split_candidate(const SeamCut& cut, std::size_t piece, int axis,
                                             const FlatPatch* flat = nullptr, bool local = false) const;
    //! The longest border-to-border arc of the section of piece `piece` by the plane through
    //! `origin` normal to `normal` (and its mirror image).
    std::optional<Candidate> section_candidate(const SeamCut& cut, std::size_t piece, Vec3 origin, Vec3 normal) const;
    std::optional<Candidate> section_candidate(const SeamCut& cut, std::size_t piece, Vec3 origin, Vec3 normal,
                                               Vec3 through) const;
    std::vector<std::optional<Candidate>> fold_candidates(const SeamCut& cut, std::size_t piece,
                                                          const FlatPatch& flat) const;
    // Symmetry: on a mirror-symmetric object (SuggestSeamsOptions::symmetric) every proposal comes
    // with its mirror image, so mirrored pieces stay twins.
    //! The piece the plane maps piece `i` onto (i itself when it halves it); -1 with no plane, or
    //! when the images of its samples land on no single piece.
    int mirror_piece(const SeamCut& cut, std::size_t i) const;
    //! Whether the plane maps a section curve onto itself (its middle's image lies on it).
    bool own_image(const SectionCurve& curve) const;
    //! A frame for cutting piece `i`: principal_frame, made symmetric when the piece is its own mirror.
    Frame cutting_frame(const SeamCut& cut, std::size_t i) const;
    //! `c` plus the mirror image of the section arc or loop `arc` (by the plane through `origin`
    //! normal to `normal`) of piece `i`; `c` itself when the arc is its own image or its image
    //! cannot be anchored.
    Candidate with_mirrored_section(const SeamCut& cut, Candidate c, const SectionCurve& arc, Vec3 origin, Vec3 normal,
                                    std::size_t i) const;
    //! `c` (whose last seam is a dart on piece `i`) plus the dart's mirror image.
    Candidate with_mirrored_dart(const SeamCut& cut, Candidate c, std::size_t i) const;
    //! Mean edge strain of a patch by plain ARAP (flatten_patches' first pass), cached.
    const std::pair<double, FlatPatch>& measure(const Patch& p, const Progress& cb);
    //! The candidate cut in, and the worst strain of the pieces its new seam borders (kInf if it
    //! cannot be cut or makes a piece that is not a disk).
    double evaluate(const Candidate& c, SeamCut& cut_out, double lo, double hi);
    //! Whether the overlap penalty (flatten_overlap.h) lays `p` out with an outline that does not
    //! cross itself (plain ARAP's layout did cross).
    bool resolves_overlap(const Patch& p, double at) const;
    //! Step 4's check of the darts: on the first piece whose outline, laid out by flatten_patches
    //! (seam sides tied), crosses itself, the newest dart that borders it is taken out again with
    //! its mirror image, and the piece that is left gets no dart again (a split may still help):
    //! a dart whose sides overlap cannot be sewn. Plain ARAP, which judged the dart, may have
    //! laid it out fine. False (nothing changed) when no dart can go without changing the pieces.
    bool drop_crossing_dart(SeamCut& cut, const std::vector<FlatPatch>& flats);
    //! How many of this search's darts border patch `p`.
    int darts_on(const Patch& p) const {
        std::set<int> darts;
        for (const auto& loop : p.boundary_seam)
            for (int seam : loop)
                if (seam >= static_cast<int>(n_user_) && static_cast<std::size_t>(seam) - n_user_ < is_dart_.size() &&
                    is_dart_[static_cast<std::size_t>(seam) - n_user_])
                    darts.insert(seam);
        return static_cast<int>(darts.size());
    }

    const Mesh& mesh_;
    SuggestSeamsOptions options_;
    Progress progress_;  // relay_ calls it; rerun_recutting() sets it anew
    std::size_t n_user_;
    std::vector<Seam> seams_;
    std::vector<Seam> creases_;
    bool verify_first_ = false;  // set by continue_from_coarse()
    bool record_fork_ = false;   // set by record_fork()
    std::optional<Fork> fork_;
    //! The flags of the proposals seams_ gained since the last call: one step's, `dart` or not.
    void added(bool dart) {
        is_dart_.resize(seams_.size() - n_user_, dart);
        group_.resize(seams_.size() - n_user_, next_group_++);
    }
    SeamCut final_cut_;
    std::vector<FlatPatch> final_flats_;
    std::vector<char> is_dart_;  // per proposal
    std::vector<int> group_;     // per proposal: the step that added it (a dart and its image share one)
    int next_group_ = 0;
    int undone_darts_ = 0;       // darts drop_crossing_dart took out
    int crossing_recuts_ = 0;    // pieces sent back to step 3 because their outline crossed
    int max_crossing_recuts_ = 0;  // set by recut_crossing()
    std::set<std::uint64_t> no_darts_;  // pieces (fingerprints) drop_crossing_dart left
    //! Pieces (fingerprints) sent back because their outline crosses itself: the two places on
    //! the model that land on each other flat (LayoutCheck::first_crossing_sides).
    std::map<std::uint64_t, std::array<Vec3, 2>> crossing_sides_;
    bool refuse_overlaps_ = false;  // evaluate(): a split whose piece's outline crosses itself is no use
    std::vector<Vec3> normals_;
    double edge_ = 1;
    double area_ = 0;  // of the whole surface, mm²
    std::unordered_map<std::uint64_t, std::pair<double, FlatPatch>> cache_;  // measure(); node-based, so
                                                                             // its entries stay put
    mutable std::mutex cache_lock_;  // cache_, shared by the candidates' threads
    OwnerProgress relay_{&progress_};
    std::optional<SymmetryPlane> plane_;
    std::unique_ptr<MeshPicker> picker_;  // over mesh_, with plane_
};

// The anchor where a new seam ending at `at` (on seam `seam`) joins it: a proposal gets `at`
// inserted into its path (at the segment nearest to it) unless an anchor of it is already there;
// an existing seam is joined at its nearest anchor.
std::optional<SurfaceAnchor> Suggester::attach(std::vector<Seam>& seams, int seam, const SurfaceAnchor& at) const {
    if (seam < 0 || static_cast<std::size_t>(seam) >= seams.size()) return std::nullopt;
    Seam& s = seams[static_cast<std::size_t>(seam)];
    const std::size_t n = s.path.size();
    std::size_t nearest = 0;
    for (std::size_t i = 1; i < n; ++i)
        if (norm(s.path[i].point - at.point) < norm(s.path[nearest].point - at.point)) nearest = i;
    if (static_cast<std::size_t>(seam) < n_user_ || norm(s.path[nearest].point - at.point) < kJoinGap * edge_)
        return s.path[nearest];
    std::size_t best = 0;
    double best_d = kInf;
    const std::size_t segments = s.closed ? n : n - 1;
    for (std::size_t i = 0; i < segments; ++i) {
        const Vec3 a = s.path[i].point, e = s.path[(i + 1) % n].point - a;
        const double t = std::clamp(dot(at.point - a, e) / std::max(dot(e, e), 1e-300), 0.0, 1.0);
        const double d = norm(a + t * e - at.point);
        if (d < best_d) best_d = d, best = i;
    }
    s.path.insert(s.path.begin() + static_cast<std::ptrdiff_t>(best + 1), at);
    return at;
}

std::optional<Candidate> Suggester::from_points(const SeamCut& cut, const Patch& p, const std::vector<SectionPoint>& pts,
                                                bool closed, std::array<int, 2> end_seam,
                                                const std::vector<Seam>& base) const {
    Candidate c;
    c.seams = base;
    Seam s;
    s.closed = closed;
    for (const SectionPoint& q : pts) s.path.push_back(anchor(cut, p, q.triangle, q.position));
    if (!closed) {
        if (s.path.size() < 2) return std::nullopt;
        const auto a = attach(c.seams, end_seam[0], s.path.front());
        const auto b = attach(c.seams, end_seam[1], s.path.back());
        if (!a || !b) return std::nullopt;
        s.path.front() = *a;
        s.path.back() = *b;
        // Interior anchors a hair from a joined end would make slivers.
        std::vector<SurfaceAnchor> kept{s.path.front()};
        for (std::size_t i = 1; i + 1 < s.path.size(); ++i)
            if (norm(s.path[i].point - a->point) > 0.3 * edge_ && norm(s.path[i].point - b->point) > 0.3 * edge_)
                kept.push_back(s.path[i]);
        kept.push_back(s.path.back());
        s.path = std::move(kept);
        if (s.path.front() == s.path.back()) return std::nullopt;
    } else if (s.path.size() < 3) {
        return std::nullopt;
    }
    c.seams.push_back(std::move(s));
    return c;
}

// The shortest way along the patch's interior edges from its first border to any other.
std::optional<Candidate> Suggester::shortest_path_between_borders(const SeamCut& cut, const Patch& p) const {
    const std::size_t nv = p.positions.size();
    std::vector<int> loop_of(nv, -1);
    for (std::size_t l = 0; l < p.boundary_loops.size(); ++l)
        for (std::uint32_t v : p.boundary_loops[l]) loop_of[v] = static_cast<int>(l);
    std::vector<std::vector<std::uint32_t>> adj(nv);
    std::vector<std::uint32_t> tri_of(nv, 0);
    for (std::uint32_t f = 0; f < p.triangles.size(); ++f)
        for (int k = 0; k < 3; ++k) {
            adj[p.triangles[f][k]].push_back(p.triangles[f][(k + 1) % 3]);
            adj[p.triangles[f][(k + 1) % 3]].push_back(p.triangles[f][k]);
            tri_of[p.triangles[f][k]] = f;
        }
    std::vector<double> dist(nv, kInf);
    std::vector<std::uint32_t> from(nv, 0);
    using Item = std::pair<double, std::uint32_t>;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
    for (std::uint32_t v : p.boundary_loops[0]) dist[v] = 0, from[v] = v, queue.push({0.0, v});
    std::int64_t goal = -1;
    while (!queue.empty() && goal < 0) {
        const auto [d, v] = queue.top();
        queue.pop();
        if (d > dist[v]) continue;
        if (loop_of[v] > 0) {
            goal = v;
            break;
        }
        for (std::uint32_t w : adj[v]) {
            if (loop_of[w] == 0) continue;  // along the first border is no way across
            const double nd = d + norm(p.positions[w] - p.positions[v]);
            if (nd < dist[w]) dist[w] = nd, from[w] = v, queue.push({nd, w});
        }
    }
    if (goal < 0) return std::nullopt;
    std::vector<SectionPoint> pts;
    for (auto v = static_cast<std::uint32_t>(goal);; v = from[v]) {
        pts.push_back({p.positions[v], tri_of[v]});
        if (from[v] == v) break;
    }
    auto seam_at = [&](std::uint32_t v) {
        const auto& loop = p.boundary_loops[static_cast<std::size_t>(loop_of[v])];
        const auto k = static_cast<std::size_t>(std::find(loop.begin(), loop.end(), v) - loop.begin());
        return p.boundary_seam[static_cast<std::size_t>(loop_of[v])][k];
    };
    auto first = static_cast<std::uint32_t>(goal), last = first;
    for (last = first; from[last] != last;) last = from[last];
    return from_points(cut, p, pts, false, {seam_at(first), seam_at(last)}, seams_);
}

std::optional<Candidate> Suggester::disk_candidate(const SeamCut& cut, std::size_t piece, const DiskCheck& t) const {
    const Patch& p = cut.patches[piece];
    const Frame f = cutting_frame(cut, piece);
    if (t.boundary_loops == 0) {
        // Front/back: across the thinnest axis first, the longest loop. On a piece that is its
        // own mirror image that loop must be its own image too, else (a round piece, whose
        // principal axes are any) the loop on the plane itself.
        const bool self_mirror = plane_ && mirror_piece(cut, piece) == static_cast<int>(piece);
        auto longest_loop = [&p](Vec3 origin, Vec3 normal) {
            std::optional<SectionCurve> best;
            for (SectionCurve& c : plane_section(p, origin, normal))
                if (c.closed && c.points.size() >= 3 && (!best || c.length > best->length)) best = std::move(c);
            return best;
        };
        for (std::size_t axis = 0; axis < 3; ++axis) {
            Vec3 normal = f.axis[axis];
            auto best = longest_loop(f.centroid, normal);
            if (!best) continue;
            if (self_mirror && !own_image(*best)) {
                normal = Vec3{0, 0, 0};
                normal[plane_->axis] = 1;
                if (auto on_plane = longest_loop(f.centroid, normal)) best = std::move(on_plane);
                else normal = f.axis[axis];
            }
            auto c = from_points(cut, p, best->points, true, {-1, -1}, seams_);
            if (c) return with_mirrored_section(cut, std::move(*c), *best, f.centroid, normal, piece);
            return c;
        }
        return std::nullopt;
    }
    // Several borders: the shortest planar arc joining two of them; on a piece that is its own
    // mirror image, the shortest that is its own image too if there is one (a cylinder's
    // generator on the plane: one seam, where any other would come with its image and cut the
    // side in two).
    std::optional<SectionCurve> best;
    Vec3 best_normal;
    bool best_self = false;
    const bool self_mirror = plane_ && mirror_piece(cut, piece) == static_cast<int>(piece);
    std::vector<Vec3> normals(f.axis.begin(), f.axis.end());
    if (self_mirror) {
        // The plane itself (a round piece's principal axes are any in its round cross-section).
        Vec3 n{0, 0, 0};
        n[plane_->axis] = 1;
        normals.push_back(n);
    }
    for (const Vec3& normal : normals)
        for (const SectionCurve& c : plane_section(p, f.centroid, normal)) {
            if (c.closed || c.end_loop[0] < 0 || c.end_loop[1] < 0 || c.end_loop[0] == c.end_loop[1]) continue;
            const bool self = self_mirror && own_image(c);
            if (!best || (self && !best_self) || (self == best_self && c.length < best->length))
                best = c, best_normal = normal, best_self = self;
        }
    if (best) {
        auto c = from_points(cut, p, best->points, false, best->end_seam, seams_);
        if (c) return with_mirrored_section(cut, std::move(*c), *best, f.centroid, best_normal, piece);
        return c;
    }
    return shortest_path_between_borders(cut, p);
}

std::optional<Candidate> Suggester::split_candidate(const SeamCut& cut, std::size_t piece, int axis,
                                                    const FlatPatch* flat, bool local) const {
    const Patch& p = cut.patches[piece];
    Frame f = cutting_frame(cut, piece);
    if (flat) {
        if (flat->face_strain.size() != p.triangles.size()) return std::nullopt;
        if (local) {
            f.axis = principal_frame(p, &flat->face_strain).axis;
            if (mirror_piece(cut, piece) == static_cast<int>(piece)) f = symmetric_frame(f, *plane_);
        }
        Vec3 sum{0, 0, 0};
        double weight = 0;
        for (std::size_t t = 0; t < p.triangles.size(); ++t) {
            const auto& tri = p.triangles[t];
            const Vec3 a = p.positions[tri[0]], b = p.positions[tri[1]], c = p.positions[tri[2]];
            const double w = 0.5 * norm(cross(b - a, c - a)) * flat->face_strain[t];
            sum = sum + (w / 3) * (a + b + c), weight += w;
        }
        if (!(weight > 0)) return std::nullopt;
        const Vec3 at = (1 / weight) * sum;
        if (norm(at - f.centroid) < 2 * edge_) return std::nullopt;  // the plain split already
        // On a piece that is its own mirror the plane stays its own image.
        f.centroid = mirror_piece(cut, piece) == static_cast<int>(piece) ? Vec3{at[0], at[1], at[2]} : at;
        if (mirror_piece(cut, piece) == static_cast<int>(piece)) f.centroid[plane_->axis] = plane_->offset;
    }
    return section_candidate(cut, piece, f.centroid, f.axis[static_cast<std::size_t>(axis)]);
}

std::optional<Candidate> Suggester::section_candidate(const SeamCut& cut, std::size_t piece, Vec3 origin,
                                                      Vec3 normal) const {
    return section_candidate(cut, piece, origin, normal, Vec3{kInf, kInf, kInf});
}

// The border-to-border arc of the piece's section by the plane (origin, normal): the longest one,
// or, when `through` is finite, the one that passes nearest to it.
std::optional<Candidate> Suggester::section_candidate(const SeamCut& cut, std::size_t piece, Vec3 origin,
                                                      Vec3 normal, Vec3 through) const {
    const Patch& p = cut.patches[piece];
    const SectionCurve* best = nullptr;
    const auto curves = plane_section(p, origin, normal);
    const bool nearest = std::isfinite(through.x);
    auto distance = [&](const SectionCurve& c) {
        double d = kInf;
        for (const SectionPoint& q : c.points) d = std::min(d, norm(q.position - through));
        return d;
    };
    double best_d = kInf;
    for (const SectionCurve& c : curves) {
        if (c.closed || c.end_seam[0] < 0 || c.end_seam[1] < 0) continue;
        if (nearest) {
            if (const double d = distance(c); d < best_d) best_d = d, best = &c;
        } else if (!best || c.length > best->length) {
            best = &c;
        }
    }
    if (!best) return std::nullopt;
    auto c = from_points(cut, p, best->points, false, best->end_seam, seams_);
    if (c) return with_mirrored_section(cut, std::move(*c), *best, origin, normal, piece);
    return c;
}

// A piece laid flat with a part of it squashed to nothing (pattern/squashed_parts: a limb or a
// finger that is a closed sock inside the piece): the cut along that part's length, through it.
// For each of the two largest squashed parts, if at least kMinSquashedShare of the piece: the
// sections by the two planes through its centroid that contain its longest axis, the arc of each
// that passes nearest to that centroid.
std::vector<std::optional<Candidate>> Suggester::fold_candidates(const SeamCut& cut, std::size_t piece,
                                                                 const FlatPatch& flat) const {
    constexpr double kMinSquashedShare = 0.01;
    const Patch& p = cut.patches[piece];
    std::vector<std::optional<Candidate>> out;
    if (flat.uv.size() != p.positions.size()) return out;
    const std::vector<SquashedPart> parts = squashed_parts(p, flat.uv);
    for (std::size_t k = 0; k < parts.size() && k < 2; ++k) {
        if (parts[k].area_mm2 < kMinSquashedShare * patch_area(p)) break;
        std::vector<double> weight(p.triangles.size(), 0.0);
        for (std::uint32_t t : parts[k].triangles) weight[t] = 1.0;
        const Frame f = principal_frame(p, &weight);
        for (std::size_t axis : {0u, 1u}) out.push_back(section_candidate(cut, piece, f.centroid, f.axis[axis], f.centroid));
    }
    return out;
}

int Suggester::mirror_piece(const SeamCut& cut, std::size_t i) const {
    if (!plane_ || !picker_) return -1;
    std::uint32_t faces = 0;
    for (std::uint32_t f : cut.original_face) faces = std::max(faces, f + 1);
    std::vector<int> patch_of(faces, -1);
    for (const Patch& q : cut.patches)
        for (std::uint32_t f : q.source_face) patch_of[cut.original_face[f]] = q.index;
    const Patch& p = cut.patches[i];
    std::unordered_map<int, int> votes;
    constexpr int kSamples = 24;
    const std::size_t step = std::max<std::size_t>(1, p.triangles.size() / kSamples);
    int samples = 0;
    for (std::size_t t = 0; t < p.triangles.size(); t += step, ++samples) {
        const auto& tri = p.triangles[t];
        const Vec3 c = (1.0 / 3) * (p.positions[tri[0]] + p.positions[tri[1]] + p.positions[tri[2]]);
        const SurfaceHit h = picker_->closest_point(plane_->mirror(c));
        if (norm(h.point - plane_->mirror(c)) < 2 * edge_ && h.face.idx() < faces) ++votes[patch_of[h.face.idx()]];
    }
    for (const auto& [patch, n] : votes)
        if (patch >= 0 && 4 * n >= 3 * samples) return patch;
    return -1;
}

bool Suggester::own_image(const SectionCurve& curve) const {
    if (!plane_ || curve.points.empty()) return false;
    const Vec3 mid = plane_->mirror(curve.points[curve.points.size() / 2].position);
    double d = kInf;
    for (const SectionPoint& q : curve.points) d = std::min(d, norm(q.position - mid));
    return d < 2 * edge_;
}

Frame Suggester::cutting_frame(const SeamCut& cut, std::size_t i) const {
    const Frame f = principal_frame(cut.patches[i]);
    return mirror_piece(cut, i) == static_cast<int>(i) ? symmetric_frame(f, *plane_) : f;
}

Candidate Suggester::with_mirrored_section(const SeamCut& cut, Candidate c, const SectionCurve& arc, Vec3 origin,
                                           Vec3 normal, std::size_t i) const {
    const int m = mirror_piece(cut, i);
    if (m < 0 || arc.points.empty()) return c;
    auto distance_to = [](const SectionCurve& curve, Vec3 q) {
        double d = kInf;
        for (const SectionPoint& s : curve.points) d = std::min(d, norm(s.position - q));
        return d;
    };
    if (m == static_cast<int>(i) && own_image(arc)) return c;
    const Vec3 mid = plane_->mirror(arc.points[arc.points.size() / 2].position);
    const Patch& q = cut.patches[static_cast<std::size_t>(m)];
    const SectionCurve* image = nullptr;
    double image_d = kInf;
    const auto curves = plane_section(q, plane_->mirror(origin), plane_->mirror_direction(normal));
    for (const SectionCurve& s : curves) {
        if (s.closed != arc.closed || (!s.closed && (s.end_seam[0] < 0 || s.end_seam[1] < 0))) continue;
        if (const double d = distance_to(s, mid); d < image_d) image_d = d, image = &s;
    }
    if (!image || image_d > 2 * edge_) return c;
    auto both = from_points(cut, q, image->points, image->closed, image->end_seam, c.seams);
    if (!both || runs_along(both->seams.back(), c.seams.back(), 2 * edge_)) return c;
    both->dart = c.dart;
    return std::move(*both);
}

Candidate Suggester::with_mirrored_dart(const SeamCut& cut, Candidate c, std::size_t i) const {
    const int m = mirror_piece(cut, i);
    if (m < 0 || c.seams.empty()) return c;
    const Seam& dart = c.seams.back();
    if (m == static_cast<int>(i) && near_own_image(dart, *plane_)) return c;
    std::vector<Vec3> points;
    for (const SurfaceAnchor& a : dart.path) points.push_back(plane_->mirror(a.point));
    Seam image;
    for (const Vec3& q : points) {
        const SurfaceHit h = picker_->closest_point(q);
        image.path.push_back(anchor_on_face(mesh_, normals_, h.face, h.point));
    }
    // Its border end joins the seam of the mirror piece's border nearest to it.
    const Patch& p = cut.patches[static_cast<std::size_t>(m)];
    int seam = -1;
    double best = kInf;
    for (std::size_t l = 0; l < p.boundary_loops.size(); ++l)
        for (std::size_t k = 0; k < p.boundary_loops[l].size(); ++k)
            if (const double d = norm(p.positions[p.boundary_loops[l][k]] - points.front()); d < best)
                best = d, seam = p.boundary_seam[l][k];
    Candidate both = c;
    const auto a = attach(both.seams, seam, image.path.front());
    if (!a || image.path.size() < 2) return c;
    image.path.front() = *a;
    drop_close_anchors(image, kMinAnchorGap * edge_);
    if (image.path.size() < 2 || image.path.front() == image.path.back() || runs_along(image, dart, 2 * edge_))
        return c;
    both.seams.push_back(std::move(image));
    return both;
}

std::optional<Candidate> Suggester::dart_candidate(const SeamCut& cut, std::size_t piece, const FlatPatch& flat) const {
    const Patch& p = cut.patches[piece];
    SuggestedCut dart;
    try {
        dart = suggest_cut(p, flat);
    } catch (const InvalidInput&) {
        return std::nullopt;
    }
    if (dart.path.size() < 2) return std::nullopt;
    // The seam of the border edge leaving the dart's start.
    int seam = -1;
    for (std::size_t l = 0; l < p.boundary_loops.size() && seam < 0; ++l)
        for (std::size_t k = 0; k < p.boundary_loops[l].size(); ++k)
            if (p.boundary_loops[l][k] == dart.path.front().vertex) {
                seam = p.boundary_seam[l][k];
                break;
            }
    Candidate c;
    c.seams = seams_;
    c.dart = true;
    Seam s;
    for (const CutPoint& q : dart.path) s.path.push_back(anchor(cut, p, q.face, q.position));
    const auto a = attach(c.seams, seam, s.path.front());
    if (!a) return std::nullopt;
    s.path.front() = *a;
    drop_close_anchors(s, kMinAnchorGap * edge_);
    if (s.path.size() < 2 || s.path.front() == s.path.back()) return std::nullopt;
    c.seams.push_back(std::move(s));
    return with_mirrored_dart(cut, std::move(c), piece);
}

const std::pair<double, FlatPatch>& Suggester::measure(const Patch& p, const Progress& cb) {
    const std::uint64_t key = patch_fingerprint(p);
    {
        const std::lock_guard<std::mutex> guard(cache_lock_);
        if (auto it = cache_.find(key); it != cache_.end()) return it->second;
    }
    FlattenOptions plain;
    plain.keep_seam_lengths = false;
    plain.remove_overlaps = false;  // only measured: the mean strain barely moves with these
    plain.spread_peaks = false;
    plain.progress = cb;
    std::pair<double, FlatPatch> entry{kInf, {}};
    try {
        entry.second = flatten(p, plain);
        entry.first = entry.second.mean_edge_strain;
    } catch (const OperationCancelled&) {
        throw;
    } catch (const Error&) {
        // Not flattenable (not a disk, or the solver failed): a piece to cut further.
    }
    // Two threads may have flattened the same piece: the same result, kept once.
    const std::lock_guard<std::mutex> guard(cache_lock_);
    return cache_.emplace(key, std::move(entry)).first->second;
}

bool Suggester::resolves_overlap(const Patch& p, double at) const {
    FlattenOptions o;
    o.keep_seam_lengths = false;
    o.spread_peaks = false;
    try {
        o.progress = window(at, at);
        return !flatten(p, o).boundary_overlaps;
    } catch (const OperationCancelled&) {
        throw;
    } catch (const Error&) {
        return false;
    }
}

bool Suggester::drop_crossing_dart(SeamCut& cut, const std::vector<FlatPatch>& flats) {
    const int first = static_cast<int>(n_user_);
    for (std::size_t i = 0; i < cut.patches.size(); ++i) {
        if (!flats[i].boundary_overlaps) continue;
        int newest = -1;
        for (const auto& loop : cut.patches[i].boundary_seam)
            for (int seam : loop)
                if (seam >= first && is_dart_[static_cast<std::size_t>(seam - first)])
                    newest = std::max(newest, group_[static_cast<std::size_t>(seam - first)]);
        if (newest < 0) continue;
        std::vector<Seam> kept(seams_.begin(), seams_.begin() + first);
        std::vector<char> kept_dart;
        std::vector<int> kept_group;
        for (std::size_t k = n_user_; k < seams_.size(); ++k)
            if (group_[k - n_user_] != newest) {
                kept.push_back(seams_[k]);
                kept_dart.push_back(is_dart_[k - n_user_]);
                kept_group.push_back(group_[k - n_user_]);
            }
        SeamCut without;
        try {
            without = cut_along_seams(mesh_, kept, kSearchSliverMerges);
        } catch (const OperationCancelled&) {
            throw;
        } catch (const Error&) {
            continue;  // another seam ends on it
        }
        if (without.patches.size() != cut.patches.size() ||
            !std::all_of(without.topology.begin(), without.topology.end(), [](const DiskCheck& t) { return t.is_disk; }))
            continue;  // it held pieces apart
        std::set<std::uint64_t> before;
        for (const Patch& p : cut.patches) before.insert(patch_fingerprint(p));
        for (const Patch& p : without.patches)
            if (!before.count(patch_fingerprint(p))) no_darts_.insert(patch_fingerprint(p));
        seams_ = std::move(kept);
        is_dart_ = std::move(kept_dart);
        group_ = std::move(kept_group);
        cut = std::move(without);
        return true;
    }
    return false;
}

double Suggester::evaluate(const Candidate& c, SeamCut& cut_out, double lo, double hi) {
    report(lo);
    try {
        cut_out = cut_along_seams(mesh_, c.seams, kSearchSliverMerges);
    } catch (const OperationCancelled&) {
        throw;
    } catch (const Error&) {
        return kInf;
    }
    // The pieces its new seams (one, or a seam and its mirror image) border.
    const int first_new = static_cast<int>(seams_.size());
    std::vector<std::size_t> touched;
    for (std::size_t i = 0; i < cut_out.patches.size(); ++i) {
        const Patch& p = cut_out.patches[i];
        bool on = false;
        for (const auto& ls : p.boundary_seam)
            on = on || std::any_of(ls.begin(), ls.end(), [first_new](int s) { return s >= first_new; });
        if (!on) continue;
        if (!cut_out.topology[i].is_disk) return kInf;
        // No sliver (pattern_check's rule: under 100 mm² or 1 % of the object is too small to
        // cut and sew): a seam that makes one is not proposed.
        const PatternLimits limits;
        if (patch_area(p) < std::max(limits.min_piece_mm2, limits.min_piece_fraction * area_)) return kInf;
        touched.push_back(i);
    }
    double worst = touched.empty() ? kInf : 0;
    for (std::size_t k = 0; k < touched.size(); ++k) {
        const double a = lo + (hi - lo) * static_cast<double>(k) / static_cast<double>(touched.size());
        const double b = lo + (hi - lo) * static_cast<double>(k + 1) / static_cast<double>(touched.size());
        const auto& m = measure(cut_out.patches[touched[k]], window(a, b));
        // A dart whose two sides overlap when laid flat runs through a saddle (a neck, the inside
        // of a bend), where the surface has more than a full turn of angle: it needs fabric
        // added, not taken out, and its piece's outline would cross itself (it cannot be cut).
        if ((c.dart || refuse_overlaps_) && m.second.boundary_overlaps && !resolves_overlap(cut_out.patches[touched[k]], b))
            return kInf;
        worst = std::max(worst, m.first);
    }
    return worst;
}

std::string percent(double f) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.2f %%", 100 * f);
    return buf;
}

SeamCut Suggester::creases_in() {
    // 1. Creases (kept only if the mesh can be cut along them).
    if (!creases_.empty()) {
        std::vector<Seam> with = seams_;
        for (Seam& s : creases_) with.push_back(std::move(s));
        if (with.size() > seams_.size()) {
            try {
                (void)cut_along_seams(mesh_, with, kSearchSliverMerges);
                seams_ = std::move(with);
            } catch (const TopologyError&) {
            }
        }
    }
    SeamCut cut = cut_along_seams(mesh_, seams_, kSearchSliverMerges);  // bad existing seams: their error, as the user sees it
    // Open crease arcs that only slit a closed part are dropped (the part gets its front/back
    // split in step 2 instead); closed crease loops, and arcs that join into pieces, stay.
    if (seams_.size() > n_user_ && std::any_of(cut.patches.begin(), cut.patches.end(), slits_only)) {
        std::vector<Seam> kept(seams_.begin(), seams_.begin() + static_cast<std::ptrdiff_t>(n_user_));
        for (std::size_t i = n_user_; i < seams_.size(); ++i)
            if (seams_[i].closed) kept.push_back(seams_[i]);
        try {
            SeamCut again = cut_along_seams(mesh_, kept, kSearchSliverMerges);
            seams_ = std::move(kept);
            cut = std::move(again);
        } catch (const TopologyError&) {
        }
    }
    // The creases kept are proposals too (not darts, each a step of its own): every proposal has
    // its flags from here on, which drop_crossing_dart reads by seam index.
    if (is_dart_.size() + n_user_ < seams_.size()) added(false);
    return cut;
}

void Suggester::open_to_disks(SeamCut& cut) {
    // 2. Every piece a disk.
    for (int guard = 0;; ++guard) {
        std::size_t bad = cut.patches.size();
        for (std::size_t i = 0; i < cut.patches.size() && bad == cut.patches.size(); ++i)
            if (!cut.topology[i].is_disk) bad = i;
        if (bad == cut.patches.size()) break;
        const DiskCheck& t = cut.topology[bad];
        const int genus = std::max(0, (2 - t.boundary_loops - t.euler) / 2);
        std::optional<Candidate> c;
        if (genus == 0 || t.boundary_loops == 0) c = disk_candidate(cut, bad, t);
        int before = 0, after = 0;
        SeamCut next;
        if (c) {
            for (const DiskCheck& q : cut.topology) before += q.is_disk ? 0 : cuts_needed(q);
            try {
                next = cut_along_seams(mesh_, c->seams, kSearchSliverMerges);
                for (const DiskCheck& q : next.topology) after += q.is_disk ? 0 : cuts_needed(q);
            } catch (const TopologyError&) {
                c.reset();
            }
        }
        if (!c || after >= before || guard > 64)
            throw TopologyError("suggest_seams: " + t.message + " (no planar seam opens it; draw that seam with the "
                                "Seam tool, then suggest again)");
        seams_ = std::move(c->seams);
        added(false);
        cut = std::move(next);
        report(0.1);
    }
}

Suggester::PieceStrains Suggester::measure_pieces(const SeamCut& cut, StrainRounds& rounds) {
    PieceStrains m;
    m.strain.assign(cut.patches.size(), 0.0);
    m.unmeasured.assign(cut.patches.size(), 0);
    for (std::size_t i = 0; i < cut.patches.size(); ++i) {
        const std::uint64_t key = patch_fingerprint(cut.patches[i]);
        if (rounds.all_unknown || rounds.passed.count(key)) {
            m.unmeasured[i] = 1;
            continue;
        }
        m.strain[i] = measure(cut.patches[i], window(rounds.done, rounds.done)).first;
        if (auto it = rounds.verified.find(key); it != rounds.verified.end()) m.strain[i] = std::max(m.strain[i], it->second);
    }
    rounds.all_unknown = false;
    m.worst = cut.patches.size();
    for (std::size_t i = 0; i < cut.patches.size(); ++i)
        if (m.strain[i] > options_.max_strain && !rounds.stuck.count(patch_fingerprint(cut.patches[i])) &&
            (m.worst == cut.patches.size() || m.strain[i] > m.strain[m.worst]))
            m.worst = i;
    m.full = static_cast<int>(cut.patches.size()) >= options_.max_pieces;
    return m;
}

std::string Suggester::summary(const SuggestSeamsResult& result, const std::string& failure, int blown, bool full,
                               bool again, int verifications) const {
    std::string message = std::to_string(result.pieces) + " pieces, worst mean strain " + percent(result.worst_strain) +
                          " (target " + percent(options_.max_strain) + ")";
    if (!failure.empty()) message += "; flattening failed: " + failure;
    else if (blown > 0)
        message += "; flatten_patches strains " + std::to_string(blown) +
                   " piece(s) far more than plain ARAP does (a flattening problem, not the seams)";
    else if (!result.reached && full)
        message += ": stopped at " + std::to_string(options_.max_pieces) + " pieces";
    else if (!result.reached && again)
        message += ": tying the seam sides together still raises " +
                   std::string(verifications > 1 ? "pieces" : "a piece") + " over it after " +
                   std::to_string(verifications) + " rounds of seams";
    else if (!result.reached)
        message += ": no seam lowered the strain of the pieces still over it";
    if (undone_darts_ > 0 && !result.reached)
        message += "; " + std::to_string(undone_darts_) +
                   " dart(s) taken out again, their sides overlapped once laid flat (a saddle needs a "
                   "seam there, not a dart)";
    return message;
}

bool Suggester::verify(SeamCut& cut, const PieceStrains& m, StrainRounds& rounds, SuggestSeamsResult& result) {
    const double target = options_.max_strain;
    const std::vector<double>& strain = m.strain;
    const std::vector<char>& unmeasured = m.unmeasured;
    const bool full = m.full;
    const bool forks = record_fork_ && !fork_ && max_crossing_recuts_ == 0;
    const StrainRounds rounds_in = forks ? rounds : StrainRounds{};
    // 4. The pieces as flatten_patches makes them.
    const double lo = rounds.done, hi = rounds.done + 0.5 * (1 - rounds.done);
    rounds.done = hi;  // if it has to go on, from here
    std::vector<FlatPatch> flats;
    std::string failure;
    try {
        FlattenOptions flat_options;
        flat_options.progress = window(lo, hi);
        flat_options.threads = options_.threads;
        flats = flatten_patches(cut.patches, flat_options);
    } catch (const OperationCancelled&) {
        throw;
    } catch (const Error& e) {
        failure = e.what();
    }
    const bool any_unmeasured = std::any_of(unmeasured.begin(), unmeasured.end(), [](char u) { return u; });
    if (any_unmeasured && !failure.empty()) {  // reported with plain ARAP's figures: measure them
        rounds.passed.clear();
        return false;
    }
    if (failure.empty() && undone_darts_ < kMaxUndoneDarts && drop_crossing_dart(cut, flats)) {
        ++undone_darts_;
        return false;
    }
    bool again = false;
    int blown = 0;
    result.piece_strain.clear();
    for (std::size_t i = 0; i < cut.patches.size(); ++i) {
        const std::uint64_t key = patch_fingerprint(cut.patches[i]);
        const double s = failure.empty() ? flats[i].mean_edge_strain : strain[i];
        const double plain = unmeasured[i] ? s : strain[i];  // not measured: taken as the same
        const bool over_edge = failure.empty() && flats[i].max_edge_strain > kMaxEdgeStrain;
        // An outline that crosses itself (a long piece laid out in a spiral, the imported
        // bear's) cannot be cut out: cut it once more too (a dart on it was taken out above).
        const LayoutCheck layout = failure.empty() ? check_layout(cut.patches[i], flats[i].uv) : LayoutCheck{};
        const bool crossing = layout.boundary_crossings > 0;
        result.piece_strain.push_back(s);
        if (failure.empty() && s <= target && !over_edge && !crossing) rounds.passed.insert(key);
        else rounds.passed.erase(key);
        // Tying the seam sides raises the strain a little; far more than that is the
        // flattening failing on the piece (plain ARAP laid it out fine), which more seams
        // would not cure: reported, not chased. A piece no seam helped (stuck) is not
        // flattened again for nothing.
        if (s > 4 * target && s > 4 * plain) {
            ++blown;
        } else if (s > target && (unmeasured[i] || s > strain[i]) && !full && !rounds.stuck.count(key)) {
            rounds.verified[key] = s;
            again = true;
        } else if ((over_edge || (crossing && crossing_recuts_ < max_crossing_recuts_)) && !full &&
                   !rounds.stuck.count(key) && plain <= target) {
            if (!over_edge) {
                ++crossing_recuts_;
                crossing_sides_[key] = {layout.first_crossing_sides[0], layout.first_crossing_sides[1]};
            }
            // An edge stretched past what can be cut and sewn (pattern_check's limit), or
            // a crossing outline, makes the piece count as over the target: cut it again.
            rounds.verified[key] = target * (1 + 1e-6);
            again = true;
        } else if (forks && !fork_ && crossing && !full && !rounds.stuck.count(key) && plain <= target) {
            note_fork(cut, m, rounds_in);  // a search recutting crossing pieces sends this one back
        }
    }
    if (again && ++rounds.verifications < kMaxVerifications) return false;
    result.pieces = static_cast<int>(cut.patches.size());
    result.worst_strain = *std::max_element(result.piece_strain.begin(), result.piece_strain.end());
    result.reached = result.worst_strain <= target && failure.empty();
    result.message = summary(result, failure, blown, full, again, rounds.verifications);
    if (failure.empty()) {
        final_cut_ = std::move(cut);
        final_flats_ = std::move(flats);
    }
    return true;
}

std::vector<std::optional<Candidate>> Suggester::candidates_for(const SeamCut& cut, std::size_t worst, double done) {
    // Candidates for the worst piece: a dart, the splits across each of its axes.
    const Patch& piece = cut.patches[worst];
    std::vector<std::optional<Candidate>> candidates;
    if (options_.darts && !no_darts_.count(patch_fingerprint(piece)) && darts_on(piece) < kMaxDartsPerPiece) {
        const auto& flat = measure(piece, window(done, done));
        if (std::isfinite(flat.first)) candidates.push_back(dart_candidate(cut, worst, flat.second));
    }
    for (int axis : {2, 1, 0}) candidates.push_back(split_candidate(cut, worst, axis));
    // Splits through where it strains most: a bent piece (an arm and the side it grows from)
    // strains at its bend, not at its centroid.
    if (const auto& flat = measure(piece, window(done, done)); std::isfinite(flat.first))
        for (int axis : {2, 1}) candidates.push_back(split_candidate(cut, worst, axis, &flat.second));
    // And along the strained region's own axes, when it is a part of the piece of its own
    // shape (a tail, a limb).
    if (const auto& flat = measure(piece, window(done, done)); std::isfinite(flat.first))
        for (int axis : {0, 2}) candidates.push_back(split_candidate(cut, worst, axis, &flat.second, true));
    // A piece sent back because it is laid out in a curl that overlaps itself: also the cut
    // half-way between the two places that land on each other, across the line joining them
    // (where the curl turns); and no split whose pieces still overlap is taken.
    const auto sides = crossing_sides_.find(patch_fingerprint(piece));
    refuse_overlaps_ = sides != crossing_sides_.end();
    if (refuse_overlaps_) {
        const auto [from, to] = sides->second;
        if (norm(to - from) > 2 * edge_)
            candidates.push_back(section_candidate(cut, worst, 0.5 * (from + to), normalized(to - from)));
    }
    return candidates;
}

void Suggester::cut_worst(SeamCut& cut, const PieceStrains& m, StrainRounds& rounds) {
    const double target = options_.max_strain;
    const std::size_t worst = m.worst;
    const double done = rounds.done;
    const Patch& piece = cut.patches[worst];
    const double hi = done + 0.8 * (1 - done) * 0.25;
    std::vector<std::optional<Candidate>> candidates = candidates_for(cut, worst, done);
    // The dart when it alone is enough (a dart that only helps would be one more seam to sew
    // for a piece still over the target), else the better split if it helps, else the dart if
    // it helps (rather than leaving the piece as it is). The dart (first,
    // when there is one) is tried alone, since when it is enough no split is needed; the
    // splits are tried on every core at once, each cut and measured on its own, and chosen
    // by index as one after the other would be: the same seams on one core as on two.
    const std::size_t n = candidates.size();
    std::vector<double> score(n, kInf);
    std::vector<SeamCut> trial(n);
    auto try_candidate = [&](std::size_t k) {
        if (!candidates[k]) return;
        const double a = done + (hi - done) * static_cast<double>(k) / static_cast<double>(n);
        const double b = done + (hi - done) * static_cast<double>(k + 1) / static_cast<double>(n);
        score[k] = evaluate(*candidates[k], trial[k], a, b);
    };
    const bool has_dart = n > 0 && candidates[0] && candidates[0]->dart;
    if (has_dart) try_candidate(0);
    const std::size_t first_split = has_dart ? 1 : 0;
    if (!(has_dart && score[0] <= target))
        parallel_for(n - first_split, [&](std::size_t j) { try_candidate(first_split + j); }, options_.threads);
    double split_score = kInf, dart_score = kInf;
    std::size_t split = n, dart = n;
    SeamCut split_cut, dart_cut;
    for (std::size_t k = 0; k < n; ++k) {
        if (!candidates[k] || !std::isfinite(score[k])) continue;
        if (candidates[k]->dart) {
            dart_score = score[k], dart = k, dart_cut = std::move(trial[k]);
        } else if (score[k] < split_score) {
            split_score = score[k], split = k, split_cut = std::move(trial[k]);
        }
    }
    // When neither is enough: the cuts through a part that could not be laid flat at all (a
    // sock: see fold_candidates), also on every core at once, the best if it helps; else the
    // dart if it helps, and the next darts or splits go on from there. Only then, so that a
    // piece the splits lower is cut as before.
    if (!(dart < n && dart_score <= target) && !(split < n && split_score < m.strain[worst])) {
        const auto& flat = measure(piece, window(done, done));
        if (std::isfinite(flat.first))
            for (auto& c : fold_candidates(cut, worst, flat.second)) candidates.push_back(std::move(c));
        const std::size_t folds = candidates.size() - n;
        score.resize(candidates.size(), kInf);
        trial.resize(candidates.size());
        parallel_for(folds, [&](std::size_t j) {
            if (!candidates[n + j]) return;
            score[n + j] = evaluate(*candidates[n + j], trial[n + j], hi, hi);
        }, options_.threads);
        for (std::size_t k = n; k < candidates.size(); ++k)
            if (candidates[k] && std::isfinite(score[k]) && score[k] < split_score)
                split_score = score[k], split = k, split_cut = std::move(trial[k]);
    }
    std::size_t best = candidates.size();
    if (dart < candidates.size() && dart_score <= target) {
        best = dart, cut = std::move(dart_cut);
    } else if (split < candidates.size() && split_score < m.strain[worst]) {
        best = split, cut = std::move(split_cut);
    } else if (dart < candidates.size() && dart_score < m.strain[worst]) {
        best = dart, cut = std::move(dart_cut);
    } else {
        rounds.stuck.insert(patch_fingerprint(piece));
        return;
    }
    seams_ = std::move(candidates[best]->seams);
    added(candidates[best]->dart);  // the seam, and its image
    rounds.done = hi;
    report(rounds.done);
}

void Suggester::note_fork(const SeamCut& cut, const PieceStrains& m, const StrainRounds& rounds) {
    fork_ = Fork{cut, m, rounds, seams_, is_dart_, group_, next_group_, undone_darts_, no_darts_};
}

SuggestSeamsResult Suggester::lower_strain(SeamCut& cut) {
    StrainRounds rounds;
    rounds.all_unknown = verify_first_;
    return lower_strain(cut, rounds, nullptr);
}

SuggestSeamsResult Suggester::lower_strain(SeamCut& cut, StrainRounds& rounds, const PieceStrains* pending) {
    SuggestSeamsResult result;
    if (pending && verify(cut, *pending, rounds, result)) return result;
    for (;;) {
        const PieceStrains m = measure_pieces(cut, rounds);
        if (m.worst == cut.patches.size() || m.full) {
            if (verify(cut, m, rounds, result)) break;
            continue;
        }
        cut_worst(cut, m, rounds);
    }
    return result;
}

SuggestSeamsResult Suggester::run() {
    report(0);
    SeamCut cut = creases_in();
    report(0.05);
    open_to_disks(cut);
    SuggestSeamsResult result = lower_strain(cut);
    named(result);
    report(1);
    return result;
}

SuggestSeamsResult& Suggester::named(SuggestSeamsResult& result) const {
    result.seams = suggest_seams_detail::named_proposals(seams_, n_user_);
    result.darts = 0;
    for (char d : is_dart_) result.darts += d;
    return result;
}

std::optional<SuggestSeamsResult> Suggester::rerun_recutting(const Progress* progress) {
    if (!fork_) return std::nullopt;
    Fork f = std::move(*fork_);
    fork_.reset();
    record_fork_ = false;
    progress_ = progress && *progress ? *progress : Progress{};
    seams_ = std::move(f.seams);
    is_dart_ = std::move(f.is_dart);
    group_ = std::move(f.group);
    next_group_ = f.next_group;
    undone_darts_ = f.undone_darts;
    no_darts_ = std::move(f.no_darts);
    crossing_recuts_ = 0;
    crossing_sides_.clear();
    recut_crossing(true);
    final_cut_ = {};
    final_flats_.clear();
    SuggestSeamsResult result = lower_strain(f.cut, f.rounds, &f.m);
    named(result);
    report(1);
    return result;
}

// Whether `seams` cut `mesh` into `pieces` disks with no sliver merged away: what the coarse
// search's seams carried back must do, the pieces it found and measured. A merged toy's coarse
// copy can differ there: seams that run a hair apart cut slivers that seam_cut merges on one mesh
// and not the other (the bird: 8 pieces on the copy, 17 on the mesh).
bool cuts_the_same(const Mesh& mesh, const std::vector<Seam>& seams, int pieces) {
    try {
        const SeamCut cut = cut_along_seams(mesh, seams, kSearchSliverMerges);
        return static_cast<int>(cut.patches.size()) == pieces && cut.slivers_merged == 0 &&
               std::all_of(cut.topology.begin(), cut.topology.end(), [](const DiskCheck& t) { return t.is_disk; });
    } catch (const Error&) {
        return false;
    }
}

// One search and the pieces it ended with, ranked by the rules of a pattern that sews
// (issue 19): pieces that cross themselves or have an edge over 50 % off first, then a missed
// strain target, then more pieces.
struct Attempt {
    SuggestSeamsResult r;
    SeamCut cut;
    std::vector<FlatPatch> flats;
    std::tuple<int, int, int> score() const {
        int broken = crossing_pieces(cut.patches, flats);
        for (const FlatPatch& f : flats) broken += f.max_edge_strain > kMaxEdgeStrain;
        return {broken, r.reached ? 0 : 1, r.pieces};
    }
};

// The figures of a result from its pieces' layouts.
void measured_result(SuggestSeamsResult& r, const std::vector<FlatPatch>& flats, double target) {
    r.piece_strain.clear();
    for (const FlatPatch& f : flats) r.piece_strain.push_back(f.mean_edge_strain);
    r.pieces = static_cast<int>(flats.size());
    r.worst_strain = r.piece_strain.empty() ? 0 : *std::max_element(r.piece_strain.begin(), r.piece_strain.end());
    r.reached = r.worst_strain <= target;
}

// 6. Pieces that still cannot be cut out: the proposals that tangle them taken out again
// (pattern/untangle_seams), the result's figures and message made again. The pieces are left less relieved:
// going on with the search from there was tried on the corpus's bunny and gave its foot a crossing
// outline again (10 pieces at 2.2 %, one crossing, for another 30 s), so it stops here.
void untangle(Attempt& a, const Mesh& mesh, const std::vector<Seam>& existing,
             const std::optional<SymmetryPlane>& plane, const SuggestSeamsOptions& options) {
    FlattenOptions flat_options;
    flat_options.threads = options.threads;
    flat_options.progress = [progress = &options.progress](double f) { return !(*progress) || (*progress)(0.96 + 0.04 * f); };
    UntangleResult u = untangle_seams(mesh, existing, a.r.seams, std::move(a.cut), std::move(a.flats), plane,
                                      flat_options);
    a.cut = std::move(u.cut);
    a.flats = std::move(u.flats);
    if (u.removed.empty()) return;
    SuggestSeamsResult& r = a.r;
    std::vector<Seam> all = existing;
    all.insert(all.end(), u.proposals.begin(), u.proposals.end());
    r.seams = suggest_seams_detail::named_proposals(all, existing.size());
    r.darts = u.darts_left;
    measured_result(r, a.flats, options.max_strain);
    // The search's reasons for stopping were about the pieces before: the message says what is
    // left and why.
    r.message = std::to_string(r.pieces) + " pieces, worst mean strain " + percent(r.worst_strain) + " (target " +
                percent(options.max_strain) + "): " + std::to_string(u.removed.size()) +
                (u.removed.size() == 1 ? " seam" : " seams") + " taken out again so that " +
                (u.crossing_before - u.crossing_after == 1
                     ? std::string("a piece that overlapped itself")
                     : std::to_string(u.crossing_before - u.crossing_after) + " pieces that overlapped themselves") +
                " once laid flat can be cut out" +
                (u.crossing_after > 0 ? " (" + std::to_string(u.crossing_after) + " still overlap)" : "") +
                (r.reached ? "" : "; the pieces those seams relieved are left over the target");
}

// The searches of suggest_seams: the first attempt, on a coarse copy first when the mesh is large
// ("Resolution"), else on the mesh itself; and the second (step 5, recutting pieces whose outline
// crosses itself), which is the first run again with recut_crossing(true). The second goes on from
// where it parts from the first (Suggester::rerun_recutting) instead of from the start: the same
// seams, without searching the steps they share twice (the imported bear: 24 → 13 s).
class Searches {
public:
    Searches(const Mesh& mesh, const std::vector<Seam>& existing, const std::vector<Seam>& creases,
             std::optional<SymmetryPlane> plane, const SuggestSeamsOptions& options)
        : mesh_(mesh), existing_(existing), creases_(creases), plane_(plane), options_(options) {}

    //! The first attempt (recut_crossing off), or with `recut` a second one from the start.
    Attempt first(const Progress* progress, bool recut = false) {
        if (options_.search_faces > 0 && mesh_.num_faces() > 2 * options_.search_faces) {
            coarse_ = coarse_copy(mesh_, options_.search_faces, options_.crease_angle_deg);
            if (!coarse_.empty()) {
                const std::vector<Vec3> normals = vertex_normals(coarse_);
                const MeshPicker picker(coarse_);
                existing_c_ = carried(existing_, coarse_, normals, picker);
                const Progress cb = window(progress, 0, 0.6);
                on_copy_ = std::make_unique<Suggester>(coarse_, existing_c_, carried(creases_, coarse_, normals, picker),
                                                       plane_, options_, &cb);
                on_copy_->recut_crossing(recut).record_fork();
                copy_ = run_copy([&] { return on_copy_->run(); });
                if (copy_)
                    if (auto a = continue_on_mesh(*copy_, progress, recut)) return std::move(*a);
            }
        }
        return whole_on_mesh(progress, recut);
    }

    //! The second attempt, as the first with recut_crossing(true) would run; nullopt when it
    //! would give the first's result again (no piece was sent back for crossing).
    std::optional<Attempt> second(const Progress* progress) {
        if (on_copy_ && on_copy_->has_fork()) {
            // The copy's search goes another way: everything after it is new.
            const Progress cb = window(progress, 0, 0.6);
            const std::optional<SuggestSeamsResult> copy = run_copy([&] { return on_copy_->rerun_recutting(&cb); });
            if (copy)
                if (auto a = continue_on_mesh(*copy, progress, true)) return a;
            if (on_mesh_ && !continued_) return rerun_on_mesh(progress, 0.6);
            return whole_on_mesh(progress, true);
        }
        // The copy's search (if any) gives what it gave, so the search on the mesh is the same one.
        return rerun_on_mesh(progress, on_copy_ && continued_ ? 0.6 : 0);
    }

private:
    static Progress window(const Progress* progress, double lo, double hi) {
        return [progress, lo, hi](double f) { return !(progress && *progress) || (*progress)(lo + (hi - lo) * f); };
    }
    // The copy's search; nullopt when it failed where the mesh may not.
    template <class Run>
    static std::optional<SuggestSeamsResult> run_copy(Run run) {
        try {
            return run();
        } catch (const OperationCancelled&) {
            throw;
        } catch (const Error&) {
            return std::nullopt;
        }
    }
    // The copy's seams carried back onto the mesh and the search continued there from them
    // (usually only its step 4: the pieces flattened at full resolution). nullopt when the copy's
    // search missed the target or its seams do not cut the mesh into the same pieces
    // (cuts_the_same): then the whole search runs on the mesh itself.
    std::optional<Attempt> continue_on_mesh(const SuggestSeamsResult& copy, const Progress* progress, bool recut) {
        std::vector<Seam> proposals = carry_back(copy.seams, coarse_, existing_c_, existing_, mesh_);
        std::vector<Seam> all = existing_;
        all.insert(all.end(), proposals.begin(), proposals.end());
        if (!copy.reached || !cuts_the_same(mesh_, all, copy.pieces)) return std::nullopt;
        SuggestSeamsOptions more = options_;
        more.creases = false;
        const Progress cb = window(progress, 0.6, 1);
        on_mesh_ = std::make_unique<Suggester>(mesh_, all, std::vector<Seam>{}, plane_, more, &cb);
        on_mesh_->continue_from_coarse().recut_crossing(recut).record_fork();
        continued_ = true;
        carried_ = std::move(proposals);
        copy_darts_ = copy.darts;
        return finish(on_mesh_->run());
    }
    // The whole search on the mesh itself.
    Attempt whole_on_mesh(const Progress* progress, bool recut) {
        on_mesh_ = std::make_unique<Suggester>(mesh_, existing_, creases_, plane_, options_, progress);
        on_mesh_->recut_crossing(recut).record_fork();
        continued_ = false;
        return finish(on_mesh_->run());
    }
    // The search on the mesh again from where recutting parts from it; nullopt: it never does.
    std::optional<Attempt> rerun_on_mesh(const Progress* progress, double lo) {
        if (!on_mesh_) return std::nullopt;
        const Progress cb = window(progress, lo, 1);
        std::optional<SuggestSeamsResult> r = on_mesh_->rerun_recutting(&cb);
        if (!r) return std::nullopt;
        return finish(std::move(*r));
    }
    // The attempt from the search on the mesh's result: the carried proposals first when it
    // continued the copy's.
    Attempt finish(SuggestSeamsResult r) {
        Attempt a;
        a.r = std::move(r);
        a.cut = std::move(on_mesh_->final_cut());
        a.flats = std::move(on_mesh_->final_flats());
        if (continued_) {
            a.r.darts += copy_darts_;
            a.r.searched_faces = coarse_.num_faces();
            std::vector<Seam> seams = carried_;
            seams.insert(seams.end(), std::make_move_iterator(a.r.seams.begin()), std::make_move_iterator(a.r.seams.end()));
            a.r.seams = std::move(seams);
        } else {
            a.r.searched_faces = mesh_.num_faces();
        }
        return a;
    }

    const Mesh& mesh_;
    const std::vector<Seam>& existing_;
    const std::vector<Seam>& creases_;
    std::optional<SymmetryPlane> plane_;
    const SuggestSeamsOptions& options_;
    Mesh coarse_;                            // the copy (empty: none)
    std::vector<Seam> existing_c_;           // the existing seams on it
    std::unique_ptr<Suggester> on_copy_;     // its search
    std::optional<SuggestSeamsResult> copy_;  // what the first attempt's search on it gave (nullopt: failed)
    std::unique_ptr<Suggester> on_mesh_;     // the last search on the mesh
    bool continued_ = false;                 // on_mesh_ continued the copy's seams
    std::vector<Seam> carried_;              // then: the copy's proposals carried back
    int copy_darts_ = 0;
};

}  // namespace

namespace suggest_seams_detail {

struct SeamSearch::Impl {
    Impl(const Mesh& mesh, const std::vector<Seam>& existing, const SuggestSeamsOptions& options)
        : progress(options.progress),
          search(mesh, existing,
                 options.creases ? crease_seams(mesh, options.crease_angle_deg) : std::vector<Seam>{},
                 options.symmetric ? find_symmetry_plane(mesh) : std::nullopt, options, &progress) {}
    Progress progress;
    Suggester search;
};

SeamSearch::SeamSearch(const Mesh& mesh, const std::vector<Seam>& existing, const SuggestSeamsOptions& options)
    : impl_(std::make_unique<Impl>(mesh, existing, options)) {}
SeamSearch::~SeamSearch() = default;
SeamCut SeamSearch::creases_in() { return impl_->search.creases_in(); }
SeamCut& SeamSearch::open_to_disks(SeamCut& cut) {
    impl_->search.open_to_disks(cut);
    return cut;
}
SuggestSeamsResult SeamSearch::lower_strain(SeamCut& cut) { return impl_->search.lower_strain(cut); }
const std::vector<Seam>& SeamSearch::seams() const { return impl_->search.seams(); }

std::vector<Seam> named_proposals(const std::vector<Seam>& seams, std::size_t n_user) {
    std::vector<Seam> named;
    std::set<std::string> taken;
    for (std::size_t i = 0; i < n_user; ++i) taken.insert(seams[i].id);
    std::size_t next = 0;
    for (std::size_t i = n_user; i < seams.size(); ++i) {
        Seam s = seams[i];
        while (taken.count(seam_label(next))) ++next;
        s.id = seam_label(next++);
        s.points.clear();
        s.outline = false;
        named.push_back(std::move(s));
    }
    return named;
}

}  // namespace suggest_seams_detail

SuggestSeamsResult suggest_seams(const Mesh& mesh, const std::vector<Seam>& existing, const SuggestSeamsOptions& options) {
    const Progress* progress = &options.progress;
    if (mesh.empty()) throw InvalidInput("suggest_seams: the mesh is empty (nothing to sew)");
    if (!(options.max_strain > 0 && options.max_strain < 1))
        throw InvalidInput("suggest_seams: the target strain must be between 0 and 1 (a fraction: 0.03 is 3 %), not " +
                           std::to_string(options.max_strain));
    if (options.max_pieces < 2)
        throw InvalidInput("suggest_seams: max_pieces must be at least 2, not " + std::to_string(options.max_pieces));
    try {
        (void)opposite_halfedges(to_arrays(mesh));
    } catch (const TopologyError& e) {
        throw TopologyError(std::string("suggest_seams needs a closed surface: ") + e.what());
    }
    const std::optional<SymmetryPlane> plane = options.symmetric ? find_symmetry_plane(mesh) : std::nullopt;
    const std::vector<Seam> creases = options.creases ? crease_seams(mesh, options.crease_angle_deg) : std::vector<Seam>{};
    Searches searches(mesh, existing, creases, plane, options);
    Attempt best = searches.first(progress);
    if (crossing_pieces(best.cut.patches, best.flats) > 0) {
        // Pieces that cannot be cut out: the search again, cutting such pieces once more (it
        // opens the owl's front, laid out in a spiral), kept only if it breaks fewer rules (on
        // the imported bear the pieces it cut had edges 55 % off their length).
        const Progress late = [progress](double f) { return !(progress && *progress) || (*progress)(0.9 + 0.06 * f); };
        std::optional<Attempt> again = options.resume_second_search
                                           ? searches.second(&late)
                                           : Searches(mesh, existing, creases, plane, options).first(&late, true);
        if (again && again->score() < best.score()) best = std::move(*again);
        best.r.searches = 2;
    }
    if (crossing_pieces(best.cut.patches, best.flats) > 0) untangle(best, mesh, existing, plane, options);
    if (best.r.searches == 2 && options.progress) (void)options.progress(1.0);  // steps 5 and 6 stop short of it
    return std::move(best.r);
}

}  // namespace easytoy
