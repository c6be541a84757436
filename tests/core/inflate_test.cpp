// Inflation: a disc becomes a sphere, r scales the depth, other shapes give valid solids.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <numbers>

#include "core/mesh/validate.h"
#include "core/model/inflate.h"
#include "core/model/inflate_phases.h"
#include "core/model/round_section.h"
#include "core/util/errors.h"
#include "core/util/polygon.h"

using namespace easytoy;

namespace {

std::vector<Vec2> circle(double radius, int n, Vec2 c = {}) {
    std::vector<Vec2> p;
    for (int i = 0; i < n; ++i) {
        const double a = 2 * std::numbers::pi * i / n;
        p.push_back({c.x + radius * std::cos(a), c.y + radius * std::sin(a)});
    }
    return p;
}

std::vector<Vec2> star(double r_out, double r_in, int points, int per_edge) {
    std::vector<Vec2> corners;
    for (int i = 0; i < 2 * points; ++i) {
        const double a = std::numbers::pi * i / points + std::numbers::pi / 2;
        const double r = i % 2 ? r_in : r_out;
        corners.push_back({r * std::cos(a), r * std::sin(a)});
    }
    std::vector<Vec2> p;
    for (std::size_t i = 0; i < corners.size(); ++i)
        for (int k = 0; k < per_edge; ++k)
            p.push_back(corners[i] + (static_cast<double>(k) / per_edge) * (corners[(i + 1) % corners.size()] - corners[i]));
    return p;
}

std::vector<Vec2> ellipse(double a, double b, int n) {
    std::vector<Vec2> p;
    for (int i = 0; i < n; ++i) {
        const double t = 2 * std::numbers::pi * i / n;
        p.push_back({a * std::cos(t), b * std::sin(t)});
    }
    return p;
}

// A bean: the band of half-width w around an arc of radius `bend` spanning `span` radians
// (centred on the +y axis), with round ends.
std::vector<Vec2> bean(double bend, double w, double span, int n) {
    std::vector<Vec2> p;
    const double a0 = std::numbers::pi / 2 - span / 2, a1 = std::numbers::pi / 2 + span / 2;
    auto on_arc = [&](double a, double r) { return Vec2{r * std::cos(a), r * std::sin(a) - bend}; };
    for (int i = 0; i <= n; ++i) p.push_back(on_arc(a0 + (a1 - a0) * i / n, bend + w));  // outer side
    const Vec2 c1 = on_arc(a1, bend);
    for (int i = 1; i < n / 4; ++i) {  // round end at a1
        const double t = a1 + std::numbers::pi * i / (n / 4);
        p.push_back({c1.x + w * std::cos(t), c1.y + w * std::sin(t)});
    }
    for (int i = n; i >= 0; --i) p.push_back(on_arc(a0 + (a1 - a0) * i / n, bend - w));  // inner side
    const Vec2 c0 = on_arc(a0, bend);
    for (int i = 1; i < n / 4; ++i) {  // round end at a0
        const double t = a0 + std::numbers::pi + std::numbers::pi * i / (n / 4);
        p.push_back({c0.x + w * std::cos(t), c0.y + w * std::sin(t)});
    }
    return p;
}

Vec3 face_normal(const Mesh& m, FaceId f) {
    auto c = m.corners(f);
    return normalized(cross(m.position(c[1]) - m.position(c[0]), m.position(c[2]) - m.position(c[0])));
}

// The largest angle (degrees) between the normals of two adjacent faces that both pass `keep`
// (a test on a face's three corners).
template <typename Keep>
double worst_dihedral_deg(const Mesh& m, Keep keep) {
    const SurfaceMesh& sm = m.surface();
    auto kept = [&](FaceId f) {
        for (VertexId v : m.corners(f))
            if (!keep(m.position(v))) return false;
        return true;
    };
    double worst = 0;
    for (EdgeId e : sm.edges()) {
        const FaceId f = sm.face(sm.halfedge(e, 0)), g = sm.face(sm.halfedge(e, 1));
        if (!kept(f) || !kept(g)) continue;
        const double c = std::clamp(dot(face_normal(m, f), face_normal(m, g)), -1.0, 1.0);
        worst = std::max(worst, std::acos(c) * 180 / std::numbers::pi);
    }
    return worst;
}

// Half the depth of the mesh at the vertices within `tol` of the point (u, v) of the view plane.
double half_depth_at(const Mesh& m, Vec2 q, double tol) {
    double hi = 0, lo = 0;
    for (VertexId v : m.surface().vertices()) {
        const Vec3 p = m.position(v);
        if (std::hypot(p.x - q.x, p.y - q.y) > tol) continue;
        hi = std::max(hi, p.z);
        lo = std::min(lo, p.z);
    }
    return 0.5 * (hi - lo);
}

void expect_valid(const Mesh& m, int genus = 0) {
    MeshReport r = validate(m);
    EXPECT_TRUE(r.ok) << r.to_json().dump();
    EXPECT_EQ(r.components, 1u);
    EXPECT_EQ(r.genus, genus);
}

}  // namespace

