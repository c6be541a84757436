// src/core/pattern/auto_darts.cpp — see auto_darts.h for the contract.
#include "core/pattern/auto_darts.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/mesh/pick.h"
#include "core/pattern/flatten_patches.h"
#include "core/pattern/layout_check.h"
#include "core/pattern/seam_cut.h"
#include "core/pattern/sim_mesh.h"
#include "core/pattern/suggest_cut.h"
#include "core/util/errors.h"

namespace easytoy {

namespace {

constexpr double kMinPointGapMm = 0.1; // closer points add nothing but slivers

// One build of the object: its cut and the flat pieces, as the patterns step makes them.
struct Build {
    SeamCut cut;
    std::vector<FlatPatch> flats;
};

// \throw as cut_along_seams and flatten_patches; TopologyError for a piece that is not a disk
Build build(const Mesh& mesh, const std::vector<Seam>& seams) {
    Build b;
    b.cut = cut_along_seams(mesh, seams);
    for (const DiskCheck& t : b.cut.topology)
        if (!t.is_disk) throw TopologyError(t.message);
    b.flats = flatten_patches(b.cut.patches);
    return b;
}

// A point well inside a patch (the centroid of the sampled triangle farthest from its outline):
// it tells which patch of a rebuilt cut is that piece, since a dart slits a piece but does not
// move faces to another one, and the patch order of a new cut is not promised.
Vec3 inner_point(const Patch& p) {
    Vec3 best{0, 0, 0};
    double best_d = -1;
    const std::size_t step = std::max<std::size_t>(1, p.triangles.size() / 400);
    for (std::size_t t = 0; t < p.triangles.size(); t += step) {
        const auto& tri = p.triangles[t];
        const Vec3 c = (1.0 / 3) * (p.positions[tri[0]] + p.positions[tri[1]] + p.positions[tri[2]]);
        double d = std::numeric_limits<double>::infinity();
        for (const auto& loop : p.boundary_loops)
            for (std::uint32_t v : loop) d = std::min(d, norm(p.positions[v] - c));
        if (d > best_d) best_d = d, best = c;
    }
    return best;
}

// The patch with the triangle centroid nearest to `q`.
std::size_t patch_at(const Build& b, const Vec3& q) {
    std::size_t best = 0;
    double best_d = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < b.cut.patches.size(); ++i) {
        const Patch& p = b.cut.patches[i];
        for (const auto& tri : p.triangles) {
            const Vec3 c = (1.0 / 3) * (p.positions[tri[0]] + p.positions[tri[1]] + p.positions[tri[2]]);
            if (const double d = norm(c - q); d < best_d) best_d = d, best = i;
        }
    }
    return best;
}

// The mean strain of the pieces a dart on piece `darted` affects (an index into `inner`), before
// and after it: the darted one and every piece whose strain it changed by more than 0.01 %. The
// mean, not the worst: a dart that relaxes its piece ties the seam it shares to a shorter length,
// so the piece sewn to it gets a little tighter until its own dart (the next round) relaxes it
// too; judged by the worst, a sphere's two halves never got their first dart.
std::pair<double, double> mean_affected(const Build& before, const Build& after, const std::vector<Vec3>& inner,
                                        std::size_t darted) {
    double sum_before = 0, sum_after = 0;
    int n = 0;
    for (std::size_t j = 0; j < inner.size(); ++j) {
        const double b = before.flats.at(patch_at(before, inner[j])).mean_edge_strain;
        const double a = after.flats.at(patch_at(after, inner[j])).mean_edge_strain;
        if (j != darted && std::abs(a - b) <= 1e-4) continue;
        sum_before += b;
        sum_after += a;
        ++n;
    }
    return {sum_before / std::max(n, 1), sum_after / std::max(n, 1)};
}

Seam anchored(const Mesh& mesh, const MeshPicker& picker, const std::vector<Seam>& seams,
              const std::vector<Vec3>& points) {
    Seam dart;
    for (const Vec3& q : points) {
        const SurfaceHit h = picker.closest_point(q);
        const auto cn = mesh.corners(h.face);
        const Vec3 p0 = mesh.position(cn[0]), p1 = mesh.position(cn[1]), p2 = mesh.position(cn[2]);
        SurfaceAnchor s{static_cast<std::uint32_t>(h.face.idx()), h.barycentric, h.point, normalized(cross(p1 - p0, p2 - p0))};
        if (!dart.path.empty() && norm(dart.path.back().point - s.point) < kMinPointGapMm) continue;
        dart.path.push_back(s);
    }
    if (dart.path.empty()) throw InvalidInput("the dart is shorter than 0.1 mm");
    // The border end onto the nearest anchor of the seams it starts from.
    const SurfaceAnchor* best = nullptr;
    double best_d = std::numeric_limits<double>::infinity();
    for (const Seam& sm : seams)
        for (const SurfaceAnchor& q : sm.path)
            if (const double d = norm(q.point - dart.path.front().point); d < best_d) best_d = d, best = &q;
    if (best) {
        if (dart.path.size() > 1 && norm(dart.path[1].point - best->point) < norm(dart.path[1].point - dart.path[0].point))
            dart.path.front() = *best;
        else
            dart.path.insert(dart.path.begin(), *best);
    }
    if (dart.path.size() < 2) throw InvalidInput("the dart is shorter than 0.1 mm");
    return dart;
}

Seam suggested(const Mesh& mesh, const MeshPicker& picker, const std::vector<Seam>& seams, const Patch& patch,
               const FlatPatch& flat, double* length) {
    const SuggestedCut cut = suggest_cut(patch, flat);
    if (cut.path.size() < 2) throw InvalidInput("it has no dart to suggest");
    if (length) *length = cut.length;
    std::vector<Vec3> points;
    for (const CutPoint& c : cut.path) points.push_back(c.position);
    return anchored(mesh, picker, seams, points);
}

std::optional<Seam> mirrored(const Mesh& mesh, const MeshPicker& picker, const std::vector<Seam>& seams,
                             const Seam& dart, const SymmetryPlane& plane, bool same_piece) {
    if (same_piece && near_own_image(dart, plane)) return std::nullopt;
    std::vector<Vec3> points;
    for (const SurfaceAnchor& a : dart.path) points.push_back(plane.mirror(a.point));
    return anchored(mesh, picker, seams, points);
}

// The search, in named phases.
class DartSearch {
public:
    DartSearch(const Mesh& mesh, const std::vector<Seam>& seams, const AutoDartsOptions& options,
               const Progress* progress)
        : mesh_(mesh), options_(options), progress_(progress), picker_(mesh), seams_(seams) {}

