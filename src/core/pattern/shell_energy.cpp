// src/core/pattern/shell_energy.cpp — membrane, bending and pressure energy of a sewn shell.
#include "core/pattern/shell_energy.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace easytoy {

namespace {

using M32 = Eigen::Matrix<double, 3, 2>;
using V3 = Eigen::Vector3d;

V3 at(const Eigen::VectorXd& x, std::uint32_t v) { return x.segment<3>(3 * static_cast<Eigen::Index>(v)); }

double cot_at(Vec2 p, Vec2 q, Vec2 r) {
    const Vec2 a = q - p, b = r - p;
    return dot(a, b) / std::abs(cross(a, b));
}

// The principal stretches and frames of a 3×2 deformation gradient F = U Σ Vᵀ, from the closed
// form eigen-decomposition of Fᵀ F (a 2×2 symmetric matrix): cheaper and branch-free compared
// with a general SVD, and exact enough for stretches far from zero.
struct Principal {
    double s1, s2;
    V3 u1, u2, u3;
    Eigen::Vector2d v1, v2;
};

Principal principal(const M32& F) {
    const double a = F.col(0).squaredNorm(), c = F.col(1).squaredNorm(), b = F.col(0).dot(F.col(1));
    const double mid = 0.5 * (a + c), rad = std::hypot(0.5 * (a - c), b);
    Principal p;
    p.s1 = std::sqrt(std::max(mid + rad, 0.0));
    p.s2 = std::sqrt(std::max(mid - rad, 0.0));
    const double theta = 0.5 * std::atan2(2 * b, a - c);
    p.v1 = {std::cos(theta), std::sin(theta)};
    p.v2 = {-std::sin(theta), std::cos(theta)};
    const V3 f1 = F * p.v1, f2 = F * p.v2;
    p.u1 = p.s1 > 0 ? V3(f1 / p.s1) : V3(1, 0, 0);
    V3 n = F.col(0).cross(F.col(1));
    if (n.norm() > 1e-300) n.normalize();
    else n = p.u1.unitOrthogonal();
    p.u2 = p.s2 > 1e-12 * p.s1 ? V3(f2 / p.s2) : V3(n.cross(p.u1));
    p.u3 = p.u1.cross(p.u2);
    return p;
}

Eigen::Matrix3d skew(const V3& v) {
    Eigen::Matrix3d m;
    m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
    return m;
}

}  // namespace

