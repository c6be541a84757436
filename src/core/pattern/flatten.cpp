// src/core/pattern/flatten.cpp — see flatten.h.
//
// Why these choices: ARAP alone (reference measured for issue 9) keeps the interior at ~1.3%
// strain but lets a sphere gore's sides come out ~3% long, and then the two sides of a seam do
// not match when sewn. Springs on the boundary edges, whose targets are re-aimed along the
// current 2D edge directions in every local step, enter the global step as constant extra
// weights on the same Laplacian: the matrix is still factorised once, and each iteration costs
// two back-substitutions.
#include "core/pattern/flatten.h"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <limits>
#include <queue>
#include <string>
#include <numbers>

#include "core/pattern/arap_rest.h"
#include "core/pattern/flatten_overlap.h"
#include "core/pattern/layout_check.h"
#include "core/pattern/pattern_check.h"
#include "core/pattern/patch_topology.h"
#include "core/pattern/strain.h"
#include "core/util/errors.h"

namespace easytoy {

namespace {

// part_overlaps' contact stiffness, times OverlapOptions' default, tried in turn.
constexpr std::array<double, 3> kStifferContacts{1.0, 10.0 / 3.0, 10.0};
// How far a stiffer layout may pull a seam side off its target (or no further than the default
// left it): half the 0.5 % a sewing pair may differ by.
constexpr double kStifferSeamDrift = 0.0025;

using SpMat = Eigen::SparseMatrix<double>;
using Trip = Eigen::Triplet<double>;

// spread_peaks: a piece whose worst edge is more than kPeakStrain off is relaxed again with the
// triangles over kPeakFrom weighted up (at most kPeakWeight times a round), kPeakRounds times at
// most, kPeakIterations each.
constexpr double kPeakStrain = 0.4;
constexpr double kPeakFrom = 0.2;
constexpr int kPeakRounds = 4;
constexpr int kPeakIterations = 60;
constexpr double kPeakWeight = 4;

// A flat triangle under this share of its 3D area is opened again at the end (open_slivers);
// pattern_check calls one under 1e-3 degenerate. Each is opened to kOpenShare of its 3D area.
constexpr double kMinFlatShare = 0.01;
constexpr double kOpenShare = 0.25;

std::string patch_name(const Patch& p) { return "patch " + std::to_string(p.index); }

std::uint64_t key(std::uint32_t a, std::uint32_t b) { return (std::uint64_t{a} << 32) | b; }

// The sparsity pattern shared by every matrix here (cotangent Laplacian, ARAP with springs and
// pin, LSCM): a diagonal entry per vertex and an entry per edge. Assembled straight into the lower
// triangle in compressed form, in a fill-reducing (AMD) order computed once for all of them:
// triplet assembly and a second ordering cost more than the factorisations themselves.
struct Pattern {
    std::size_t n = 0;
    std::vector<int> perm;  // new index of each vertex
    std::vector<int> outer, inner;
    std::vector<int> diag, edge;  // value slot of each vertex's diagonal, of each edge

    void build(const std::vector<std::array<std::uint32_t, 2>>& edges) {
        const std::size_t ne = edges.size();
        outer.assign(n + 1, 0);
        for (std::size_t v = 0; v < n; ++v) outer[perm[v] + 1]++;
        for (const auto& e : edges) outer[std::min(perm[e[0]], perm[e[1]]) + 1]++;
        for (std::size_t c = 0; c < n; ++c) outer[c + 1] += outer[c];
        inner.assign(n + ne, 0);
        diag.assign(n, 0);
        edge.assign(ne, 0);
        std::vector<int> fill(outer.begin(), outer.end() - 1);
        for (std::size_t v = 0; v < n; ++v) {  // the diagonal first: the smallest row of its column
            diag[v] = fill[perm[v]]++;
            inner[diag[v]] = perm[v];
        }
        std::vector<std::pair<int, int>> col;  // (row, edge) of one column, sorted by row
        std::vector<std::vector<std::pair<int, int>>> by_col(n);
        for (std::size_t e = 0; e < ne; ++e) {
            const int a = perm[edges[e][0]], b = perm[edges[e][1]];
            by_col[std::min(a, b)].push_back({std::max(a, b), static_cast<int>(e)});
        }
        for (std::size_t c = 0; c < n; ++c) {
            std::sort(by_col[c].begin(), by_col[c].end());
            for (const auto& [row, e] : by_col[c]) {
                edge[e] = fill[c]++;
                inner[edge[e]] = row;
            }
        }
    }

    template <class S>
    Eigen::SparseMatrix<S> matrix(const std::vector<S>& values) const {
        Eigen::SparseMatrix<S> m(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
        m.resizeNonZeros(static_cast<Eigen::Index>(values.size()));
        std::copy(outer.begin(), outer.end(), m.outerIndexPtr());
        std::copy(inner.begin(), inner.end(), m.innerIndexPtr());
        std::copy(values.begin(), values.end(), m.valuePtr());
        return m;
    }

    void init(std::size_t vertices, const std::vector<std::array<std::uint32_t, 2>>& edges) {
        n = vertices;
        perm.resize(n);
        for (std::size_t v = 0; v < n; ++v) perm[v] = static_cast<int>(v);
        build(edges);
        const SpMat lower = matrix(std::vector<double>(n + edges.size(), 1.0));
        Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> pinv;
        Eigen::AMDOrdering<int>()(lower.selfadjointView<Eigen::Lower>(), pinv);  // pinv: new → old
        for (std::size_t k = 0; k < n; ++k) perm[pinv.indices()[static_cast<Eigen::Index>(k)]] = static_cast<int>(k);
        build(edges);
    }
};

struct Flattener {
    //! The patch, the options and the progress are the inputs; everything else is built by run().
    Flattener(const Patch& patch, const FlattenOptions& options, const Progress* progress_cb)
        : p(patch), opt(options), progress(progress_cb) {}