    AutoDartsResult run() {
        first_build();
        choose_plane();
        for (std::size_t i = 0; i < n_; ++i) dart_piece(i);
        return finish();
    }

private:
    void poll(double f) const {
        if (progress_ && *progress_ && !(*progress_)(std::clamp(f, 0.0, 1.0))) throw OperationCancelled();
    }

    void first_build() {
        set_ = build(mesh_, seams_);
        n_ = set_.cut.patches.size();
        result_.pieces.resize(n_);
        for (std::size_t i = 0; i < n_; ++i) {
            inner_.push_back(inner_point(set_.cut.patches[i]));
            result_.pieces[i].strain_before = set_.flats[i].mean_edge_strain;
        }
        for (std::size_t i = 0; i < n_; ++i) {
            piece_at_.push_back(patch_at(set_, inner_[i]));
            area_.push_back(fabric_area_mm2({set_.cut.patches[piece_at_[i]]}));
        }
        twin_of_.assign(n_, n_);
    }

    // The piece (index into inner_) the mirror image of piece i lies on, n_ if none.
    std::size_t image_of(const SymmetryPlane& plane, std::size_t i) const {
        const std::size_t at = patch_at(set_, plane.mirror(inner_[i]));
        for (std::size_t j = 0; j < n_; ++j)
            if (piece_at_[j] == at) return j;
        return n_;
    }
    bool twins(std::size_t i, std::size_t j) const {
        return j < n_ && j != i &&
               std::abs(area_[i] - area_[j]) <= options_.twin_area_tolerance * std::max(area_[i], area_[j]);
    }

    // Of the planes the toy is symmetric about (a sphere has three), the one that pairs the most
    // pieces into twins of the same size (a front and a back half), else the most symmetric.
    void choose_plane() {
        int most = -1;
        for (const SymmetryPlane& plane : find_symmetry_planes(mesh_)) {
            int pairs = 0;
            for (std::size_t i = 0; i < n_; ++i) pairs += twins(i, image_of(plane, i));
            if (pairs > most) most = pairs, mirror_ = plane;
        }
    }

    // The object cut and flattened with `candidate` (a dart, and its mirror image when `added` is
    // 2). A dart and its image on the same piece that do not cut cleanly together (the snowman's
    // front: they made a tube) are tried again without the image: the piece is its own twin, so
    // nothing else stops matching. \throw as build
    Build build_with_fallback(std::vector<Seam>& candidate, int& added, bool same_piece) const {
        try {
            return build(mesh_, candidate);
        } catch (const OperationCancelled&) {
            throw;
        } catch (const std::exception&) {
            if (added != 2 || !same_piece) throw;
        }
        candidate.pop_back();
        added = 1;
        return build(mesh_, candidate);
    }

