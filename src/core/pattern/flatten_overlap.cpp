// src/core/pattern/flatten_overlap.cpp — see flatten_overlap.h.
//
// Why retract along the vertex's own inward normal rather than push it to the nearest boundary:
// where two parts of a piece lie on each other, the nearest boundary of the part a vertex is
// under is as often the wrong one (the far side, across which the parts would overlap even more)
// as the right one. Each part pulling back from under the other is right in both cases: the
// parts separate, and ARAP spreads the bend over the piece.
#include "core/pattern/flatten_overlap.h"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <cmath>
#include <string>

#include "core/pattern/arap_rest.h"
#include "core/util/errors.h"

namespace easytoy {

namespace {

using SpMat = Eigen::SparseMatrix<double>;

// A uniform grid over the layout's bounding box, holding indices by their (padded) boxes.
struct Grid {
    Vec2 lo{};
    double cell = 1;
    int nx = 1, ny = 1;
    std::vector<std::vector<std::uint32_t>> cells;
    std::vector<std::uint32_t> stamp;
    std::uint32_t visit = 0;

    void init(const std::vector<Vec2>& uv, double cell_size, std::size_t items, std::size_t max_cells) {
        Vec2 hi = uv.front();
        lo = uv.front();
        for (Vec2 p : uv) {
            lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)};
            hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
        }
        const double w = hi.x - lo.x, h = hi.y - lo.y;
        cell = std::max({cell_size, std::sqrt(w * h / static_cast<double>(std::max<std::size_t>(max_cells, 1))), 1e-9});
        nx = std::max(1, static_cast<int>(w / cell) + 1);
        ny = std::max(1, static_cast<int>(h / cell) + 1);
        cells.assign(static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny), {});
        stamp.assign(items, 0);
        visit = 0;
    }
    int cx(double x) const { return std::clamp(static_cast<int>((x - lo.x) / cell), 0, nx - 1); }
    int cy(double y) const { return std::clamp(static_cast<int>((y - lo.y) / cell), 0, ny - 1); }
    void insert(std::uint32_t item, Vec2 a, Vec2 b, double pad) {
        for (int j = cy(std::min(a.y, b.y) - pad); j <= cy(std::max(a.y, b.y) + pad); ++j)
            for (int i = cx(std::min(a.x, b.x) - pad); i <= cx(std::max(a.x, b.x) + pad); ++i)
                cells[static_cast<std::size_t>(j) * nx + i].push_back(item);
    }
    // Calls f(item) once for every item in the cells of the box [a, b].
    template <class F>
    void query(Vec2 a, Vec2 b, F&& f) {
        ++visit;
        for (int j = cy(std::min(a.y, b.y)); j <= cy(std::max(a.y, b.y)); ++j)
            for (int i = cx(std::min(a.x, b.x)); i <= cx(std::max(a.x, b.x)); ++i)
                for (std::uint32_t item : cells[static_cast<std::size_t>(j) * nx + i]) {
                    if (stamp[item] == visit) continue;
                    stamp[item] = visit;
                    f(item);
                }
    }
};

double orient(Vec2 a, Vec2 b, Vec2 c) { return cross(b - a, c - a); }

bool segments_cross(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
    const double o1 = orient(a, b, c), o2 = orient(a, b, d), o3 = orient(c, d, a), o4 = orient(c, d, b);
    return ((o1 > 0) != (o2 > 0)) && ((o3 > 0) != (o4 > 0));
}

// What is wrong with the outline now, per boundary loop position.
struct Contacts {
    std::vector<Vec2> push;        // per loop position: the displacement wanted
    std::vector<char> pushed;      // per loop position
    std::size_t inside = 0, crossings = 0, near = 0;
    bool overlap() const { return inside > 0 || crossings > 0; }
};

class Detector {
public:
    Detector(std::span<const std::uint32_t> loop, const std::vector<std::array<std::uint32_t, 3>>* triangles,
             const std::vector<Vec3>* positions, double margin)
        : loop_(loop), tris_(triangles), margin_(margin) {
        const std::size_t b = loop.size();
        arc_.assign(b + 1, 0.0);
        if (positions)
            for (std::size_t k = 0; k < b; ++k)
                arc_[k + 1] = arc_[k] + norm((*positions)[loop[(k + 1) % b]] - (*positions)[loop[k]]);
    }

