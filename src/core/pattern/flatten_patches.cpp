// src/core/pattern/flatten_patches.cpp — see flatten_patches.h.
#include "core/pattern/flatten_patches.h"

#include <algorithm>
#include <cmath>
#include <limits>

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

// Per seam index: the 3D and 2D lengths of a patch's boundary edges on that seam.
struct SeamLengths {
    std::vector<double> l3, l2;
    void add(int seam, double a3, double a2) {
        if (static_cast<std::size_t>(seam) >= l3.size()) l3.resize(seam + 1, 0.0), l2.resize(seam + 1, 0.0);
        l3[seam] += a3;
        l2[seam] += a2;
    }
};

SeamLengths seam_lengths(const Patch& p, const std::vector<Vec2>& uv) {
    SeamLengths out;
    for (std::size_t l = 0; l < p.boundary_loops.size() && l < p.boundary_seam.size(); ++l) {
        const auto& loop = p.boundary_loops[l];
        for (std::size_t k = 0; k < loop.size() && k < p.boundary_seam[l].size(); ++k) {
            const int s = p.boundary_seam[l][k];
            const std::uint32_t a = loop[k], b = loop[(k + 1) % loop.size()];
            if (s >= 0) out.add(s, norm(p.positions[a] - p.positions[b]), norm(uv[a] - uv[b]));
        }
    }
    return out;
}

}  // namespace

std::vector<FlatPatch> flatten_patches(const std::vector<Patch>& patches, const FlattenOptions& options,
                                       const ProgressCallback* progress) {
    const double steps = 3.0 * static_cast<double>(std::max<std::size_t>(1, patches.size()));
    auto stage = [&](std::size_t k) {
        return ProgressCallback([progress, k, steps](double f) {
            return !(progress && *progress) || (*progress)((static_cast<double>(k) + f) / steps);
        });
    };
    // Pass 1: ARAP without the springs, to learn how much each seam side wants to stretch.
    FlattenOptions plain = options;
    plain.keep_seam_lengths = false;
    std::vector<FlatPatch> out;
    std::vector<SeamLengths> sides;
    for (std::size_t i = 0; i < patches.size(); ++i) {
        const ProgressCallback cb = stage(i);
        out.push_back(flatten(patches[i], plain, &cb));
        sides.push_back(seam_lengths(patches[i], out[i].uv));
    }
    // Each seam's common ratio: the length-weighted mean of its sides' 2D/3D ratios.
    SeamLengths all;
    for (const SeamLengths& s : sides)
        for (std::size_t k = 0; k < s.l3.size(); ++k)
            if (s.l3[k] > 0) all.add(static_cast<int>(k), s.l3[k], s.l2[k]);
    FlattenOptions tied = options;
    tied.keep_seam_lengths = true;
    tied.seam_ratio.assign(all.l3.size(), 1.0);
    for (std::size_t k = 0; k < all.l3.size(); ++k)
        if (all.l3[k] > 0)
            tied.seam_ratio[k] = std::clamp(all.l2[k] / all.l3[k], 1 - kMaxSeamStretch, 1 + kMaxSeamStretch);
    // Pass 2, from pass 1's layout, for the patches with a side off its seam's ratio by more than
    // a fifth of the tolerance (identical gores are not).
    for (std::size_t i = 0; i < patches.size(); ++i) {
        const ProgressCallback cb = stage(patches.size() + i);
        bool off = false;
        for (std::size_t k = 0; k < sides[i].l3.size(); ++k)
            if (sides[i].l3[k] > 0 &&
                std::abs(sides[i].l2[k] / sides[i].l3[k] / tied.seam_ratio[k] - 1) > 0.2 * options.seam_tolerance)
                off = true;
        if (!off) {
            if (!cb(1.0)) throw OperationCancelled();
            continue;
        }
        FlattenOptions o = tied;
        o.initial_uv = out[i].uv;
        out[i] = flatten(patches[i], o, &cb);
    }
    // Pass 3: a side that could not reach its seam's ratio (its outline would fold there, at a
    // neck or a concave bend, so the fold-free relaxation held it back: the merged body's back
    // reached +1.6 % where +4.7 % was asked) sets the ratio for its seam: the sides that did
    // reach it are relaxed again to the shortest side's ratio, which they can reach by shrinking.
    for (std::size_t i = 0; i < patches.size(); ++i) sides[i] = seam_lengths(patches[i], out[i].uv);
    std::vector<double> lo(tied.seam_ratio.size(), std::numeric_limits<double>::infinity()), hi(lo.size(), 0.0);
    for (const SeamLengths& s : sides)
        for (std::size_t k = 0; k < s.l3.size() && k < lo.size(); ++k)
            if (s.l3[k] > 0) lo[k] = std::min(lo[k], s.l2[k] / s.l3[k]), hi[k] = std::max(hi[k], s.l2[k] / s.l3[k]);
    FlattenOptions fitted = tied;
    bool any = false;
    for (std::size_t k = 0; k < lo.size(); ++k)
        if (hi[k] > lo[k] * (1 + 0.5 * options.seam_tolerance)) fitted.seam_ratio[k] = lo[k], any = true;
    for (std::size_t i = 0; i < patches.size(); ++i) {
        const ProgressCallback cb = stage(2 * patches.size() + i);
        bool off = false;
        for (std::size_t k = 0; any && k < sides[i].l3.size(); ++k)
            if (sides[i].l3[k] > 0 && fitted.seam_ratio[k] != tied.seam_ratio[k] &&
                sides[i].l2[k] / sides[i].l3[k] > fitted.seam_ratio[k] * (1 + 0.2 * options.seam_tolerance))
                off = true;
        if (!off) {
            if (!cb(1.0)) throw OperationCancelled();
            continue;
        }
        FlattenOptions o = fitted;
        o.initial_uv = out[i].uv;
        out[i] = flatten(patches[i], o, &cb);
    }
    return out;
}

}  // namespace easytoy