ShellEnergy::ShellEnergy(std::size_t vertex_count, const std::vector<std::array<std::uint32_t, 3>>& triangles,
                         const std::vector<std::array<Vec2, 3>>& rest, const Fabric& fabric, double pressure)
    : tris_(triangles), fabric_(fabric), pressure_(pressure) {
    const std::size_t nt = triangles.size();
    tri_.resize(nt);
    for (std::size_t t = 0; t < nt; ++t) {
        const auto& r = rest[t];
        Eigen::Matrix2d Dm;
        Dm << r[1].x - r[0].x, r[2].x - r[0].x, r[1].y - r[0].y, r[2].y - r[0].y;
        const Eigen::Matrix2d inv = Dm.inverse();
        Triangle& T = tri_[t];
        T.v = triangles[t];
        T.area = 0.5 * std::abs(Dm.determinant());
        T.b[1] = {inv(0, 0), inv(0, 1)};
        T.b[2] = {inv(1, 0), inv(1, 1)};
        T.b[0] = {-T.b[1][0] - T.b[2][0], -T.b[1][1] - T.b[2][1]};
    }
    // Hinges: every edge with its two triangles; halfedge i→j lies in t1, j→i in t2.
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::pair<std::uint32_t, int>> half;
    for (std::uint32_t t = 0; t < nt; ++t)
        for (int k = 0; k < 3; ++k) half[{triangles[t][k], triangles[t][(k + 1) % 3]}] = {t, k};
    for (const auto& [key, tk] : half) {
        if (key.first > key.second) continue;
        const auto other = half.find({key.second, key.first});
        if (other == half.end()) continue;
        const auto [t1, k1] = tk;
        const auto [t2, k2] = other->second;
        // In t1 corners k1 = i, k1+1 = j, k1+2 = opposite k; in t2 corners k2 = j, k2+1 = i.
        const auto& r1 = rest[t1];
        const auto& r2 = rest[t2];
        const Vec2 i1 = r1[k1], j1 = r1[(k1 + 1) % 3], o1 = r1[(k1 + 2) % 3];
        const Vec2 j2 = r2[k2], i2 = r2[(k2 + 1) % 3], o2 = r2[(k2 + 2) % 3];
        // A seam is a hinge: the two triangles lie in different pieces (their shared corners sit at
        // different places in the fabric), the sewn fold there carries no bending moment.
        const double tol = 1e-6 * (norm(j1 - i1) + norm(j2 - i2));
        if (norm(i1 - i2) > tol || norm(j1 - j2) > tol) continue;
        const double c01 = cot_at(i1, j1, o1), c03 = cot_at(j1, i1, o1);
        const double c02 = cot_at(i2, j2, o2), c04 = cot_at(j2, i2, o2);
        const double w = std::sqrt(fabric.bending_stiffness * 3.0 / (tri_[t1].area + tri_[t2].area));
        hinge_.push_back({{key.first, key.second, triangles[t1][(k1 + 2) % 3], triangles[t2][(k2 + 2) % 3]},
                          {w * (c03 + c04), w * (c01 + c02), -w * (c01 + c03), -w * (c02 + c04)}});
    }
    // Pattern: a full 3×3 block for every coupled vertex pair (triangle corners, hinge stencils).
    using Trip = Eigen::Triplet<double>;
    std::vector<Trip> trips;
    trips.reserve(nt * 81 + hinge_.size() * 144);
    auto add_block = [&](std::uint32_t a, std::uint32_t b) {
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c) trips.emplace_back(3 * a + r, 3 * b + c, 0.0);
    };
    for (const auto& T : tri_)
        for (auto a : T.v)
            for (auto b : T.v) add_block(a, b);
    for (const auto& h : hinge_)
        for (auto a : h.v)
            for (auto b : h.v) add_block(a, b);
    const auto n3 = static_cast<Eigen::Index>(3 * vertex_count);
    pattern_.resize(n3, n3);
    pattern_.setFromTriplets(trips.begin(), trips.end());
    pattern_.makeCompressed();
    for (auto& T : tri_)
        for (int a = 0; a < 3; ++a)
            for (int b = 0; b < 3; ++b) T.block[3 * a + b] = block_index(T.v[a], T.v[b]);
    diagonal_.resize(static_cast<std::size_t>(n3));
    for (Eigen::Index i = 0; i < n3; ++i)
        diagonal_[static_cast<std::size_t>(i)] = pattern_.outerIndexPtr()[i] + block_index(static_cast<std::uint32_t>(i / 3), static_cast<std::uint32_t>(i / 3)) + i % 3;
    // The constant bending Hessian: k_b w Kᵢ Kⱼ I₃ (the weights are inside k already).
    base_values_ = Eigen::VectorXd::Zero(pattern_.nonZeros());
    const int* outer = pattern_.outerIndexPtr();
    for (const auto& h : hinge_)
        for (int a = 0; a < 4; ++a)
            for (int b = 0; b < 4; ++b) {
                const std::int64_t off = block_index(h.v[a], h.v[b]);
                for (int c = 0; c < 3; ++c) base_values_[outer[3 * h.v[b] + c] + off + c] += h.k[a] * h.k[b];
            }
}

std::int64_t ShellEnergy::block_index(std::uint32_t row_vertex, std::uint32_t col_vertex) const {
    // Offset of row 3·row_vertex inside column 3·col_vertex; columns 3c, 3c+1, 3c+2 share it.
    const int* outer = pattern_.outerIndexPtr();
    const int* inner = pattern_.innerIndexPtr();
    const int col = static_cast<int>(3 * col_vertex);
    const int* begin = inner + outer[col];
    const int* end = inner + outer[col + 1];
    const int* it = std::lower_bound(begin, end, static_cast<int>(3 * row_vertex));
    return it - begin;
}

// Compression: the wrinkles' small stiffness down to half the rest length, full stiffness past
// that (a triangle cannot gather more than half of itself into folds), so an unstuffed shell
// goes slack without its triangles collapsing.
constexpr double kCompressionLimit = 0.5;

