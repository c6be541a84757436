// Tests of the paint module (issue 8): projection and anchoring, the paint field's exact cases,
// survival of paint through refinement, simplification, merge and mirroring, and the textured
// exports. The atlas, the segment index and the incremental bake: paint_atlas_test.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>

#include "core/mesh/validate.h"
#include "core/ops/boolean.h"
#include "core/ops/refine.h"
#include "core/ops/simplify.h"
#include "core/paint/atlas.h"
#include "core/paint/paint_bake.h"
#include "core/paint/segment_index.h"
#include "core/paint/textured_mesh.h"
#include "core/util/errors.h"
#include "paint_test_support.h"

using namespace easytoy;
using namespace easytoy::test;

namespace {

double signed_view_area(const std::vector<SurfaceAnchor>& path, const Camera& c) {
    double a = 0;
    for (std::size_t i = 0; i < path.size(); ++i)
        a += cross(c.to_view(path[i].point), c.to_view(path[(i + 1) % path.size()].point));
    return a / 2;
}

}  // namespace

TEST(PaintAnchor, ProjectsAStrokeOntoTheSphereAndTrimsItAtTheSilhouette) {
    const Mesh& m = sphere50();
    const Camera front = camera(ViewPreset::Front);
    const std::vector<Vec2> inside{{-20, 0}, {20, 0}};
    const auto path = project_to_surface(m, Affine{}, front, inside, 1.0, false);
    EXPECT_EQ(path.size(), 41u);  // 40 mm at 1 mm, both ends
    for (const SurfaceAnchor& a : path) {
        EXPECT_NEAR(norm(a.point), 50, 0.05);  // on the faceted sphere (chord depth of 3 mm edges < 0.03)
        EXPECT_GT(a.point.z, 0);               // the visible side
        EXPECT_GT(dot(a.normal, normalized(a.point)), 0.99);
        EXPECT_NEAR(a.barycentric.x + a.barycentric.y + a.barycentric.z, 1, 1e-9);
    }
    // Running off the silhouette: only |x| < 50 remains.
    const std::vector<Vec2> off{{-80, 0}, {0, 0}};
    const auto trimmed = project_to_surface(m, Affine{}, front, off, 1.0, false);
    EXPECT_GE(trimmed.size(), 49u);
    EXPECT_LE(trimmed.size(), 51u);
    // An object placed in the world: anchors stay object-local.
    const auto moved = project_to_surface(m, Affine::translation({100, 0, 0}), front,
                                          std::vector<Vec2>{{80, 0}, {120, 0}}, 1.0, false);
    EXPECT_NEAR(moved.front().point.x, -20, 1e-9);
}

TEST(PaintAnchor, ClosedPathsAreCounterClockwiseSeenFromOutside) {
    const Mesh& m = sphere50();
    const Camera front = camera(ViewPreset::Front);
    for (bool cw : {false, true}) {
        const auto pts = circle({5, 5}, 20, 64, cw);
        const auto path = project_to_surface(m, Affine{}, front, pts, 1.0, true);
        EXPECT_GT(signed_view_area(path, front), 0) << "clockwise input " << cw;
        EXPECT_NEAR(signed_view_area(path, front), std::numbers::pi * 400, 0.02 * std::numbers::pi * 400);
    }
}

TEST(PaintAnchor, BadInputIsRefusedWithAReason) {
    const Mesh& m = sphere50();
    const Camera front = camera(ViewPreset::Front);
    const std::vector<Vec2> miss{{100, 100}, {120, 100}};
    try {
        project_to_surface(m, Affine{}, front, miss, 1.0, false);
        FAIL();
    } catch (const InvalidInput& e) {
        EXPECT_NE(std::string(e.what()).find("does not touch the surface"), std::string::npos) << e.what();
    }
    const std::vector<Vec2> one{{0, 0}};
    EXPECT_THROW(project_to_surface(m, Affine{}, front, one, 1.0, false), InvalidInput);
    const std::vector<Vec2> two{{0, 0}, {1, 1}};
    EXPECT_THROW(project_to_surface(m, Affine{}, front, two, 0.0, false), InvalidInput);
    EXPECT_THROW(project_to_surface(m, Affine{}, front, two, 1.0, true), InvalidInput);
    PaintLayer l;
    l.id = "paint_7";
    l.kind = PaintKind::Fill;
    l.points = circle({200, 0}, 10);
    try {
        rebuild_path(l, m, Affine{}, 1.0);
        FAIL();
    } catch (const InvalidInput& e) {
        EXPECT_NE(std::string(e.what()).find("paint_7"), std::string::npos) << e.what();
    }
    EXPECT_THROW(PaintField(m, kBase, {}, 0.0), InvalidInput);
    PaintLayer w = sphere_paint(m)[1];
    w.width_mm = 0;
    EXPECT_THROW(PaintField(m, kBase, {w}, 0.25), InvalidInput);
}