    const Patch& p;
    const FlattenOptions& opt;
    const Progress* progress;
    PatchTopology topo;
    std::vector<RestTriangle> rest;
    std::vector<std::array<std::uint32_t, 2>> springs;  // boundary edges, along the loop
    std::vector<double> spring_len;
    std::vector<int> spring_seam;  // per spring: the seam of its boundary edge (-1: an open border)
    double spring_w = 0;
    std::uint32_t pin = 0;
    double pin_w = 0;
    Pattern pattern;
    std::vector<std::uint32_t> tri_edge;  // per triangle corner k: the edge opposite it
    Eigen::SimplicialLDLT<SpMat, Eigen::Lower, Eigen::NaturalOrdering<int>> arap_solver;
    std::size_t n = 0;

    std::uint32_t edge_id(std::uint32_t a, std::uint32_t b) const {
        const std::array<std::uint32_t, 2> e{std::min(a, b), std::max(a, b)};
        return static_cast<std::uint32_t>(std::lower_bound(topo.edges.begin(), topo.edges.end(), e) - topo.edges.begin());
    }

    // Adds w·(x_i − x_j)² to the quadratic form with these values.
    template <class S>
    void add_edge(std::vector<S>& values, std::uint32_t i, std::uint32_t j, std::uint32_t e, double w) const {
        values[pattern.diag[i]] += w;
        values[pattern.diag[j]] += w;
        values[pattern.edge[e]] -= w;
    }

    template <class S>
    std::vector<S> laplacian() const {
        std::vector<S> values(pattern.inner.size(), S(0));
        for (std::size_t f = 0; f < p.triangles.size(); ++f)
            for (int k = 0; k < 3; ++k)
                add_edge(values, p.triangles[f][(k + 1) % 3], p.triangles[f][(k + 2) % 3], tri_edge[3 * f + k], rest[f].w[k]);
        return values;
    }

    Eigen::MatrixXd solve_arap(const Eigen::MatrixXd& rhs) const {
        std::vector<double> xy(2 * n);
        for (std::size_t v = 0; v < n; ++v) {
            xy[2 * static_cast<std::size_t>(pattern.perm[v])] = rhs(static_cast<Eigen::Index>(v), 0);
            xy[2 * static_cast<std::size_t>(pattern.perm[v]) + 1] = rhs(static_cast<Eigen::Index>(v), 1);
        }
        solve_xy_in_place(xy);
        Eigen::MatrixXd out(rhs.rows(), rhs.cols());
        for (std::size_t v = 0; v < n; ++v) {
            out(static_cast<Eigen::Index>(v), 0) = xy[2 * static_cast<std::size_t>(pattern.perm[v])];
            out(static_cast<Eigen::Index>(v), 1) = xy[2 * static_cast<std::size_t>(pattern.perm[v]) + 1];
        }
        return out;
    }

    // arap_solver.solve() of both columns of an n × 2 right-hand side at once, interleaved
    // (xy[2i], xy[2i + 1] for row i in the factor's order): Eigen's SimplicialLDLT solve (the
    // forward substitution by the unit lower factor L, the product by D's inverse, the back
    // substitution by Lᵀ) done with the same operations in the same order for each column, so
    // to the same bits, but in one pass over the factor for both columns instead of one each:
    // the solve was a quarter of every flattening. O(nnz(L)).
    void solve_xy_in_place(std::vector<double>& xy) const {
        const SpMat& L = arap_solver.matrixL().nestedExpression();
        const auto& d = arap_solver.vectorD();
        const auto rows = static_cast<Eigen::Index>(n);
        // The entries of column i below the diagonal (as Eigen's triangular solvers skip them).
        auto below = [&L](Eigen::Index i) {
            SpMat::InnerIterator it(L, i);
            while (it && it.index() < i) ++it;
            if (it && it.index() == i) ++it;
            return it;
        };
        for (Eigen::Index i = 0; i < rows; ++i) {
            const double x0 = xy[2 * static_cast<std::size_t>(i)], x1 = xy[2 * static_cast<std::size_t>(i) + 1];
            // Eigen skips a column whose value is zero (x − 0·l could turn a −0 into +0).
            if (x0 != 0 && x1 != 0) {
                for (auto it = below(i); it; ++it) {
                    const auto r = 2 * static_cast<std::size_t>(it.index());
                    xy[r] -= x0 * it.value();
                    xy[r + 1] -= x1 * it.value();
                }
            } else if (x0 != 0) {
                for (auto it = below(i); it; ++it) xy[2 * static_cast<std::size_t>(it.index())] -= x0 * it.value();
            } else if (x1 != 0) {
                for (auto it = below(i); it; ++it) xy[2 * static_cast<std::size_t>(it.index()) + 1] -= x1 * it.value();
            }
        }
        for (Eigen::Index i = 0; i < rows; ++i) {
            const double inv = 1.0 / d[i];
            xy[2 * static_cast<std::size_t>(i)] = inv * xy[2 * static_cast<std::size_t>(i)];
            xy[2 * static_cast<std::size_t>(i) + 1] = inv * xy[2 * static_cast<std::size_t>(i) + 1];
        }
        for (Eigen::Index i = rows - 1; i >= 0; --i) {
            double x0 = xy[2 * static_cast<std::size_t>(i)], x1 = xy[2 * static_cast<std::size_t>(i) + 1];
            for (auto it = below(i); it; ++it) {
                const auto r = 2 * static_cast<std::size_t>(it.index());
                x0 -= it.value() * xy[r];
                x1 -= it.value() * xy[r + 1];
            }
            xy[2 * static_cast<std::size_t>(i)] = x0;
            xy[2 * static_cast<std::size_t>(i) + 1] = x1;
        }
    }

    void report(double fraction) const {
        if (progress && *progress && !(*progress)(fraction)) throw OperationCancelled();
    }

