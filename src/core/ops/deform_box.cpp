#include "core/ops/deform_box.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/util/errors.h"
#include "core/util/parallel.h"

namespace easytoy {

void bernstein(int n, double x, double* out) {
    out[0] = 1;
    for (int k = 1; k <= n; ++k) {
        out[k] = x * out[k - 1];
        for (int i = k - 1; i >= 1; --i) out[i] = (1 - x) * out[i] + x * out[i - 1];
        out[0] = (1 - x) * out[0];
    }
}

BoxLattice::BoxLattice(Vec2 origin, Vec2 axis_u, double length_u, double length_v, int nu, int nv)
    : origin_(origin), length_u_(length_u), length_v_(length_v), nu_(nu), nv_(nv) {
    if (!(length_u > 0) || !(length_v > 0) || !std::isfinite(length_u) || !std::isfinite(length_v))
        throw InvalidInput("the box must have a positive size");
    if (nu < 2 || nv < 2 || nu > kMaxPoints || nv > kMaxPoints)
        throw InvalidInput("a box lattice has 2 to " + std::to_string(kMaxPoints) + " control points along each side");
    const double l = norm(axis_u);
    if (!(l > 0)) throw InvalidInput("the box's axis has no direction");
    axis_u_ = (1.0 / l) * axis_u;
    d_.assign(static_cast<std::size_t>(nu * nv), Vec2{});
}

Vec2 BoxLattice::rest(int i, int j) const {
    const double s = static_cast<double>(i) / (nu_ - 1), t = static_cast<double>(j) / (nv_ - 1);
    return origin_ + (s * length_u_) * axis_u_ + (t * length_v_) * axis_v();
}

bool BoxLattice::moved() const {
    return std::any_of(d_.begin(), d_.end(), [](Vec2 d) { return d.x != 0 || d.y != 0; });
}

std::pair<int, double> BoxLattice::nearest(Vec2 p) const {
    int best = 0;
    double best_d = std::numeric_limits<double>::infinity();
    for (int i = 0; i < nu_; ++i)
        for (int j = 0; j < nv_; ++j) {
            const double d = norm(point(i, j) - p);
            if (d < best_d) best_d = d, best = index(i, j);
        }
    return {best, best_d};
}

double BoxLattice::spacing() const { return std::min(length_u_ / (nu_ - 1), length_v_ / (nv_ - 1)); }

Vec2 BoxLattice::box_coordinates(Vec2 p) const {
    const Vec2 q = p - origin_;
    return {dot(q, axis_u_) / length_u_, dot(q, axis_v()) / length_v_};
}

Vec2 BoxLattice::displacement_at(Vec2 st) const {
    double bu[kMaxPoints], bv[kMaxPoints];
    bernstein(nu_ - 1, st.x, bu);
    bernstein(nv_ - 1, st.y, bv);
    Vec2 d{};
    for (int i = 0; i < nu_; ++i) {
        Vec2 column{};
        for (int j = 0; j < nv_; ++j) column = column + bv[j] * d_[index(i, j)];
        d = d + bu[i] * column;
    }
    return d;
}

void BoxLattice::elevate(bool u_direction) {
    const int n = u_direction ? nu_ : nv_;  // points now; degree n − 1
    if (n + 1 > kMaxPoints)
        throw InvalidInput("a box side holds at most " + std::to_string(kMaxPoints) + " control points");
    const int nu = u_direction ? nu_ + 1 : nu_, nv = u_direction ? nv_ : nv_ + 1;
    std::vector<Vec2> e(static_cast<std::size_t>(nu * nv));
    auto old_at = [&](int i, int j) { return d_[index(i, j)]; };
    for (int i = 0; i < nu; ++i)
        for (int j = 0; j < nv; ++j) {
            const int k = u_direction ? i : j;  // index along the elevated direction, 0..n
            const double a = static_cast<double>(k) / n;
            Vec2 prev{}, here{};
            if (k > 0) prev = u_direction ? old_at(i - 1, j) : old_at(i, j - 1);
            if (k < n) here = u_direction ? old_at(i, j) : old_at(i, j);
            e[static_cast<std::size_t>(i * nv + j)] = a * prev + (1 - a) * here;
        }
    nu_ = nu, nv_ = nv;
    d_ = std::move(e);
}

void BoxLattice::reduce(bool u_direction) {
    const int n = u_direction ? nu_ : nv_;
    if (n - 1 < 2) throw InvalidInput("a box side keeps at least 2 control points (its corners)");
    const int m = n - 1;                  // points after
    const int samples = 8 * n;
    Eigen::MatrixXd a(samples, m);
    std::vector<double> old_basis(static_cast<std::size_t>(samples * n));
    double b[kMaxPoints];
    for (int k = 0; k < samples; ++k) {
        const double x = (k + 0.5) / samples;
        bernstein(m - 1, x, b);
        for (int c = 0; c < m; ++c) a(k, c) = b[c];
        bernstein(n - 1, x, b);
        for (int c = 0; c < n; ++c) old_basis[static_cast<std::size_t>(k * n + c)] = b[c];
    }
    const auto qr = a.colPivHouseholderQr();
    const int other = u_direction ? nv_ : nu_;
    const int nu = u_direction ? m : nu_, nv = u_direction ? nv_ : m;
    std::vector<Vec2> r(static_cast<std::size_t>(nu * nv));
    for (int o = 0; o < other; ++o) {
        Eigen::MatrixXd f(samples, 2);
        for (int k = 0; k < samples; ++k) {
            Vec2 v{};
            for (int c = 0; c < n; ++c)
                v = v + old_basis[static_cast<std::size_t>(k * n + c)] * (u_direction ? d_[index(c, o)] : d_[index(o, c)]);
            f(k, 0) = v.x, f(k, 1) = v.y;
        }
        const Eigen::MatrixXd x = qr.solve(f);
        for (int c = 0; c < m; ++c) {
            const int i = u_direction ? c : o, j = u_direction ? o : c;
            r[static_cast<std::size_t>(i * nv + j)] = {x(c, 0), x(c, 1)};
        }
    }
    nu_ = nu, nv_ = nv;
    d_ = std::move(r);
}

BoxLattice make_box_lattice(const Mesh& mesh, const Affine& to_view, Vec2 axis_from, Vec2 axis_to, int nu, int nv) {
    const Vec2 axis = axis_to - axis_from;
    const double l = norm(axis);
    if (!(l > 1e-6)) throw InvalidInput("the box's axis needs two different points");
    if (mesh.empty()) throw InvalidInput("the object has no surface to put a box around");
    const Vec2 e = (1.0 / l) * axis, f{-e.y, e.x};
    double s0 = std::numeric_limits<double>::infinity(), s1 = -s0, t0 = s0, t1 = -s0;
    for (VertexId v : mesh.surface().vertices()) {
        const Vec3 p = to_view.apply(mesh.position(v));
        const double s = dot(Vec2{p.x, p.y}, e), t = dot(Vec2{p.x, p.y}, f);
        s0 = std::min(s0, s), s1 = std::max(s1, s), t0 = std::min(t0, t), t1 = std::max(t1, t);
    }
    const double pad = std::max(1.0, 0.04 * std::max(s1 - s0, t1 - t0));
    s0 -= pad, s1 += pad, t0 -= pad, t1 += pad;
    if (nu == 0 && nv == 0) {
        if (s1 - s0 >= t1 - t0) nu = 4, nv = 2;
        else nu = 2, nv = 4;
    } else if (nu == 0 || nv == 0) {
        throw InvalidInput("give both lattice counts or neither");
    }
    return BoxLattice(s0 * e + t0 * f, e, s1 - s0, t1 - t0, nu, nv);
}

BoxSelection::BoxSelection(const Mesh& mesh, const Affine& to_view, const BoxLattice& rest)
    : nu_(rest.nu()), nv_(rest.nv()) {
    const Affine from_view = to_view.inverse();
    along_u_ = from_view.apply_linear({1, 0, 0});
    along_v_ = from_view.apply_linear({0, 1, 0});
    const std::size_t stride = static_cast<std::size_t>(nu_ + nv_);
    basis_.reserve(mesh.num_vertices() * stride);
    for (VertexId v : mesh.surface().vertices()) {
        const Vec3 p = to_view.apply(mesh.position(v));
        const Vec2 st = rest.box_coordinates({p.x, p.y});
        if (st.x < 0 || st.x > 1 || st.y < 0 || st.y > 1) continue;
        vertices_.push_back(v);
        original_local_.push_back(mesh.position(v));
        st_.push_back(st);
        basis_.resize(basis_.size() + stride);
        double* b = basis_.data() + basis_.size() - stride;
        bernstein(nu_ - 1, st.x, b);
        bernstein(nv_ - 1, st.y, b + nu_);
    }
}

void BoxSelection::apply(Mesh& mesh, const BoxLattice& lattice) const {
    const std::size_t n = vertices_.size();
    if (!lattice.moved()) {
        for (std::size_t i = 0; i < n; ++i) mesh.set_position(vertices_[i], original_local_[i]);
        return;
    }
    // A view-plane move (d.x, d.y, 0) is this local move: to_view⁻¹ is affine.
    auto place = [&](std::size_t k, Vec2 d) {
        mesh.set_position(vertices_[k], original_local_[k] + d.x * along_u_ + d.y * along_v_);
    };
    constexpr std::size_t kMinChunk = 8192;  // vertices a thread takes at least
    if (lattice.nu() != nu_ || lattice.nv() != nv_) {
        parallel_ranges(n, kMinChunk, [&](std::size_t begin, std::size_t end) {
            for (std::size_t k = begin; k < end; ++k) place(k, lattice.displacement_at(st_[k]));
        });
        return;
    }
    // The control points' displacements, x and y apart; the sums run in displacement_at's order.
    double dx[BoxLattice::kMaxPoints * BoxLattice::kMaxPoints], dy[BoxLattice::kMaxPoints * BoxLattice::kMaxPoints];
    for (int i = 0; i < nu_; ++i)
        for (int j = 0; j < nv_; ++j) {
            const Vec2 d = lattice.displacement(i, j);
            dx[i * nv_ + j] = d.x, dy[i * nv_ + j] = d.y;
        }
    const std::size_t stride = static_cast<std::size_t>(nu_ + nv_);
    parallel_ranges(n, kMinChunk, [&](std::size_t begin, std::size_t end) {
        for (std::size_t k = begin; k < end; ++k) {
            const double* bu = basis_.data() + k * stride;
            const double* bv = bu + nu_;
            double x = 0, y = 0;
            for (int i = 0; i < nu_; ++i) {
                double cx = 0, cy = 0;
                for (int j = 0; j < nv_; ++j) cx += bv[j] * dx[i * nv_ + j], cy += bv[j] * dy[i * nv_ + j];
                x += bu[i] * cx, y += bu[i] * cy;
            }
            place(k, {x, y});
        }
    });
}

}  // namespace easytoy
