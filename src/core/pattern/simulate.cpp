// src/core/pattern/simulate.cpp — damped Newton solve of the stuffed shell (see simulate.h).
#include "core/pattern/simulate.h"

#include "core/pattern/simulate_local_global.h"
#include "core/pattern/simulate_phases.h"

#include <Eigen/CholmodSupport>
#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <sstream>

#include "core/pattern/shell_energy.h"
#include "core/util/errors.h"
#include "core/util/finite.h"

namespace easytoy {

namespace {

// The Newton matrix: far from the solution the membrane Hessian with its negative eigenvalues
// clamped to zero (projected Newton: positive semi-definite wherever the fabric is compressed,
// so every step goes downhill); near it, the exact Hessian, without which the convergence is
// only linear: on the corpus cat, 58 iterations with the residual shrinking about a sixth each
// step, against 32 (docs/performance.md). "Near": the residual (relative to the pressure force
// on a vertex) under kExactBelow, after kExactAfterFullSteps full-length steps in a row.
constexpr double kExactBelow = 10;
constexpr int kExactAfterFullSteps = 2;
// The smallest force the residual is measured against, as a strain of a mean rest edge (see
// force_scale): far below any stuffing (felt at firmness 0.8 pushes a mean vertex with ~500×
// this), so only a pressure no fabric feels is judged by it.
constexpr double kFloorStrain = 1e-6;

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

std::string where(Vec3 p) {
    std::ostringstream s;
    s.precision(4);
    s << "(" << p.x << ", " << p.y << ", " << p.z << ")";
    return s.str();
}

// The Newton step's sparse direct solve: one symbolic analysis, a numeric factorisation each
// iteration. factorize() is false when the matrix is not positive definite (more damping).
class DirectSolver {
public:
    explicit DirectSolver(LinearSolver kind) : kind_(kind) { cholmod_.cholmod().print = 0; }
    void analyze(const Eigen::SparseMatrix<double>& h) {
        if (kind_ == LinearSolver::CholmodSupernodal) cholmod_.analyzePattern(h);
        else ldlt_.analyzePattern(h);
    }
    bool factorize(const Eigen::SparseMatrix<double>& h) {
        if (kind_ == LinearSolver::CholmodSupernodal) {
            cholmod_.factorize(h);
            return cholmod_.info() == Eigen::Success;
        }
        ldlt_.factorize(h);
        return ldlt_.info() == Eigen::Success && (ldlt_.vectorD().array() > 0).all();
    }
    Eigen::VectorXd solve(const Eigen::VectorXd& b) const {
        return kind_ == LinearSolver::CholmodSupernodal ? Eigen::VectorXd(cholmod_.solve(b)) : Eigen::VectorXd(ldlt_.solve(b));
    }

private:
    LinearSolver kind_;
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt_;
    Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>, Eigen::Lower> cholmod_;
};


void check_options(const SimulateOptions& o) {
    const Fabric& f = o.fabric;
    auto positive = [](double v) { return std::isfinite(v) && v > 0; };
    if (!positive(f.stretch_stiffness)) throw InvalidInput("fabric \"" + f.name + "\": stretch stiffness must be positive");
    if (!positive(f.stretch_limit)) throw InvalidInput("fabric \"" + f.name + "\": stretch limit must be positive");
    if (!std::isfinite(f.compression_ratio) || f.compression_ratio < 0 || f.compression_ratio > 1)
        throw InvalidInput("fabric \"" + f.name + "\": compression ratio must be in 0..1");
    if (!std::isfinite(f.bending_stiffness) || f.bending_stiffness < 0)
        throw InvalidInput("fabric \"" + f.name + "\": bending stiffness must not be negative");
    if (!std::isfinite(o.pressure) || o.pressure < 0) throw InvalidInput("stuffing pressure must be finite and not negative");
    if (!positive(o.tolerance)) throw InvalidInput("simulation tolerance must be positive");
    if (o.max_iterations < 1) throw InvalidInput("simulation needs at least one iteration");
    if (o.local_global_iterations < 1) throw InvalidInput("the local-global solver needs at least one iteration");
}

using CgSolver = Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower | Eigen::Upper,
                                        Eigen::IncompleteCholesky<double>>;

// The damped Newton iteration: its state (positions, gradient, energy, damping) and its linear
// solver, analysed once for the Hessian's pattern.
class Newton {
public:
    Newton(const SewnShell& shell, const SimulateOptions& options, const ShellEnergy& energy, Eigen::VectorXd x,
           simulate_detail::ForceScale scale, double max_step)
        : shell_(shell), options_(options), energy_(energy), scale_(scale), max_step_(max_step), H_(energy.pattern()),
          // Small shells: exact Newton steps (sparse LDLT). Large ones: the LDLT's fill grows too
          // fast (seconds per factorisation at 10k triangles), so the step is an inexact Newton
          // step, by conjugate gradients preconditioned with an incomplete Cholesky factor, to a
          // relative accuracy that tightens as the residual falls (Eisenstat–Walker).
          direct_(shell.positions.size() <= options.direct_solver_vertices), solver_(options.solver), x_(std::move(x)),
          normals_(shell.triangles.size()) {
        if (direct_) solver_.analyze(H_);
        else cg_.analyzePattern(H_);
        energy_.hessian(x_, 0, H_);
        const simulate_detail::Damping damping = simulate_detail::initial_damping(H_);
        mu_min_ = damping.floor;
        mu_ = damping.start;
        e_ = energy_.gradient(x_, g_);
    }

