// src/core/pattern/simulate_phases.h — the phases of simulate() (simulate.h), one function each,
// so a test can run one and check what it promises. Internal: only simulate.cpp and the tests
// include it.
//
// simulate() is: validate the shell and the options; force_scale (what the residual is relative
// to); initial_damping (from the Hessian's diagonal at the design); then Newton iterations, each
// reporting progress_fraction, solving the damped Newton system, limit_step, and line_search;
// last the result's strain and deviation.
#pragma once
#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <array>
#include <cstdint>
#include <vector>

#include "core/pattern/shell_energy.h"
#include "core/pattern/simulate.h"

namespace easytoy::simulate_detail {

//! The scale of the force residual and of a step.
struct ForceScale {
    //! The pressure force on a mean vertex, pressure · (total rest area) / vertices, but never
    //! under the membrane force of a 1e-6 strain along a mean rest edge (a push no fabric feels
    //! counts as none); for zero pressure, that of a 0.1 % strain, 1e-3 · stretch_stiffness ·
    //! mean_edge. N.
    double force_ref = 0;
    double mean_edge = 0;  //!< mean length of the rest triangles' edges, mm
};
//! O(triangles). The shell must have at least one triangle and one vertex (validate_sewn_shell).
ForceScale force_scale(const SewnShell& shell, double pressure, double stretch_stiffness);

//! The Levenberg–Marquardt damping the solve starts from and never goes below: with D the mean
//! |diagonal entry| of H (at least 1e-300), {start = 1e-6·D, floor = 1e-10·D}. O(rows).
struct Damping {
    double start = 0, floor = 0;
};
Damping initial_damping(const Eigen::SparseMatrix<double>& H);

//! The fraction done reported at Newton iteration `iteration`: how far the residual has come
//! from `residual0` towards `tolerance` on a log scale, clamped to 0..0.99, and never less than
//! iteration / max_iterations. Needs residual0 > tolerance > 0 and residual > 0.
double progress_fraction(double residual0, double residual, double tolerance, int iteration, int max_iterations);

//! Limits the Newton direction d (3 coordinates a vertex) in place: the whole step is scaled down
//! so that no vertex moves more than `max_step`; then each vertex is capped at `mean_edge`, kept
//! only when that capped step still goes downhill (g·d < 0), so a slack region's long move does
//! not make the line search shorten the step everywhere. O(n).
void limit_step(Eigen::VectorXd& d, const Eigen::VectorXd& g, double max_step, double mean_edge);

//! The largest |3-vector| of v (one a vertex). O(n).
double max_vertex_norm(const Eigen::VectorXd& v);

//! What line_search() did.
struct LineSearchResult {
    bool accepted = false;
    double alpha = 1;  //!< the last step length tried (1 when the full step was taken)
};
//! Backtracking from x along d (gd = g·d < 0), halving up to 30 times, skipping steps that flip a
//! triangle (its normal against `normals`, the normals at x; a triangle without area cannot flip)
//! or give a non-finite energy; a step is accepted when it meets Armijo's condition
//! (E ≤ e + 1e-4·α·gd), or, where the energy change is within `noise`, when it lowers the largest
//! vertex force. On acceptance x, g and e become the new point's; xt and gt are scratch.
//! Counts the energy evaluations in stats. O(tries · (triangles + energy)).
LineSearchResult line_search(const ShellEnergy& energy, const std::vector<std::array<std::uint32_t, 3>>& triangles,
                             const std::vector<Eigen::Vector3d>& normals, const Eigen::VectorXd& d, double gd, double noise,
                             Eigen::VectorXd& x, Eigen::VectorXd& g, double& e, Eigen::VectorXd& xt, Eigen::VectorXd& gt,
                             SolveStats& stats);

//! The (unnormalised) normal of triangle t at positions x: (b − a) × (c − a).
Eigen::Vector3d normal_of(const Eigen::VectorXd& x, const std::array<std::uint32_t, 3>& t);

}  // namespace easytoy::simulate_detail
