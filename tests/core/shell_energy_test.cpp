// tests/core/shell_energy_test.cpp — the stuffed preview's energy (pattern/shell_energy) against
// its own definition: the gradient is the derivative of the energy and the exact Hessian the
// derivative of the gradient (central differences), and the projected Hessian equals the exact
// one where no triangle is compressed. Newton's quadratic convergence near the solution
// (pattern/simulate) rests on the second.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/model/primitive.h"
#include "core/pattern/fabric.h"
#include "core/pattern/shell_energy.h"
#include "simulate_support.h"

using namespace easytoy;

namespace {

struct Case {
    SewnShell shell;
    Eigen::VectorXd x;
};

// A sphere shell (R = 40 mm) sewn from its own triangles, placed at scale × the design
// plus a random jiggle of up to `jiggle` mm a coordinate: with a jiggle, some triangles are
// stretched and others compressed.
Case sphere_case(double scale, double jiggle) {
    Case c;
    c.shell = test::isometric_shell(make_primitive(PrimitiveShape::Sphere, {0, 0, 0}, {80, 80, 80}, {.edge_mm = 8}));
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-jiggle, jiggle);
    c.x.resize(3 * static_cast<Eigen::Index>(c.shell.positions.size()));
    for (std::size_t i = 0; i < c.shell.positions.size(); ++i) {
        const Vec3 p = scale * c.shell.positions[i];
        c.x.segment<3>(3 * static_cast<Eigen::Index>(i)) << p.x + u(rng), p.y + u(rng), p.z + u(rng);
    }
    return c;
}

// Felt, but resisting compression at 0.3 of its stretch stiffness (the presets' 1e-5 makes the
// compressed triangles' terms too small to tell from rounding in a central difference).
ShellEnergy energy_of(const SewnShell& s) {
    Fabric f = fabric_preset(FabricPreset::Felt);
    f.compression_ratio = 0.3;
    return ShellEnergy(s.positions.size(), s.triangles, s.rest, f, stuffing_pressure(0.8));
}

Eigen::VectorXd random_direction(Eigen::Index n) {
    std::mt19937 rng(11);
    std::normal_distribution<double> g;
    Eigen::VectorXd v(n);
    for (Eigen::Index i = 0; i < n; ++i) v[i] = g(rng);
    return v / v.norm();
}

}  // namespace

TEST(ShellEnergy, GradientIsTheDerivativeOfTheEnergy) {
    const Case c = sphere_case(1.0, 0.6);
    const ShellEnergy e = energy_of(c.shell);
    Eigen::VectorXd g;
    e.gradient(c.x, g);
    const Eigen::VectorXd v = random_direction(c.x.size());
    const double h = 1e-5;
    const double numeric = (e.energy(c.x + h * v) - e.energy(c.x - h * v)) / (2 * h);
    EXPECT_NEAR(g.dot(v), numeric, 1e-5 * std::max(1.0, std::abs(numeric)));
}

// The exact Hessian times a direction is the change of the gradient along it, on a shell with
// both compressed and stretched triangles (where the projected one drops the compressed
// triangles' negative out-of-plane stiffness).
TEST(ShellEnergy, ExactHessianIsTheDerivativeOfTheGradient) {
    const Case c = sphere_case(1.0, 0.6);
    const ShellEnergy e = energy_of(c.shell);
    Eigen::SparseMatrix<double> H;
    e.hessian(c.x, 0, H, true);
    const Eigen::VectorXd v = random_direction(c.x.size());
    const double h = 1e-6;
    Eigen::VectorXd gp, gm;
    e.gradient(c.x + h * v, gp);
    e.gradient(c.x - h * v, gm);
    const Eigen::VectorXd numeric = (gp - gm) / (2 * h);
    const Eigen::VectorXd analytic = H * v;
    EXPECT_LT((analytic - numeric).norm(), 1e-6 * numeric.norm());
    // The projected Hessian is not: it leaves out the compressed triangles' negative modes. They
    // are small with the presets (whose compression stiffness is 1e-5 of the stretch stiffness),
    // but in a slack, wrinkling region they compete only with the bending stiffness, and without
    // them Newton converges linearly there (pattern/simulate).
    Eigen::SparseMatrix<double> P;
    e.hessian(c.x, 0, P, false);
    EXPECT_GT((P * v - numeric).norm(), 1e-4 * numeric.norm());
}

// Uniformly stretched by 1 % (under the 3 % limit), no triangle is compressed and no eigenvalue is
// clamped: the projected Hessian is the exact one.
TEST(ShellEnergy, ProjectedIsExactWhereNothingIsCompressed) {
    const Case c = sphere_case(1.01, 0.0);
    const ShellEnergy e = energy_of(c.shell);
    Eigen::SparseMatrix<double> H, P;
    e.hessian(c.x, 0, H, true);
    e.hessian(c.x, 0, P, false);
    EXPECT_LT(Eigen::MatrixXd(H - P).norm(), 1e-9 * Eigen::MatrixXd(H).norm());
}