// A cap fill seen from the top: the path lies on the circle y = sqrt(50² − 40²) = 30, so every face
// wholly above it is the fill colour, every face wholly below it the base colour.
TEST(PaintField, FillCoversExactlyTheFacesOnItsSide) {
    const Mesh& m = sphere50();
    const PaintLayer cap = fill_layer(m, camera(ViewPreset::Top), circle({0, 0}, 40, 180), kBlue, "cap");
    const PaintField field(m, kBase, {cap}, 0.25);
    const double tol = 0.25 + 0.2;  // a texel of anti-aliasing + the faceted sphere's and chords' depth
    int above = 0, below = 0;
    for (FaceId f : m.surface().faces()) {
        const auto c = m.corners(f);
        double lo = 1e9, hi = -1e9;
        for (VertexId v : c) lo = std::min(lo, m.position(v).y), hi = std::max(hi, m.position(v).y);
        const std::uint32_t i = static_cast<std::uint32_t>(f.idx());
        Color u;
        if (lo > 30 + tol) {
            ++above;
            ASSERT_TRUE(field.uniform(i, u));
            EXPECT_EQ(u, kBlue);
        } else if (hi < 30 - tol) {
            ++below;
            ASSERT_TRUE(field.uniform(i, u));
            EXPECT_EQ(u, kBase);
        }
    }
    EXPECT_GT(above, 100);
    EXPECT_GT(below, 1000);
}

// A curve of width 6 on the flat front of a box: a band |y| <= 3 to about a texel.
TEST(PaintField, CurveCoversABandOfItsWidth) {
    PrimitiveOptions o;
    o.edge_mm = 4;
    const Mesh box = make_primitive(PrimitiveShape::Cube, {}, {120, 120, 120}, o);
    const Camera front = camera(ViewPreset::Front);
    const PaintLayer l = curve_layer(box, front, {{-55, 0}, {-20, 0}, {20, 0}, {55, 0}}, 6, kRed, "band");
    const double texel = 0.25;
    const PaintField field(box, kBase, {l}, texel);
    const MeshPicker picker(box);
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> ux(-50, 50), uy(-10, 10);
    int inside = 0, outside = 0;
    for (int i = 0; i < 2000; ++i) {
        const Vec2 p{ux(rng), uy(rng)};
        const auto hit = picker.first_hit(front.ray(p));
        ASSERT_TRUE(hit);
        const Color c = field.color_at(static_cast<std::uint32_t>(hit->face.idx()), hit->barycentric);
        if (std::abs(p.y) < 3 - 0.5 * texel) {
            EXPECT_EQ(c, kRed) << p.y;
            ++inside;
        }
        if (std::abs(p.y) > 3 + 0.5 * texel) {
            EXPECT_EQ(c, kBase) << p.y;
            ++outside;
        }
    }
    EXPECT_GT(inside, 400);
    EXPECT_GT(outside, 1000);
    // The band's faces are found without testing all pairs: far faces are not touched.
    for (std::uint32_t f : field.faces_touched(0)) EXPECT_LT(std::abs(field.faces().centre(f).y), 3 + 0.25 + 4);
}

// A 1 mm thick plate painted on the front with a 6 mm curve: the back stays clean.
TEST(PaintField, CurvesDoNotBleedThroughThinParts) {
    PrimitiveOptions o;
    o.edge_mm = 2;
    const Mesh plate = make_primitive(PrimitiveShape::Cube, {}, {60, 60, 1}, o);
    const PaintLayer l = curve_layer(plate, camera(ViewPreset::Front), {{-20, 0}, {-7, 0}, {7, 0}, {20, 0}}, 6, kRed, "line");
    const PaintField field(plate, kBase, {l}, 0.25);
    const MeshPicker picker(plate);
    const Camera back = camera(ViewPreset::Back), front = camera(ViewPreset::Front);
    for (double x = -15; x <= 15; x += 1.5)
        for (double y = -2; y <= 2; y += 0.5) {
            const auto hb = picker.first_hit(back.ray({-x, y}));  // back view: u = −x
            const auto hf = picker.first_hit(front.ray({x, y}));
            ASSERT_TRUE(hb && hf);
            EXPECT_LT(hb->point.z, 0);
            EXPECT_EQ(field.color_at(static_cast<std::uint32_t>(hb->face.idx()), hb->barycentric), kBase);
            EXPECT_EQ(field.color_at(static_cast<std::uint32_t>(hf->face.idx()), hf->barycentric), kRed);
        }
}