TEST(Inflate, CircleWithThicknessOneIsASphere) {
    const double R = 50;
    Mesh m = inflate({circle(R, 400), {}}, {.thickness = 1.0});
    expect_valid(m);
    EXPECT_GT(m.num_faces(), 6000u);
    EXPECT_LT(m.num_faces(), 16000u);
    double worst = 0;
    for (VertexId v : m.surface().vertices()) worst = std::max(worst, std::abs(norm(m.position(v)) - R) / R);
    EXPECT_LE(worst, 0.015);
    const double exact = 4.0 / 3.0 * std::numbers::pi * R * R * R;
    EXPECT_NEAR(validate(m).volume / exact, 1.0, 0.02);
}

// Issue 25: the draft the sketch tool shows while a control point is dragged is the plane
// triangulation lifted onto the same surface (no remeshed band): a closed solid with the two
// halves of the region's triangles, every vertex on the sphere (the section's 3 % in R²), and
// the sphere's volume less the thin shells its chords cut off the steep rim (under 2 %).
TEST(Inflate, DraftIsTheSameSphereWithoutTheRemeshedBand) {
    const double R = 50;
    const InflateRegion region{circle(R, 400), {}};
    Mesh draft = inflate(region, {.thickness = 1.0, .draft = true});
    expect_valid(draft);
    const inflate_detail::RegionTriangulation t(region, inflate_detail::inflate_edge_length(region, {}));
    EXPECT_EQ(draft.num_faces(), 2 * t.triangles().size());
    for (VertexId v : draft.surface().vertices())
        EXPECT_NEAR(dot(draft.position(v), draft.position(v)), R * R, 0.03 * R * R);
    const double exact = 4.0 / 3.0 * std::numbers::pi * R * R * R;
    const double volume = validate(draft).volume;
    EXPECT_NEAR(volume / exact, 1.0, 0.02);
    EXPECT_LT(volume, validate(inflate(region, {.thickness = 1.0})).volume);
}

TEST(Inflate, HalfThicknessHalvesTheDepth) {
    const double R = 40;
    Mesh m = inflate({circle(R, 300), {}}, {.thickness = 0.5});
    expect_valid(m);
    auto [lo, hi] = m.bounds();
    EXPECT_NEAR(hi.z, 0.5 * R, 0.02 * 0.5 * R);
    EXPECT_NEAR(lo.z, -0.5 * R, 0.02 * 0.5 * R);
    // Every vertex on the ellipsoid x² + y² + (z/0.5)² = R².
    for (VertexId v : m.surface().vertices()) {
        const Vec3 p = m.position(v);
        EXPECT_NEAR(std::sqrt(p.x * p.x + p.y * p.y + 4 * p.z * p.z), R, 0.015 * R);
    }
}

TEST(Inflate, SilhouetteMatchesTheCurve) {
    const double R = 30;
    Mesh m = inflate({circle(R, 300), {}}, {});
    auto [lo, hi] = m.bounds();
    EXPECT_NEAR(hi.x - lo.x, 2 * R, 0.005 * 2 * R);
    EXPECT_NEAR(hi.y - lo.y, 2 * R, 0.005 * 2 * R);
    for (VertexId v : m.surface().vertices()) EXPECT_LE(std::hypot(m.position(v).x, m.position(v).y), R * 1.0001);
}