    // Least-squares conformal map, pinned at two far apart boundary vertices, scaled to the 3D
    // area and oriented counter-clockwise. Its real 2n x 2n matrix [[L, −C], [C, L]] (L the
    // cotangent Laplacian, C the antisymmetric boundary area form) is the complex Hermitian n x n
    // matrix L + iC acting on u + iv: factorising that has the fill of L alone, about half the
    // work of the real form.
    std::vector<Vec2> lscm() const {
        using Cx = std::complex<double>;
        const auto& loop = topo.loops[0];
        const std::uint32_t p0 = loop[0];
        std::uint32_t p1 = loop[loop.size() / 2];
        for (std::uint32_t v : loop)
            if (norm(p.positions[v] - p.positions[p0]) > norm(p.positions[p1] - p.positions[p0])) p1 = v;
        std::vector<Cx> values = laplacian<Cx>();
        // Minus the signed area ½ Σ (u_i v_j − u_j v_i) over boundary edges i → j: +i/2 at
        // (i, j), −i/2 at (j, i); only the lower one is stored.
        for (std::size_t k = 0; k < loop.size(); ++k) {
            const std::uint32_t i = loop[k], j = loop[(k + 1) % loop.size()];
            values[pattern.edge[edge_id(i, j)]] += pattern.perm[i] > pattern.perm[j] ? Cx(0, 0.5) : Cx(0, -0.5);
        }
        const double big = 1e8 * pin_scale();
        values[pattern.diag[p0]] += big;
        values[pattern.diag[p1]] += big;
        Eigen::SimplicialLDLT<Eigen::SparseMatrix<Cx>, Eigen::Lower, Eigen::NaturalOrdering<int>> solver(
            pattern.matrix(values));
        if (solver.info() != Eigen::Success)
            throw SolverError("flatten: the conformal layout of " + patch_name(p) + " could not be factorised");
        Eigen::VectorXcd rhs = Eigen::VectorXcd::Zero(static_cast<Eigen::Index>(n));
        rhs[pattern.perm[p1]] = big * norm(p.positions[p1] - p.positions[p0]);
        const Eigen::VectorXcd x = solver.solve(rhs);
        std::vector<Vec2> uv(n);
        for (std::size_t v = 0; v < n; ++v) uv[v] = {x[pattern.perm[v]].real(), x[pattern.perm[v]].imag()};
        normalise_area(uv);
        return uv;
    }

    double pin_scale() const {
        double s = 0;
        for (const auto& r : rest) s = std::max({s, std::abs(r.w[0]), std::abs(r.w[1]), std::abs(r.w[2])});
        return std::max(s, 1.0);
    }

    void normalise_area(std::vector<Vec2>& uv) const {
        double a2 = 0, a3 = 0;
        for (const auto& t : p.triangles) {
            a2 += 0.5 * cross(uv[t[1]] - uv[t[0]], uv[t[2]] - uv[t[0]]);
            a3 += 0.5 * norm(cross(p.positions[t[1]] - p.positions[t[0]], p.positions[t[2]] - p.positions[t[0]]));
        }
        if (!(std::abs(a2) > 0)) throw SolverError("flatten: the initial layout of " + patch_name(p) + " collapsed");
        const double s = std::sqrt(a3 / std::abs(a2));
        for (Vec2& q : uv) q = {s * q.x * (a2 < 0 ? -1 : 1), s * q.y};
    }

    void factorise_arap() {
        std::vector<double> values = laplacian<double>();
        if (opt.keep_seam_lengths)
            for (const auto& e : springs) add_edge(values, e[0], e[1], edge_id(e[0], e[1]), spring_w);
        values[pattern.diag[pin]] += pin_w;
        arap_solver.compute(pattern.matrix(values));
        if (arap_solver.info() != Eigen::Success)
            throw SolverError("flatten: the ARAP system of " + patch_name(p) + " could not be factorised");
    }

