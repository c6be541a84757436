// src/core/pattern/flatten_patches.cpp — see flatten_patches.h.
#include "core/pattern/flatten_patches.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <map>
#include <mutex>
#include <tuple>
#include <utility>
#include <vector>

#include "core/util/errors.h"
#include "core/util/parallel.h"

namespace easytoy {

namespace {

// A seam's common 2D/3D ratio stays within 1 ± this (see flatten_patches.h). Measured on a 60 mm
// sphere cut front/back, with and without a dart (tests/core/darts_test.cpp):
//   no limit: hemisphere seam +38.6 %, strain 10.8 %, darted piece's sides 4.1 % apart;
//   0.3: +30 %, 12.5 %, sides 0.25 % apart; 0.1: +10.8 %, 21 %; 0.047: +4.7 %, 24 %, and two
//   such discs stuffed into 0.31 of the ball's volume.
// Without a limit a side that cannot stretch as far as ARAP wants for its neighbour (a darted
// piece) is held back and the sides disagree; a tight limit shrinks a dome's piece to half its
// area. 0.3 keeps every side reachable and the pieces near their 3D area.
constexpr double kMaxSeamStretch = 0.3;

// A seam edge's ratio is the mean of its seam's ratios within this arc length of it (see
// local_ratios): a dome's outline wants to be longer flat than in 3D, but not by the same
// amount everywhere. At a concave bend (an armpit, a fish tail's inner corner) it wants less, and
// one ratio for the whole seam forced the extra length in there, where the outline then folded
// and crossed itself.
constexpr double kRatioWindowMm = 10.0;
// Pass 4 (see there) evens out a seam whose sides are at most this fraction apart.
constexpr double kMaxPass4Gap = 0.10;
constexpr int kPass4Rounds = 4;

// One boundary edge of a patch on a seam: its patch vertices (as the boundary runs), the edge of
// the cut mesh it lies on (the same key on both sides of the seam) and its 3D length.
struct SideEdge {
    std::uint32_t a = 0, b = 0;
    std::uint64_t shared = 0;
    int seam = -1;
    double l3 = 0;
};

std::uint64_t edge_key(std::uint32_t a, std::uint32_t b) { return (std::uint64_t{a} << 32) | b; }

// Per patch, per boundary loop, its edges in loop order.
std::vector<std::vector<SideEdge>> side_edges(const Patch& p) {
    std::vector<std::vector<SideEdge>> out;
    for (std::size_t l = 0; l < p.boundary_loops.size() && l < p.boundary_seam.size(); ++l) {
        const auto& loop = p.boundary_loops[l];
        auto& edges = out.emplace_back();
        for (std::size_t k = 0; k < loop.size() && k < p.boundary_seam[l].size(); ++k) {
            SideEdge e;
            e.a = loop[k], e.b = loop[(k + 1) % loop.size()];
            const std::uint32_t sa = p.source_vertex.at(e.a), sb = p.source_vertex.at(e.b);
            e.shared = edge_key(std::min(sa, sb), std::max(sa, sb));
            e.seam = p.boundary_seam[l][k];
            e.l3 = norm(p.positions[e.a] - p.positions[e.b]);
            edges.push_back(e);
        }
    }
    return out;
}

// Each seam edge's ratio: the 2D/3D ratio both sides reached without springs, averaged over the
// stretch of its seam within kRatioWindowMm of it along the boundary (a triangular window),
// within 1 ± kMaxSeamStretch. Both sides of an edge get the same ratio (it is computed once, on
// the first side met), so they keep the same length edge by edge.
std::map<std::uint64_t, double> local_ratios(const std::vector<std::vector<std::vector<SideEdge>>>& sides,
                                             const std::map<std::uint64_t, std::tuple<double, double, int>>& raw) {
    std::map<std::uint64_t, double> ratio;
    constexpr double W = kRatioWindowMm;
    for (const auto& patch : sides)
        for (const auto& loop : patch) {
            const std::size_t n = loop.size();
            for (std::size_t k = 0; k < n; ++k) {
                const SideEdge& e = loop[k];
                if (e.seam < 0 || ratio.count(e.shared)) continue;
                double w3 = 0, w2 = 0;
                auto add = [&](const SideEdge& f, double d) {
                    const auto& [l3, l2, count] = raw.at(f.shared);
                    const double w = std::max(0.0, 1 - d / W);
                    w3 += w * l3, w2 += w * l2;
                };
                add(e, 0);
                for (int dir : {1, -1}) {
                    double d = 0.5 * e.l3;
                    for (std::size_t step = 1; step < n; ++step) {
                        const SideEdge& f = loop[(k + n + static_cast<std::size_t>(dir) * step) % n];
                        if (f.seam != e.seam || d >= W) break;
                        add(f, d + 0.5 * f.l3);
                        d += f.l3;
                    }
                }
                ratio[e.shared] = std::clamp(w3 > 0 ? w2 / w3 : 1.0, 1 - kMaxSeamStretch, 1 + kMaxSeamStretch);
            }
        }
    return ratio;
}

// One side of a seam on a patch: a run of its boundary edges along one seam, as the loop goes.
// A dart's two sides are both in its patch and follow each other round its tip (where the loop
// turns back along the same cut edge), so a run also ends there: summed together, a dart whose
// one side came out 3 % long and the other 3 % short looked right, and was never relaxed again.
struct Side {
    int seam = -1;
    double reached = 0;  //!< its 2D length over its target length
};

std::vector<Side> reached(const std::vector<std::vector<SideEdge>>& loops, const std::vector<Vec2>& uv,
                          const std::map<std::uint64_t, double>& ratio, const std::vector<double>& scale) {
    std::vector<Side> out;
    for (const auto& loop : loops) {
        const std::size_t n = loop.size();
        // Start where a run begins, so that no run wraps round the loop's first edge.
        std::size_t start = 0;
        for (std::size_t k = 0; k < n; ++k) {
            const SideEdge& prev = loop[(k + n - 1) % n];
            if (loop[k].seam != prev.seam || loop[k].shared == prev.shared) {
                start = k;
                break;
            }
        }
        double l2 = 0, target = 0;
        int seam = -1;
        auto close = [&] {
            if (seam >= 0 && target > 0) out.push_back({seam, l2 / target});
            l2 = target = 0;
        };
        for (std::size_t step = 0; step < n; ++step) {
            const std::size_t k = (start + step) % n;
            const SideEdge& e = loop[k];
            const SideEdge& prev = loop[(k + n - 1) % n];
            if (step == 0 || e.seam != seam || e.shared == prev.shared) {
                close();
                seam = e.seam;
            }
            if (e.seam < 0) continue;
            const auto si = static_cast<std::size_t>(e.seam);
            l2 += norm(uv[e.a] - uv[e.b]);
            target += ratio.at(e.shared) * (si < scale.size() ? scale[si] : 1.0) * e.l3;
        }
        close();
    }
    return out;
}

// The springs' targets of one patch: every seam edge at its ratio, times its seam's scale.
std::vector<std::pair<std::uint64_t, double>> edge_targets(const std::vector<std::vector<SideEdge>>& loops,
                                                           const std::map<std::uint64_t, double>& ratio,
                                                           const std::vector<double>& scale) {
    std::vector<std::pair<std::uint64_t, double>> out;
    for (const auto& loop : loops)
        for (const SideEdge& e : loop)
            if (e.seam >= 0) {
                const auto s = static_cast<std::size_t>(e.seam);
                out.push_back({edge_key(e.a, e.b), ratio.at(e.shared) * (s < scale.size() ? scale[s] : 1.0)});
            }
    std::sort(out.begin(), out.end());
    return out;
}


std::vector<FlatPatch> flatten_all(const std::vector<Patch>& patches, const FlattenOptions& options,
                                   const Progress* progress) {
    // The patches of each pass are flattened on every core at once (util/parallel.h): each is
    // laid out on its own, and what they share (the seams' ratios) is summed in patch order
    // after, so the result is the same on one core as on two.
    const double steps = 3.0 * static_cast<double>(std::max<std::size_t>(1, patches.size()));
    const OwnerProgress relay(progress);
    auto stage = [&](std::size_t k) {
        return Progress([&relay, k, steps](double f) { return relay((static_cast<double>(k) + f) / steps); });
    };
    const std::size_t threads = options.threads;
    // Pass 1: ARAP without the springs, to learn how much each seam edge wants to stretch.
    FlattenOptions plain = options;
    plain.keep_seam_lengths = false;
    // Overlaps and strain peaks are seen to once a patch's layout is final (below): most patches
    // are relaxed again in pass 2.
    plain.remove_overlaps = false;
    plain.spread_peaks = false;
    std::vector<char> final(patches.size(), 0);
    std::vector<FlatPatch> out(patches.size());
    std::vector<std::vector<std::vector<SideEdge>>> sides(patches.size());
    parallel_for(patches.size(), [&](std::size_t i) {
        FlattenOptions mine = plain;
        mine.progress = stage(i);
        out[i] = flatten(patches[i], mine);
        sides[i] = side_edges(patches[i]);
    }, threads);
    std::map<std::uint64_t, std::tuple<double, double, int>> raw;  // shared edge -> both sides' l3, l2; sides
    for (std::size_t i = 0; i < patches.size(); ++i) {
        for (const auto& loop : sides[i])
            for (const SideEdge& e : loop)
                if (e.seam >= 0) {
                    auto& [l3, l2, count] = raw[e.shared];
                    l3 += e.l3;
                    l2 += norm(out[i].uv[e.a] - out[i].uv[e.b]);
                    ++count;
                }
    }
    std::map<std::uint64_t, double> ratio = local_ratios(sides, raw);
    // A seam whose sides do not share their edges (patches made elsewhere than seam_cut, with
    // their own vertices along it) cannot be tied edge by edge: all its edges get the seam's
    // mean ratio instead, so that its sides still come out the same length.
    {
        std::map<int, std::pair<double, double>> whole;  // seam -> l3, l2 over every side
        std::map<int, bool> unmatched;
        for (const auto& patch : sides)
            for (const auto& loop : patch)
                for (const SideEdge& e : loop) {
                    if (e.seam < 0) continue;
                    const auto& [l3, l2, count] = raw.at(e.shared);
                    whole[e.seam].first += e.l3;
                    whole[e.seam].second += l2 * e.l3 / l3;
                    if (count != 2) unmatched[e.seam] = true;
                }
        for (const auto& patch : sides)
            for (const auto& loop : patch)
                for (const SideEdge& e : loop)
                    if (e.seam >= 0 && unmatched[e.seam])
                        ratio[e.shared] = std::clamp(whole[e.seam].second / whole[e.seam].first, 1 - kMaxSeamStretch,
                                                     1 + kMaxSeamStretch);
    }
    FlattenOptions tied = options;
    tied.keep_seam_lengths = true;
    // Pass 2, from pass 1's layout, for the patches with a side off its target by more than a
    // fifth of the tolerance (identical gores are not).
    std::vector<double> none;
    parallel_for(patches.size(), [&](std::size_t i) {
        const Progress cb = stage(patches.size() + i);
        bool off = false;
        for (const Side& side : reached(sides[i], out[i].uv, ratio, none))
            if (std::abs(side.reached - 1) > 0.2 * options.seam_tolerance) off = true;
        if (!off) {
            if (!cb(1.0)) throw OperationCancelled();
            return;
        }
        FlattenOptions o = tied;
        o.initial_uv = out[i].uv;
        o.edge_ratio = edge_targets(sides[i], ratio, none);
        o.progress = cb;
        out[i] = flatten(patches[i], o);
        final[i] = 1;
    }, threads);
    // Pass 3: a side that could not reach its target (its outline would fold there, at a neck or
    // a concave bend, so the fold-free relaxation held it back) sets the scale for its seam: the
    // sides that did reach it are relaxed again to the shortest side's, which they can reach by
    // shrinking.
    std::vector<std::vector<Side>> got(patches.size());
    for (std::size_t i = 0; i < patches.size(); ++i) got[i] = reached(sides[i], out[i].uv, ratio, none);
    std::vector<double> lo, hi;
    for (const auto& g : got)
        for (const Side& side : g) {
            const auto s = static_cast<std::size_t>(side.seam);
            if (s >= lo.size()) lo.resize(s + 1, std::numeric_limits<double>::infinity()), hi.resize(s + 1, 0.0);
            lo[s] = std::min(lo[s], side.reached), hi[s] = std::max(hi[s], side.reached);
        }
    std::vector<double> scale(lo.size(), 1.0);
    bool any = false;
    for (std::size_t s = 0; s < lo.size(); ++s)
        if (hi[s] > lo[s] * (1 + 0.5 * options.seam_tolerance)) scale[s] = lo[s], any = true;
    parallel_for(patches.size(), [&](std::size_t i) {
        const Progress cb = stage(2 * patches.size() + i);
        bool off = false;
        for (const Side& side : got[i]) {
            const auto s = static_cast<std::size_t>(side.seam);
            if (any && scale[s] != 1.0 && side.reached > scale[s] * (1 + 0.2 * options.seam_tolerance)) off = true;
        }
        if (!off) {
            if (!cb(1.0)) throw OperationCancelled();
            return;
        }
        FlattenOptions o = tied;
        o.initial_uv = out[i].uv;
        o.edge_ratio = edge_targets(sides[i], ratio, scale);
        o.progress = cb;
        out[i] = flatten(patches[i], o);
        final[i] = 1;
    }, threads);
    // Pass 4: a side that pass 3 could not shrink either (its piece far from flat, the springs
    // held back by the fold-free relaxation: design-soak's design 7, a body cut front and back
    // with a cube limb, whose front sides stayed 1.7 % over the back's at 28 % mean strain) sets
    // the scale the other way: the shorter sides of its seam are relaxed again to the longest
    // side's, which they can reach by stretching. Only for a seam whose sides are still more than
    // 1.5 tolerances apart (so no pattern that sews today changes) and less than kMaxPass4Gap (a
    // piece whose side is off by more has collapsed somewhere, and stretching its neighbour would
    // spread that). A patch keeps its pass-4 layout only where its sides came closer; up to
    // kPass4Rounds rounds, while one came closer (a darted side gets there in steps: design 7's
    // darted back 1.7 % short of the front, 1.4 % after one round).
    for (int round = 0; any && round < kPass4Rounds; ++round) {
        std::vector<std::vector<Side>> now(patches.size());
        for (std::size_t i = 0; i < patches.size(); ++i) now[i] = reached(sides[i], out[i].uv, ratio, none);
        std::vector<double> lo4(lo.size(), std::numeric_limits<double>::infinity()), hi4(lo.size(), 0.0);
        for (const auto& g : now)
            for (const Side& side : g) {
                const auto k = static_cast<std::size_t>(side.seam);
                lo4[k] = std::min(lo4[k], side.reached), hi4[k] = std::max(hi4[k], side.reached);
            }
        std::vector<double> scale4 = scale;
        std::vector<char> widen(lo.size(), 0);
        for (std::size_t k = 0; k < lo.size(); ++k)
            if (hi4[k] > lo4[k] * (1 + 1.5 * options.seam_tolerance) && hi4[k] < lo4[k] * (1 + kMaxPass4Gap))
                scale4[k] = hi4[k], widen[k] = 1;
        // How far patch i's sides on a widened seam are from its longest side.
        auto gap = [&](const std::vector<Side>& g) {
            double worst = 0;
            for (const Side& side : g) {
                const auto k = static_cast<std::size_t>(side.seam);
                if (widen[k]) worst = std::max(worst, 1 - side.reached / scale4[k]);
            }
            return worst;
        };
        std::vector<char> kept(patches.size(), 0);
        parallel_for(patches.size(), [&](std::size_t i) {
            if (!(gap(now[i]) > 0.2 * options.seam_tolerance)) return;
            FlattenOptions o = tied;
            o.initial_uv = out[i].uv;
            o.edge_ratio = edge_targets(sides[i], ratio, scale4);
            o.progress = stage(2 * patches.size() + i);
            FlatPatch again = flatten(patches[i], o);
            if (gap(reached(sides[i], again.uv, ratio, none)) < gap(now[i])) {
                again.iterations += out[i].iterations;
                out[i] = std::move(again);
                final[i] = 1;
                kept[i] = 1;
            }
        }, threads);
        if (std::find(kept.begin(), kept.end(), 1) == kept.end()) break;
    }
    // The patches pass 1 left as they were: their overlaps and peaks, from pass 1's layout.
    if (options.remove_overlaps || options.spread_peaks)
        parallel_for(patches.size(), [&](std::size_t i) {
            if (final[i]) return;
            FlattenOptions o = options;
            o.keep_seam_lengths = false;
            o.initial_uv = out[i].uv;
            o.progress = stage(2 * patches.size() + i);
            const int before = out[i].iterations;
            out[i] = flatten(patches[i], o);
            out[i].iterations += before;
        }, threads);
    return out;
}

// The last results (see the header): the inputs kept whole and compared exactly, not hashed.
struct Remembered {
    std::vector<Patch> patches;
    FlattenOptions options;
    std::vector<FlatPatch> flats;
};
constexpr std::size_t kRemembered = 2;
std::mutex remembered_mutex;
std::deque<Remembered> remembered;  // newest first

}  // namespace

std::vector<FlatPatch> flatten_patches(const std::vector<Patch>& patches, const FlattenOptions& options) {
    const Progress* progress = &options.progress;
    {
        std::lock_guard lock(remembered_mutex);
        for (const Remembered& r : remembered)
            if (r.options == options && r.patches == patches) {
                if (progress && *progress && !(*progress)(1.0)) throw OperationCancelled();
                return r.flats;
            }
    }
    std::vector<FlatPatch> flats = flatten_all(patches, options, progress);
    std::lock_guard lock(remembered_mutex);
    remembered.push_front({patches, options, flats});
    remembered.front().options.progress = nullptr;  // the caller's, not an input to remember
    if (remembered.size() > kRemembered) remembered.pop_back();
    return flats;
}

}  // namespace easytoy