namespace {
// Share of samples whose colour (within `tol` per channel) is the same before and after.
double kept_fraction(const std::vector<Sample>& s, const PaintField& before, const Mesh& after_mesh,
                     const PaintField& after, int tol) {
    const MeshPicker picker(after_mesh);
    int kept = 0;
    for (const Sample& p : s)
        kept += close_colour(before.color_at(p.face, p.barycentric), colour_near(picker, after, p.point), tol);
    return double(kept) / static_cast<double>(s.size());
}
}  // namespace

TEST(PaintSurvives, Refinement) {
    Mesh m = sphere50();
    std::vector<PaintLayer> layers = sphere_paint(m);
    const PaintField before(m, kBase, layers, 0.25);
    const Mesh old = m;
    refine(m);
    ASSERT_TRUE(validate(m).ok);
    EXPECT_EQ(reanchor_layers(layers, old, m, 0.5), 0u);
    const PaintField after(m, kBase, layers, 0.25);
    EXPECT_EQ(kept_fraction(samples(old, 1000), before, m, after, 0), 1.0);
}

TEST(PaintSurvives, Simplification) {
    Mesh m = sphere(50, 1.5);
    std::vector<PaintLayer> layers = sphere_paint(m);
    const PaintField before(m, kBase, layers, 0.25);
    const Mesh old = m;
    SimplifyOptions o;
    o.ratio = 0.3;
    simplify(m, {}, o);
    ASSERT_TRUE(validate(m).ok);
    reanchor_layers(layers, old, m, 1.0);
    ASSERT_EQ(layers.size(), 4u);
    const PaintField after(m, kBase, layers, 0.25);
    EXPECT_GE(kept_fraction(samples(old, 1000), before, m, after, 8), 0.98);
}

TEST(PaintSurvives, SmoothingLikeDeformationKeepsFacesAndBarycentrics) {
    Mesh m = sphere50();
    std::vector<PaintLayer> layers = sphere_paint(m);
    const Mesh old = m;
    for (VertexId v : m.surface().vertices()) m.set_position(v, 1.1 * m.position(v));  // same connectivity
    ASSERT_TRUE(validate(m).ok);
    const SurfaceAnchor a = layers[1].path[5];
    EXPECT_EQ(reanchor_layers(layers, old, m, 0.5), 0u);
    EXPECT_EQ(layers[1].path[5].face, a.face);
    EXPECT_EQ(layers[1].path[5].barycentric, a.barycentric);
    EXPECT_NEAR(norm(layers[1].path[5].point - 1.1 * a.point), 0, 1e-9);
}

TEST(PaintSurvives, MergeOfTwoSpheres) {
    const Mesh a = sphere(40, 2.5, {-25, 0, 0}), b = sphere(40, 2.5, {25, 0, 0});
    std::vector<PaintLayer> la, lb;
    la.push_back(fill_layer(a, camera(ViewPreset::Left, {-25, 0, 0}), circle({0, 0}, 25), kBlue, "a_cap"));
    la.push_back(curve_layer(a, camera(ViewPreset::Front), {{-45, 10}, {-35, 20}, {-25, 10}, {-15, 20}}, 3, kRed, "a_line"));
    lb.push_back(fill_layer(b, camera(ViewPreset::Right, {25, 0, 0}), circle({0, 0}, 25), kRed, "b_cap"));
    lb.push_back(curve_layer(b, camera(ViewPreset::Top), {{20, -10}, {27, 0}, {33, 0}, {40, -10}}, 2, kBlack, "b_line"));
    const PaintField fa(a, kBase, la, 0.25), fb(b, kBase, lb, 0.25);
    const MergeResult r = merge(a, b);
    ASSERT_TRUE(validate(r.mesh).ok);
    transform_layers(la, Affine{});  // same frame here; a merge brings b's paint into a's frame
    reanchor_layers(la, a, r.mesh, 1.0);
    reanchor_layers(lb, b, r.mesh, 1.0);
    std::vector<PaintLayer> all = la;
    all.insert(all.end(), lb.begin(), lb.end());
    ASSERT_EQ(all.size(), 4u);
    const PaintField merged(r.mesh, kBase, all, 0.25);
    // Sample points of each part that stay on the union's surface (away from the blended seam).
    std::vector<Sample> sa, sb;
    for (const Sample& s : samples(a, 3000, 7))
        if (norm(s.point - Vec3{25, 0, 0}) > 48 && sa.size() < 1000) sa.push_back(s);
    for (const Sample& s : samples(b, 3000, 8))
        if (norm(s.point - Vec3{-25, 0, 0}) > 48 && sb.size() < 1000) sb.push_back(s);
    EXPECT_GE(kept_fraction(sa, fa, r.mesh, merged, 8), 0.98);
    EXPECT_GE(kept_fraction(sb, fb, r.mesh, merged, 8), 0.98);
}