    // Triangle-by-triangle unfolding (the paper's first phase), done in the least-squares sense:
    // every triangle gets the rotation that lays it next to its parent across their common edge,
    // along a shortest-path tree of the triangles from the middle of the patch (so the rotations
    // drift apart only by the curvature between neighbouring branches, as in geodesic polar
    // coordinates); one global ARAP step with those rotations places the vertices. Costs one
    // back-substitution with the ARAP factor instead of a conformal map's own factorisation.
    std::vector<Vec2> unfold() const {
        const std::size_t nf = p.triangles.size();
        std::vector<std::pair<std::uint64_t, std::uint32_t>> he;  // (i→j, 3f + k)
        he.reserve(nf * 3);
        for (std::uint32_t f = 0; f < nf; ++f)
            for (std::uint32_t k = 0; k < 3; ++k)
                he.push_back({key(p.triangles[f][(k + 1) % 3], p.triangles[f][(k + 2) % 3]), 3 * f + k});
        std::sort(he.begin(), he.end());
        std::vector<Vec3> centre(nf);
        Vec3 mid{};
        for (const Vec3& q : p.positions) mid = mid + q;
        mid = (1.0 / static_cast<double>(n)) * mid;
        std::uint32_t root = 0;
        for (std::uint32_t f = 0; f < nf; ++f) {
            const auto& t = p.triangles[f];
            centre[f] = (1.0 / 3) * (p.positions[t[0]] + p.positions[t[1]] + p.positions[t[2]]);
            if (norm(centre[f] - mid) < norm(centre[root] - mid)) root = f;
        }
        std::vector<double> dist(nf, std::numeric_limits<double>::infinity()), theta(nf, 0.0);
        std::vector<char> done(nf, 0);
        using Item = std::pair<double, std::uint32_t>;
        std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
        dist[root] = 0;
        queue.push({0.0, root});
        while (!queue.empty()) {
            const auto [d, f] = queue.top();
            queue.pop();
            if (done[f]) continue;
            done[f] = 1;
            for (int k = 0; k < 3; ++k) {
                const std::uint32_t i = p.triangles[f][(k + 1) % 3], j = p.triangles[f][(k + 2) % 3];
                auto it = std::lower_bound(he.begin(), he.end(), std::pair<std::uint64_t, std::uint32_t>{key(j, i), 0});
                if (it == he.end() || it->first != key(j, i)) continue;
                const std::uint32_t g = it->second / 3, kg = it->second % 3;
                const double nd = d + norm(centre[g] - centre[f]);
                if (done[g] || !(nd < dist[g])) continue;
                dist[g] = nd;
                const double* xf = rest[f].x[k];
                const double* xg = rest[g].x[kg];
                theta[g] = theta[f] + std::atan2(xf[1], xf[0]) - std::atan2(-xg[1], -xg[0]);
                queue.push({nd, g});
            }
        }
        Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(n), 2);
        std::vector<Vec2> dir(n);  // per boundary edge start: the spring direction
        for (std::size_t f = 0; f < nf; ++f) {
            const double cs = std::cos(theta[f]), sn = std::sin(theta[f]);
            for (int k = 0; k < 3; ++k) {
                const RestTriangle& r = rest[f];
                const double rx = cs * r.x[k][0] - sn * r.x[k][1], ry = sn * r.x[k][0] + cs * r.x[k][1];
                const std::uint32_t i = p.triangles[f][(k + 1) % 3], j = p.triangles[f][(k + 2) % 3];
                rhs(j, 0) += r.w[k] * rx, rhs(j, 1) += r.w[k] * ry;
                rhs(i, 0) -= r.w[k] * rx, rhs(i, 1) -= r.w[k] * ry;
                if (topo.on_boundary[i] && topo.on_boundary[j]) dir[i] = Vec2{rx, ry};
            }
        }
        if (opt.keep_seam_lengths)
            for (std::size_t s = 0; s < springs.size(); ++s) {
                const std::uint32_t i = springs[s][0], j = springs[s][1];
                const double len = norm(dir[i]);
                const Vec2 target = len > 0 ? (spring_len[s] / len) * dir[i] : Vec2{spring_len[s], 0};
                rhs(j, 0) += spring_w * target.x, rhs(j, 1) += spring_w * target.y;
                rhs(i, 0) -= spring_w * target.x, rhs(i, 1) -= spring_w * target.y;
            }
        const Eigen::MatrixXd x = solve_arap(rhs);
        std::vector<Vec2> uv(n);
        for (std::size_t v = 0; v < n; ++v) uv[v] = {x(v, 0), x(v, 1)};
        return uv;
    }

    // The largest step t in (0, 1] along uv + t·d that keeps triangle `tri` counter-clockwise (uv
    // fold-free), times a margin so that it is not left degenerate: its signed area is a
    // quadratic in t, positive at 0; its first positive root bounds t.
    static double fold_free_root(const std::vector<Vec2>& uv, const std::vector<Vec2>& d, const std::array<std::uint32_t, 3>& tri) {
        const Vec2 e1 = uv[tri[1]] - uv[tri[0]], e2 = uv[tri[2]] - uv[tri[0]];
        const Vec2 f1 = d[tri[1]] - d[tri[0]], f2 = d[tri[2]] - d[tri[0]];
        const double c = cross(e1, e2), b = cross(e1, f2) + cross(f1, e2), a = cross(f1, f2);
        double root = std::numeric_limits<double>::infinity();
        if (std::abs(a) < 1e-14 * (std::abs(b) + std::abs(c))) {
            if (b < 0) root = -c / b;
        } else {
            const double disc = b * b - 4 * a * c;
            if (disc >= 0) {
                const double sq = std::sqrt(disc);
                // The roots without cancellation: q = −(b + sign(b)·√disc)/2, roots q/a, c/q.
                const double q = -0.5 * (b + (b < 0 ? -sq : sq));
                for (double r : {q / a, q != 0 ? c / q : std::numeric_limits<double>::infinity()})
                    if (r > 0) root = std::min(root, r);
            }
        }
        return std::clamp(0.8 * root, 0.0, 1.0);
    }

    // A step from fold-free uv along d that folds nothing. Each vertex goes as far as the
    // triangles round it allow (one global fraction would let the one triangle about to fold
    // stop the whole piece: the outline of a repaired fold then never got its length back);
    // vertices of a triangle that the unequal fractions still fold stay where they are, until
    // nothing folds (at worst nothing moves).
    void fold_free_move(std::vector<Vec2>& uv, const std::vector<Vec2>& d) const {
        std::vector<double> t(n, 1.0);
        for (const auto& tri : p.triangles) {
            const double r = fold_free_root(uv, d, tri);
            for (std::uint32_t v : tri) t[v] = std::min(t[v], r);
        }
        std::vector<Vec2> next(n);
        for (int round = 0; round < 50; ++round) {
            for (std::size_t v = 0; v < n; ++v) next[v] = uv[v] + t[v] * d[v];
            bool folded = false;
            for (const auto& tri : p.triangles)
                if (!(cross(next[tri[1]] - next[tri[0]], next[tri[2]] - next[tri[0]]) > 0)) {
                    folded = true;
                    for (std::uint32_t v : tri) t[v] = 0;
                }
            if (!folded) {
                uv.swap(next);
                return;
            }
        }
    }

