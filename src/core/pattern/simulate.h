// src/core/pattern/simulate.h — the stuffed-toy preview: the sewn pattern pieces, inflated by
// the stuffing, solved to static equilibrium (issue 11, after Plushie, Mori & Igarashi 2007).
//
// Input is the sewn shell: the design's closed triangle mesh with seams already joined (the
// matching boundary points of neighbouring pieces are one vertex), and for every triangle its
// rest shape, the corners of that triangle in its flat pattern piece. The shell starts at the
// design and settles where the fabric's membrane and bending forces balance the pressure
// (pattern/shell_energy for the energy).
//
// Method: Newton's method on the total potential energy with Levenberg–Marquardt damping and an
// Armijo backtracking line search (projected Newton far from the solution, the exact Hessian
// near it: see simulate.cpp), the linear systems solved by Eigen's SimplicialLDLT (pattern
// analysed once, refactorised each iteration; SimulateOptions::solver picks CHOLMOD's supernodal
// LLᵀ instead, slower on the preview's meshes of a few thousand triangles: docs/performance.md). Why Newton rather than projective dynamics or
// XPBD: the acceptance test is a force residual of 1e-4 of the pressure force on fabrics whose
// stiffness is 10⁴× the pressure (felt); a second-order method converges quadratically near the
// solution (a sphere: 5 iterations), while both alternatives converge linearly at a rate that
// worsens with that stiffness ratio. (On a cow-shaped toy the line search still cuts many steps
// where triangles switch between slack and taut: ~100 iterations, see bench/simulate_bench.)
// LinearSolver::LocalGlobal is the projective-dynamics alternative (pattern/simulate_local_global),
// with an L-BFGS history on its one prefactorised matrix: hundreds of cheap iterations, faster
// than Newton in felt and on the test shapes, slower in fleece (docs/performance.md), so not the
// default. Energy descent also makes the tension-field (wrinkling) membrane, whose compressed
// directions have no stiffness, robust: the damping takes over there, never a division by zero.
//
// Thread-safety: no global state; simulate() may run on a background thread, with progress and
// cancel through options.progress.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "core/util/progress.h"
#include "core/pattern/fabric.h"
#include "core/util/geometry.h"

namespace easytoy {

struct SewnShell {
    std::vector<Vec3> positions;                          //!< start = the 3D design, mm
    std::vector<std::array<std::uint32_t, 3>> triangles;  //!< closed, outward oriented
    std::vector<std::array<Vec2, 3>> rest;                //!< per triangle, flat corners (mm)
};

//! The sparse direct solver of the Newton steps (issue 20 compares them: docs/performance.md).
enum class LinearSolver {
    SimplicialLDLT,     //!< Eigen's, natural AMD ordering
    CholmodSupernodal,  //!< SuiteSparse CHOLMOD's supernodal LLᵀ (AMD/METIS ordering, BLAS kernels)
    //! Not Newton: local–global (projective-dynamics) iterations with one constant matrix,
    //! factorised once (pattern/simulate_local_global.h), to options.local_global_iterations.
    LocalGlobal,
};

struct SimulateOptions {
    Fabric fabric = fabric_preset(FabricPreset::Felt);
    double pressure = kFirmPressure;  //!< N/mm² (stuffing_pressure(firmness))
    //! Converged when the residual (see SimulationResult) is below this.
    double tolerance = 1e-4;
    int max_iterations = 300;
    //! Up to this many vertices each Newton step is exact (sparse LDLT); above, it is inexact
    //! (incomplete-Cholesky preconditioned conjugate gradients), which needs more Newton
    //! iterations but no fill-in (measured on the 10k-triangle benchmark toy: LDLT 5.4 s,
    //! PCG 17.5 s, on a loaded machine).
    std::size_t direct_solver_vertices = 20000;
    LinearSolver solver = LinearSolver::SimplicialLDLT;
    //! The iteration budget of LinearSolver::LocalGlobal (each one a gradient and a triangular
    //! solve, no factorisation: far cheaper than a Newton iteration, and many more are needed).
    int local_global_iterations = 20000;
    //! Called with the fraction done (an estimate from the residual, which may dip); false
    //! cancels (OperationCancelled). Called on the thread that runs simulate().
    Progress progress = {};
};

//! How far the simulated toy is from the design.
struct Deviation {
    //! Per vertex: distance of the simulated vertex from the design surface, mm.
    std::vector<double> vertex_mm;
    //! Symmetric Hausdorff distance, vertex-to-surface both ways, mm.
    double hausdorff_mm = 0;
    //! Enclosed volume of the simulated toy / that of the design.
    double volume_ratio = 1;
    //! Where the deviation is largest: the vertex, and the connected region around it whose
    //! deviation is at least half the largest (the place to suggest a dart or a seam change).
    std::uint32_t worst_vertex = 0;
    std::vector<std::uint32_t> worst_region;
    Vec3 worst_region_centre;  //!< mean design position of the region's vertices
    //! The toy bulges outward there (too much fabric for the shape: a dart takes it in); false
    //! when it sinks inward (a concave detail the stuffing pushes out: it needs a seam there).
    bool worst_bulges_out = true;
};

//! Where the solve's time went (wall seconds of this thread) and how much work it did.
struct SolveStats {
    int factorizations = 0;       //!< Hessian factorisations (one per damping attempt)
    int energy_evaluations = 0;   //!< energy + gradient evaluations in the line search
    int shortened_steps = 0;      //!< accepted or failed steps the line search cut below 1
    int exact_steps = 0;          //!< accepted steps with the exact (not projected) Hessian
    double assemble_s = 0, factor_s = 0, solve_s = 0, line_search_s = 0;
    double solve_total_s = 0;     //!< the Newton loop, without validation and deviation
};

struct SimulationResult {
    std::vector<Vec3> positions;  //!< the stuffed toy, mm
    int iterations = 0;
    //! max over vertices |net force| / mean pressure force on a vertex (p · area / vertices);
    //! for zero pressure, relative to the membrane force of a 0.1 % strain on a mean edge; never
    //! relative to less than that of a 1e-6 strain (a push no fabric feels counts as none).
    double residual = 0;
    bool converged = false;
    double max_strain = 0;  //!< largest principal strain of any triangle (0.01 = 1 %)
    Deviation deviation;
    SolveStats stats;
};

//! Refuses a shell the simulation cannot sew: mismatched sizes, indices out of range, non-finite
//! coordinates, an edge with one triangle ("the pattern has a seam without a partner near
//! (x, y, z)"), an edge with more than two or with inconsistent orientation, a degenerate rest
//! triangle. \throw InvalidInput naming what and where
void validate_sewn_shell(const SewnShell& shell);

//! Inflates the shell to static equilibrium. O(iterations × sparse LDLT of 3n unknowns); a
//! 10k-triangle toy takes about 100 Newton iterations, ~5 s (not yet the 2 s of issue 11: the
//! line search cuts most steps where triangles switch between slack and taut).
//! \throw InvalidInput for a bad shell (validate_sewn_shell) or bad options
//! \throw OperationCancelled when options.progress returns false
//! A solve that stalls (no acceptable step after raising the damping 40 times) returns what it
//! reached with converged = false.
SimulationResult simulate(const SewnShell& shell, const SimulateOptions& options = {});

//! The deviation of `simulated` (same triangles) from the design `shell.positions`.
Deviation measure_deviation(const SewnShell& shell, const std::vector<Vec3>& simulated);

}  // namespace easytoy
