// src/core/pattern/simulate_local_global.cpp — local–global (projective-dynamics) solve of the
// stuffed shell with one prefactorised matrix (see simulate_local_global.h).
#include "core/pattern/simulate_local_global.h"

#include <Eigen/SparseCholesky>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>

#include "core/pattern/simulate_phases.h"
#include "core/util/errors.h"

namespace easytoy::simulate_detail {

namespace {

// L-BFGS pairs kept. 0 is the plain local–global iteration.
constexpr int kHistory = 8;
// The proximal term ε I, relative to the mean diagonal of M: fixes the translation, which no
// force moves (the pressure and the fabric's forces on a closed shell sum to zero).
constexpr double kProximal = 1e-6;

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// v ← M⁻¹ v for a 3n vector (x, y, z a vertex): the three coordinates solved together.
void apply_inverse(const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>>& ldlt, Eigen::VectorXd& v) {
    const Eigen::Index n = v.size() / 3;
    Eigen::Map<Eigen::Matrix<double, 3, Eigen::Dynamic>> m(v.data(), 3, n);
    const Eigen::Matrix<double, Eigen::Dynamic, 3> rhs = m.transpose();
    const Eigen::Matrix<double, Eigen::Dynamic, 3> sol = ldlt.solve(rhs);
    m = sol.transpose();
}

struct Pair {
    Eigen::VectorXd s, y;
    double rho;
};

// The L-BFGS direction −H∇E with H₀ = M⁻¹ (two-loop recursion).
Eigen::VectorXd direction(const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>>& ldlt, const std::deque<Pair>& history,
                          const Eigen::VectorXd& g) {
    Eigen::VectorXd q = -g;
    std::vector<double> alpha(history.size());
    for (std::size_t i = history.size(); i-- > 0;) {
        alpha[i] = history[i].rho * history[i].s.dot(q);
        q -= alpha[i] * history[i].y;
    }
    apply_inverse(ldlt, q);
    for (std::size_t i = 0; i < history.size(); ++i) {
        const double beta = history[i].rho * history[i].y.dot(q);
        q += (alpha[i] - beta) * history[i].s;
    }
    return q;
}

}  // namespace

void solve_local_global(const SewnShell& shell, const SimulateOptions& options, const ShellEnergy& energy,
                        Eigen::VectorXd& x, SimulationResult& result) {
    const ForceScale scale = force_scale(shell, options.pressure, options.fabric.stretch_stiffness);
    const double max_step = 0.25 * std::max(x.maxCoeff() - x.minCoeff(), scale.mean_edge);
    SolveStats& stats = result.stats;

    auto t0 = Clock::now();
    Eigen::SparseMatrix<double> M = energy.constant_stiffness(options.fabric.stretch_stiffness);
    double diag = 0;
    for (Eigen::Index i = 0; i < M.rows(); ++i) diag += M.coeff(i, i);
    diag = std::max(diag / static_cast<double>(M.rows()), 1e-300);
    for (Eigen::Index i = 0; i < M.rows(); ++i) M.coeffRef(i, i) += kProximal * diag;
    stats.assemble_s += since(t0);
    t0 = Clock::now();
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(M);
    ++stats.factorizations;
    stats.factor_s += since(t0);
    if (ldlt.info() != Eigen::Success) throw InvalidInput("the local-global solver's matrix could not be factorised");

    Eigen::VectorXd g, gt, xt, d;
    double e = energy.gradient(x, g);
    std::vector<Eigen::Vector3d> normals(shell.triangles.size());
    std::deque<Pair> history;
    auto residual = [&] { return max_vertex_norm(g) / scale.force_ref; };
    result.residual = residual();
    const double residual0 = std::max(result.residual, options.tolerance * 1.0001);
    const auto start = Clock::now();
    const Progress& progress = options.progress;
    for (int it = 0; it < options.local_global_iterations; ++it) {
        if (result.residual < options.tolerance) {
            result.converged = true;
            break;
        }
        if (progress && it % 16 == 0 &&
            !progress(progress_fraction(residual0, result.residual, options.tolerance, it, options.local_global_iterations)))
            throw OperationCancelled();
        for (std::size_t t = 0; t < shell.triangles.size(); ++t) normals[t] = normal_of(x, shell.triangles[t]);
        const Eigen::VectorXd x_old = x, g_old = g;
        bool accepted = false;
        // With the history first; when its step is refused, the plain local–global step.
        for (int attempt = 0; attempt < 2 && !accepted; ++attempt) {
            if (attempt == 1) {
                if (history.empty()) break;
                history.clear();
            }
            t0 = Clock::now();
            d = direction(ldlt, history, g);
            stats.solve_s += since(t0);
            if (!std::isfinite(max_vertex_norm(d))) continue;
            limit_step(d, g, max_step, scale.mean_edge);
            const double gd = g.dot(d);
            if (!(gd < 0)) continue;
            const double noise =
                1e-11 * (std::abs(e) + options.pressure * std::abs(ShellEnergy::volume(x, shell.triangles)) + 1e-300);
            accepted = line_search(energy, shell.triangles, normals, d, gd, noise, x, g, e, xt, gt, stats).accepted;
        }
        result.iterations = it + 1;
        result.residual = residual();
        if (!accepted) break;  // stalled
        Pair p{x - x_old, g - g_old, 0};
        const double sy = p.s.dot(p.y);
        if (sy > 1e-12 * p.s.norm() * p.y.norm()) {
            p.rho = 1 / sy;
            history.push_back(std::move(p));
            if (static_cast<int>(history.size()) > kHistory) history.pop_front();
        }
    }
    if (result.residual < options.tolerance) result.converged = true;
    stats.solve_total_s = since(start);
}

}  // namespace easytoy::simulate_detail