    // Local/global iterations from uv; progress from f0 to f1. `fold_free`: each global step is
    // shortened so that no triangle flips (from a fold-free uv). With the rotations fixed, the
    // energy is a convex quadratic minimised by the full step, so a shorter step along it still
    // lowers it: the iteration still descends, only slower where a triangle is about to fold.
    int arap(std::vector<Vec2>& uv, double f0, double f1, bool fold_free = false, int max_iterations = -1) const {
        // The right-hand side, interleaved in the factor's order (solve_xy_in_place): row perm[v].
        std::vector<double> xy(2 * n);
        std::vector<std::size_t> at(n);
        for (std::size_t v = 0; v < n; ++v) at[v] = 2 * static_cast<std::size_t>(pattern.perm[v]);
        const Vec2 pinned = uv[pin];
        double last = std::numeric_limits<double>::infinity();
        int it = 0;
        const int cap = max_iterations >= 0 ? std::min(max_iterations, opt.max_iterations) : opt.max_iterations;
        for (; it < cap; ++it) {
            std::fill(xy.begin(), xy.end(), 0.0);
            double energy = 0;
            for (std::size_t f = 0; f < p.triangles.size(); ++f) {
                const auto& t = p.triangles[f];
                const RestTriangle& r = rest[f];
                double e[3][2];
                double a = 0, b = 0, c = 0, d = 0;
                for (int k = 0; k < 3; ++k) {
                    const Vec2 u = uv[t[(k + 2) % 3]] - uv[t[(k + 1) % 3]];
                    e[k][0] = u.x, e[k][1] = u.y;
                    a += r.w[k] * u.x * r.x[k][0];
                    b += r.w[k] * u.x * r.x[k][1];
                    c += r.w[k] * u.y * r.x[k][0];
                    d += r.w[k] * u.y * r.x[k][1];
                }
                // The rotation closest to the covariance [[a, b], [c, d]].
                // (sqrt, not std::hypot: these are mm², far from overflow, and hypot's care costs
                // a sixth of a whole flattening.)
                const double h = std::sqrt((a + d) * (a + d) + (c - b) * (c - b));
                const double cs = h > 0 ? (a + d) / h : 1.0, sn = h > 0 ? (c - b) / h : 0.0;
                for (int k = 0; k < 3; ++k) {
                    const double rx = cs * r.x[k][0] - sn * r.x[k][1], ry = sn * r.x[k][0] + cs * r.x[k][1];
                    const double dx = e[k][0] - rx, dy = e[k][1] - ry;
                    energy += r.w[k] * (dx * dx + dy * dy);
                    const std::uint32_t i = t[(k + 1) % 3], j = t[(k + 2) % 3];
                    xy[at[j]] += r.w[k] * rx, xy[at[j] + 1] += r.w[k] * ry;
                    xy[at[i]] -= r.w[k] * rx, xy[at[i] + 1] -= r.w[k] * ry;
                }
            }
            if (opt.keep_seam_lengths)
                for (std::size_t s = 0; s < springs.size(); ++s) {
                    const std::uint32_t i = springs[s][0], j = springs[s][1];
                    const Vec2 u = uv[j] - uv[i];
                    const double len = norm(u);
                    const Vec2 target = len > 0 ? (spring_len[s] / len) * u : Vec2{spring_len[s], 0};
                    energy += spring_w * (len - spring_len[s]) * (len - spring_len[s]);
                    xy[at[j]] += spring_w * target.x, xy[at[j] + 1] += spring_w * target.y;
                    xy[at[i]] -= spring_w * target.x, xy[at[i] + 1] -= spring_w * target.y;
                }
            xy[at[pin]] += pin_w * pinned.x;
            xy[at[pin] + 1] += pin_w * pinned.y;
            // (The fold-free move, vertex by vertex, may raise the energy a little on the way
            // to its length: it stops when the energy settles, not at the first rise.)
            if (it > 0 && (fold_free ? std::abs(last - energy) : last - energy) <= opt.tolerance * last) break;
            last = energy;
            solve_xy_in_place(xy);
            if (fold_free) {
                std::vector<Vec2> d(n);
                for (std::size_t v = 0; v < n; ++v) d[v] = Vec2{xy[at[v]], xy[at[v] + 1]} - uv[v];
                fold_free_move(uv, d);
            } else {
                for (std::size_t v = 0; v < n; ++v) uv[v] = {xy[at[v]], xy[at[v] + 1]};
            }
            report(f0 + (f1 - f0) * (it + 1) / std::max(1, opt.max_iterations));
        }
        return it;
    }

    // Per triangle: the largest |l2D − l3D| / l3D of its edges (strain.h's edge strain).
    std::vector<double> peak_strain(const std::vector<Vec2>& uv) const {
        std::vector<double> out(p.triangles.size(), 0.0);
        for (std::size_t f = 0; f < p.triangles.size(); ++f) {
            const auto& t = p.triangles[f];
            for (int k = 0; k < 3; ++k) {
                const std::uint32_t i = t[k], j = t[(k + 1) % 3];
                const double l3 = norm(p.positions[j] - p.positions[i]);
                if (l3 > 0) out[f] = std::max(out[f], std::abs(norm(uv[j] - uv[i]) - l3) / l3);
            }
        }
        return out;
    }

    // Peaks: ARAP minimises the strain summed over the piece, so a few triangles where the
    // surface is hardest to lay flat (the inner corner of a fish's tail, a merged limb's armpit)
    // can end up squashed to half their size while the piece as a whole is at 3 %: an edge more
    // than 50 % off cannot be sewn as drawn (pattern_check). Those triangles' weights are raised
    // with the square of their strain (at most kPeakWeight times a round) and the piece relaxed
    // again from where it is, fold-free: iteratively reweighted ARAP, a step from the least total
    // strain towards the least worst. A round is kept only if it lowers the worst edge without
    // raising the mean by more than 2 % of itself or making the outline cross itself more; a
    // few rounds at most, each one more factorisation and a short relaxation. A piece with no
    // edge over kPeakStrain is left as it is.
    int spread_peaks(std::vector<Vec2>& uv) {
        FlatPatch best;
        best.uv = uv;
        measure_strain(p, best);
        if (!(best.max_edge_strain > kPeakStrain)) return 0;
        const std::size_t crossings = check_layout(p, uv).boundary_crossings;
        const std::vector<RestTriangle> original = rest;
        std::vector<Vec2> trial = uv;
        int iterations = 0;
        for (int round = 0; round < kPeakRounds && best.max_edge_strain > kPeakStrain; ++round) {
            const std::vector<double> s = peak_strain(trial);
            for (std::size_t f = 0; f < s.size(); ++f) {
                if (!(s[f] > kPeakFrom)) continue;
                const double q = s[f] / kPeakFrom;
                for (double& w : rest[f].w) w *= std::min(1 + q * q, kPeakWeight);
            }
            factorise_arap();
            // Progress: each round its own share of 0.995–0.998, so it only runs forwards.
            const double f0 = 0.995 + 0.003 * round / kPeakRounds;
            iterations += arap(trial, f0, f0 + 0.003 / kPeakRounds, true, kPeakIterations);
            FlatPatch t;
            t.uv = trial;
            measure_strain(p, t);
            if (t.max_edge_strain < best.max_edge_strain && t.mean_edge_strain <= 1.02 * best.mean_edge_strain &&
                check_layout(p, trial).boundary_crossings <= crossings) {
                best = std::move(t);
                uv = trial;
            }
        }
        rest = original;
        return iterations;
    }