TEST(Inflate, RescaleThicknessIsExact) {
    Mesh a = inflate({circle(20, 200), {}}, {.thickness = 1.0});
    Mesh b = a;
    rescale_thickness(b, 1.0, 0.3);
    expect_valid(b);
    for (VertexId v : a.surface().vertices()) EXPECT_DOUBLE_EQ(b.position(v).z, 0.3 * a.position(v).z);
}

TEST(Inflate, StarAndConcaveShapesAreValid) {
    Mesh s = inflate({star(50, 20, 5, 20), {}}, {});
    expect_valid(s);
    rescale_thickness(s, 1.0, 0.3);
    expect_valid(s);
    // A letter-like C: a thick arc, concave on one side.
    std::vector<Vec2> c;
    for (int i = 0; i <= 60; ++i) {
        const double a = 0.6 + (2 * std::numbers::pi - 1.2) * i / 60;
        c.push_back({40 * std::cos(a), 40 * std::sin(a)});
    }
    for (int i = 60; i >= 0; --i) {
        const double a = 0.6 + (2 * std::numbers::pi - 1.2) * i / 60;
        c.push_back({22 * std::cos(a), 22 * std::sin(a)});
    }
    expect_valid(inflate({c, {}}, {.thickness = 0.6}));
}

// The paper's round section: across its local width every part is an ellipse of radii (1, r),
// so a long ellipse of half-width b is 2·r·b deep at its middle (the Poisson height made it 39 %
// thicker: √2·b for a strip) and its spine has no ridge.
TEST(Inflate, LongEllipseIsRoundAcrossItsWidth) {
    const double a = 80, b = 15;
    for (double r : {1.0, 0.5}) {
        Mesh m = inflate({ellipse(a, b, 400), {}}, {.thickness = r});
        expect_valid(m);
        EXPECT_NEAR(2 * half_depth_at(m, {0, 0}, 1.5), 2 * r * b, 0.03 * 2 * r * b) << "r = " << r;
        // Halfway to the tip the local half-width is b·√(1 − (x/a)²) (the inscribed circle there
        // is limited by the opposite side, the ellipse being so long).
        const double x = 0.5 * a, w = b * std::sqrt(1 - 0.25);
        EXPECT_NEAR(half_depth_at(m, {x, 0}, 1.5), r * w, 0.04 * r * w) << "r = " << r;
        // Along the spine, away from the tips and the rim: no two adjacent faces at more than 10°.
        const double spine = worst_dihedral_deg(m, [&](Vec3 p) {
            const double local = b * std::sqrt(std::max(0.0, 1 - (p.x / a) * (p.x / a)));
            return std::abs(p.x) < 0.6 * a && std::abs(p.y) < 0.5 * local;
        });
        EXPECT_LE(spine, 10.0) << "r = " << r;
    }
}

TEST(Inflate, BeanIsRoundAlongItsCurvedSpine) {
    const double bend = 60, w = 14;
    Mesh m = inflate({bean(bend, w, 2.0, 200), {}}, {.thickness = 1.0});
    expect_valid(m);
    // On the arc's centreline, away from the ends, the section is a circle of radius w.
    for (double a : {-0.6, -0.3, 0.0, 0.3, 0.6}) {
        const Vec2 q{bend * std::cos(std::numbers::pi / 2 + a), bend * std::sin(std::numbers::pi / 2 + a) - bend};
        EXPECT_NEAR(half_depth_at(m, q, 1.5), w, 0.03 * w) << "at " << a << " rad";
    }
    const double spine = worst_dihedral_deg(m, [&](Vec3 p) {
        const double rho = std::hypot(p.x, p.y + bend), angle = std::atan2(p.y + bend, p.x) - std::numbers::pi / 2;
        return std::abs(rho - bend) < 0.5 * w && std::abs(angle) < 0.7;
    });
    EXPECT_LE(spine, 10.0);
}

