// src/core/pattern/simulate_local_global.h — the stuffed shell solved by local–global iterations
// with one prefactorised matrix (projective dynamics, Bouaziz et al. 2014, for statics), the
// LinearSolver::LocalGlobal choice of simulate() (issue 20 compares it with Newton:
// docs/performance.md). Internal: only simulate.cpp and the tests include it.
//
// The energy is pattern/shell_energy's, unchanged, so the fixed point is Newton's equilibrium.
//  - Local step, per triangle: F = U Σ Vᵀ against the flat rest shape, projected onto
//    T = U Σ* Vᵀ with σ* = σ − w′(σ)/k (k the fabric's stretch stiffness): the rest shape (σ* = 1)
//    where the triangle is taut up to the stretch limit; σ* = σ, no pull, where it is slack
//    (tension field: σ clamped to [0.5, 1], up to the tiny compression ratio); past the stretch
//    limit pulled back 99× further (the lock-up).
//  - Bending: the constant hinge term, exactly quadratic.
//  - Pressure: the external force p ∂V/∂x at the current positions, updated each iteration.
//  - Global step: M x′ = Σ k A₀ GᵀT + p ∂V/∂x + ε x, with the constant
//    M = k Σ A₀ GᵀG + L_bend + ε I (ShellEnergy::constant_stiffness; ε = 1e-6 of its mean diagonal
//    fixes the free translation), one n×n sparse LDLT for all three coordinates, factorised once.
//    This step is x − M⁻¹∇E(x), so it is taken as a direction: the step limit and the line search
//    of simulate_phases keep every iteration downhill and no triangle flipped, and an L-BFGS
//    history (kHistory pairs, M⁻¹ its initial inverse Hessian: Liu, Bouaziz & Kavan 2017)
//    speeds up the linear convergence of the plain iteration.
// Converged when the residual (SimulationResult::residual, the same as Newton's) is below the
// tolerance. Cost: one factorisation of n×n, then per iteration one energy gradient, O(triangles),
// and a triangular solve for 3 right-hand sides.
// A solve that stalls (no acceptable step, even without the history) returns what it reached.
#pragma once
#include <Eigen/Core>

#include "core/pattern/shell_energy.h"
#include "core/pattern/simulate.h"

namespace easytoy::simulate_detail {

//! Runs the local–global iterations from x (3 coordinates a vertex, the design) until the
//! residual is below options.tolerance or options.local_global_iterations; fills result's
//! iterations, residual, converged and stats. \throw OperationCancelled through options.progress
void solve_local_global(const SewnShell& shell, const SimulateOptions& options, const ShellEnergy& energy,
                        Eigen::VectorXd& x, SimulationResult& result);

}  // namespace easytoy::simulate_detail