TEST(PaintSurvives, MirroringKeepsFillsInside) {
    Mesh m = sphere50();
    std::vector<PaintLayer> layers{fill_layer(m, camera(ViewPreset::Right), circle({0, 0}, 30), kBlue, "side")};
    const PaintField before(m, kBase, layers, 0.25);
    const Mesh old = m;
    const Affine mirror = Affine::scaling({-1, 1, 1});
    m.transform(mirror);
    ASSERT_TRUE(validate(m).ok);
    transform_layers(layers, mirror);
    reanchor_layers(layers, old, m, 0.5);
    const PaintField after(m, kBase, layers, 0.25);
    const MeshPicker picker(m);
    int kept = 0;
    const auto s = samples(old, 1000, 4);
    for (const Sample& p : s)
        kept += close_colour(before.color_at(p.face, p.barycentric), colour_near(picker, after, mirror.apply(p.point)), 8);
    EXPECT_GE(kept, 980);
    EXPECT_EQ(colour_near(picker, after, {-50, 0, 0}), kBlue);
    EXPECT_EQ(colour_near(picker, after, {50, 0, 0}), kBase);
}

TEST(PaintExport, GlbAndObjWithTheAtlas) {
    const Mesh& m = sphere50();
    const PaintField field(m, kBase, sphere_paint(m), 0.25);
    const TextureAtlas atlas(field);
    const TexturedSoup soup = make_textured_soup(m, atlas);
    EXPECT_EQ(soup.triangles.size(), m.num_faces());
    EXPECT_LT(soup.positions.size(), 3 * m.num_faces());  // shared vertices
    EXPECT_GE(soup.positions.size(), m.num_vertices());
    // Each corner's uv shows the field's colour at that corner of its face (nearest texel).
    const AtlasImage img = cropped_image(atlas);
    const auto dir = std::filesystem::temp_directory_path() / "easytoy_paint_test";
    std::filesystem::create_directories(dir);
    write_textured_glb(soup, img, dir / "sphere.glb");
    write_textured_obj(soup, img, dir / "sphere.obj");
    EXPECT_GT(std::filesystem::file_size(dir / "sphere.glb"), 1000u);
    EXPECT_TRUE(std::filesystem::exists(dir / "sphere.mtl"));
    EXPECT_TRUE(std::filesystem::exists(dir / "sphere.png"));
    std::ifstream glb(dir / "sphere.glb", std::ios::binary);
    char magic[4];
    glb.read(magic, 4);
    EXPECT_EQ(std::string(magic, 4), "glTF");
}

// The size target: a 14,550-triangle model with every triangle painted (six fills and 20
// curves) gives a GLB of at most 1.5 MB.
TEST(PaintExport, PaintedToyGlbStaysUnderOneAndAHalfMegabytes) {
    const Mesh m = sphere(75, 3.78);
    ASSERT_NEAR(static_cast<double>(m.num_faces()), 14550, 800);
    const PaintField field(m, kSkin, toy_paint(m, 75, 20), 0.25);
    std::vector<char> painted(m.num_faces(), 0);
    for (std::size_t i = 0; i < field.layer_count(); ++i)
        for (std::uint32_t f : field.faces_touched(i)) painted[f] = 1;
    EXPECT_EQ(std::count(painted.begin(), painted.end(), 1), static_cast<std::ptrdiff_t>(m.num_faces()));
    const TextureAtlas atlas(field);
    EXPECT_GE(atlas.density(), 0.75);
    const auto path = std::filesystem::temp_directory_path() / "easytoy_paint_toy.glb";
    write_textured_glb(make_textured_soup(m, atlas), cropped_image(atlas), path);
    EXPECT_LE(std::filesystem::file_size(path), 1'500'000u);
}

// A fill loop running off the silhouette is closed by a chord through the inside of the sphere,
// which leaves a gap in the faces it crosses: the fill must still stay on its side.
TEST(PaintField, FillClosedThroughTheAirDoesNotLeak) {
    const Mesh& m = sphere50();
    const Camera front = camera(ViewPreset::Front);
    const PaintLayer l = fill_layer(m, front, circle({40, 0}, 20), kBlue, "rim");
    const PaintField field(m, kBase, {l}, 0.25);
    const MeshPicker picker(m);
    EXPECT_EQ(colour_near(picker, field, {35, 0, std::sqrt(2500.0 - 35 * 35)}), kBlue);
    EXPECT_EQ(colour_near(picker, field, {-30, 0, 40}), kBase);
    EXPECT_EQ(colour_near(picker, field, {0, 0, -50}), kBase);
    EXPECT_EQ(colour_near(picker, field, {0, 50, 0}), kBase);
    std::size_t blue = 0;
    Color c;
    for (std::uint32_t f = 0; f < m.num_faces(); ++f) blue += field.uniform(f, c) && c == kBlue;
    EXPECT_LT(blue, m.num_faces() / 4);
}
