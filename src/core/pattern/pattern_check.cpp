#include "core/pattern/pattern_check.h"

#include <algorithm>
#include <clipper.hpp>
#include <cmath>
#include <cstdio>
#include <map>
#include <utility>

#include "core/pattern/layout_check.h"
#include "core/pattern/seam_cut.h"
#include "core/pattern/sewing_pairs.h"
#include "core/util/errors.h"

namespace easytoy {
namespace {

std::string piece_name(const std::string& object, std::size_t patch) {
    return (object.empty() ? std::string("piece") : object) + " " + std::to_string(patch + 1);
}

double triangle_area(const Patch& p, const std::array<std::uint32_t, 3>& t) {
    return 0.5 * norm(cross(p.positions[t[1]] - p.positions[t[0]], p.positions[t[2]] - p.positions[t[0]]));
}

Vec3 centroid(const Patch& p, const std::array<std::uint32_t, 3>& t) {
    return (1.0 / 3) * (p.positions[t[0]] + p.positions[t[1]] + p.positions[t[2]]);
}

std::string percent(double fraction) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.1f %%", 100 * fraction);
    return buf;
}

std::string place(const PlaceText& where, Vec3 p) { return where ? where(p) : location(p); }

// "3 flipped triangles, the first around x=…" / "1 flipped triangle around x=…".
std::string counted(std::size_t n, const char* what, Vec3 first, const PlaceText& where) {
    return std::to_string(n) + " " + what + (n == 1 ? " " : "s, the first ") + place(where, first);
}

}  // namespace

std::string StageCheck::message() const {
    if (ok()) return {};
    std::string s = stage + ": ";
    for (std::size_t i = 0; i < problems.size(); ++i) s += (i ? "; " : "") + problems[i];
    return s;
}

StageCheck check_patches(const std::vector<Patch>& patches, const PatternLimits& limits, const std::string& object,
                         const PlaceText& where) {
    StageCheck r{"cut", {}};
    std::vector<double> area(patches.size(), 0);
    double total = 0;
    for (std::size_t i = 0; i < patches.size(); ++i) {
        for (const auto& t : patches[i].triangles) area[i] += triangle_area(patches[i], t);
        total += area[i];
    }
    for (std::size_t i = 0; i < patches.size(); ++i) {
        const Patch& p = patches[i];
        if (p.triangles.empty()) {
            r.problems.push_back(piece_name(object, i) + " has no triangles");
            continue;
        }
        const DiskCheck d = disk_check(p);
        if (!d.is_disk)
            r.problems.push_back(!d.message.empty() ? d.message
                                                    : piece_name(object, i) + " is not a disk (" +
                                                          std::to_string(d.boundary_loops) + " borders)");
        if (area[i] < limits.min_piece_mm2 || area[i] < limits.min_piece_fraction * total) {
            char buf[96];
            std::snprintf(buf, sizeof buf, " is a sliver: %.1f mm² (%.2f %% of the object)", area[i],
                          total > 0 ? 100 * area[i] / total : 0.0);
            r.problems.push_back(piece_name(object, i) + " " + place(where, centroid(p, p.triangles.front())) + buf);
        }
    }
    return r;
}

StageCheck check_flats(const std::vector<Patch>& patches, const std::vector<FlatPatch>& flats,
                       const PatternLimits& limits, const std::string& object, const PlaceText& where) {
    if (patches.size() != flats.size())
        throw InvalidInput("check_flats: " + std::to_string(flats.size()) + " flat pieces for " +
                           std::to_string(patches.size()) + " patches");
    StageCheck r{"flatten", {}};
    for (std::size_t i = 0; i < patches.size(); ++i) {
        const Patch& p = patches[i];
        const std::vector<Vec2>& uv = flats[i].uv;
        if (uv.size() != p.positions.size()) {
            r.problems.push_back(piece_name(object, i) + " has " + std::to_string(uv.size()) + " flat points for " +
                                 std::to_string(p.positions.size()) + " vertices");
            continue;
        }
        std::size_t flipped = 0, degenerate = 0;
        Vec3 first_flipped, first_degenerate;
        std::map<std::pair<std::uint32_t, std::uint32_t>, char> seen;
        double worst = 0;
        Vec3 worst_at;
        for (const auto& t : p.triangles) {
            const double flat = 0.5 * cross(uv[t[1]] - uv[t[0]], uv[t[2]] - uv[t[0]]);
            const double space = triangle_area(p, t);
            if (!(flat > 0)) {
                if (flipped++ == 0) first_flipped = centroid(p, t);
            } else if (!(flat > limits.min_flat_area_ratio * space)) {
                if (degenerate++ == 0) first_degenerate = centroid(p, t);
            }
            for (int k = 0; k < 3; ++k) {
                std::uint32_t a = t[k], b = t[(k + 1) % 3];
                if (a > b) std::swap(a, b);
                if (!seen.emplace(std::pair{a, b}, 1).second) continue;
                const double l3 = norm(p.positions[a] - p.positions[b]), l2 = norm(uv[a] - uv[b]);
                const double s = l3 > 0 ? std::abs(l2 - l3) / l3 : (l2 > 0 ? INFINITY : 0.0);
                if (s > worst) worst = s, worst_at = 0.5 * (p.positions[a] + p.positions[b]);
            }
        }
        if (flipped) r.problems.push_back(piece_name(object, i) + ": " + counted(flipped, "flipped flat triangle", first_flipped, where));
        if (degenerate)
            r.problems.push_back(piece_name(object, i) + ": " + counted(degenerate, "degenerate flat triangle", first_degenerate, where));
        if (worst > limits.max_edge_strain)
            r.problems.push_back(piece_name(object, i) + ": an edge " + place(where, worst_at) + " is " + percent(worst) +
                                 " off its length on the model (at most " + percent(limits.max_edge_strain) + ")");
        if (const LayoutCheck layout = check_layout(p, uv); flipped == 0 && layout.boundary_crossings > 0)
            r.problems.push_back(piece_name(object, i) + ": its outline crosses itself " + place(where, layout.first_crossing));
    }
    return r;
}