double ShellEnergy::membrane(double s) const {
    const double e = s - 1, k = fabric_.stretch_stiffness;
    if (e < 0) {
        const double under = kCompressionLimit - s;
        return 0.5 * k * fabric_.compression_ratio * e * e + (under > 0 ? 0.5 * k * under * under : 0.0);
    }
    const double over = e - fabric_.stretch_limit;
    return 0.5 * k * e * e + (over > 0 ? 0.5 * 99 * k * over * over : 0.0);
}
double ShellEnergy::membrane_d(double s) const {
    const double e = s - 1, k = fabric_.stretch_stiffness;
    if (e < 0) return k * fabric_.compression_ratio * e - (s < kCompressionLimit ? k * (kCompressionLimit - s) : 0.0);
    const double over = e - fabric_.stretch_limit;
    return k * e + (over > 0 ? 99 * k * over : 0.0);
}
double ShellEnergy::membrane_dd(double s) const {
    const double e = s - 1, k = fabric_.stretch_stiffness;
    if (e < 0) return k * fabric_.compression_ratio + (s < kCompressionLimit ? k : 0.0);
    return e > fabric_.stretch_limit ? 100 * k : k;
}

double ShellEnergy::volume(const Eigen::VectorXd& x, const std::vector<std::array<std::uint32_t, 3>>& triangles) {
    double v = 0;
    for (const auto& t : triangles) v += at(x, t[0]).dot(at(x, t[1]).cross(at(x, t[2])));
    return v / 6;
}

namespace {
M32 deformation(const Eigen::VectorXd& x, const std::array<std::uint32_t, 3>& v,
                const std::array<std::array<double, 2>, 3>& b) {
    M32 F = M32::Zero();
    for (int a = 0; a < 3; ++a) F += at(x, v[a]) * Eigen::RowVector2d(b[a][0], b[a][1]);
    return F;
}
}  // namespace

double ShellEnergy::energy(const Eigen::VectorXd& x) const {
    double e = 0;
    for (const auto& T : tri_) {
        const M32 F = deformation(x, T.v, T.b);
        const double a = F.col(0).squaredNorm(), c = F.col(1).squaredNorm(), b = F.col(0).dot(F.col(1));
        const double mid = 0.5 * (a + c), rad = std::hypot(0.5 * (a - c), b);
        e += T.area * (membrane(std::sqrt(mid + rad)) + membrane(std::sqrt(std::max(mid - rad, 0.0))));
    }
    for (const auto& h : hinge_) {
        V3 s = V3::Zero();
        for (int a = 0; a < 4; ++a) s += h.k[a] * at(x, h.v[a]);
        e += 0.5 * s.squaredNorm();
    }
    return e - pressure_ * volume(x, tris_);
}

double ShellEnergy::gradient(const Eigen::VectorXd& x, Eigen::VectorXd& g) const {
    g.setZero(x.size());
    double e = 0, vol = 0;
    for (const auto& T : tri_) {
        const M32 F = deformation(x, T.v, T.b);
        const Principal p = principal(F);
        e += T.area * (membrane(p.s1) + membrane(p.s2));
        const M32 P = T.area * (membrane_d(p.s1) * p.u1 * p.v1.transpose() + membrane_d(p.s2) * p.u2 * p.v2.transpose());
        for (int a = 0; a < 3; ++a)
            g.segment<3>(3 * T.v[a]) += P * Eigen::Vector2d(T.b[a][0], T.b[a][1]);
        const V3 x0 = at(x, T.v[0]), x1 = at(x, T.v[1]), x2 = at(x, T.v[2]);
        vol += x0.dot(x1.cross(x2));
        const double q = pressure_ / 6;
        g.segment<3>(3 * T.v[0]) -= q * x1.cross(x2);
        g.segment<3>(3 * T.v[1]) -= q * x2.cross(x0);
        g.segment<3>(3 * T.v[2]) -= q * x0.cross(x1);
    }
    for (const auto& h : hinge_) {
        V3 s = V3::Zero();
        for (int a = 0; a < 4; ++a) s += h.k[a] * at(x, h.v[a]);
        e += 0.5 * s.squaredNorm();
        for (int a = 0; a < 4; ++a) g.segment<3>(3 * h.v[a]) += h.k[a] * s;
    }
    return e - pressure_ * vol / 6;
}