    // Fills the contacts of layout uv. The arc lengths along the loop come from 3D when given
    // (intrinsic: a fold does not make two parts "adjacent"), else from the layout itself.
    Contacts detect(const std::vector<Vec2>& uv) {
        const std::size_t b = loop_.size();
        if (arc_.back() <= 0)
            for (std::size_t k = 0; k < b; ++k) arc_[k + 1] = arc_[k] + norm(uv[loop_[(k + 1) % b]] - uv[loop_[k]]);
        double seg2 = 0;
        for (std::size_t k = 0; k < b; ++k) seg2 += norm(uv[loop_[(k + 1) % b]] - uv[loop_[k]]);
        seg2 /= static_cast<double>(b);
        const double adjacent = std::max(8 * margin_, 3 * arc_.back() / static_cast<double>(b));
        Contacts c;
        c.push.assign(b, Vec2{});
        c.pushed.assign(b, 0);
        seg_.init(uv, std::max(seg2, 2 * margin_), b, 4 * b);
        for (std::uint32_t k = 0; k < b; ++k) seg_.insert(k, uv[loop_[k]], uv[loop_[(k + 1) % b]], margin_);
        auto far_apart = [&](std::size_t i, std::size_t k) {  // loop position i, segment k
            const double total = arc_.back();
            auto gap = [&](double s, double t) {
                const double d = std::abs(s - t);
                return std::min(d, total - d);
            };
            return std::min(gap(arc_[i], arc_[k]), gap(arc_[i], arc_[(k + 1) % b])) > adjacent;
        };
        auto outward = [&](std::size_t i) {
            const Vec2 p = uv[loop_[(i + b - 1) % b]], q = uv[loop_[i]], r = uv[loop_[(i + 1) % b]];
            auto right = [](Vec2 d) {
                const double n = norm(d);
                return n > 0 ? Vec2{d.y / n, -d.x / n} : Vec2{};
            };
            const Vec2 s = right(q - p) + right(r - q);
            const double n = norm(s);
            return n > 0 ? (1.0 / n) * s : right(r - p);
        };
        // (c) Crossings of two segments, through the segment grid.
        for (std::uint32_t k = 0; k < b; ++k) {
            const std::size_t k1 = (k + 1) % b;
            const Vec2 a = uv[loop_[k]], d = uv[loop_[k1]];
            seg_.query(a, d, [&](std::uint32_t j) {
                const std::size_t j1 = (j + 1) % b;
                if (j <= k || j == k1 || j1 == k) return;
                const Vec2 p = uv[loop_[j]], q = uv[loop_[j1]];
                if (!segments_cross(a, d, p, q)) return;
                ++c.crossings;
                // Each end lying on the inner (left) side of the other segment goes out past it.
                auto out = [&](std::size_t end, Vec2 s0, Vec2 s1) {
                    const Vec2 e = s1 - s0;
                    const double l = norm(e);
                    if (!(l > 0)) return;
                    const Vec2 n{e.y / l, -e.x / l};  // right = outside
                    const double depth = -dot(uv[loop_[end]] - s0, n);
                    if (depth < 0) return;
                    c.push[end] = c.push[end] + std::min(depth + margin_, 0.25 * seg2) * n;
                    c.pushed[end] = std::max<char>(c.pushed[end], 1);
                };
                out(j, a, d), out(j1, a, d), out(k, p, q), out(k1, p, q);
            });
        }
        // (b) Vertices inside the piece: the point just outside the vertex lies in a triangle.
        // Only when the outline crosses itself: otherwise the fold-free piece is embedded.
        if (tris_ && c.crossings > 0) {
            const auto& tris = *tris_;
            tri_.init(uv, seg2, tris.size(), 4 * tris.size());
            for (std::uint32_t f = 0; f < tris.size(); ++f) {
                const auto& t = tris[f];
                const Vec2 a = uv[t[0]], bb = uv[t[1]], d = uv[t[2]];
                tri_.insert(f, {std::min({a.x, bb.x, d.x}), std::min({a.y, bb.y, d.y})},
                            {std::max({a.x, bb.x, d.x}), std::max({a.y, bb.y, d.y})}, 0);
            }
            for (std::size_t i = 0; i < b; ++i) {
                const std::uint32_t v = loop_[i];
                const Vec2 n = outward(i);
                const double l = std::min(norm(uv[loop_[(i + 1) % b]] - uv[v]), norm(uv[loop_[(i + b - 1) % b]] - uv[v]));
                const Vec2 q = uv[v] + (1e-3 * l) * n;
                bool in = false;
                tri_.query(q, q, [&](std::uint32_t f) {
                    const auto& t = tris[f];
                    if (in || t[0] == v || t[1] == v || t[2] == v) return;
                    const double o0 = orient(uv[t[0]], uv[t[1]], q), o1 = orient(uv[t[1]], uv[t[2]], q),
                                 o2 = orient(uv[t[2]], uv[t[0]], q);
                    in = o0 > 0 && o1 > 0 && o2 > 0;
                });
                if (!in) continue;
                ++c.inside;
                c.pushed[i] = 2;  // inside: only the retraction moves it
                c.push[i] = c.push[i] - (0.25 * seg2) * n;  // retract into its own part
            }
        }
        // (a) Near contacts, through the segment grid.
        for (std::size_t i = 0; i < b; ++i) {
            const Vec2 p = uv[loop_[i]];
            seg_.query(p - Vec2{margin_, margin_}, p + Vec2{margin_, margin_}, [&](std::uint32_t k) {
                if (c.pushed[i] == 2 || k == i || (k + 1) % b == i || !far_apart(i, k)) return;
                const Vec2 a = uv[loop_[k]], d = uv[loop_[(k + 1) % b]];
                const Vec2 e = d - a;
                const double ee = dot(e, e);
                const double t = ee > 0 ? std::clamp(dot(p - a, e) / ee, 0.0, 1.0) : 0.0;
                const Vec2 foot = a + t * e;
                const double dist = norm(p - foot);
                if (!(dist < margin_)) return;
                // Away from the segment: from its foot; out past it (its right side) when the vertex
                // is on its inner side or on it.
                const bool under = t > 0 && t < 1 && cross(e, p - a) >= 0;
                const Vec2 away = !under && dist > 1e-12 ? (1.0 / dist) * (p - foot)
                                                         : (ee > 0 ? (1.0 / std::sqrt(ee)) * Vec2{e.y, -e.x} : Vec2{1, 0});
                const double gap = 0.5 * (under ? margin_ + dist : margin_ - dist);
                ++c.near;
                c.push[i] = c.push[i] + gap * away;
                c.pushed[i] = std::max<char>(c.pushed[i], 1);
                c.push[k] = c.push[k] - ((1 - t) * gap) * away;
                c.push[(k + 1) % b] = c.push[(k + 1) % b] - (t * gap) * away;
                c.pushed[k] = std::max<char>(c.pushed[k], 1);
                c.pushed[(k + 1) % b] = std::max<char>(c.pushed[(k + 1) % b], 1);
            });
        }
        return c;
    }

private:
    std::span<const std::uint32_t> loop_;
    const std::vector<std::array<std::uint32_t, 3>>* tris_;
    double margin_;
    std::vector<double> arc_;
    Grid seg_, tri_;
};

