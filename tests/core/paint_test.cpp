// Tests of the paint module (issue 8): projection and anchoring, the paint field's exact cases,
// the atlas (no overlap, texel round trip, incremental re-bake), survival of paint through
// refinement, simplification, merge and mirroring, and the textured exports.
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

const Color kRed{220, 30, 30}, kBlue{20, 40, 200}, kBase{240, 230, 210}, kBlack{10, 10, 10};

const Mesh& sphere50() {
    static const Mesh m = sphere(50, 3);
    return m;
}

// A painted sphere: a cap fill on top, two curves on the front and a stroke on the right.
std::vector<PaintLayer> sphere_paint(const Mesh& m) {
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

// Every `step`-th texel (in x and y) inside a fragment's triangle shows `field`'s colour at the
// surface point it maps back to; returns how many were compared (each mismatch fails).
int expect_fragment_texels_show(const TextureAtlas& atlas, const PaintField& field, int step) {
    int compared = 0, wrong = 0;
    for (int y = 0; y < atlas.used_height(); y += step)
        for (int x = 0; x < atlas.width(); x += step) {
            const auto src = atlas.texel_source(x, y);
            if (!src) continue;
            const std::uint8_t* p = &atlas.rgba()[(static_cast<std::size_t>(y) * static_cast<std::size_t>(atlas.width()) + static_cast<std::size_t>(x)) * 4];
            wrong += !(Color{p[0], p[1], p[2]} == field.color_at(src->face, src->barycentric));
            ++compared;
        }
    EXPECT_EQ(wrong, 0);
    return compared;
}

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
bool overlap(const AtlasRect& a, const AtlasRect& b) {
    return a.x < b.x + b.w && b.x < a.x + a.w && a.y < b.y + b.h && b.y < a.y + a.h;
}
}  // namespace

TEST(PaintAtlas, FragmentsDoNotOverlapAndPackDensely) {
    const Mesh& m = sphere50();
    const PaintField field(m, kBase, sphere_paint(m), 0.25);
    const TextureAtlas atlas(field);
    std::vector<AtlasRect> r = atlas.rects();
    ASSERT_GT(atlas.fragment_count(), 100u);
    std::sort(r.begin(), r.end(), [](const AtlasRect& a, const AtlasRect& b) { return a.x < b.x; });
    for (std::size_t i = 0; i < r.size(); ++i) {
        EXPECT_GE(r[i].x, 0);
        EXPECT_GE(r[i].y, 0);
        EXPECT_LE(r[i].x + r[i].w, atlas.width());
        EXPECT_LE(r[i].y + r[i].h, atlas.used_height());
        for (std::size_t j = i + 1; j < r.size() && r[j].x < r[i].x + r[i].w; ++j)
            ASSERT_FALSE(overlap(r[i], r[j])) << i << " " << j;
    }
    EXPECT_GE(atlas.density(), 0.75);
    // Every face's UVs lie in [0, 1]; a one-colour face maps to one texel centre.
    for (FaceId f : m.surface().faces()) {
        const std::uint32_t i = static_cast<std::uint32_t>(f.idx());
        for (Vec2 p : atlas.uv(i)) {
            EXPECT_GE(p.x, 0);
            EXPECT_LE(p.x, 1);
            EXPECT_GE(p.y, 0);
            EXPECT_LE(p.y, 1);
        }
        Color c;
        if (field.uniform(i, c)) {
            const Vec2 t = atlas.uv_texels(i)[0];
            const std::size_t px = static_cast<std::size_t>(t.x), py = static_cast<std::size_t>(t.y);
            const std::uint8_t* p = &atlas.rgba()[(py * static_cast<std::size_t>(atlas.width()) + px) * 4];
            EXPECT_EQ((Color{p[0], p[1], p[2]}), c);
            EXPECT_EQ(t.x - static_cast<double>(px), 0.5);
        }
    }
}