void ShellEnergy::hessian(const Eigen::VectorXd& x, double damping, Eigen::SparseMatrix<double>& H, bool exact) const {
    if (H.nonZeros() != pattern_.nonZeros()) H = pattern_;
    Eigen::Map<Eigen::VectorXd> values(H.valuePtr(), H.nonZeros());
    values = base_values_;
    const int* outer = H.outerIndexPtr();
    double* val = H.valuePtr();
    Eigen::Matrix<double, 9, 9> local;
    for (const auto& T : tri_) {
        const M32 F = deformation(x, T.v, T.b);
        const Principal p = principal(F);
        const double d1 = membrane_d(p.s1), d2 = membrane_d(p.s2);
        const double dd1 = membrane_dd(p.s1), dd2 = membrane_dd(p.s2);
        const double flip = p.s1 - p.s2 > 1e-8 ? (d1 - d2) / (p.s1 - p.s2) : 0.5 * (dd1 + dd2);
        const double r2 = 1 / std::sqrt(2.0);
        // The six eigenmodes of ∂²ψ/∂F² and their eigenvalues, clamped to >= 0.
        const std::array<std::pair<M32, double>, 6> modes{{
            {p.u1 * p.v1.transpose(), dd1},
            {p.u2 * p.v2.transpose(), dd2},
            {r2 * (p.u2 * p.v1.transpose() - p.u1 * p.v2.transpose()), (d1 + d2) / std::max(p.s1 + p.s2, 1e-12)},
            {r2 * (p.u2 * p.v1.transpose() + p.u1 * p.v2.transpose()), flip},
            {p.u3 * p.v1.transpose(), d1 / std::max(p.s1, 1e-12)},
            {p.u3 * p.v2.transpose(), d2 / std::max(p.s2, 1e-12)},
        }};
        local.setZero();
        for (const auto& [M, lambda] : modes) {
            if (!exact && lambda <= 0) continue;
            Eigen::Matrix<double, 9, 1> q;
            for (int a = 0; a < 3; ++a) q.segment<3>(3 * a) = M * Eigen::Vector2d(T.b[a][0], T.b[a][1]);
            local.noalias() += (T.area * lambda) * q * q.transpose();
        }
        // Pressure: H(a, a+1) = p/6 [x_{a+2}]×, H(a+1, a) its transpose.
        for (int a = 0; a < 3; ++a) {
            const Eigen::Matrix3d S = (pressure_ / 6) * skew(at(x, T.v[(a + 2) % 3]));
            const int b = (a + 1) % 3;
            local.block<3, 3>(3 * a, 3 * b) += S;
            local.block<3, 3>(3 * b, 3 * a) -= S;
        }
        for (int a = 0; a < 3; ++a)
            for (int b = 0; b < 3; ++b) {
                const std::int64_t off = T.block[3 * a + b];
                for (int c = 0; c < 3; ++c) {
                    double* col = val + outer[3 * T.v[b] + c] + off;
                    for (int r = 0; r < 3; ++r) col[r] += local(3 * a + r, 3 * b + c);
                }
            }
    }
    for (std::int64_t d : diagonal_) val[d] += damping;
}

Eigen::SparseMatrix<double> ShellEnergy::constant_stiffness(double membrane_weight) const {
    std::vector<Eigen::Triplet<double>> trips;
    trips.reserve(tri_.size() * 9 + hinge_.size() * 16);
    for (const auto& T : tri_)
        for (int a = 0; a < 3; ++a)
            for (int b = 0; b < 3; ++b)
                trips.emplace_back(T.v[a], T.v[b], membrane_weight * T.area * (T.b[a][0] * T.b[b][0] + T.b[a][1] * T.b[b][1]));
    for (const auto& h : hinge_)
        for (int a = 0; a < 4; ++a)
            for (int b = 0; b < 4; ++b) trips.emplace_back(h.v[a], h.v[b], h.k[a] * h.k[b]);
    const auto n = static_cast<Eigen::Index>(pattern_.rows() / 3);
    Eigen::SparseMatrix<double> m(n, n);
    m.setFromTriplets(trips.begin(), trips.end());
    m.makeCompressed();
    return m;
}

double ShellEnergy::max_strain(const Eigen::VectorXd& x) const {
    double m = 0;
    for (const auto& T : tri_) m = std::max(m, principal(deformation(x, T.v, T.b)).s1 - 1);
    return m;
}

}  // namespace easytoy