bool fold_free(const Patch& p, const std::vector<Vec2>& uv) {
    for (const auto& t : p.triangles)
        if (!(cross(uv[t[1]] - uv[t[0]], uv[t[2]] - uv[t[0]]) > 0)) return false;
    return true;
}

}  // namespace

bool outline_overlaps(std::span<const std::uint32_t> loop, const std::vector<Vec2>& uv) {
    if (loop.size() < 3) return false;
    Detector d(loop, nullptr, nullptr, 0);
    return d.detect(uv).crossings > 0;
}

OverlapResult remove_overlaps(const Patch& p, std::span<const std::uint32_t> loop, std::vector<Vec2>& uv,
                              const BoundarySprings& springs, const OverlapOptions& o) {
    const std::size_t n = p.positions.size(), b = loop.size();
    const std::string where = "remove_overlaps: patch " + std::to_string(p.index);
    if (uv.size() != n)
        throw InvalidInput(where + ": " + std::to_string(uv.size()) + " points for " + std::to_string(n) + " vertices");
    for (std::uint32_t v : loop)
        if (v >= n) throw InvalidInput(where + ": boundary vertex " + std::to_string(v) + " out of range");
    if (springs.edges.size() != springs.length.size())
        throw InvalidInput(where + ": " + std::to_string(springs.edges.size()) + " springs but " +
                           std::to_string(springs.length.size()) + " lengths");
    if (!(o.margin_mm >= 0) || !(o.weight > 0) || o.max_iterations < 0)
        throw InvalidInput(where + ": margin must not be negative, weight must be positive");
    OverlapResult result;
    if (b < 3 || !fold_free(p, uv)) return result;
    Detector detector(loop, &p.triangles, &p.positions, o.margin_mm);
    Contacts c = detector.detect(uv);
    if (!c.overlap()) return result;

    const std::vector<RestTriangle> rest = rest_shapes(p);
    constexpr double kEdge = 0.29;  // ARAP stiffness of a well-shaped triangle's edge, ½·cot 60°
    const double wc = o.weight * kEdge;
    std::vector<Eigen::Triplet<double>> base;
    auto edge = [&](std::uint32_t i, std::uint32_t j, double w) {
        base.emplace_back(i, i, w), base.emplace_back(j, j, w);
        base.emplace_back(i, j, -w), base.emplace_back(j, i, -w);
    };
    for (std::size_t f = 0; f < p.triangles.size(); ++f)
        for (int k = 0; k < 3; ++k) edge(p.triangles[f][(k + 1) % 3], p.triangles[f][(k + 2) % 3], rest[f].w[k]);
    if (springs.weight > 0)
        for (const auto& e : springs.edges) edge(e[0], e[1], springs.weight);
    for (std::size_t v = 0; v < n; ++v) base.emplace_back(v, v, 0.0);  // every diagonal present
    std::vector<char> sticky(b, 0);
    Eigen::SimplicialLDLT<SpMat> solver;
    bool analysed = false, dirty = true;
    auto factorise = [&] {
        std::vector<Eigen::Triplet<double>> t = base;
        for (std::size_t i = 0; i < b; ++i)
            if (sticky[i]) t.emplace_back(loop[i], loop[i], wc);
        SpMat m(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
        m.setFromTriplets(t.begin(), t.end());
        if (!analysed) solver.analyzePattern(m), analysed = true;
        solver.factorize(m);
        if (solver.info() != Eigen::Success)
            throw SolverError("flatten: the overlap penalty system of patch " + std::to_string(p.index) +
                              " could not be factorised");
        dirty = false;
    };

    Eigen::MatrixXd rhs(static_cast<Eigen::Index>(n), 2);
    std::vector<Vec2> clean;  // the last layout without overlap, once there is one
    int since_clean = 0;
    for (int it = 0; it < o.max_iterations; ++it) {
        if (o.progress && !o.progress(static_cast<double>(it + 1) / std::max(1, o.max_iterations)))
            throw OperationCancelled();
        if (!c.overlap()) {
            clean = uv;
            // A few more steps let the margin open up; stop when it has or after 20.
            if (c.near == 0 || ++since_clean > 20) break;
        }
        for (std::size_t i = 0; i < b; ++i)
            if (c.pushed[i] && !sticky[i]) sticky[i] = 1, dirty = true, ++result.contacts;
        if (dirty) factorise();
        // Local step: best rotations, spring directions, contact targets.
        rhs.setZero();
        for (std::size_t f = 0; f < p.triangles.size(); ++f) {
            const auto& t = p.triangles[f];
            const RestTriangle& r = rest[f];
            double a = 0, bb = 0, cc = 0, d = 0;
            for (int k = 0; k < 3; ++k) {
                const Vec2 u = uv[t[(k + 2) % 3]] - uv[t[(k + 1) % 3]];
                a += r.w[k] * u.x * r.x[k][0], bb += r.w[k] * u.x * r.x[k][1];
                cc += r.w[k] * u.y * r.x[k][0], d += r.w[k] * u.y * r.x[k][1];
            }
            const double h = std::sqrt((a + d) * (a + d) + (cc - bb) * (cc - bb));  // as flatten.cpp
            const double cs = h > 0 ? (a + d) / h : 1.0, sn = h > 0 ? (cc - bb) / h : 0.0;
            for (int k = 0; k < 3; ++k) {
                const double rx = cs * r.x[k][0] - sn * r.x[k][1], ry = sn * r.x[k][0] + cs * r.x[k][1];
                const std::uint32_t i = t[(k + 1) % 3], j = t[(k + 2) % 3];
                rhs(j, 0) += r.w[k] * rx, rhs(j, 1) += r.w[k] * ry;
                rhs(i, 0) -= r.w[k] * rx, rhs(i, 1) -= r.w[k] * ry;
            }
        }
        if (springs.weight > 0)
            for (std::size_t s = 0; s < springs.edges.size(); ++s) {
                const std::uint32_t i = springs.edges[s][0], j = springs.edges[s][1];
                const Vec2 u = uv[j] - uv[i];
                const double len = norm(u);
                const Vec2 target = len > 0 ? (springs.length[s] / len) * u : Vec2{springs.length[s], 0};
                rhs(j, 0) += springs.weight * target.x, rhs(j, 1) += springs.weight * target.y;
                rhs(i, 0) -= springs.weight * target.x, rhs(i, 1) -= springs.weight * target.y;
            }
        for (std::size_t i = 0; i < b; ++i)
            if (sticky[i]) {
                const Vec2 target = uv[loop[i]] + c.push[i];
                rhs(loop[i], 0) += wc * target.x, rhs(loop[i], 1) += wc * target.y;
            }
        // Global step, shortened while it would flip a triangle.
        const Eigen::MatrixXd x = solver.solve(rhs);
        std::vector<Vec2> next(n);
        for (std::size_t v = 0; v < n; ++v) next[v] = {x(v, 0), x(v, 1)};
        double step = 1;
        int halvings = 0;
        std::vector<Vec2> trial = next;
        while (!fold_free(p, trial) && ++halvings <= 12) {
            step *= 0.5;
            for (std::size_t v = 0; v < n; ++v) trial[v] = uv[v] + step * (next[v] - uv[v]);
        }
        ++result.iterations;
        if (halvings > 12) break;  // no fold-free step: keep the layout as it is
        uv.swap(trial);
        c = detector.detect(uv);
    }
    if (c.overlap() && !clean.empty()) uv = clean;
    result.resolved = !c.overlap() || !clean.empty();
    return result;
}

}  // namespace easytoy