TEST(Inflate, StarArmsAreRound) {
    // Arm along +y: tip (0, 50), inner corners at radius 20, ±36° off the axis. The arm is a
    // wedge of half-angle α; its medial balls grow as s·sin α with the distance s from the tip, and
    // their union is the round cone of the same half-angle: across the arm, at every height, the
    // section is the circle of the arm's half-width there, w(y) = (50 − y)·tan α.
    Mesh s = inflate({star(50, 20, 5, 20), {}}, {.thickness = 1.0});
    expect_valid(s);
    const Vec2 tip{0, 50}, corner{20 * std::sin(std::numbers::pi / 5), 20 * std::cos(std::numbers::pi / 5)};
    const double tan_alpha = corner.x / (tip.y - corner.y);
    for (double y : {24.0, 28.0, 32.0}) {
        const double w = (tip.y - y) * tan_alpha;
        EXPECT_NEAR(half_depth_at(s, {0, y}, 1.0), w, 0.04 * w) << "at y = " << y;
    }
    // No ridge along the arm: away from the tip and the rim, adjacent faces meet at under 20°
    // (the arm is only 12–18 mm across there, at the default ~2 mm edges).
    const double spine = worst_dihedral_deg(s, [&](Vec3 p) {
        return p.y > 22 && p.y < 36 && std::abs(p.x) < 0.5 * (tip.y - p.y) * tan_alpha;
    });
    EXPECT_LE(spine, 20.0);
}

// Replays give the same design: the same curve inflates to the same mesh, vertex for vertex.
TEST(Inflate, IsDeterministic) {
    const InflateRegion long_part{ellipse(80, 15, 300), {}};
    const Mesh first = inflate(long_part);
    for (int run = 0; run < 3; ++run) {
        const Mesh again = inflate(long_part);
        ASSERT_EQ(again.num_faces(), first.num_faces());
        const TriangleSoup a = first.to_soup(), b = again.to_soup();
        ASSERT_EQ(a.vertices.size(), b.vertices.size());
        for (std::size_t i = 0; i < a.vertices.size(); ++i) {
            ASSERT_EQ(a.vertices[i].x, b.vertices[i].x);
            ASSERT_EQ(a.vertices[i].y, b.vertices[i].y);
            ASSERT_EQ(a.vertices[i].z, b.vertices[i].z);
        }
        ASSERT_EQ(a.triangles, b.triangles);
    }
}

TEST(Inflate, HoleMakesARing) {
    Mesh m = inflate({circle(40, 300), {circle(15, 200)}}, {});
    expect_valid(m, 1);
}

TEST(Inflate, RefusesBadCurves) {
    EXPECT_THROW(inflate({{{0, 0}, {1, 0}}, {}}), InvalidInput);
    EXPECT_THROW(inflate({circle(0.1, 20), {}}), InvalidInput);
    EXPECT_THROW(inflate({circle(10, 50), {}}, {.thickness = 0}), InvalidInput);
    std::vector<Vec2> bowtie = {{0, 0}, {20, 20}, {20, 0}, {0, 20}};
    EXPECT_THROW(inflate({bowtie, {}}), InvalidInput);
    EXPECT_THROW(inflate({circle(10, 50), {circle(5, 30, {30, 0})}}), InvalidInput);
    EXPECT_THROW(inflate({circle(10, 50), {circle(12, 60)}}), InvalidInput);
}

