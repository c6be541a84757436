// src/core/pattern/piece.cpp — see piece.h for the contract.
#include "core/pattern/piece.h"

#include "core/pattern/seam.h"

#include <polyclipping/clipper.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

#include "core/pattern/piece_shape.h"
#include "core/util/errors.h"
#include "core/util/polygon.h"

namespace easytoy {

namespace {

// Clipper works on integers: 1e4 units per mm (0.1 µm) keeps rounding far below the 0.05 mm
// the allowance must be exact to, and ±4.6e14 mm of range is plenty.
constexpr double kClipperScale = 1e4;
// Largest gap between a round join's chords and the true arc, mm.
constexpr double kArcToleranceMm = 0.002;
// How far inside the sewing line a seam label sits, mm.
constexpr double kLabelInsetMm = 8;

ClipperLib::IntPoint to_clipper(Vec2 p) {
    return {static_cast<ClipperLib::cInt>(std::llround(p.x * kClipperScale)),
            static_cast<ClipperLib::cInt>(std::llround(p.y * kClipperScale))};
}
Vec2 from_clipper(ClipperLib::IntPoint p) {
    return {static_cast<double>(p.X) / kClipperScale, static_cast<double>(p.Y) / kClipperScale};
}

std::vector<Vec2> allowance_outline(const std::vector<Vec2>& outline, const std::vector<double>& width,
                                    const std::string& where) {
    const std::size_t n = outline.size();
    ClipperLib::Path polygon;
    for (Vec2 p : outline) polygon.push_back(to_clipper(p));
    ClipperLib::Paths pieces{polygon};
    ClipperLib::ClipperOffset offset(2.0, kArcToleranceMm * kClipperScale);
    const bool uniform = std::all_of(width.begin(), width.end(), [&](double w) { return w == width[0]; });
    if (uniform) {
        if (width[0] > 0) {
            offset.AddPath(polygon, ClipperLib::jtRound, ClipperLib::etClosedPolygon);
            offset.Execute(pieces, width[0] * kClipperScale);
        }
    } else {
        // Runs of equal width, starting where the width changes so that no run wraps.
        std::size_t start = 0;
        while (width[start] == width[(start + n - 1) % n]) ++start;
        for (std::size_t done = 0; done < n;) {
            const std::size_t first = (start + done) % n;
            const double w = width[first];
            ClipperLib::Path run{to_clipper(outline[first])};
            while (done < n && width[(start + done) % n] == w) {
                run.push_back(to_clipper(outline[(start + done + 1) % n]));
                ++done;
            }
            if (w <= 0) continue;
            ClipperLib::ClipperOffset one(2.0, kArcToleranceMm * kClipperScale);
            one.AddPath(run, ClipperLib::jtRound, ClipperLib::etOpenRound);
            ClipperLib::Paths band;
            one.Execute(band, w * kClipperScale);
            pieces.insert(pieces.end(), band.begin(), band.end());
        }
        ClipperLib::Clipper clip;
        clip.AddPaths(pieces, ClipperLib::ptSubject, true);
        ClipperLib::Paths united;
        clip.Execute(ClipperLib::ctUnion, united, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
        pieces = std::move(united);
    }
    // The cutting line is the outer boundary: the ring of largest area (holes are dropped).
    const ClipperLib::Path* best = nullptr;
    double best_area = 0;
    for (const auto& p : pieces) {
        const double a = std::abs(ClipperLib::Area(p));
        if (a > best_area) best_area = a, best = &p;
    }
    if (!best) throw InvalidInput(where + ": the seam allowance could not be built (degenerate outline)");
    std::vector<Vec2> out;
    for (auto p : *best) out.push_back(from_clipper(p));
    if (polygon_area(out) < 0) std::reverse(out.begin(), out.end());
    return out;
}

// A stretch of one piece's boundary along one seam: vertex positions in loop order.
struct Run {
    int piece = 0, seam = -1;
    bool closed = false;                 //!< the whole loop (then the last vertex is not repeated)
    std::vector<std::uint32_t> vertices;  //!< patch vertices, open: n+1 for n edges
    std::vector<std::size_t> loop_pos;   //!< their positions in the piece outline
};

// One side of a seam, as a polyline measured from the seam end shared with the other side.
struct Side {
    int piece = 0;
    std::vector<Vec2> points;
    std::vector<std::uint32_t> sources;
    bool reversed = false;  //!< walks against the outline's CCW order
};

double length(const std::vector<Vec2>& pts) {
    double l = 0;
    for (std::size_t i = 1; i < pts.size(); ++i) l += norm(pts[i] - pts[i - 1]);
    return l;
}

// Point and unit tangent at arc length t along a polyline.
std::pair<Vec2, Vec2> point_at(const std::vector<Vec2>& pts, double t) {
    for (std::size_t i = 1; i < pts.size(); ++i) {
        const Vec2 d = pts[i] - pts[i - 1];
        const double l = norm(d);
        if (l <= 0) continue;
        if (t <= l || i + 1 == pts.size()) {
            const double s = std::clamp(t / l, 0.0, 1.0);
            return {pts[i - 1] + s * d, (1.0 / l) * d};
        }
        t -= l;
    }
    return {pts.empty() ? Vec2{} : pts.front(), Vec2{1, 0}};
}

Vec2 outward(const Side& s, Vec2 tangent) {
    // CCW outline: the outside is on the right of the walking direction.
    const Vec2 right{tangent.y, -tangent.x};
    return s.reversed ? -1.0 * right : right;
}

}  // namespace

std::string default_seam_name(int seam) {
    return seam < 0 ? "" : seam_label(static_cast<std::size_t>(seam));
}

std::string seam_name(const PieceOptions& options, int seam) {
    const auto it = options.seam_names.find(seam);
    return it != options.seam_names.end() ? it->second : default_seam_name(seam);
}

double polygon_area(const std::vector<Vec2>& p) { return signed_area(p); }

double polygon_perimeter(const std::vector<Vec2>& p) {
    double l = 0;
    for (std::size_t i = 0; i < p.size(); ++i) l += norm(p[(i + 1) % p.size()] - p[i]);
    return l;
}

namespace {

std::vector<Run> seam_runs(const PatternPiece& piece, const std::vector<std::uint32_t>& loop, int index) {
    const std::size_t n = loop.size();
    const auto& seam = piece.outline_seam;
    std::vector<Run> runs;
    if (std::all_of(seam.begin(), seam.end(), [&](int s) { return s == seam[0]; })) {
        if (seam[0] < 0) return runs;
        Run r{index, seam[0], true, loop, {}};
        for (std::size_t i = 0; i < n; ++i) r.loop_pos.push_back(i);
        runs.push_back(std::move(r));
        return runs;
    }
    std::size_t start = 0;
    while (seam[start] == seam[(start + n - 1) % n]) ++start;
    for (std::size_t done = 0; done < n;) {
        const std::size_t first = (start + done) % n;
        Run r{index, seam[first], false, {loop[first]}, {first}};
        while (done < n && seam[(start + done) % n] == r.seam) {
            const std::size_t next = (start + done + 1) % n;
            r.vertices.push_back(loop[next]);
            r.loop_pos.push_back(next);
            ++done;
        }
        if (r.seam >= 0) runs.push_back(std::move(r));
    }
    return runs;
}

Side make_side(const Run& r, const std::vector<PatternPiece>& pieces, const std::vector<Patch>& patches,
               std::size_t from, std::size_t to, bool reversed) {
    // Positions from..to (inclusive) of the run's vertices, walking backwards if reversed.
    Side s{r.piece, {}, {}, reversed};
    const auto& outline = pieces[static_cast<std::size_t>(r.piece)].outline;
    const auto& src = patches[static_cast<std::size_t>(r.piece)].source_vertex;
    const std::size_t m = r.vertices.size();
    for (std::size_t k = from;; k = reversed ? (k + m - 1) % m : (k + 1) % m) {
        s.points.push_back(outline[r.loop_pos[k]]);
        s.sources.push_back(src[r.vertices[k]]);
        if (k == to && s.points.size() > 1) break;
    }
    return s;
}

// The two sides of a seam from two runs, aligned at a common end; nullopt if they share none.
std::optional<std::pair<Side, Side>> align(const Run& a, const Run& b, const std::vector<PatternPiece>& pieces,
                                           const std::vector<Patch>& patches) {
    auto src = [&](const Run& r, std::size_t k) {
        return patches[static_cast<std::size_t>(r.piece)].source_vertex[r.vertices[k]];
    };
    const std::size_t na = a.vertices.size(), nb = b.vertices.size();
    if (a.closed != b.closed) {
        // A seam loop against a loop cut open at one point (a cylinder's side against its cap):
        // the open run's two ends are the same seam vertex; start the loop there.
        const Run& c = a.closed ? a : b;
        const Run& o = a.closed ? b : a;
        const std::size_t nc = c.vertices.size(), no = o.vertices.size();
        if (no < 3 || src(o, 0) != src(o, no - 1)) return std::nullopt;
        std::size_t ic = 0;
        while (ic < nc && src(c, ic) != src(o, 0)) ++ic;
        if (ic == nc) return std::nullopt;
        const bool rev = src(c, (ic + 1) % nc) != src(o, 1);
        Side sc = make_side(c, pieces, patches, ic, ic, rev), so = make_side(o, pieces, patches, 0, no - 1, false);
        return a.closed ? std::pair{std::move(sc), std::move(so)} : std::pair{std::move(so), std::move(sc)};
    }
    if (a.closed) {
        std::optional<std::uint32_t> common;
        for (std::size_t i = 0; i < na; ++i)
            for (std::size_t j = 0; j < nb; ++j)
                if (src(a, i) == src(b, j) && (!common || src(a, i) < *common)) common = src(a, i);
        if (!common) return std::nullopt;
        std::size_t ia = 0, ib = 0;
        while (src(a, ia) != *common) ++ia;
        while (src(b, ib) != *common) ++ib;
        // Same walking direction if the next vertex agrees, else b walks backwards.
        const bool rev = src(b, (ib + 1) % nb) != src(a, (ia + 1) % na);
        return std::pair{make_side(a, pieces, patches, ia, ia, false), make_side(b, pieces, patches, ib, ib, rev)};
    }
    const auto a0 = src(a, 0), an = src(a, na - 1), b0 = src(b, 0), bn = src(b, nb - 1);
    auto side = [&](const Run& r, bool rev) {
        const std::size_t m = r.vertices.size();
        return rev ? make_side(r, pieces, patches, m - 1, 0, true) : make_side(r, pieces, patches, 0, m - 1, false);
    };
    if (a0 == b0) return std::pair{side(a, false), side(b, false)};
    if (a0 == bn) return std::pair{side(a, false), side(b, true)};
    if (an == b0) return std::pair{side(a, true), side(b, false)};
    if (an == bn) return std::pair{side(a, true), side(b, true)};
    return std::nullopt;
}

// A dart or slit: one open run whose two halves fold back at the tip (equal sources around it).
std::optional<std::pair<Side, Side>> fold(const Run& r, const std::vector<PatternPiece>& pieces,
                                          const std::vector<Patch>& patches) {
    if (r.closed || r.vertices.size() < 3) return std::nullopt;
    const auto& src = patches[static_cast<std::size_t>(r.piece)].source_vertex;
    for (std::size_t k = 1; k + 1 < r.vertices.size(); ++k)
        if (src[r.vertices[k - 1]] == src[r.vertices[k + 1]])
            return std::pair{make_side(r, pieces, patches, k, 0, true),
                             make_side(r, pieces, patches, k, r.vertices.size() - 1, false)};
    return std::nullopt;
}

void add_notches(std::vector<PatternPiece>& pieces, const Side& a, const Side& b, int seam,
                 const std::string& name, double spacing) {
    const double la = length(a.points), lb = length(b.points), l = (la + lb) / 2;
    std::vector<double> ts;
    if (spacing > 0)
        for (double t = spacing; t <= std::min(la, lb) - spacing / 2; t += spacing) ts.push_back(t);
    // The midpoint notch, unless a spaced one is already within a quarter spacing of it.
    if (std::none_of(ts.begin(), ts.end(), [&](double t) { return std::abs(t - l / 2) < spacing / 4; }))
        ts.push_back(l / 2);
    std::sort(ts.begin(), ts.end());
    int k = 1;
    for (double t : ts) {
        const std::string label = name + std::to_string(k++);
        for (const Side* s : {&a, &b}) {
            const auto [p, tangent] = point_at(s->points, t);
            pieces[static_cast<std::size_t>(s->piece)].notches.push_back({p, outward(*s, tangent), label, seam, t});
        }
    }
}

}  // namespace

std::vector<PatternPiece> build_pieces(const std::vector<Patch>& patches, const std::vector<FlatPatch>& flats,
                                       const PieceOptions& options) {
    if (flats.size() != patches.size())
        throw InvalidInput("build_pieces: " + std::to_string(patches.size()) + " patches but " +
                           std::to_string(flats.size()) + " flat patches");
    if (options.allowance_mm < 0 || !std::isfinite(options.allowance_mm))
        throw InvalidInput("build_pieces: seam allowance " + std::to_string(options.allowance_mm) + " mm is negative");
    std::vector<PatternPiece> pieces(patches.size());
    std::vector<std::vector<std::uint32_t>> loops(patches.size());
    for (std::size_t i = 0; i < patches.size(); ++i) {
        const Patch& patch = patches[i];
        const FlatPatch& flat = flats[i];
        const std::string where = "patch " + std::to_string(patch.index);
        if (flat.uv.size() != patch.positions.size())
            throw InvalidInput(where + ": " + std::to_string(flat.uv.size()) + " flat vertices for " +
                               std::to_string(patch.positions.size()) + " vertices");
        if (patch.source_vertex.size() != patch.positions.size())
            throw InvalidInput(where + ": source_vertex has " + std::to_string(patch.source_vertex.size()) +
                               " entries for " + std::to_string(patch.positions.size()) + " vertices");
        if (patch.boundary_loops.size() != 1)
            throw TopologyError(where + " has " + std::to_string(patch.boundary_loops.size()) +
                                " boundary loops; a pattern piece needs exactly one (cut a seam to make it a disk)");
        const auto& loop = patch.boundary_loops[0];
        if (loop.size() < 3) throw TopologyError(where + ": boundary loop of " + std::to_string(loop.size()) + " vertices");
        if (patch.boundary_seam.size() != 1 || patch.boundary_seam[0].size() != loop.size())
            throw InvalidInput(where + ": boundary_seam does not match its boundary loop");
        for (auto v : loop)
            if (v >= patch.positions.size()) throw InvalidInput(where + ": boundary vertex " + std::to_string(v) + " out of range");

        PatternPiece& piece = pieces[i];
        piece.patch = patch.index;
        const auto name = options.piece_names.find(patch.index);
        piece.name = name != options.piece_names.end() ? name->second : "Piece " + std::to_string(patch.index + 1);
        if (const auto c = options.colors.find(patch.index); c != options.colors.end()) piece.color = c->second;
        for (auto v : loop) piece.outline.push_back(flat.uv[v]);
        piece.flipped = polygon_area(piece.outline) < 0;
        std::vector<Vec2> uv = flat.uv;
        if (piece.flipped) {
            for (Vec2& p : uv) p.x = -p.x;
            for (Vec2& p : piece.outline) p.x = -p.x;
        }
        // Turned so that the grain line points along +y (the rotation keeps every length).
        const GrainLine grain = grain_line(patch, uv, piece.outline, options.up);
        const Vec2 along = grain.to - grain.from;
        piece.turn_rad = norm(along) > 0 ? std::atan2(along.x, along.y) : 0.0;
        const double cs = std::cos(piece.turn_rad), sn = std::sin(piece.turn_rad);
        auto turn = [&](Vec2 q) { return Vec2{cs * q.x - sn * q.y, sn * q.x + cs * q.y}; };
        for (Vec2& q : piece.outline) q = turn(q);
        piece.grain = {turn(grain.from), turn(grain.to)};
        piece.area_mm2 = polygon_area(piece.outline);
        if (!(piece.area_mm2 > 0)) throw TopologyError(where + ": its flat outline has no area");
        piece.outline_seam = patch.boundary_seam[0];

        const double base = [&] {
            const auto it = options.piece_allowance_mm.find(patch.index);
            return it != options.piece_allowance_mm.end() ? it->second : options.allowance_mm;
        }();
        for (int s : piece.outline_seam) {
            const auto it = options.seam_allowance_mm.find(s);
            const double w = it != options.seam_allowance_mm.end() ? it->second : base;
            if (w < 0 || !std::isfinite(w))
                throw InvalidInput(where + ": seam allowance " + std::to_string(w) + " mm on seam " + std::to_string(s));
            piece.edge_allowance_mm.push_back(w);
        }
        piece.allowance = allowance_outline(piece.outline, piece.edge_allowance_mm, where);
        loops[i] = loop;
    }

    // Seams: runs per seam, paired into sides; notches and labels.
    std::map<int, std::vector<Run>> by_seam;
    for (std::size_t i = 0; i < pieces.size(); ++i)
        for (Run& r : seam_runs(pieces[i], loops[i], static_cast<int>(i))) by_seam[r.seam].push_back(std::move(r));
    for (auto& [seam, runs] : by_seam) {
        const std::string name = seam_name(options, seam);
        for (const Run& r : runs) {
            PatternPiece& piece = pieces[static_cast<std::size_t>(r.piece)];
            std::vector<Vec2> pts;
            for (auto k : r.loop_pos) pts.push_back(piece.outline[k]);
            if (r.closed) pts.push_back(pts.front());
            const auto [p, tangent] = point_at(pts, length(pts) / 2);
            piece.seam_labels.push_back({p + kLabelInsetMm * Vec2{-tangent.y, tangent.x}, tangent, name, seam});
        }
        std::vector<bool> used(runs.size(), false);
        for (std::size_t i = 0; i < runs.size(); ++i) {
            if (used[i]) continue;
            for (std::size_t j = i + 1; j < runs.size() && !used[i]; ++j) {
                if (used[j]) continue;
                if (auto sides = align(runs[i], runs[j], pieces, patches)) {
                    add_notches(pieces, sides->first, sides->second, seam, name, options.notch_spacing_mm);
                    used[i] = used[j] = true;
                }
            }
            if (!used[i])
                if (auto sides = fold(runs[i], pieces, patches)) {
                    add_notches(pieces, sides->first, sides->second, seam, name, options.notch_spacing_mm);
                    used[i] = true;
                }
        }
    }

    if (options.detect_duplicates) mark_duplicates(pieces);
    return pieces;
}

Vec2 PatternPiece::from_flat(Vec2 uv) const {
    if (flipped) uv.x = -uv.x;
    const double cs = std::cos(turn_rad), sn = std::sin(turn_rad);
    return {cs * uv.x - sn * uv.y, sn * uv.x + cs * uv.y};
}

std::vector<SeamSides> seam_sides(const std::vector<Patch>& patches, const std::vector<FlatPatch>& flats) {
    PieceOptions options;
    options.allowance_mm = 0;
    options.detect_duplicates = false;
    const auto pieces = build_pieces(patches, flats, options);
    std::vector<SeamSides> out;
    std::map<int, std::vector<Run>> by_seam;
    for (std::size_t i = 0; i < pieces.size(); ++i)
        for (Run& r : seam_runs(pieces[i], patches[i].boundary_loops[0], static_cast<int>(i)))
            by_seam[r.seam].push_back(std::move(r));
    for (auto& [seam, runs] : by_seam) {
        SeamSides s{seam, {}};
        auto add = [&](const Run& r, const std::vector<std::uint32_t>& verts) {
            const Patch& patch = patches[static_cast<std::size_t>(r.piece)];
            double flat = 0, space = 0;
            for (std::size_t k = 1; k < verts.size(); ++k) {
                flat += norm(flats[static_cast<std::size_t>(r.piece)].uv[verts[k]] -
                             flats[static_cast<std::size_t>(r.piece)].uv[verts[k - 1]]);
                space += norm(patch.positions[verts[k]] - patch.positions[verts[k - 1]]);
            }
            s.sides.push_back({patch.index, flat, space});
        };
        for (const Run& r : runs) {
            std::vector<std::uint32_t> verts = r.vertices;
            if (r.closed) verts.push_back(verts.front());
            const auto folded = fold(r, pieces, patches);
            if (runs.size() == 1 && folded) {
                const std::size_t half = folded->first.points.size();
                add(r, {verts.begin(), verts.begin() + static_cast<std::ptrdiff_t>(half)});
                add(r, {verts.begin() + static_cast<std::ptrdiff_t>(half - 1), verts.end()});
            } else {
                add(r, verts);
            }
        }
        out.push_back(std::move(s));
    }
    return out;
}

}  // namespace easytoy