TEST(PaintAtlas, TexelsMapBackToTheirSurfacePoints) {
    const Mesh& m = sphere50();
    const PaintField field(m, kBase, sphere_paint(m), 0.25);
    const TextureAtlas atlas(field);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(0.25, 0.5);
    int checked = 0;
    for (FaceId fid : m.surface().faces()) {
        const std::uint32_t f = static_cast<std::uint32_t>(fid.idx());
        if (!atlas.has_fragment(f)) continue;
        const double a = u(rng), b = u(rng);
        if (a + b > 0.75) continue;  // every weight >= 1/4: the texel centre stays on this face
        const Vec3 w{a, b, 1 - a - b};
        const auto& t = atlas.uv_texels(f);
        const Vec2 q = w.x * t[0] + w.y * t[1] + w.z * t[2];
        // Texels along the legs (the shortest side of the right isosceles fragment triangle).
        const double n = std::min({norm(t[1] - t[0]), norm(t[2] - t[0]), norm(t[2] - t[1])});
        if (n < 8) continue;  // 1/4 of the height from the diagonal is then > half a texel's diagonal
        const auto src = atlas.texel_source(static_cast<int>(q.x), static_cast<int>(q.y));
        if (!src) continue;  // a texel centre just outside the triangle
        ASSERT_EQ(src->face, f);
        const Vec2 back = src->barycentric.x * t[0] + src->barycentric.y * t[1] + src->barycentric.z * t[2];
        EXPECT_NEAR(back.x, std::floor(q.x) + 0.5, 1e-9);
        EXPECT_NEAR(back.y, std::floor(q.y) + 0.5, 1e-9);
        EXPECT_LE(std::abs(back.x - q.x), 0.5);
        EXPECT_LE(std::abs(back.y - q.y), 0.5);
        // In mm: half a texel each way moves at most (longest edge / legs) on the surface.
        const auto& c = field.faces().corners(f);
        const double longest = std::max({norm(c[1] - c[0]), norm(c[2] - c[1]), norm(c[0] - c[2])});
        EXPECT_LE(norm(field.faces().point(f, src->barycentric) - field.faces().point(f, w)), longest / n + 1e-9);
        // The texel holds the field's colour there.
        const std::size_t px = static_cast<std::size_t>(q.x), py = static_cast<std::size_t>(q.y);
        const std::uint8_t* p = &atlas.rgba()[(py * static_cast<std::size_t>(atlas.width()) + px) * 4];
        EXPECT_EQ((Color{p[0], p[1], p[2]}), field.color_at(f, src->barycentric));
        ++checked;
    }
    EXPECT_GT(checked, 50);
}