    //! The force residual at the current positions (see SimulationResult::residual).
    double residual() const { return simulate_detail::max_vertex_norm(g_) / scale_.force_ref; }
    const Eigen::VectorXd& positions() const { return x_; }

    //! One Newton iteration: damped solves, raising the damping (or dropping the exact Hessian)
    //! after each refused attempt, until a step is accepted (at most 40 attempts). False when none
    //! was: the solve has stalled.
    bool iterate(double residual, double residual0, SolveStats& prof);

private:
    // The Newton direction into d_ with the current damping; false when the matrix is not
    // positive definite (or the solve failed) and the caller must change the damping.
    bool direction(bool exact, double residual, double residual0, SolveStats& prof);

    const SewnShell& shell_;
    const SimulateOptions& options_;
    const ShellEnergy& energy_;
    simulate_detail::ForceScale scale_;
    double max_step_;
    Eigen::SparseMatrix<double> H_;
    bool direct_;
    DirectSolver solver_;
    CgSolver cg_;
    Eigen::VectorXd x_, g_, gt_, d_, xt_;
    double e_ = 0;
    double mu_ = 0, mu_min_ = 0;
    int full_steps_ = 0;  // accepted at full length in a row
    std::vector<Eigen::Vector3d> normals_;
};

bool Newton::direction(bool exact, double residual, double residual0, SolveStats& prof) {
    auto t0 = Clock::now();
    energy_.hessian(x_, mu_, H_, exact);
    prof.assemble_s += since(t0);
    t0 = Clock::now();
    ++prof.factorizations;
    if (direct_) {
        const bool ok = solver_.factorize(H_);
        prof.factor_s += since(t0);
        if (!ok) return false;
        t0 = Clock::now();
        d_ = solver_.solve(-g_);
        prof.solve_s += since(t0);
        return true;
    }
    cg_.factorize(H_);
    if (cg_.info() != Eigen::Success) return false;
    cg_.setTolerance(std::clamp(std::sqrt(residual / residual0), 1e-6, 0.1));
    cg_.setMaxIterations(400);
    d_ = cg_.solve(-g_);
    return true;
}

bool Newton::iterate(double residual, double residual0, SolveStats& prof) {
    using namespace simulate_detail;
    for (std::size_t t = 0; t < shell_.triangles.size(); ++t) normals_[t] = normal_of(x_, shell_.triangles[t]);
    bool accepted = false;
    // Near the solution the step uses the exact Hessian (see kExactBelow); when that is not
    // positive definite, or its step is not accepted, this iteration falls back to the
    // projected one.
    bool exact = full_steps_ >= kExactAfterFullSteps && residual < kExactBelow;
    for (int attempt = 0; attempt < 40 && !accepted; ++attempt) {
        if (!direction(exact, residual, residual0, prof)) {
            // Not positive definite: the projected Hessian first, then more damping (the
            // iterative solver has no exact mode to drop).
            if (direct_ && exact) exact = false;
            else mu_ = std::max(10 * mu_, mu_min_);
            continue;
        }
        if (!std::isfinite(max_vertex_norm(d_))) {
            mu_ = std::max(10 * mu_, mu_min_);
            continue;
        }
        limit_step(d_, g_, max_step_, scale_.mean_edge);
        const double gd = g_.dot(d_);
        if (!(gd < 0)) {
            mu_ *= 10;
            continue;
        }
        // Backtracking on the energy; near the solution the energy change drowns in rounding
        // (p·V is large), so a step that lowers the force residual is accepted there too.
        const double noise =
            1e-11 * (std::abs(e_) + options_.pressure * std::abs(ShellEnergy::volume(x_, shell_.triangles)) + 1e-300);
        const LineSearchResult ls = line_search(energy_, shell_.triangles, normals_, d_, gd, noise, x_, g_, e_, xt_, gt_, prof);
        accepted = ls.accepted;
        if (!accepted && exact) {
            exact = false;
            continue;
        }
        if (!accepted) mu_ = std::max(10 * mu_, mu_min_);
        else if (ls.alpha == 1) mu_ = std::max(mu_ / 4, mu_min_);
        if (accepted) {
            full_steps_ = ls.alpha == 1 ? full_steps_ + 1 : 0;
            prof.exact_steps += exact;
        }
    }
    return accepted;
}

}  // namespace

namespace simulate_detail {

Eigen::Vector3d normal_of(const Eigen::VectorXd& x, const std::array<std::uint32_t, 3>& t) {
    const Eigen::Vector3d a = x.segment<3>(3 * t[0]), b = x.segment<3>(3 * t[1]), c = x.segment<3>(3 * t[2]);
    return (b - a).cross(c - a);
}

double max_vertex_norm(const Eigen::VectorXd& v) {
    double m = 0;
    for (Eigen::Index i = 0; i < v.size(); i += 3) m = std::max(m, v.segment<3>(i).norm());
    return m;
}

ForceScale force_scale(const SewnShell& shell, double pressure, double stretch_stiffness) {
    double rest_area = 0, edge_sum = 0;
    for (const auto& r : shell.rest) {
        rest_area += 0.5 * std::abs(cross(r[1] - r[0], r[2] - r[0]));
        edge_sum += norm(r[1] - r[0]) + norm(r[2] - r[1]) + norm(r[0] - r[2]);
    }
    ForceScale s;
    s.mean_edge = edge_sum / (3.0 * static_cast<double>(shell.rest.size()));
    // Never under the membrane force of a kFloorStrain strain: a pressure the fabric cannot feel
    // (firmness 1e-300, a push of 1e-303 N) asked for a balance no solve reaches, and ran all 300
    // steps (5.8 s on the numeric-fields ball, where firmness 0 converges in 33).
    const double membrane_force = stretch_stiffness * s.mean_edge;  // of a unit strain
    s.force_ref = pressure > 0 ? std::max(pressure * rest_area / static_cast<double>(shell.positions.size()),
                                          kFloorStrain * membrane_force)
                               : 1e-3 * membrane_force;
    return s;
}

Damping initial_damping(const Eigen::SparseMatrix<double>& H) {
    double diag_scale = 0;
    for (Eigen::Index i = 0; i < H.rows(); ++i) diag_scale += std::abs(H.coeff(i, i));
    diag_scale = std::max(diag_scale / static_cast<double>(H.rows()), 1e-300);
    return {1e-6 * diag_scale, 1e-10 * diag_scale};
}

double progress_fraction(double residual0, double residual, double tolerance, int iteration, int max_iterations) {
    const double f = std::log(residual0 / residual) / std::log(residual0 / tolerance);
    return std::max(std::clamp(f, 0.0, 0.99), static_cast<double>(iteration) / max_iterations);
}

void limit_step(Eigen::VectorXd& d, const Eigen::VectorXd& g, double max_step, double mean_edge) {
    const double step = max_vertex_norm(d);
    if (step > max_step) d *= max_step / step;
    // Each vertex moves at most one mean edge per step: a slack (wrinkling) region's Newton move
    // can be far too long, and one global line search would then shorten the step everywhere
    // else too (10k-triangle felt cow: 115 -> 105 iterations).
    Eigen::VectorXd dc = d;
    for (Eigen::Index i = 0; i < dc.size(); i += 3) {
        const double l = dc.segment<3>(i).norm();
        if (l > mean_edge) dc.segment<3>(i) *= mean_edge / l;
    }
    if (g.dot(dc) < 0) d.swap(dc);
}

LineSearchResult line_search(const ShellEnergy& energy, const std::vector<std::array<std::uint32_t, 3>>& triangles,
                             const std::vector<Eigen::Vector3d>& normals, const Eigen::VectorXd& d, double gd, double noise,
                             Eigen::VectorXd& x, Eigen::VectorXd& g, double& e, Eigen::VectorXd& xt, Eigen::VectorXd& gt,
                             SolveStats& stats) {
    LineSearchResult r;
    const auto t0 = Clock::now();
    for (int ls = 0; ls < 30; ++ls, r.alpha *= 0.5) {
        ++stats.energy_evaluations;
        xt = x + r.alpha * d;
        bool flipped = false;
        // (A triangle with no area yet, two corners at one place, has no side to flip to:
        // before, it refused every step, and the corpus bird's rough preview stalled at its
        // first.)
        for (std::size_t t = 0; t < triangles.size() && !flipped; ++t)
            flipped = normals[t].squaredNorm() > 0 && normal_of(xt, triangles[t]).dot(normals[t]) <= 0;
        if (flipped) continue;
        const double et = energy.gradient(xt, gt);
        if (!std::isfinite(et)) continue;
        const bool armijo = et <= e + 1e-4 * r.alpha * gd;
        const bool flat = std::abs(et - e) <= noise && max_vertex_norm(gt) < max_vertex_norm(g);
        if (armijo || flat) {
            r.accepted = true;
            x.swap(xt);
            g.swap(gt);
            e = et;
            break;
        }
    }
    stats.line_search_s += since(t0);
    if (r.alpha < 1) ++stats.shortened_steps;
    return r;
}

}  // namespace simulate_detail

void validate_sewn_shell(const SewnShell& shell) {
    const std::size_t n = shell.positions.size(), nt = shell.triangles.size();
    if (nt == 0) throw InvalidInput("the sewn shell has no triangles");
    if (shell.rest.size() != nt)
        throw InvalidInput("the sewn shell has " + std::to_string(nt) + " triangles but " +
                           std::to_string(shell.rest.size()) + " rest (pattern) triangles");
    for (std::size_t i = 0; i < n; ++i)
        if (!finite(shell.positions[i])) throw InvalidInput("vertex " + std::to_string(i) + " of the sewn shell is not finite");
    std::vector<char> used(n, 0);
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
    for (std::size_t t = 0; t < nt; ++t) {
        const auto& tri = shell.triangles[t];
        for (auto v : tri)
            if (v >= n)
                throw InvalidInput("triangle " + std::to_string(t) + " refers to vertex " + std::to_string(v) +
                                   ", but the sewn shell has " + std::to_string(n));
        if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2])
            throw InvalidInput("triangle " + std::to_string(t) + " uses a vertex twice");
        for (int k = 0; k < 3; ++k) {
            used[tri[k]] = 1;
            if (++directed[{tri[k], tri[(k + 1) % 3]}] > 1)
                throw InvalidInput("the pattern pieces are sewn inside out at the seam near " +
                                   where(0.5 * (shell.positions[tri[k]] + shell.positions[tri[(k + 1) % 3]])) +
                                   " (two triangles run along the edge in the same direction)");
        }
        const auto& r = shell.rest[t];
        for (const Vec2& c : r)
            if (!std::isfinite(c.x) || !std::isfinite(c.y))
                throw InvalidInput("rest triangle " + std::to_string(t) + " has a non-finite corner");
        const double e = std::max({dot(r[1] - r[0], r[1] - r[0]), dot(r[2] - r[1], r[2] - r[1]), dot(r[0] - r[2], r[0] - r[2])});
        if (!(std::abs(cross(r[1] - r[0], r[2] - r[0])) > 1e-10 * e))
            throw InvalidInput("rest triangle " + std::to_string(t) + " (in its pattern piece near (" + std::to_string(r[0].x) +
                               ", " + std::to_string(r[0].y) + ") mm) is degenerate");
    }
    for (std::size_t i = 0; i < n; ++i)
        if (!used[i]) throw InvalidInput("vertex " + std::to_string(i) + " of the sewn shell is on no triangle");
    for (const auto& [edge, count] : directed) {
        (void)count;
        if (!directed.count({edge.second, edge.first}))
            throw InvalidInput("the pattern has a seam without a partner near " +
                               where(0.5 * (shell.positions[edge.first] + shell.positions[edge.second])));
    }
}

