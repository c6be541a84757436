// src/core/pattern/opening_place.cpp — see opening_place.h for the contract.
#include "core/pattern/opening_place.h"
#include "core/pattern/opening_drag.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <set>

#include "core/pattern/piece.h"
#include "core/pattern/seam_cut.h"
#include "core/pattern/sewing_pairs.h"
#include "core/util/errors.h"
#include "core/util/text.h"

namespace easytoy {

namespace {

// One seam as a chain of cut-mesh vertices with its cumulative 3D arc length.
struct SeamChain {
    std::vector<std::uint32_t> vertices;
    std::vector<double> arc;  // arc[i] at vertices[i]; for a closed seam arc.back() == length at the wrap
    bool closed = false;
    double length = 0;
    std::size_t edges() const { return closed ? vertices.size() : (vertices.empty() ? 0 : vertices.size() - 1); }
};

using EdgeKey = std::pair<std::uint32_t, std::uint32_t>;  // cut-mesh vertices, smaller first

// The flat (sewn) length of every seam edge of the cut: the mean over the piece edges on it (its
// two sides), by undirected cut-mesh edge.
std::map<EdgeKey, double> sewn_edge_lengths(const SeamCut& cut, const std::vector<FlatPatch>& flats) {
    std::map<EdgeKey, std::pair<double, int>> sum;
    for (std::size_t p = 0; p < cut.patches.size() && p < flats.size(); ++p) {
        const Patch& patch = cut.patches[p];
        for (std::size_t l = 0; l < patch.boundary_loops.size(); ++l) {
            const auto& loop = patch.boundary_loops[l];
            for (std::size_t k = 0; k < loop.size(); ++k) {
                if (patch.boundary_seam[l][k] < 0) continue;
                const std::uint32_t a = loop[k], b = loop[(k + 1) % loop.size()];
                std::uint32_t u = patch.source_vertex[a], w = patch.source_vertex[b];
                if (u > w) std::swap(u, w);
                auto& e = sum[{u, w}];
                e.first += norm(flats[p].uv[b] - flats[p].uv[a]);
                e.second += 1;
            }
        }
    }
    std::map<EdgeKey, double> out;
    for (const auto& [k, v] : sum) out[k] = v.first / v.second;
    return out;
}

// The seam's chain, measured as sewn (the flat length of its edges; the 3D length where an edge
// is on no piece's border, which a cut seam edge always is).
SeamChain chain_of(const SeamCut& cut, const std::map<EdgeKey, double>& sewn, std::size_t seam, bool closed) {
    SeamChain c;
    c.vertices = cut.seam_vertices[seam];
    c.closed = closed && c.vertices.size() >= 3;
    c.arc.assign(c.vertices.size() + 1, 0.0);
    for (std::size_t i = 0; i < c.edges(); ++i) {
        std::uint32_t u = c.vertices[i], w = c.vertices[(i + 1) % c.vertices.size()];
        const Vec3 a = cut.mesh.position(VertexId(u)), b = cut.mesh.position(VertexId(w));
        if (u > w) std::swap(u, w);
        const auto it = sewn.find({u, w});
        c.arc[i + 1] = c.arc[i] + (it != sewn.end() ? it->second : norm(b - a));
    }
    c.length = c.arc[c.edges()];
    return c;
}

// The seam point at arc length s (wrapped on a closed seam, clamped on an open one).
Vec3 point_at(const SeamCut& cut, const SeamChain& c, double s) {
    if (c.edges() == 0) return c.vertices.empty() ? Vec3{} : cut.mesh.position(VertexId(c.vertices[0]));
    if (c.closed) s = s - c.length * std::floor(s / c.length);
    s = std::clamp(s, 0.0, c.length);
    const std::size_t i = std::min<std::size_t>(
        c.edges() - 1, static_cast<std::size_t>(std::upper_bound(c.arc.begin(), c.arc.begin() + long(c.edges()) + 1, s) -
                                                c.arc.begin()) - 1);
    const double len = c.arc[i + 1] - c.arc[i];
    const double t = len > 0 ? (s - c.arc[i]) / len : 0.0;
    const Vec3 a = cut.mesh.position(VertexId(c.vertices[i]));
    const Vec3 b = cut.mesh.position(VertexId(c.vertices[(i + 1) % c.vertices.size()]));
    return a + t * (b - a);
}

// The seams whose stretches join two different pieces (a dart's legs are in one).
std::set<int> joining_seams(const SeamCut& cut, const std::vector<FlatPatch>& flats) {
    std::set<int> out;
    for (const SewingPair& p : sewing_pairs(cut.patches, flats))
        if (p.patch_a != p.patch_b) out.insert(p.seam);
    return out;
}

// World bounding box of the cut mesh.
struct Box {
    Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
    Vec3 center() const { return 0.5 * (lo + hi); }
    Vec3 half() const { return 0.5 * (hi - lo); }
};
Box world_box(const Mesh& mesh, const Affine& to_world) {
    Box b;
    for (VertexId v : mesh.surface().vertices()) {
        const Vec3 p = to_world.apply(mesh.position(v));
        b.lo = {std::min(b.lo.x, p.x), std::min(b.lo.y, p.y), std::min(b.lo.z, p.z)};
        b.hi = {std::max(b.hi.x, p.x), std::max(b.hi.y, p.y), std::max(b.hi.z, p.z)};
    }
    return b;
}

// How visible a point is from the front view: low on the back (−z), lower still at the bottom.
double visibility(Vec3 world, const Box& box) {
    const Vec3 c = box.center(), h = box.half();
    const double hz = h.z > 0 ? h.z : 1.0, hy = h.y > 0 ? h.y : 1.0;
    return (world.z - c.z) / hz + 0.5 * (world.y - c.y) / hy;
}

// The window of `len` on chain `c` with the lowest mean visibility (sampled at kSamples points),
// tried centred at every seam vertex (on an open seam only where it fits): its centre (arc
// length) and that mean.
struct Window {
    double center = 0, score = std::numeric_limits<double>::infinity();
};
// A window that holds a point where another seam meets this one (a dart's mouth, a crossing
// seam) is taken only when every window does: the gap would be split there, or end at a corner
// of three pieces.
Window least_visible(const SeamCut& cut, const SeamChain& c, double len, const Affine& to_world, const Box& box,
                     const std::vector<double>& junctions) {
    constexpr int kSamples = 16;
    Window best, best_blocked;
    best.center = best_blocked.center = c.closed ? 0.0 : 0.5 * c.length;
    auto blocked = [&](double s) {
        for (double j : junctions)
            for (double shift : {0.0, c.length, -c.length}) {
                if (shift != 0 && !c.closed) continue;
                if (std::abs(j + shift - s) < 0.5 * len + 1.0) return true;  // 1 mm clear of the ends
            }
        return false;
    };
    for (std::size_t i = 0; i < c.vertices.size(); ++i) {
        double s = c.arc[i];
        if (!c.closed) {
            if (s < 0.5 * len - 1e-9 || s > c.length - 0.5 * len + 1e-9) continue;
        }
        double score = 0;
        for (int k = 0; k < kSamples; ++k) {
            const double at = s - 0.5 * len + len * (k + 0.5) / kSamples;
            score += visibility(to_world.apply(point_at(cut, c, at)), box);
        }
        score /= kSamples;
        Window& w = blocked(s) ? best_blocked : best;
        if (score < w.score - 1e-12) w = {s, score};
    }
    return std::isfinite(best.score) ? best : best_blocked;
}

// The arc positions on chain `c` (seam `seam`) of the vertices other seams share with it.
std::vector<double> junctions_on(const SeamCut& cut, const SeamChain& c, std::size_t seam) {
    std::set<std::uint32_t> others;
    for (std::size_t s = 0; s < cut.seam_vertices.size(); ++s)
        if (s != seam) others.insert(cut.seam_vertices[s].begin(), cut.seam_vertices[s].end());
    std::vector<double> out;
    for (std::size_t i = 0; i < c.vertices.size(); ++i)
        if (others.count(c.vertices[i])) out.push_back(c.arc[i]);
    return out;
}

// The part [t0, t1] (fractions of the edge, from its first vertex) of seam edge i that lies in
// the opening [a, b] (arc lengths; on a closed seam also a shifted by ±length).
bool edge_part(const SeamChain& c, std::size_t i, double a, double b, double& t0, double& t1) {
    const double s0 = c.arc[i], s1 = c.arc[i + 1], len = s1 - s0;
    if (!(len > 0)) return false;
    for (double shift : {0.0, c.length, -c.length}) {
        if (shift != 0 && !c.closed) continue;
        const double lo = std::max(s0, a + shift), hi = std::min(s1, b + shift);
        if (hi - lo > 1e-9 * std::max(1.0, c.length)) {
            t0 = (lo - s0) / len;
            t1 = (hi - s0) / len;
            return true;
        }
    }
    return false;
}

struct Covered {
    std::size_t k;   // outline edge outline[k] -> outline[k + 1]
    double t0, t1;   // along it
};

// The covered parts of one piece's outline as polylines (consecutive edges joined).
std::vector<std::vector<Vec2>> polylines(const PatternPiece& piece, std::vector<Covered> parts) {
    std::vector<std::vector<Vec2>> out;
    if (parts.empty()) return out;
    const std::size_t n = piece.outline.size();
    std::sort(parts.begin(), parts.end(), [](const Covered& x, const Covered& y) { return x.k < y.k; });
    auto joins = [&](const Covered& prev, const Covered& cur) {
        return (prev.k + 1) % n == cur.k && prev.t1 > 1 - 1e-9 && cur.t0 < 1e-9;
    };
    // Start at a part that does not continue the one before it (the loop may wrap at index 0).
    std::size_t start = 0;
    for (std::size_t j = 0; j < parts.size(); ++j)
        if (!joins(parts[(j + parts.size() - 1) % parts.size()], parts[j])) {
            start = j;
            break;
        }
    auto at = [&](const Covered& p, double t) {
        const Vec2 a = piece.outline[p.k], b = piece.outline[(p.k + 1) % n];
        return a + t * (b - a);
    };
    for (std::size_t m = 0; m < parts.size(); ++m) {
        const Covered& cur = parts[(start + m) % parts.size()];
        if (m == 0 || !joins(parts[(start + m - 1) % parts.size()], cur)) out.push_back({at(cur, cur.t0)});
        out.back().push_back(at(cur, cur.t1));
    }
    return out;
}

double distance_to(const std::vector<Vec2>& line, Vec2 q) {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i + 1 < line.size(); ++i) {
        const Vec2 a = line[i], d = line[i + 1] - a;
        const double dd = dot(d, d);
        const double t = dd > 0 ? std::clamp(dot(q - a, d) / dd, 0.0, 1.0) : 0.0;
        best = std::min(best, norm(q - (a + t * d)));
    }
    return best;
}

std::string num(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}

std::string mm(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.1f mm", v);
    return buf;
}

}  // namespace