StageCheck check_pairs(const std::vector<Patch>& patches, const std::vector<FlatPatch>& flats,
                       const PatternLimits& limits, const std::string& object,
                       const std::map<int, std::string>& seam_names) {
    StageCheck r{"pairs", {}};
    for (const SewingPair& s : sewing_pairs(patches, flats)) {
        if (!(s.difference_pct() > limits.max_pair_pct)) continue;
        const auto named = seam_names.find(s.seam);
        const std::string seam = named != seam_names.end() ? named->second : default_seam_name(s.seam);
        char buf[240];
        std::snprintf(buf, sizeof buf, "seam %s between %s and %s: sides %.1f and %.1f mm, %.2f %% apart (at most %.2f %%)",
                      seam.c_str(), piece_name(object, static_cast<std::size_t>(s.patch_a)).c_str(),
                      piece_name(object, static_cast<std::size_t>(s.patch_b)).c_str(), s.flat_a_mm, s.flat_b_mm,
                      s.difference_pct(), limits.max_pair_pct);
        r.problems.push_back(buf);
    }
    return r;
}

StageCheck check_sheets(const std::vector<PatternPiece>& pieces, const Layout& layout) {
    StageCheck r{"layout", {}};
    constexpr double kScale = 1000;  // µm: Clipper works on integers
    std::vector<int> placed(pieces.size(), 0);
    std::vector<ClipperLib::Path> paths(layout.placements.size());
    for (std::size_t k = 0; k < layout.placements.size(); ++k) {
        const Placement& pl = layout.placements[k];
        if (pl.piece < 0 || static_cast<std::size_t>(pl.piece) >= pieces.size()) {
            r.problems.push_back("placement " + std::to_string(k + 1) + " is of no piece");
            continue;
        }
        ++placed[static_cast<std::size_t>(pl.piece)];
        const PatternPiece& piece = pieces[static_cast<std::size_t>(pl.piece)];
        double lo = INFINITY, hi = -INFINITY;
        for (Vec2 q : piece.allowance) {
            const Vec2 s = pl.apply(q);
            lo = std::min(lo, s.x), hi = std::max(hi, s.x);
            paths[k].push_back({static_cast<ClipperLib::cInt>(std::llround(s.x * kScale)),
                                static_cast<ClipperLib::cInt>(std::llround(s.y * kScale))});
        }
        if (lo < -1e-6 || hi > layout.width_mm + 1e-6) {
            char buf[160];
            std::snprintf(buf, sizeof buf, "%s on sheet %d runs from x=%.1f to %.1f mm, outside the %.0f mm width",
                          piece.name.c_str(), pl.sheet + 1, lo, hi, layout.width_mm);
            r.problems.push_back(buf);
        }
    }
    for (std::size_t i = 0; i < pieces.size(); ++i)
        if (pieces[i].duplicate_of < 0 && placed[i] != 1)
            r.problems.push_back(pieces[i].name + " is placed " + std::to_string(placed[i]) + " times");
    for (std::size_t a = 0; a < paths.size(); ++a)
        for (std::size_t b = a + 1; b < paths.size(); ++b) {
            if (layout.placements[a].sheet != layout.placements[b].sheet || paths[a].empty() || paths[b].empty())
                continue;
            ClipperLib::Clipper c;
            c.AddPath(paths[a], ClipperLib::ptSubject, true);
            c.AddPath(paths[b], ClipperLib::ptClip, true);
            ClipperLib::Paths common;
            c.Execute(ClipperLib::ctIntersection, common, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
            double overlap = 0;
            for (const auto& q : common) overlap += std::abs(ClipperLib::Area(q)) / (kScale * kScale);
            if (overlap > 0.01) {  // mm²: more than rounding
                char buf[200];
                std::snprintf(buf, sizeof buf, "%s and %s overlap by %.1f mm² on sheet %d",
                              pieces[static_cast<std::size_t>(layout.placements[a].piece)].name.c_str(),
                              pieces[static_cast<std::size_t>(layout.placements[b].piece)].name.c_str(), overlap,
                              layout.placements[a].sheet + 1);
                r.problems.push_back(buf);
            }
        }
    return r;
}

}  // namespace easytoy