    std::vector<std::uint32_t> flipped(const std::vector<Vec2>& uv) const {
        std::vector<std::uint32_t> out;
        for (std::uint32_t f = 0; f < p.triangles.size(); ++f) {
            const auto& t = p.triangles[f];
            if (!(cross(uv[t[1]] - uv[t[0]], uv[t[2]] - uv[t[0]]) > 0)) out.push_back(f);
        }
        return out;
    }

    // Untangles flipped triangles by moving the vertices around them to the average of their
    // neighbours (a local Tutte embedding), in growing neighbourhoods. A fold at the outline (a
    // free boundary bulging into itself where two domes meet at a neck, or a sliver triangle of a
    // seam cut whose inner corner slipped across the seam) cannot be undone by the interior
    // alone: a boundary vertex whose two loop neighbours are in the neighbourhood too moves to
    // their midpoint, straightening the outline there.
    bool repair(std::vector<Vec2>& uv) const {
        std::vector<std::vector<std::uint32_t>> adj(n);
        for (const auto& e : topo.edges) {
            if (topo.on_boundary[e[0]] && topo.on_boundary[e[1]]) continue;  // along the loop: below
            adj[e[0]].push_back(e[1]);
            adj[e[1]].push_back(e[0]);
        }
        const auto& loop = topo.loops[0];
        std::vector<std::array<std::uint32_t, 2>> along(n);  // a boundary vertex's loop neighbours
        for (std::size_t k = 0; k < loop.size(); ++k) {
            along[loop[k]] = {loop[(k + loop.size() - 1) % loop.size()], loop[(k + 1) % loop.size()]};
            adj[loop[k]].push_back(along[loop[k]][0]);
            adj[loop[k]].push_back(along[loop[k]][1]);
        }
        for (int round = 0; round < 6; ++round) {
            const auto bad = flipped(uv);
            if (bad.empty()) return true;
            std::vector<char> in(n, 0);
            for (std::uint32_t f : bad)
                for (std::uint32_t v : p.triangles[f]) in[v] = 1;
            for (int g = 0; g < round + 1; ++g) {
                std::vector<char> grown = in;
                for (std::size_t v = 0; v < n; ++v)
                    if (in[v])
                        for (std::uint32_t w : adj[v]) grown[w] = 1;
                in.swap(grown);
            }
            std::vector<std::uint32_t> free, rim;
            for (std::uint32_t v = 0; v < n; ++v) {
                if (!in[v]) continue;
                if (!topo.on_boundary[v]) free.push_back(v);
                else if (round > 0 && in[along[v][0]] && in[along[v][1]]) rim.push_back(v);
            }
            for (int sweep = 0; sweep < 200; ++sweep) {
                for (std::uint32_t v : rim) uv[v] = 0.5 * (uv[along[v][0]] + uv[along[v][1]]);
                for (std::uint32_t v : free) {
                    Vec2 s{};
                    for (std::uint32_t w : adj[v]) s = s + uv[w];
                    uv[v] = (1.0 / static_cast<double>(adj[v].size())) * s;
                }
            }
        }
        return flipped(uv).empty();
    }

    // Flat triangles squashed to (nearly) a segment: a small triangle by a seam, pulled flat by
    // its spring or straightened by the repair, while the fold-free steps kept it from turning
    // over (the teddy's body had triangles at 1e-11 of their 3D area). Each gets its corner
    // opposite its longest flat edge moved off that edge, to the side that turns it the right
    // way, until it has kOpenShare of its 3D area; halved until no triangle round that corner
    // folds or falls under kMinFlatShare. A local move of a fraction of a millimetre: the rest
    // of the layout does not see it. Returns how many were opened.
    int open_slivers(std::vector<Vec2>& uv) const {
        auto flat2 = [&](const std::array<std::uint32_t, 3>& t) { return cross(uv[t[1]] - uv[t[0]], uv[t[2]] - uv[t[0]]); };
        auto space2 = [&](const std::array<std::uint32_t, 3>& t) {
            return norm(cross(p.positions[t[1]] - p.positions[t[0]], p.positions[t[2]] - p.positions[t[0]]));
        };
        std::vector<std::vector<std::uint32_t>> around;  // triangles round each vertex, built on demand
        int opened = 0;
        for (std::size_t f = 0; f < p.triangles.size(); ++f) {
            const auto& t = p.triangles[f];
            const double want = space2(t);
            if (!(want > 0) || flat2(t) >= kMinFlatShare * want) continue;
            if (around.empty()) {
                around.resize(n);
                for (std::uint32_t g = 0; g < p.triangles.size(); ++g)
                    for (std::uint32_t v : p.triangles[g]) around[v].push_back(g);
            }
            // Corner k is opposite the longest flat edge (from t[k+1] to t[k+2]).
            int k = 0;
            double longest = -1;
            for (int c = 0; c < 3; ++c)
                if (const double l = norm(uv[t[(c + 2) % 3]] - uv[t[(c + 1) % 3]]); l > longest) longest = l, k = c;
            if (!(longest > 0)) continue;
            const Vec2 a = uv[t[(k + 1) % 3]], b = uv[t[(k + 2) % 3]];
            const Vec2 e = (1.0 / longest) * (b - a);
            const Vec2 left{-e.y, e.x};  // t[k] left of a → b turns (t[k], a, b) counter-clockwise
            const std::uint32_t v = t[k];
            const double h = kOpenShare * want / longest - dot(uv[v] - a, left);  // height to add
            const Vec2 from = uv[v];
            for (double step = 1; step > 1.0 / 64; step *= 0.5) {
                uv[v] = from + (step * h) * left;
                bool ok = true;
                for (std::uint32_t g : around[v]) {
                    const double s = space2(p.triangles[g]), q = flat2(p.triangles[g]);
                    if (!(q > 0) || (g != f && q < kMinFlatShare * s)) ok = false;
                }
                if (ok && flat2(t) >= kMinFlatShare * want) {
                    ++opened;
                    break;
                }
                uv[v] = from;
            }
        }
        return opened;
    }