bool is_closed_sewn(const SeamCut& cut) {
    for (const Patch& p : cut.patches)
        for (const auto& loop : p.boundary_seam)
            for (int s : loop)
                if (s < 0) return false;
    return !cut.patches.empty();
}

void check_opening_fields(const std::string& object, const std::vector<Seam>& seams, const SeamOpening& o) {
    const std::string where = "opening: object " + in_quotes(object);
    if (std::none_of(seams.begin(), seams.end(), [&](const Seam& s) { return s.id == o.seam; })) {
        std::string names;
        for (const Seam& s : seams) names += (names.empty() ? "" : ", ") + s.id;
        throw InvalidInput(where + ": field \"seam\": there is no seam " + in_quotes(o.seam) +
                           (names.empty() ? std::string(" (it has no seams)") : " (its seams: " + names + ")"));
    }
    if (!std::isfinite(o.at) || o.at < 0 || o.at > 1)
        throw InvalidInput(where + ": field \"at\" must be a fraction from 0 to 1 along the seam, not " + num(o.at));
    if (!std::isfinite(o.length_mm) || !(o.length_mm > 0))
        throw InvalidInput(where + ": field \"length_mm\" must be a length over 0 mm, not " + num(o.length_mm));
}

PlacedOpening place_opening(const std::string& object, const SeamCut& cut, const std::vector<Seam>& seams,
                            const std::vector<FlatPatch>& flats, std::vector<PatternPiece>& pieces,
                            const SeamOpening& saved, const Affine& to_world) {
    PlacedOpening out;
    out.object = object;
    const Box box = world_box(cut.mesh, to_world);
    out.width_mm = std::max(0.0, box.hi.x - box.lo.x);
    const std::set<int> joining = joining_seams(cut, flats);
    const auto sewn = sewn_edge_lengths(cut, flats);
    // Phase 1: which seam, where and how long.
    int seam = -1;
    if (!saved.seam.empty()) {
        for (std::size_t s = 0; s < seams.size() && s < cut.seam_vertices.size(); ++s)
            if (seams[s].id == saved.seam) seam = int(s);
        if (seam < 0)
            out.warnings.push_back(object + ": the opening's seam " + in_quotes(saved.seam) +
                                   " is gone: the default opening is used");
    }
    if (seam < 0 && !is_closed_sewn(cut)) return out;
    SeamChain chain;
    if (seam >= 0) {
        const std::string where = "opening: object " + in_quotes(object) + ", seam " + in_quotes(saved.seam);
        if (!joining.count(seam))
            throw InvalidInput(where + ": field \"seam\": it joins no two pieces (a dart or a slit); leave the "
                               "opening on a seam between two pieces");
        chain = chain_of(cut, sewn, std::size_t(seam), seams[std::size_t(seam)].closed);
        check_opening_fields(object, seams, saved);
        if (saved.length_mm > chain.length)
            throw InvalidInput(where + ": field \"length_mm\": " + mm(saved.length_mm) + " is longer than the seam (" +
                               mm(chain.length) + ")");
        const double centre = saved.at * chain.length;
        if (!chain.closed && (centre - 0.5 * saved.length_mm < -1e-9 || centre + 0.5 * saved.length_mm > chain.length + 1e-9))
            throw InvalidInput(where + ": field \"at\": an opening of " + mm(saved.length_mm) + " centred at " +
                               num(saved.at) + " runs off the end of the seam (" + mm(chain.length) +
                               ", open): move it inwards or shorten it");
        out.is_default = false;
        out.at = saved.at;
        out.length_mm = saved.length_mm;
    } else {
        // Every seam between two pieces with its default length; those whose opening is long
        // enough to turn the toy through (kMinTurningMm, or the longest seam's when none is)
        // compete, and the least visible window wins (a longer opening on a near tie).
        struct Candidate {
            int seam;
            SeamChain chain;
            double length;
        };
        std::vector<Candidate> all;
        double longest = 0;
        for (int s : joining) {
            if (std::size_t(s) >= cut.seam_vertices.size() || std::size_t(s) >= seams.size()) continue;
            SeamChain c = chain_of(cut, sewn, std::size_t(s), seams[std::size_t(s)].closed);
            if (!(c.length > 0)) continue;
            const double len = std::min(kDefaultOpeningMm, kDefaultOpeningShare * c.length);
            longest = std::max(longest, len);
            all.push_back({s, std::move(c), len});
        }
        if (all.empty()) return out;
        const double enough = std::min(kMinTurningMm, longest);
        constexpr double kTie = 0.05;  // visibility scores closer than this are a tie
        Window best;
        double best_len = 0;
        for (Candidate& c : all) {
            if (c.length < enough - 1e-9) continue;
            const Window w = least_visible(cut, c.chain, c.length, to_world, box, junctions_on(cut, c.chain, std::size_t(c.seam)));
            const bool better = w.score < best.score - kTie || (w.score < best.score + kTie && c.length > best_len + 1e-9);
            if (seam < 0 || better) {
                seam = c.seam, best = w, best_len = c.length;
                chain = c.chain;
            }
        }
        out.length_mm = best_len;
        out.at = best.center / chain.length;
    }
    out.seam = seam;
    out.seam_id = seams[std::size_t(seam)].id;
    out.seam_length_mm = chain.length;
    const double a = out.at * chain.length - 0.5 * out.length_mm, b = a + out.length_mm;
    out.center = point_at(cut, chain, out.at * chain.length);

    // Phase 2: the seam edges inside, by directed cut-mesh edge.
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::pair<double, double>> inside;
    for (std::size_t i = 0; i < chain.edges(); ++i) {
        double t0 = 0, t1 = 0;
        if (edge_part(chain, i, a, b, t0, t1))
            inside[{chain.vertices[i], chain.vertices[(i + 1) % chain.vertices.size()]}] = {t0, t1};
    }
    // Phase 3: on every piece, its outline edges on those seam edges, joined into polylines.
    for (std::size_t p = 0; p < cut.patches.size() && p < pieces.size(); ++p) {
        const Patch& patch = cut.patches[p];
        if (patch.boundary_loops.size() != 1) continue;
        const auto& loop = patch.boundary_loops[0];
        std::vector<Covered> parts;
        for (std::size_t k = 0; k < loop.size(); ++k) {
            if (patch.boundary_seam[0][k] != seam) continue;
            const std::uint32_t u = patch.source_vertex[loop[k]], w = patch.source_vertex[loop[(k + 1) % loop.size()]];
            if (auto it = inside.find({u, w}); it != inside.end()) parts.push_back({k, it->second.first, it->second.second});
            else if (auto jt = inside.find({w, u}); jt != inside.end())
                parts.push_back({k, 1 - jt->second.second, 1 - jt->second.first});
        }
        if (parts.empty()) continue;
        PatternPiece& piece = pieces[p];
        piece.opening = polylines(piece, std::move(parts));
        out.patches.push_back(int(p));
        // No notch inside the opening: it matches nothing there (one at an end stays).
        constexpr double kOnLineMm = 0.05, kEndMm = 0.5;
        std::erase_if(piece.notches, [&](const Notch& n) {
            for (const auto& line : piece.opening)
                if (distance_to(line, n.position) < kOnLineMm && norm(n.position - line.front()) > kEndMm &&
                    norm(n.position - line.back()) > kEndMm)
                    return true;
            return false;
        });
    }
    if (out.length_mm < kMinTurningMm && out.width_mm > kWideToyMm)
        out.warnings.push_back(object + ": the opening on seam " + out.seam_id + " is " + mm(out.length_mm) + ", under " +
                               mm(kMinTurningMm) + ": turning a toy " + mm(out.width_mm) +
                               " wide right side out through it will be hard");
    return out;
}

