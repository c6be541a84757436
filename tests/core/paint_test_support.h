// Helpers for the paint tests and benchmark: painted spheres, curves and sample points.
#pragma once
#include <cmath>
#include <numbers>
#include <string>
#include <random>
#include <vector>

#include "core/mesh/pick.h"
#include "core/model/primitive.h"
#include "core/paint/anchor.h"
#include "core/paint/paint_field.h"
#include "core/paint/paint_layer.h"

namespace easytoy::test {

inline Mesh sphere(double radius, double edge, Vec3 centre = {}) {
    PrimitiveOptions o;
    o.edge_mm = edge;
    return make_primitive(PrimitiveShape::Sphere, centre, {2 * radius, 2 * radius, 2 * radius}, o);
}

inline Camera camera(ViewPreset p, Vec3 target = {}) {
    Camera c;
    c.preset = p;
    c.target = target;
    return c;
}

//! A circle of n points in the view plane, counter-clockwise unless `clockwise`.
inline std::vector<Vec2> circle(Vec2 c, double r, int n = 96, bool clockwise = false) {
    std::vector<Vec2> out;
    for (int i = 0; i < n; ++i) {
        const double a = 2 * std::numbers::pi * i / n * (clockwise ? -1 : 1);
        out.push_back({c.x + r * std::cos(a), c.y + r * std::sin(a)});
    }
    return out;
}

//! An open cubic B-spline through-ish the given control points (uniform clamped knots).
inline BSplineCurve open_curve(std::vector<Vec2> ctrl) {
    const std::size_t n = ctrl.size();
    std::vector<double> knots(4, 0.0);
    for (std::size_t i = 1; i + 3 < n; ++i) knots.push_back(static_cast<double>(i) / static_cast<double>(n - 3));
    for (int i = 0; i < 4; ++i) knots.push_back(1.0);
    return BSplineCurve::open(std::move(ctrl), std::move(knots));
}

inline PaintLayer fill_layer(const Mesh& m, const Camera& view, std::vector<Vec2> pts, Color c, const std::string& id) {
    PaintLayer l;
    l.id = id;
    l.kind = PaintKind::Fill;
    l.color = c;
    l.points = std::move(pts);
    l.view = view;
    rebuild_path(l, m, Affine{}, 1.0);
    return l;
}

inline PaintLayer curve_layer(const Mesh& m, const Camera& view, std::vector<Vec2> ctrl, double width, Color c,
                              const std::string& id, double spacing = 1.0) {
    PaintLayer l;
    l.id = id;
    l.kind = PaintKind::Curve;
    l.color = c;
    l.width_mm = width;
    l.curve = open_curve(std::move(ctrl));
    l.view = view;
    rebuild_path(l, m, Affine{}, spacing);
    return l;
}

struct Sample {
    std::uint32_t face;
    Vec3 barycentric;
    Vec3 point;
};

//! n random surface points (uniform over faces by area is not needed: uniform over faces).
inline std::vector<Sample> samples(const Mesh& m, int n, unsigned seed = 1) {
    std::mt19937 rng(seed);
    std::vector<FaceId> faces(m.surface().faces().begin(), m.surface().faces().end());
    std::uniform_int_distribution<std::size_t> pick(0, faces.size() - 1);
    std::uniform_real_distribution<double> u(0, 1);
    std::vector<Sample> out;
    for (int i = 0; i < n; ++i) {
        const FaceId f = faces[pick(rng)];
        double a = u(rng), b = u(rng);
        if (a + b > 1) a = 1 - a, b = 1 - b;
        const Vec3 w{1 - a - b, a, b};
        const auto c = m.corners(f);
        out.push_back({static_cast<std::uint32_t>(f.idx()), w,
                       w.x * m.position(c[0]) + w.y * m.position(c[1]) + w.z * m.position(c[2])});
    }
    return out;
}

//! Colour of `field` (over `mesh`) at the surface point closest to p.
inline Color colour_near(const MeshPicker& picker, const PaintField& field, Vec3 p) {
    const SurfaceHit h = picker.closest_point(p);
    return field.color_at(static_cast<std::uint32_t>(h.face.idx()), h.barycentric);
}

inline bool close_colour(Color a, Color b, int tol) {
    return std::abs(a.r - b.r) <= tol && std::abs(a.g - b.g) <= tol && std::abs(a.b - b.b) <= tol;
}

//! A toy's paint on a sphere of `radius` at the origin: a cap fill from each of the six views,
//! covering every triangle, and `curves` curves.
inline const Color kSkin{240, 200, 170}, kShirt{40, 90, 200}, kDark{30, 20, 20}, kPink{240, 120, 150};

// Fills covering the whole sphere (a cap from each of the six views) and `curves` curves.
inline std::vector<PaintLayer> toy_paint(const Mesh& m, double radius, int curves) {
    std::vector<PaintLayer> layers;
    const ViewPreset views[] = {ViewPreset::Front, ViewPreset::Back, ViewPreset::Left,
                                ViewPreset::Right, ViewPreset::Top,  ViewPreset::Bottom};
    const Color fills[] = {kSkin, kShirt, kSkin, kShirt, kPink, kShirt};
    for (int i = 0; i < 6; ++i)
        layers.push_back(fill_layer(m, camera(views[i]), circle({0, 0}, 0.85 * radius, 128), fills[i],
                                          "fill_" + std::to_string(i)));
    for (int i = 0; i < curves; ++i) {
        const double y = -0.6 * radius + 1.2 * radius * i / std::max(1, curves - 1);
        const double s = 0.4 * radius;
        layers.push_back(curve_layer(m, camera(views[i % 4]), {{-s, y}, {-s / 3, y + 5}, {s / 3, y - 5}, {s, y}},
                                           1.5 + (i % 3), kDark, "curve_" + std::to_string(i)));
    }
    return layers;
}

// The paint tests' colours and painted sphere (radius 50 mm, edge 3 mm).
inline const Color kRed{220, 30, 30}, kBlue{20, 40, 200}, kBase{240, 230, 210}, kBlack{10, 10, 10};

inline const Mesh& sphere50() {
    static const Mesh m = sphere(50, 3);
    return m;
}

// A painted sphere: a cap fill on top, two curves on the front and a stroke on the right.
inline std::vector<PaintLayer> sphere_paint(const Mesh& m) {
    std::vector<PaintLayer> layers;
    layers.push_back(fill_layer(m, camera(ViewPreset::Top), circle({0, 0}, 30), kBlue, "cap"));
    layers.push_back(curve_layer(m, camera(ViewPreset::Front), {{-30, -10}, {-10, 10}, {10, -10}, {30, 10}}, 4, kRed, "c1"));
    layers.push_back(curve_layer(m, camera(ViewPreset::Front), {{-20, -30}, {-7, -20}, {7, -20}, {20, -30}}, 2, kBlack, "c2"));
    PaintLayer s;
    s.id = "s1";
    s.kind = PaintKind::Stroke;
    s.color = kBlack;
    s.width_mm = 3;
    s.points = {{-20, 5}, {0, 8}, {20, 5}};
    s.view = camera(ViewPreset::Right);
    rebuild_path(s, m, Affine{}, 1.0);
    layers.push_back(s);
    return layers;
}

}  // namespace easytoy::test