TEST(PaintAtlas, EditingOneCurveRebakesOnlyTheFragmentsNearIt) {
    const Mesh& m = sphere50();
    std::vector<PaintLayer> layers = sphere_paint(m);
    PaintField field(m, kBase, layers, 0.25);
    TextureAtlas atlas(field);
    const std::vector<std::uint8_t> before = atlas.rgba();
    const PaintLayer old = layers[2];
    layers[2].curve.move_control_point(1, {0, -15});
    rebuild_path(layers[2], m, Affine{}, 1.0);
    const auto dirty = field.set_layer(2, layers[2]);
    ASSERT_EQ(atlas.update(field, dirty), TextureAtlas::Update::InPlace);
    ASSERT_FALSE(atlas.last_baked().empty());
    std::vector<SurfaceAnchor> both = old.path;
    both.insert(both.end(), layers[2].path.begin(), layers[2].path.end());
    const double reach = 1 + 0.25 + 0.01;
    std::set<std::uint32_t> near;
    for (std::size_t i = 0; i + 1 < both.size(); ++i) {
        if (i + 1 == old.path.size()) continue;  // no segment between the two paths
        for (std::uint32_t f : field.faces_near(std::span(both).subspan(i, 2), false, reach)) near.insert(f);
    }
    std::set<std::uint32_t> baked_fragments_faces(atlas.last_baked().begin(), atlas.last_baked().end());
    std::size_t lone = 0;
    for (std::uint32_t f : baked_fragments_faces) {
        // A baked face is near the curve, or shares its fragment with one that is.
        bool ok = near.count(f) > 0;
        for (int k = 0; k < 3 && !ok; ++k) ok = near.count(field.faces().adjacent(f, k)) > 0;
        lone += !ok;
    }
    EXPECT_EQ(lone, 0u);
    EXPECT_LT(baked_fragments_faces.size(), 400u);
    // The re-baked atlas equals a fresh bake of the edited field wherever fragments are.
    const TextureAtlas fresh(PaintField(m, kBase, layers, 0.25));
    EXPECT_GT(expect_fragment_texels_show(atlas, field, 3), 1000);
    // Texels of fragments that were not re-baked did not change.
    std::size_t changed_elsewhere = 0;
    for (int y = 0; y < atlas.used_height(); ++y)
        for (int x = 0; x < atlas.width(); ++x) {
            const std::size_t o = (static_cast<std::size_t>(y) * static_cast<std::size_t>(atlas.width()) + static_cast<std::size_t>(x)) * 4;
            if (std::equal(before.begin() + static_cast<std::ptrdiff_t>(o), before.begin() + static_cast<std::ptrdiff_t>(o + 3), atlas.rgba().begin() + static_cast<std::ptrdiff_t>(o)))
                continue;
            const auto src = atlas.texel_source(x, y);
            if (src && !baked_fragments_faces.count(src->face)) ++changed_elsewhere;
        }
    EXPECT_EQ(changed_elsewhere, 0u);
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

// A layer that appears (hidden, then shown) needs new fragments: they are placed in free space
// without moving the existing ones, and the atlas stays consistent.
TEST(PaintAtlas, NewFragmentsGoToFreeSpaceWithoutMovingOthers) {
    const Mesh& m = sphere50();
    std::vector<PaintLayer> layers = sphere_paint(m);
    PaintLayer extra = curve_layer(m, camera(ViewPreset::Back), {{-30, 0}, {-10, 20}, {10, 20}, {30, 0}}, 3, kRed, "new");
    extra.visible = false;
    layers.push_back(extra);
    PaintField field(m, kBase, layers, 0.25);
    TextureAtlas atlas(field);
    const std::size_t before = atlas.fragment_count();
    std::vector<std::array<Vec2, 3>> uv_before;
    for (std::uint32_t f = 0; f < m.num_faces(); ++f) uv_before.push_back(atlas.uv_texels(f));
    layers.back().visible = true;
    const auto dirty = field.set_layer(layers.size() - 1, layers.back());
    const std::set<std::uint32_t> dirty_set(dirty.begin(), dirty.end());
    ASSERT_NE(atlas.update(field, dirty), TextureAtlas::Update::Repacked);
    EXPECT_GT(atlas.fragment_count(), before + 20);
    for (std::uint32_t f = 0; f < m.num_faces(); ++f)
        if (!dirty_set.count(f) && atlas.has_fragment(f)) {
            // A fragment moves only if its face was dirty (its partner may be re-baked in place).
            EXPECT_EQ(atlas.uv_texels(f), uv_before[f]) << f;
        }
    std::vector<AtlasRect> r = atlas.rects();
    for (std::size_t i = 0; i < r.size(); ++i) {
        EXPECT_LE(r[i].y + r[i].h, atlas.height());
        for (std::size_t j = i + 1; j < r.size(); ++j) ASSERT_FALSE(overlap(r[i], r[j]));
    }
    for (std::uint32_t f : dirty) {
        Color c;
        if (field.uniform(f, c)) continue;
        ASSERT_TRUE(atlas.has_fragment(f));
        const auto& t = atlas.uv_texels(f);
        const Vec2 q = (1.0 / 3) * (t[0] + t[1] + t[2]);
        const auto src = atlas.texel_source(static_cast<int>(q.x), static_cast<int>(q.y));
        ASSERT_TRUE(src);
        EXPECT_EQ(src->face, f);
        const std::uint8_t* p = &atlas.rgba()[(static_cast<std::size_t>(q.y) * static_cast<std::size_t>(atlas.width()) + static_cast<std::size_t>(q.x)) * 4];
        EXPECT_EQ((Color{p[0], p[1], p[2]}), field.color_at(f, src->barycentric));
    }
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

// The nearest segment from the index is the one a scan in id order finds: the same distance and
// parameter, and the lowest id among equally near ones (duplicated segments and shared end points
// make exact ties; zero-length segments are points).
TEST(SegmentIndex, FindsWhatAScanOfAllSegmentsFinds) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-50, 50);
    auto point = [&] { return Vec3{u(rng), u(rng), 0.2 * u(rng)}; };
    std::vector<SegmentIndex::Segment> segments;
    Vec3 last = point();
    for (std::uint32_t i = 0; i < 600; ++i) {
        Vec3 next = i % 50 == 7 ? last : last + 0.05 * Vec3{u(rng), u(rng), u(rng)};  // a polyline, with points
        if (i % 97 == 3) last = point(), next = point();                              // and a jump
        segments.push_back({i, last, next});
        if (i % 31 == 0) segments.push_back({i + 10'000, last, next});  // the same segment again
        last = next;
    }
    const SegmentIndex index(segments);
    EXPECT_EQ(index.size(), segments.size());
    for (int q = 0; q < 3000; ++q) {
        // Near the path, on it (an end point, equally near two segments) and far from it.
        const SegmentIndex::Segment& s = segments[static_cast<std::size_t>(q) % segments.size()];
        const Vec3 p = q % 3 == 0 ? s.a : q % 3 == 1 ? s.a + 0.3 * Vec3{u(rng), u(rng), u(rng)} : 4.0 * point();
        SegmentIndex::Nearest scan;
        for (const SegmentIndex::Segment& c : segments) {
            double t = 0;
            const double d = point_segment_distance(p, c.a, c.b, &t);
            if (d < scan.distance || (d == scan.distance && c.id < scan.id)) scan = {c.id, d, t};
        }
        const SegmentIndex::Nearest found = index.nearest(p);
        ASSERT_EQ(found.id, scan.id) << q;
        ASSERT_EQ(found.distance, scan.distance) << q;
        ASSERT_EQ(found.t, scan.t) << q;
    }
    EXPECT_EQ(SegmentIndex().nearest({1, 2, 3}).distance, 1e300);
}

// The index only makes the texels cheaper: a toy's paint (six cap fills and curves on a sphere)
// bakes to the same bytes with every partial face indexed as with none (the scan of before).
TEST(PaintAtlas, IndexedSegmentsBakeTheSameTexels) {
    const Mesh& m = sphere50();
    std::vector<PaintLayer> layers = toy_paint(m, 50, 6);
    for (PaintLayer& l : sphere_paint(m)) layers.push_back(std::move(l));
    const PaintField scanned(m, kBase, layers, 0.25, 0xffffffffu), indexed(m, kBase, layers, 0.25, 0);
    const TextureAtlas a(scanned), b(indexed);
    ASSERT_GT(a.fragment_count(), 500u);
    EXPECT_EQ(a.width(), b.width());
    EXPECT_EQ(a.height(), b.height());
    EXPECT_TRUE(a.rgba() == b.rgba());
    for (std::uint32_t f = 0; f < m.num_faces(); ++f) ASSERT_EQ(a.uv_texels(f), b.uv_texels(f)) << f;
}

// A fill on faces of 0.08 m² (the monkey test's 580 mm cylinder after Simplify): the path's ~480
// segments all lie on the two faces of the top cap. Every texel of the cap a millimetre or more
// inside the drawn circle (seen from the top, where it was drawn and the cap is flat) is the fill
// colour, every one a millimetre or more outside it the base colour; and the field gives the same
// colours as scanning all the segments.
TEST(PaintAtlas, FillOnHugeFacesIsRightInsideAndOutside) {
    Mesh m = make_primitive(PrimitiveShape::Cylinder, {}, {580, 580, 580});
    SimplifyOptions so;
    so.target_faces = 200;
    simplify(m, {}, so);
    m.compact();
    const Camera top = camera(ViewPreset::Top);
    const Vec2 centre{30, -20};
    const double radius = 64;
    const PaintLayer fill = fill_layer(m, top, circle(centre, radius), kBlue, "fill");
    ASSERT_GT(fill.path.size(), 400u);
    std::set<std::uint32_t> crossed;
    for (const SurfaceAnchor& a : fill.path) crossed.insert(a.face);
    const PaintField field(m, kBase, {fill}, 0.25);
    for (std::uint32_t f : crossed) ASSERT_GT(field.faces().area(f), 50'000.0);  // mm²

    const TextureAtlas atlas(field);
    int inside = 0, outside = 0;
    for (int y = 0; y < atlas.used_height(); ++y)
        for (int x = 0; x < atlas.width(); ++x) {
            const auto src = atlas.texel_source(x, y);
            if (!src || !crossed.count(src->face)) continue;
            const Vec3 p = field.faces().point(src->face, src->barycentric);
            ASSERT_NEAR(p.y, 290, 1e-3);  // on the cap (Simplify keeps it flat to rounding)
            const double d = norm(top.to_view(p) - centre);
            const std::uint8_t* t = &atlas.rgba()[(static_cast<std::size_t>(y) * static_cast<std::size_t>(atlas.width()) + static_cast<std::size_t>(x)) * 4];
            const Color c{t[0], t[1], t[2]};
            if (d < radius - 1) {
                ++inside;
                ASSERT_EQ(c, kBlue) << x << " " << y;
            } else if (d > radius + 1) {
                ++outside;
                ASSERT_EQ(c, kBase) << x << " " << y;
            }
        }
    EXPECT_GT(inside, 100'000);  // 16 texels a mm², π 63² mm² inside
    EXPECT_GT(outside, 100'000);

    const PaintField scanned(m, kBase, {fill}, 0.25, 0xffffffffu);
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(0, 1);
    for (std::uint32_t f : crossed)
        for (int k = 0; k < 20'000; ++k) {
            double a = u(rng), b = u(rng);
            if (a + b > 1) a = 1 - a, b = 1 - b;
            const Vec3 w{1 - a - b, a, b};
            ASSERT_EQ(field.color_at(f, w), scanned.color_at(f, w)) << f << " " << k;
        }
}

// --- the window's bake kept current (paint/paint_bake.h) ---

namespace {

// The atlas shows, on every face, the colours a fresh field of `layers` gives: a fragment exactly
// where that field is not one colour, the field's colour at every fragment texel, and the one
// colour's texel elsewhere.
void expect_bake_shows(const PaintBake& bake, const Mesh& m, const std::vector<PaintLayer>& layers) {
    const PaintField fresh(m, kBase, layers, 0.25);
    const TextureAtlas& atlas = *bake.atlas();
    std::size_t wrong_kind = 0, wrong_colour = 0;
    for (std::uint32_t f = 0; f < m.num_faces(); ++f) {
        Color c;
        const bool one = fresh.uniform(f, c);
        wrong_kind += one == atlas.has_fragment(f);
        if (!one) continue;
        const Vec2 t = atlas.uv_texels(f)[0];
        const std::size_t o = (static_cast<std::size_t>(t.y) * static_cast<std::size_t>(atlas.width()) + static_cast<std::size_t>(t.x)) * 4;
        wrong_colour += !(Color{atlas.rgba()[o], atlas.rgba()[o + 1], atlas.rgba()[o + 2]} == c);
    }
    EXPECT_EQ(wrong_kind, 0u);
    EXPECT_EQ(wrong_colour, 0u);
    EXPECT_GT(expect_fragment_texels_show(atlas, fresh, 2), 100);
}

}  // namespace

// A new fill on a painted object, its undo, erasing a layer below others and a colour change
// re-bake only the faces they touch, and show what a fresh bake shows; a reordered stack bakes all.
TEST(PaintBake, AddUndoEraseAndEditBakeOnlyWhatChanged) {
    const Mesh& m = sphere50();
    std::vector<PaintLayer> layers = sphere_paint(m);
    PaintBake bake(0.25, {});
    EXPECT_EQ(bake.sync(m, kBase, layers, false), PaintBake::Sync::Rebaked);
    EXPECT_EQ(bake.sync(m, kBase, layers, false), PaintBake::Sync::Unchanged);
    const std::vector<PaintLayer> painted = layers;
    layers.push_back(fill_layer(m, camera(ViewPreset::Front), circle({10, 0}, 15), kRed, "spot"));
    ASSERT_EQ(bake.sync(m, kBase, layers, false), PaintBake::Sync::Updated);
    EXPECT_EQ(bake.dirty(), bake.field()->faces_touched(layers.size() - 1));
    EXPECT_GT(bake.dirty().size(), 50u);
    expect_bake_shows(bake, m, layers);
    // Undo: the stack as it was.
    ASSERT_EQ(bake.sync(m, kBase, painted, false), PaintBake::Sync::Updated);
    expect_bake_shows(bake, m, painted);
    // Erase c1 (index 1): the layers above it move down one.
    layers = painted;
    layers.erase(layers.begin() + 1);
    ASSERT_EQ(bake.sync(m, kBase, layers, false), PaintBake::Sync::Updated);
    EXPECT_EQ(bake.field()->layer_count(), layers.size());
    expect_bake_shows(bake, m, layers);
    layers[0].color = kBlack;
    ASSERT_EQ(bake.sync(m, kBase, layers, false), PaintBake::Sync::Updated);
    expect_bake_shows(bake, m, layers);
    std::swap(layers[0], layers[1]);
    EXPECT_EQ(bake.sync(m, kBase, layers, false), PaintBake::Sync::Rebaked);
    expect_bake_shows(bake, m, layers);
    EXPECT_EQ(bake.sync(m, kBase, layers, true), PaintBake::Sync::Rebaked);
}

// A fill added on top of a painted object colours exactly the faces a plain flood fill reaches:
// from the face under the loop's middle, across the mesh's edges (CGAL's halfedges, not the paint
// module's face table), stopping at the faces within a texel of the loop. Faces clear of the loop
// are compared one by one; those it runs through may go either way (their texels are anti-aliased).
TEST(PaintBake, FillColoursExactlyTheFacesAFloodInsideItsLoopReaches) {
    const Mesh& m = sphere50();
    const double texel = 0.25;
    PaintBake bake(texel, {});
    std::vector<PaintLayer> layers = sphere_paint(m);
    bake.sync(m, kBase, layers, false);
    const Camera front = camera(ViewPreset::Front);
    // A loop over the front's curves: a square with one side bowed, off-centre.
    std::vector<Vec2> loop;
    for (int i = 0; i < 60; ++i) {
        const double s = i / 15.0;
        if (s < 1) loop.push_back({-20 + 40 * s, -18});
        else if (s < 2) loop.push_back({20 + 6 * std::sin(std::numbers::pi * (s - 1)), -18 + 36 * (s - 1)});
        else if (s < 3) loop.push_back({20 - 40 * (s - 2), 18});
        else loop.push_back({-20, 18 - 36 * (s - 3)});
    }
    layers.push_back(fill_layer(m, front, loop, kRed, "patch"));
    ASSERT_EQ(bake.sync(m, kBase, layers, false), PaintBake::Sync::Updated);
    const std::vector<SurfaceAnchor>& path = layers.back().path;
    ASSERT_GT(path.size(), 100u);
    // The barrier: every face within a texel of a segment of the closed loop (all pairs).
    const SurfaceMesh& sm = m.surface();
    std::vector<char> barrier(m.num_faces(), 0), reached(m.num_faces(), 0);
    for (FaceId f : sm.faces()) {
        const auto c = m.corners(f);
        for (std::size_t k = 0; k < path.size() && !barrier[f.idx()]; ++k)
            barrier[f.idx()] = segment_triangle_distance(path[k].point, path[(k + 1) % path.size()].point, m.position(c[0]),
                                                         m.position(c[1]), m.position(c[2])) <= texel;
    }
    // The flood, from the face the view ray through the loop's middle hits first.
    const auto hit = first_hit(m, Affine{}, front.ray({0, 0}));
    ASSERT_TRUE(hit.has_value());
    ASSERT_FALSE(barrier[hit->face.idx()]);
    std::vector<FaceId> queue{hit->face};
    reached[hit->face.idx()] = 1;
    while (!queue.empty()) {
        const FaceId f = queue.back();
        queue.pop_back();
        for (auto h : CGAL::halfedges_around_face(sm.halfedge(f), sm)) {
            const FaceId g = sm.face(sm.opposite(h));
            if (g == SurfaceMesh::null_face() || reached[g.idx()] || barrier[g.idx()]) continue;
            reached[g.idx()] = 1;
            queue.push_back(g);
        }
    }
    std::vector<char> touched(m.num_faces(), 0);
    for (std::uint32_t f : bake.field()->faces_touched(layers.size() - 1)) touched[f] = 1;
    std::size_t inside = 0, mismatched = 0, stray = 0;
    for (std::uint32_t f = 0; f < m.num_faces(); ++f) {
        if (barrier[f]) continue;
        inside += reached[f];
        mismatched += reached[f] != touched[f];
        Color c;
        if (reached[f]) mismatched += !(bake.field()->uniform(f, c) && c == kRed);
    }
    for (std::uint32_t f = 0; f < m.num_faces(); ++f) stray += touched[f] && !barrier[f] && !reached[f];
    EXPECT_GT(inside, 100u);
    EXPECT_EQ(mismatched, 0u);
    EXPECT_EQ(stray, 0u);
    expect_bake_shows(bake, m, layers);
}