// The phases of inflate() one by one (inflate_phases.h), on a disc of radius R, where each has a
// value known without the program: the region's area is the disc's, H = R² − ρ², the two halves
// make the sphere.
TEST(InflatePhases, DiscRegionHasTheDiscsAreaAndTheSectionOfASphere) {
    using namespace inflate_detail;
    const double R = 30;
    const InflateRegion region{circle(R, 400), {}};
    // Phase 0: the default edge is √area / 28, the area that of the disc (a 400-gon: within 1e-4).
    const double edge = inflate_edge_length(region, {});
    EXPECT_NEAR(edge, std::sqrt(std::numbers::pi) * R / 28, 1e-4 * edge);
    EXPECT_EQ(inflate_edge_length(region, {.edge_mm = 2}), 2.0);
    EXPECT_THROW(inflate_edge_length(region, {.thickness = 0}), InvalidInput);

    // Phase 1: counter-clockwise triangles that cover the disc: their areas add up to πR² (less
    // the slivers between the circle and its resampled chords, under 0.2 %), and exactly to the
    // area of the boundary loop as meshed. Every boundary vertex is on the circle (on a chord of it).
    const RegionTriangulation t(region, edge);
    ASSERT_EQ(t.loops().size(), 1u);
    const auto& v = t.vertices();
    double area = 0;
    for (const auto& tri : t.triangles()) {
        const double a = 0.5 * cross(v[static_cast<std::size_t>(tri[1])] - v[static_cast<std::size_t>(tri[0])],
                                     v[static_cast<std::size_t>(tri[2])] - v[static_cast<std::size_t>(tri[0])]);
        EXPECT_GT(a, 0);
        area += a;
    }
    EXPECT_NEAR(area, std::numbers::pi * R * R, 2e-3 * std::numbers::pi * R * R);
    EXPECT_LE(area, std::numbers::pi * R * R);
    EXPECT_NEAR(area, std::abs(signed_area(t.loops()[0])), 1e-9 * area);
    std::size_t on_boundary = 0;
    for (std::size_t i = 0; i < v.size(); ++i) {
        if (t.on_boundary()[i]) {
            ++on_boundary;
            EXPECT_NEAR(norm(v[i]), R, 1e-3 * R);
        }
    }
    // The loop's points, and those the refinement put on its edges (it splits them to the edge length).
    EXPECT_GE(on_boundary, t.loops()[0].size());
    EXPECT_TRUE(t.contains({0, 0}));
    EXPECT_TRUE(t.contains({0.9 * R, 0}));
    EXPECT_FALSE(t.contains({1.1 * R, 0}));

    // Phase 2: the round section of a disc is the sphere's, H = R² − ρ² (the medial balls of a
    // 400-gon: within 3 % of R²), 0 on the boundary.
    const RoundSection section(t.loops());
    const std::vector<double> h = section_heights(t, section);
    ASSERT_EQ(h.size(), v.size());
    for (std::size_t i = 0; i < v.size(); ++i) {
        if (t.on_boundary()[i]) {
            EXPECT_EQ(h[i], 0.0);
        } else {
            EXPECT_NEAR(h[i], R * R - dot(v[i], v[i]), 0.03 * R * R) << v[i].x << " " << v[i].y;
        }
    }

    // Phase 3: the halves at r = 1 are a closed solid of the sphere's volume (the triangles are
    // chords of it, so a little less), with one vertex per boundary vertex and two per inside one.
    Mesh m = front_and_back(t, h, 1.0);
    EXPECT_EQ(m.surface().num_vertices(), 2 * v.size() - on_boundary);
    EXPECT_EQ(m.num_faces(), 2 * t.triangles().size());
    const MeshReport r = validate(m);
    EXPECT_TRUE(r.ok) << r.to_json().dump();
    const double ball = 4.0 / 3.0 * std::numbers::pi * R * R * R;
    EXPECT_NEAR(r.volume / ball, 1.0, 0.03);

    // Phases 4–6: after remeshing the band, lifting and unfolding, no face is folded over and
    // every vertex is on the section surface: |p|² = ρ² + H = R² within the section's 3 %.
    remesh_silhouette_band(m, edge);
    const SectionSurface surface(t, section, 1.0);
    lift_onto_section(m, surface);
    unfold_halves(m, surface);
    for (FaceId f : m.surface().faces()) EXPECT_FALSE(folded_over(m, f));
    for (VertexId w : m.surface().vertices()) EXPECT_NEAR(dot(m.position(w), m.position(w)), R * R, 0.03 * R * R);
    EXPECT_TRUE(validate(m).ok);
}

// Phase 1 with a hole: the region's area is the annulus's.
TEST(InflatePhases, AnnulusRegionHasTheAnnulussArea) {
    const inflate_detail::RegionTriangulation t({circle(30, 300), {circle(10, 100)}}, 1.5);
    ASSERT_EQ(t.loops().size(), 2u);
    double area = 0;
    const auto& v = t.vertices();
    for (const auto& tri : t.triangles())
        area += 0.5 * cross(v[static_cast<std::size_t>(tri[1])] - v[static_cast<std::size_t>(tri[0])],
                            v[static_cast<std::size_t>(tri[2])] - v[static_cast<std::size_t>(tri[0])]);
    const double annulus = std::numbers::pi * (30.0 * 30.0 - 10.0 * 10.0);
    EXPECT_NEAR(area, annulus, 2e-3 * annulus);
    EXPECT_FALSE(t.contains({0, 0}));  // in the hole
    EXPECT_TRUE(t.contains({20, 0}));
}