double seam_fraction_at(const SeamCut& cut, const std::vector<FlatPatch>& flats, const std::vector<PatternPiece>& pieces,
                        int seam, bool closed, int patch, Vec2 q) {
    if (seam < 0 || std::size_t(seam) >= cut.seam_vertices.size() || patch < 0 || std::size_t(patch) >= cut.patches.size() ||
        std::size_t(patch) >= flats.size() || std::size_t(patch) >= pieces.size())
        return -1;
    const SeamChain c = chain_of(cut, sewn_edge_lengths(cut, flats), std::size_t(seam), closed);
    if (!(c.length > 0)) return -1;
    std::map<std::uint32_t, std::size_t> index;  // cut-mesh vertex -> its place on the chain
    for (std::size_t k = 0; k < c.vertices.size(); ++k) index.emplace(c.vertices[k], k);
    const Patch& p = cut.patches[std::size_t(patch)];
    double best = std::numeric_limits<double>::infinity(), at = -1;
    for (const auto& loop : p.boundary_loops)
        for (std::uint32_t v : loop) {
            const auto it = index.find(p.source_vertex[v]);
            if (it == index.end()) continue;
            const double d = norm(pieces[std::size_t(patch)].from_flat(flats[std::size_t(patch)].uv[v]) - q);
            if (d < best) best = d, at = c.arc[it->second] / c.length;
        }
    return at;
}

}  // namespace easytoy