    void dart_piece(std::size_t i) {
        AutoDartsPiece& piece = result_.pieces[i];
        if (twin_of_[i] < n_) {
            piece.mirrors = static_cast<int>(twin_of_[i]);
            return;
        }
        std::size_t at = patch_at(set_, inner_[i]);
        // The piece the mirror image of this one is: itself, or its twin (n_: none). A twin is one
        // only if it is the same size: the cat's halves are not, its curled tail is on one of them
        // (then each gets its own darts, as without a mirror).
        std::size_t twin = mirror_ ? image_of(*mirror_, i) : n_;
        if (twin != i && !twins(i, twin)) twin = n_;
        if (twin < n_ && twin != i) twin_of_[twin] = i;  // it gets this piece's darts, mirrored, or none
        // Now, after the darts of the pieces before (they share seams, so their flattening moves).
        double strain = set_.flats[at].mean_edge_strain;
        const int most = options_.max_darts_per_piece;
        for (int k = 0; k < most && strain > options_.max_strain; ++k) {
            poll((static_cast<double>(i) + k / static_cast<double>(most)) / static_cast<double>(n_));
            std::vector<Seam> candidate = seams_;
            int added = 1;
            try {
                candidate.push_back(suggested(mesh_, picker_, seams_, set_.cut.patches[at], set_.flats[at], nullptr));
                if (twin < n_)
                    if (std::optional<Seam> m = mirrored(mesh_, picker_, seams_, candidate.back(), *mirror_, twin == i)) {
                        candidate.push_back(std::move(*m));
                        ++added;
                    }
            } catch (const InvalidInput&) {
                piece.why_stopped = "no further dart to suggest";
                break;
            }
            Build next;
            try {
                next = build_with_fallback(candidate, added, twin == i);
            } catch (const OperationCancelled&) {
                throw;
            } catch (const std::exception&) {  // the dart made a piece that cannot be laid flat
                piece.why_stopped = "the next dart would not cut cleanly";
                break;
            }
            if (next.cut.patches.size() != n_) {
                piece.why_stopped = "the next dart would split the piece";
                break;
            }
            // A dart whose sides cross once laid flat cannot be cut out and sewn (the bear's
            // darts P and Q): its tip is cut back, else it is not taken.
            if (newly_crossing(next, i, twin) && !cut_back(candidate, added, twin, i, next)) {
                piece.why_stopped = "the next dart's sides would cross once laid flat, even shortened";
                break;
            }
            const std::size_t next_at = patch_at(next, inner_[i]);
            const double s = next.flats[next_at].mean_edge_strain;
            // Judged by every piece the dart moves, not the darted one alone: the pieces sewn to
            // it are flattened with it (flatten_patches ties the sides of their common seams),
            // so a dart that relaxes its piece can strain a neighbour more than it gains.
            const auto [mean_before, mean_after] = mean_affected(set_, next, inner_, i);
            if (!(mean_after < mean_before)) {
                piece.why_stopped = s < strain ? "the next dart would strain the pieces sewn to it more than it relieves"
                                               : "the next dart would not lower the strain";
                break;
            }
            const std::size_t first = candidate.size() - static_cast<std::size_t>(added);
            if (added == 2 && twin != i) {  // the mirror image went onto the twin piece
                piece.darts.push_back(first);
                result_.pieces[twin].darts.push_back(first + 1);
            } else {
                for (std::size_t d = first; d < candidate.size(); ++d) piece.darts.push_back(d);
            }
            strain = s;
            seams_ = std::move(candidate);
            set_ = std::move(next);
            at = next_at;
        }
    }

    // Whether piece i's (or its twin's) outline crosses itself in `b` where it did not before.
    bool laid_out_crossing(const Build& b, std::size_t piece) const {
        const std::size_t at = patch_at(b, inner_[piece]);
        return check_layout(b.cut.patches[at], b.flats[at].uv).boundary_crossings > 0;
    }
    bool newly_crossing(const Build& b, std::size_t i, std::size_t twin) const {
        for (std::size_t j : {i, twin})
            if (j < n_ && laid_out_crossing(b, j) && !laid_out_crossing(set_, j)) return true;
        return false;
    }

    // Phase of dart_piece: the last dart of `candidate` (with its image when `added` is 2) made
    // an outline cross; the dart cut back to 70 %, then 45 % of its length, the shortest that
    // lays flat without crossing taking its place in `candidate`, `added` and `next`. False when
    // none does.
    bool cut_back(std::vector<Seam>& candidate, int& added, std::size_t twin, std::size_t i, Build& next) const {
        const Seam dart = candidate[candidate.size() - static_cast<std::size_t>(added)];
        for (double keep : {0.7, 0.45}) {
            try {
                std::vector<Seam> shorter = seams_;
                int n = 1;
                shorter.push_back(cut_back_dart(mesh_, picker_, dart, keep));
                if (added == 2)
                    if (std::optional<Seam> m = mirrored(mesh_, picker_, seams_, shorter.back(), *mirror_, twin == i)) {
                        shorter.push_back(std::move(*m));
                        ++n;
                    }
                Build b = build_with_fallback(shorter, n, twin == i);
                if (b.cut.patches.size() != n_ || newly_crossing(b, i, twin)) continue;
                candidate = std::move(shorter);
                added = n;
                next = std::move(b);
                return true;
            } catch (const OperationCancelled&) {
                throw;
            } catch (const std::exception&) {
                continue;  // this length does not cut cleanly: try the next
            }
        }
        return false;
    }

