// src/core/pattern/shell_energy.h — the potential energy of a sewn, stuffed fabric shell, with its
// gradient and a Newton Hessian (the solver behind pattern/simulate).
//
//   E(x) = Σ_triangles A₀ (w(σ₁) + w(σ₂))          membrane, σ = principal stretches of the
//                                                      triangle against its flat rest shape
//        + ½ k_b Σ_edges 3/(A₁+A₂) |Σ Kᵢ xᵢ|²       bending (Bergou et al. 2006, flat rest),
//                                                      over edges inside a piece: a seam is a hinge
//        − p V(x)                                    stuffing pressure × enclosed volume
//
// w(σ) = ½ k (σ−1)² for σ ≥ 1, plus ½·99k (σ−1−limit)² past the stretch limit, and only
// ½ k·compression_ratio (σ−1)² for σ < 1: tension-field behaviour (a compressed direction
// wrinkles instead of pushing back), plus ½ k (0.5−σ)² below half the rest length. The membrane Hessian is built from the analytic eigensystem
// of an isotropic energy of a 3×2 deformation gradient (scaling, twist, flip and the two
// out-of-plane modes), each eigenvalue clamped at zero, so that block is positive semi-definite
// (or, on request, kept as it is: the exact Hessian, which simulate uses near the solution);
// the bending Hessian is constant and PSD; the pressure Hessian (skew 3×3 blocks) is exact and
// indefinite, which the solver's damping handles. The sparse pattern is fixed at construction, so
// each Hessian assembly writes straight into the matrix's value array.
#pragma once
#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <array>
#include <cstdint>
#include <vector>

#include "core/pattern/fabric.h"
#include "core/util/geometry.h"

namespace easytoy {

class ShellEnergy {
public:
    //! \pre a valid shell (closed, non-degenerate rest triangles): see validate_sewn_shell
    ShellEnergy(std::size_t vertex_count, const std::vector<std::array<std::uint32_t, 3>>& triangles,
                const std::vector<std::array<Vec2, 3>>& rest, const Fabric& fabric, double pressure);

    double energy(const Eigen::VectorXd& x) const;
    //! Energy, and the gradient into g (size 3n).
    double gradient(const Eigen::VectorXd& x, Eigen::VectorXd& g) const;
    //! The Hessian at x in the fixed pattern (full symmetric storage), plus damping·I. The
    //! membrane eigenvalues are clamped at zero (PSD) unless `exact`: then they are kept as they
    //! are, negative where a compressed triangle would buckle, and the matrix may be indefinite.
    void hessian(const Eigen::VectorXd& x, double damping, Eigen::SparseMatrix<double>& H, bool exact = false) const;
    //! The constant quadratic part a local–global solver factorises once (pattern/
    //! simulate_local_global): an n×n matrix, one row a vertex and the same for each coordinate,
    //! membrane_weight · Σ_triangles A₀ GᵀG (G the rest-shape gradient operator, F = G x: the
    //! membrane's Hessian where every triangle is taut at its rest shape, at that weight) plus the
    //! bending term's Hessian (constant, exact). Symmetric, full storage, PSD with the constant
    //! vectors (translations) in its kernel. O(triangles + hinges).
    Eigen::SparseMatrix<double> constant_stiffness(double membrane_weight) const;
    //! An empty matrix with the Hessian's pattern (analyse it once).
    const Eigen::SparseMatrix<double>& pattern() const { return pattern_; }
    //! Largest principal strain σ₁ − 1 over the triangles at x.
    double max_strain(const Eigen::VectorXd& x) const;

    static double volume(const Eigen::VectorXd& x, const std::vector<std::array<std::uint32_t, 3>>& triangles);

private:
    struct Triangle {
        std::array<std::uint32_t, 3> v;
        std::array<std::array<double, 2>, 3> b;  // F = Σ x_a b_aᵀ
        double area;
        std::array<std::int64_t, 9> block;      // value index of block (a, b) column 0, row 3a
    };
    struct Hinge {
        std::array<std::uint32_t, 4> v;
        std::array<double, 4> k;  // already multiplied by sqrt(k_b · 3/(A₁+A₂))
    };
    double membrane(double s) const;
    double membrane_d(double s) const;
    double membrane_dd(double s) const;
    std::int64_t block_index(std::uint32_t row_vertex, std::uint32_t col_vertex) const;

    const std::vector<std::array<std::uint32_t, 3>>& tris_;
    Fabric fabric_;
    double pressure_;
    std::vector<Triangle> tri_;
    std::vector<Hinge> hinge_;
    Eigen::SparseMatrix<double> pattern_;
    Eigen::VectorXd base_values_;            // the constant bending part
    std::vector<std::int64_t> diagonal_;     // value index of each diagonal entry
};

}  // namespace easytoy