    // Tutte embedding: the boundary on a circle of the 3D perimeter, every interior vertex at the
    // average of its neighbours. Fold-free by Tutte's theorem, so a safe restart.
    std::vector<Vec2> tutte() const {
        const auto& loop = topo.loops[0];
        std::vector<double> arc(loop.size() + 1, 0.0);
        for (std::size_t k = 0; k < loop.size(); ++k)
            arc[k + 1] = arc[k] + norm(p.positions[loop[(k + 1) % loop.size()]] - p.positions[loop[k]]);
        const double radius = arc.back() / (2 * std::numbers::pi);
        std::vector<Vec2> uv(n);
        for (std::size_t k = 0; k < loop.size(); ++k) {
            const double a = arc[k] / radius;
            uv[loop[k]] = {radius * std::cos(a), radius * std::sin(a)};
        }
        std::vector<std::int64_t> row(n, -1);
        std::size_t m = 0;
        for (std::size_t v = 0; v < n; ++v)
            if (!topo.on_boundary[v]) row[v] = static_cast<std::int64_t>(m++);
        if (m == 0) return uv;
        std::vector<Trip> t;
        Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(m), 2);
        for (const auto& e : topo.edges)
            for (int s = 0; s < 2; ++s) {
                const std::uint32_t a = e[s], b = e[1 - s];
                if (row[a] < 0) continue;
                t.emplace_back(row[a], row[a], 1.0);
                if (row[b] >= 0) t.emplace_back(row[a], row[b], -1.0);
                else rhs(row[a], 0) += uv[b].x, rhs(row[a], 1) += uv[b].y;
            }
        SpMat mat(static_cast<Eigen::Index>(m), static_cast<Eigen::Index>(m));
        mat.setFromTriplets(t.begin(), t.end());
        Eigen::SimplicialLDLT<SpMat> solver(mat);
        if (solver.info() != Eigen::Success)
            throw SolverError("flatten: the fallback layout of " + patch_name(p) + " could not be factorised");
        const Eigen::MatrixXd x = solver.solve(rhs);
        for (std::size_t v = 0; v < n; ++v)
            if (row[v] >= 0) uv[v] = {x(row[v], 0), x(row[v], 1)};
        return uv;
    }

    // The largest |flat / target − 1| of the seam sides along the outline (runs of boundary edges
    // of one seam; a dart's two sides are two runs), targets the springs' lengths.
    double seam_side_drift(const std::vector<Vec2>& uv) const {
        const std::size_t m = springs.size();
        std::size_t start = 0;  // a run's first edge, so no run wraps past the end
        while (start < m && spring_seam[start] == spring_seam[(start + m - 1) % m]) ++start;
        if (start == m) start = 0;  // one seam all round
        double worst = 0, flat = 0, target = 0;
        for (std::size_t k = 0; k < m; ++k) {
            const std::size_t e = (start + k) % m;
            flat += norm(uv[springs[e][1]] - uv[springs[e][0]]);
            target += spring_len[e];
            const bool ends = k + 1 == m || spring_seam[(e + 1) % m] != spring_seam[e];
            if (ends) {
                if (spring_seam[e] >= 0 && target > 0) worst = std::max(worst, std::abs(flat / target - 1));
                flat = target = 0;
            }
        }
        return worst;
    }

    double max_edge_strain(const std::vector<Vec2>& uv) const {
        FlatPatch f;
        f.uv = uv;
        measure_strain(p, f);
        return f.max_edge_strain;
    }

    // The overlap penalty (flatten_overlap.h) on an outline that crosses itself. Its default
    // contact stiffness keeps the interior moving with the outline; where that cannot part it
    // in max_iterations (spot's dart tip: 400 steps, 18 contacts, still crossing), stiffer
    // contacts again from the same layout, which part it (spot: in 350 steps at ×10/3). Pieces
    // the default parts are laid out as before. Returns the steps run, in all.
    int part_overlaps(const std::vector<std::uint32_t>& loop, std::vector<Vec2>& uv) const {
        const BoundarySprings pull{springs, spring_len, opt.keep_seam_lengths ? spring_w : 0.0};
        auto relax = [&](std::vector<Vec2>& layout, double stiffer) {
            OverlapOptions overlap{.margin_mm = opt.overlap_margin_mm};
            overlap.weight *= stiffer;
            overlap.progress = [this](double f) { return !(progress && *progress) || (*progress)(0.99 + 0.005 * f); };
            return remove_overlaps(p, loop, layout, pull, overlap);
        };
        // An outline that does not cross at the start always comes out uncrossed (only its near
        // contacts are opened): the default, in place (no copies: every flattening passes here).
        if (!outline_overlaps(loop, uv)) return relax(uv, kStifferContacts.front()).iterations;
        const std::vector<Vec2> before = uv;
        std::vector<Vec2> plain;  // the default's layout: kept when no stiffness parts the outline
        int steps = 0;
        for (double stiffer : kStifferContacts) {
            std::vector<Vec2> trial = before;
            const OverlapResult r = relax(trial, stiffer);
            steps += r.iterations;
            // A stiffer push that parts the outline by squashing an edge past what can be cut
            // and sewn (pattern_check's limit: the octopus got one 60 % off), or by pulling a
            // seam side off the length its other side is held to (the pair would not sew), is
            // no better than the crossing.
            if (r.resolved && (stiffer == kStifferContacts.front() ||
                               (max_edge_strain(trial) <= PatternLimits{}.max_edge_strain &&
                                (!opt.keep_seam_lengths ||
                                 seam_side_drift(trial) <= std::max(seam_side_drift(plain), kStifferSeamDrift))))) {
                uv = std::move(trial);
                return steps;
            }
            if (plain.empty()) plain = std::move(trial);
        }
        uv = std::move(plain);
        return steps;
    }