    // What was reached, from the final build: a later piece's darts move the pieces it shares
    // seams with.
    AutoDartsResult finish() {
        for (std::size_t i = 0; i < n_; ++i)
            result_.pieces[i].strain_after = set_.flats[patch_at(set_, inner_[i])].mean_edge_strain;
        result_.seams = std::move(seams_);
        return std::move(result_);
    }

    const Mesh& mesh_;
    AutoDartsOptions options_;
    const Progress* progress_;
    MeshPicker picker_;
    std::vector<Seam> seams_;
    Build set_;
    std::size_t n_ = 0;
    std::vector<Vec3> inner_;
    std::vector<std::size_t> piece_at_;
    std::vector<double> area_;
    std::vector<std::size_t> twin_of_;
    std::optional<SymmetryPlane> mirror_;
    AutoDartsResult result_;
};

}  // namespace

AutoDartsResult auto_darts(const Mesh& mesh, const std::vector<Seam>& seams, const AutoDartsOptions& options) {
    if (!(options.max_strain > 0 && options.max_strain < 1))
        throw InvalidInput("auto_darts: the target strain must be between 0 and 1 (a fraction: 0.03 is 3 %), not " +
                           std::to_string(options.max_strain));
    if (options.max_darts_per_piece < 0)
        throw InvalidInput("auto_darts: max_darts_per_piece must not be negative");
    DartSearch search(mesh, seams, options, &options.progress);
    return search.run();
}

bool near_own_image(const Seam& dart, const SymmetryPlane& plane) {
    constexpr double kGapMm = 3.0;
    for (const SurfaceAnchor& q : dart.path)
        for (const SurfaceAnchor& a : dart.path)
            if (norm(plane.mirror(q.point) - a.point) < kGapMm) return true;
    return false;
}

Seam dart_on_surface(const Mesh& mesh, const MeshPicker& picker, const std::vector<Seam>& seams,
                     const std::vector<Vec3>& points) {
    return anchored(mesh, picker, seams, points);
}

Seam cut_back_dart(const Mesh& mesh, const MeshPicker& picker, const Seam& dart, double keep) {
    double total = 0;
    for (std::size_t k = 1; k < dart.path.size(); ++k) total += norm(dart.path[k].point - dart.path[k - 1].point);
    Seam out = dart;
    out.path.clear();
    out.points.clear();
    if (!dart.path.empty()) out.path.push_back(dart.path.front());
    double walked = 0;
    for (std::size_t k = 1; k < dart.path.size(); ++k) {
        const Vec3 a = dart.path[k - 1].point, b = dart.path[k].point;
        const double l = norm(b - a);
        if (walked + l >= keep * total) {
            const Vec3 q = a + (l > 0 ? (keep * total - walked) / l : 0.0) * (b - a);
            if (norm(q - out.path.back().point) < kMinPointGapMm) break;
            const SurfaceHit h = picker.closest_point(q);
            const auto cn = mesh.corners(h.face);
            const Vec3 p0 = mesh.position(cn[0]), p1 = mesh.position(cn[1]), p2 = mesh.position(cn[2]);
            out.path.push_back(SurfaceAnchor{static_cast<std::uint32_t>(h.face.idx()), h.barycentric, h.point,
                                             normalized(cross(p1 - p0, p2 - p0))});
            break;
        }
        out.path.push_back(dart.path[k]);  // the anchors kept as they were: shared ones stay shared
        walked += l;
    }
    if (out.path.size() < 2) throw InvalidInput("the dart cut back is shorter than 0.1 mm");
    return out;
}

Seam suggested_dart(const Mesh& mesh, const std::vector<Seam>& seams, const Patch& patch, const FlatPatch& flat,
                    double* length) {
    return suggested(mesh, MeshPicker(mesh), seams, patch, flat, length);
}

std::optional<Seam> mirrored_dart(const Mesh& mesh, const std::vector<Seam>& seams, const Seam& dart,
                                  const SymmetryPlane& plane, bool same_piece) {
    return mirrored(mesh, MeshPicker(mesh), seams, dart, plane, same_piece);
}

}  // namespace easytoy