SimulationResult simulate(const SewnShell& shell, const SimulateOptions& options) {
    using namespace simulate_detail;
    const Progress& progress = options.progress;
    validate_sewn_shell(shell);
    check_options(options);
    const std::size_t n = shell.positions.size();
    const ShellEnergy energy(n, shell.triangles, shell.rest, options.fabric, options.pressure);

    Eigen::VectorXd x(3 * static_cast<Eigen::Index>(n));
    for (std::size_t i = 0; i < n; ++i) x.segment<3>(3 * static_cast<Eigen::Index>(i)) << shell.positions[i].x, shell.positions[i].y, shell.positions[i].z;
    SimulationResult result;
    if (options.solver == LinearSolver::LocalGlobal) {
        solve_local_global(shell, options, energy, x, result);
    } else {
        const ForceScale scale = force_scale(shell, options.pressure, options.fabric.stretch_stiffness);
        const double max_step = 0.25 * std::max(x.maxCoeff() - x.minCoeff(), scale.mean_edge);
        Newton newton(shell, options, energy, std::move(x), scale, max_step);
        result.residual = newton.residual();
        const double residual0 = std::max(result.residual, options.tolerance * 1.0001);
        const auto start = Clock::now();
        for (int it = 0; it < options.max_iterations; ++it) {
            if (result.residual < options.tolerance) {
                result.converged = true;
                break;
            }
            if (progress && !progress(progress_fraction(residual0, result.residual, options.tolerance, it, options.max_iterations)))
                throw OperationCancelled();
            const bool accepted = newton.iterate(result.residual, residual0, result.stats);
            result.iterations = it + 1;
            result.residual = newton.residual();
            if (!accepted) break;  // stalled: report what was reached, not converged
        }
        if (!result.converged && result.residual < options.tolerance) result.converged = true;
        result.stats.solve_total_s = since(start);
        x = newton.positions();
    }
    if (progress && !progress(1.0)) throw OperationCancelled();

    result.positions.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const auto p = x.segment<3>(3 * static_cast<Eigen::Index>(i));
        result.positions[i] = {p.x(), p.y(), p.z()};
    }
    result.max_strain = energy.max_strain(x);
    result.deviation = measure_deviation(shell, result.positions);
    return result;
}

}  // namespace easytoy
