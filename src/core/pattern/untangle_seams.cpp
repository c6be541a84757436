// src/core/pattern/untangle_seams.cpp — see untangle_seams.h.
#include "core/pattern/untangle_seams.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "core/pattern/flatten.h"
#include "core/pattern/flatten_patches.h"
#include "core/pattern/layout_check.h"
#include "core/pattern/pattern_check.h"
#include "core/util/errors.h"

namespace easytoy {

namespace {


// What the rules of a pattern that can be cut out say about one cut and layout.
struct LaidOut {
    SeamCut cut;
    std::vector<FlatPatch> flats;
    int crossing = 0;
    int over_edge = 0;
};

LaidOut measured(SeamCut cut, std::vector<FlatPatch> flats) {
    LaidOut l;
    l.crossing = crossing_pieces(cut.patches, flats);
    const double limit = PatternLimits{}.max_edge_strain;
    for (const FlatPatch& f : flats) l.over_edge += f.max_edge_strain > limit;
    l.cut = std::move(cut);
    l.flats = std::move(flats);
    return l;
}

// Whether a piece of `cut` that `before` does not have (patch_fingerprint), laid flat alone,
// crosses itself: then the whole object is not flattened for it (flatten_patches ties the seams'
// sides to each other, which is not counted on to part a piece that crosses on its own; on the
// elephant this saves most of the 9 s its trials took).
bool new_piece_crosses(const SeamCut& cut, const std::set<std::uint64_t>& before, const FlattenOptions& flat_options) {
    for (const Patch& p : cut.patches)
        if (!before.count(patch_fingerprint(p)) && flatten(p, flat_options).boundary_overlaps) return true;
    return false;
}

// The object cut along existing + proposals and flattened; nullopt when it cannot be, when a
// piece is not a disk, or when a new piece crosses itself laid flat alone.
std::optional<LaidOut> trial(const Mesh& mesh, const std::vector<Seam>& existing, const std::vector<Seam>& proposals,
                            const std::set<std::uint64_t>& before, const FlattenOptions& flat_options) {
    std::vector<Seam> all = existing;
    all.insert(all.end(), proposals.begin(), proposals.end());
    try {
        SeamCut cut = cut_along_seams(mesh, all, kSearchSliverMerges);
        if (!std::all_of(cut.topology.begin(), cut.topology.end(), [](const DiskCheck& t) { return t.is_disk; }))
            return std::nullopt;
        if (new_piece_crosses(cut, before, flat_options)) return std::nullopt;
        std::vector<FlatPatch> flats = flatten_patches(cut.patches, flat_options);
        return measured(std::move(cut), std::move(flats));
    } catch (const OperationCancelled&) {
        throw;
    } catch (const Error&) {
        return std::nullopt;
    }
}

// Per seam of the cut's seam list (the first `seams` of them), how many of its pieces it borders.
std::vector<int> pieces_per_seam(const SeamCut& cut, std::size_t seams) {
    std::vector<int> count(seams, 0);
    for (const Patch& p : cut.patches) {
        std::set<int> on;
        for (const auto& loop : p.boundary_seam) on.insert(loop.begin(), loop.end());
        for (int s : on)
            if (s >= 0 && static_cast<std::size_t>(s) < seams) ++count[static_cast<std::size_t>(s)];
    }
    return count;
}

// The proposals (indices into them) on the border of patch `piece`, and those of them that border
// no other patch (its darts and slits: both sides in it).
struct Border {
    std::set<std::size_t> on;
    std::set<std::size_t> alone;
};

Border border_of(const SeamCut& cut, std::size_t piece, std::size_t n_existing, std::size_t n_proposals) {
    const std::vector<int> count = pieces_per_seam(cut, n_existing + n_proposals);
    Border b;
    for (const auto& loop : cut.patches[piece].boundary_seam)
        for (int s : loop)
            if (s >= static_cast<int>(n_existing)) b.on.insert(static_cast<std::size_t>(s) - n_existing);
    for (std::size_t k : b.on)
        if (count[n_existing + k] == 1) b.alone.insert(k);
    return b;
}

// A seam's shape for the mirror test: its length, and its two ends and middle by arc length (a
// loop: its centroid instead of the ends, which depend on where it starts).
struct Shape {
    double length = 0;
    std::vector<Vec3> marks;
};

Shape shape_of(const Seam& s) {
    Shape sh;
    const std::size_t n = s.path.size();
    if (n == 0) return sh;
    std::vector<double> at(1, 0.0);
    const std::size_t segments = s.closed ? n : n - 1;
    for (std::size_t i = 0; i < segments; ++i) at.push_back(at.back() + norm(s.path[(i + 1) % n].point - s.path[i].point));
    sh.length = at.back();
    auto point_at = [&](double d) {
        const std::size_t i = static_cast<std::size_t>(std::upper_bound(at.begin(), at.end(), d) - at.begin());
        const std::size_t j = std::min(i, at.size() - 1);
        const std::size_t a = j == 0 ? 0 : j - 1;
        const double len = at[j] - at[a];
        const double t = len > 0 ? (d - at[a]) / len : 0.0;
        return s.path[a % n].point + t * (s.path[j % n].point - s.path[a % n].point);
    };
    if (s.closed) {
        // The centroid of the loop as a curve (each segment weighted by its length), which does
        // not depend on where the anchors fall along it.
        Vec3 c{0, 0, 0};
        for (std::size_t i = 0; i < n; ++i) {
            const Vec3 a = s.path[i].point, b = s.path[(i + 1) % n].point;
            c = c + (0.5 * norm(b - a)) * (a + b);
        }
        if (!(sh.length > 0)) return {};
        sh.marks = {(1.0 / sh.length) * c};
    } else {
        sh.marks = {s.path.front().point, point_at(0.5 * sh.length), s.path.back().point};
    }
    return sh;
}

// The proposal that is the mirror image of proposal k about `plane`, if there is one (not k).
std::optional<std::size_t> mirror_of(const std::vector<Shape>& shapes, const std::vector<Seam>& proposals,
                                     std::size_t k, const SymmetryPlane& plane) {
    const Shape& a = shapes[k];
    if (a.marks.empty()) return std::nullopt;
    const double tol = std::max(1.5, 0.02 * a.length);
    std::vector<Vec3> image;
    for (const Vec3& p : a.marks) image.push_back(plane.mirror(p));
    for (std::size_t j = 0; j < proposals.size(); ++j) {
        if (j == k || proposals[j].closed != proposals[k].closed) continue;
        const Shape& b = shapes[j];
        if (b.marks.empty() || std::abs(b.length - a.length) > tol || b.marks.size() != image.size()) continue;
        auto near = [&](bool reversed) {
            for (std::size_t m = 0; m < image.size(); ++m)
                if (norm(b.marks[reversed ? image.size() - 1 - m : m] - image[m]) > tol) return false;
            return true;
        };
        if (near(false) || near(true)) return j;
    }
    return std::nullopt;
}

}  // namespace

UntangleResult untangle_seams(const Mesh& mesh, const std::vector<Seam>& existing, std::vector<Seam> proposals,
                              SeamCut cut, std::vector<FlatPatch> flats, const std::optional<SymmetryPlane>& plane,
                              const FlattenOptions& flat_options, int max_trials) {
    LaidOut now = measured(std::move(cut), std::move(flats));
    UntangleResult result;
    result.crossing_before = now.crossing;
    // Original indices of the proposals still in.
    std::vector<std::size_t> index(proposals.size());
    for (std::size_t k = 0; k < index.size(); ++k) index[k] = k;
    std::set<std::set<std::size_t>> tried;  // removals tried since the last one kept (input indices)
    std::set<std::size_t> tried_pieces;  // pieces (indices into now.cut) given up on, until a trial is kept
    int trials = 0;
    while (now.crossing > 0 && trials < max_trials) {
        // The first piece that crosses itself and has not been given up on.
        std::optional<std::size_t> piece;
        for (std::size_t i = 0; i < now.cut.patches.size() && !piece; ++i)
            if (check_layout(now.cut.patches[i], now.flats[i].uv).boundary_crossings > 0 && !tried_pieces.count(i))
                piece = i;
        if (!piece) break;
        const Border border = border_of(now.cut, *piece, existing.size(), proposals.size());
        // The sets to try: its darts and slits together, then each proposal on it, newest first.
        std::vector<std::set<std::size_t>> sets;
        if (!border.alone.empty()) sets.push_back(border.alone);
        for (auto it = border.on.rbegin(); it != border.on.rend(); ++it)
            if (border.alone.size() != 1 || !border.alone.count(*it)) sets.push_back({*it});
        std::set<std::uint64_t> before;
        for (const Patch& p : now.cut.patches) before.insert(patch_fingerprint(p));
        std::vector<Shape> shapes;
        for (const Seam& s : proposals) shapes.push_back(shape_of(s));
        bool parted = false;
        for (std::set<std::size_t> out : sets) {
            if (trials >= max_trials) break;
            if (plane)
                for (std::size_t k : std::set<std::size_t>(out))
                    if (auto m = mirror_of(shapes, proposals, k, *plane)) out.insert(*m);
            // The same removal gives the same trial: not tried twice (a seam and its mirror both
            // on the piece's border, or a seam on the border of two crossing pieces).
            std::set<std::size_t> original;
            for (std::size_t k : out) original.insert(index[k]);
            if (!tried.insert(original).second) continue;
            std::vector<Seam> kept;
            for (std::size_t k = 0; k < proposals.size(); ++k)
                if (!out.count(k)) kept.push_back(proposals[k]);
            // Progress: trial k of at most max_trials takes [k, k + 1) / max_trials.
            FlattenOptions options = flat_options;
            if (flat_options.progress) {
                const double lo = static_cast<double>(trials) / max_trials, width = 1.0 / max_trials;
                options.progress = [&flat_options, lo, width](double f) { return flat_options.progress(lo + width * f); };
            }
            ++trials;
            std::optional<LaidOut> t = trial(mesh, existing, kept, before, options);
            if (!t || t->crossing >= now.crossing || t->over_edge > now.over_edge ||
                t->cut.slivers_merged > now.cut.slivers_merged)
                continue;
            std::vector<std::size_t> kept_index;
            for (std::size_t k = 0; k < proposals.size(); ++k)
                if (out.count(k)) result.removed.push_back(index[k]);
                else kept_index.push_back(index[k]);
            proposals = std::move(kept);
            index = std::move(kept_index);
            now = std::move(*t);
            tried_pieces.clear();  // the pieces are numbered anew
            tried.clear();         // and each removal is tried from the new seams
            parted = true;
            break;
        }
        if (!parted) tried_pieces.insert(*piece);
    }
    std::sort(result.removed.begin(), result.removed.end());
    if (!result.removed.empty()) {
        const std::vector<int> count = pieces_per_seam(now.cut, existing.size() + proposals.size());
        for (std::size_t k = 0; k < proposals.size(); ++k)
            if (!proposals[k].closed && count[existing.size() + k] == 1) ++result.darts_left;
    }
    result.proposals = std::move(proposals);
    result.crossing_after = now.crossing;
    result.cut = std::move(now.cut);
    result.flats = std::move(now.flats);
    return result;
}

}  // namespace easytoy