    FlatPatch run() {
        if (opt.max_iterations < 0 || !(opt.seam_weight >= 0) || !(opt.tolerance >= 0))
            throw InvalidInput("flatten: max_iterations, seam_weight and tolerance must not be negative");
        n = p.positions.size();
        topo = disk_topology(p, "flatten");
        rest = rest_shapes(p);
        pattern.init(n, topo.edges);
        tri_edge.resize(3 * p.triangles.size());
        for (std::size_t f = 0; f < p.triangles.size(); ++f)
            for (int k = 0; k < 3; ++k) tri_edge[3 * f + k] = edge_id(p.triangles[f][(k + 1) % 3], p.triangles[f][(k + 2) % 3]);
        const auto& loop = topo.loops[0];
        // The seam of each boundary edge, from the patch's own loops (an edge they do not list
        // counts as an open border, at its 3D length).
        std::vector<std::pair<std::uint64_t, int>> seam_of;
        for (std::size_t l = 0; l < p.boundary_loops.size() && l < p.boundary_seam.size(); ++l)
            for (std::size_t k = 0; k < p.boundary_loops[l].size() && k < p.boundary_seam[l].size(); ++k)
                seam_of.push_back({key(p.boundary_loops[l][k], p.boundary_loops[l][(k + 1) % p.boundary_loops[l].size()]),
                                   p.boundary_seam[l][k]});
        std::sort(seam_of.begin(), seam_of.end());
        for (std::size_t k = 0; k < loop.size(); ++k) {
            const std::uint32_t i = loop[k], j = loop[(k + 1) % loop.size()];
            auto it = std::lower_bound(seam_of.begin(), seam_of.end(), std::pair<std::uint64_t, int>{key(i, j), -1});
            const int seam = it != seam_of.end() && it->first == key(i, j) ? it->second : -1;
            double ratio = 1.0;
            if (seam >= 0 && static_cast<std::size_t>(seam) < opt.seam_ratio.size() && opt.seam_ratio[seam] > 0)
                ratio = opt.seam_ratio[seam];
            if (const auto e = std::lower_bound(opt.edge_ratio.begin(), opt.edge_ratio.end(),
                                                std::pair<std::uint64_t, double>{key(i, j), -1.0});
                e != opt.edge_ratio.end() && e->first == key(i, j) && e->second > 0)
                ratio = e->second;
            springs.push_back({i, j});
            spring_len.push_back(ratio * norm(p.positions[j] - p.positions[i]));
            spring_seam.push_back(seam);
        }
        // The stiffness of an ARAP edge of a well-shaped triangle is ½·cot 60° ≈ 0.29.
        spring_w = opt.seam_weight * 0.29;
        pin = loop[0];
        pin_w = 1e8 * pin_scale();
        report(0.0);
        std::vector<Vec2> uv;
        if (!opt.initial_uv.empty()) {
            if (opt.initial_uv.size() != n)
                throw InvalidInput("flatten: the initial layout of " + patch_name(p) + " has " +
                                   std::to_string(opt.initial_uv.size()) + " points for " + std::to_string(n) +
                                   " vertices");
            uv = opt.initial_uv;
        }
        factorise_arap();
        report(0.1);
        if (uv.empty()) uv = opt.start == FlattenStart::Unfold ? unfold() : lscm();
        report(0.25);
        FlatPatch out;
        // A fold-free start to fall back on: the start itself, untangled if needed, or else the
        // Tutte embedding (fold-free by Tutte's theorem).
        std::vector<Vec2> start = uv;
        if (!flipped(start).empty() && !repair(start)) start = tutte();
        if (!flipped(start).empty())
            throw SolverError("flatten: " + patch_name(p) + " could not be laid out without folds");
        out.iterations = arap(uv, 0.25, 0.95);
        auto bad = flipped(uv);
        out.flips_repaired = static_cast<int>(bad.size());
        if (!bad.empty() && !repair(uv)) {
            // Free ARAP folds here (an outline bulging into itself, a sliver at a seam): again
            // from the fold-free start, every step shortened so that nothing folds. What used
            // to happen instead, a restart from the Tutte disc that ARAP folded again, gave the
            // teddy's body a round piece at 80 % strain.
            uv = start;
            out.iterations += arap(uv, 0.95, 0.99, true);
        } else if (!bad.empty() && opt.keep_seam_lengths) {
            // The repair straightened the outline where it had folded (at a neck, at a seam's
            // short edges), and that shortens it: on the teddy's body by up to 2 %, so the two
            // sides of its seam no longer matched. The springs pull it back to its length, every
            // step shortened so that it does not fold again.
            out.iterations += arap(uv, 0.95, 0.99, true);
        }
        if (opt.remove_overlaps) out.overlap_iterations = part_overlaps(loop, uv);
        if (opt.spread_peaks) out.iterations += spread_peaks(uv);
        open_slivers(uv);
        out.uv = std::move(uv);
        measure_strain(p, out);
        out.boundary_overlaps = check_layout(p, out.uv).boundary_crossings > 0;
        report(1.0);
        return out;
    }
};

}  // namespace

FlatPatch flatten(const Patch& patch, const FlattenOptions& options) {
    Flattener f(patch, options, &options.progress);
    return f.run();
}

}  // namespace easytoy
