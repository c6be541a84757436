// Tests of the paint atlas (issue 8): no overlap, texel round trip, incremental re-bake, free
// space for new fragments, fills on huge faces; the segment index; and PaintBake's updates.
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
#include "core/util/parallel.h"
#include "paint_test_support.h"

using namespace easytoy;
using namespace easytoy::test;

namespace {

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

}  // namespace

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

// issue 25: the whole bake split over two threads gives the atlas one thread gives, byte for
// byte (the same packing, UVs and texels), and so does an update. The toy is the whole-bake
// benchmark's painting (bench/paint_bench.cpp: six cap fills and six curves) on a finer ball,
// 37k triangles, so that every parallel phase really splits: the layers, the face table's rows
// (≥ 2 × 4096 faces), the faces' classing (≥ 2 × 16384) and the fragments (≥ 2 × 16). Its texels
// show the field's colours where they map back (checked on one thread).
TEST(PaintBake, OneAndTwoThreadsBakeTheSameBytes) {
    const Mesh ball = sphere(75, 2.0);
    std::vector<PaintLayer> layers = toy_paint(ball, 75, 6);
    AtlasOptions options;
    options.texels_per_mm = 4;
    PaintBake one(0.25, options), two(0.25, options);
    auto same = [&](const char* what) {
        SCOPED_TRACE(what);
        const TextureAtlas &a = *one.atlas(), &b = *two.atlas();
        ASSERT_EQ(a.width(), b.width());
        ASSERT_EQ(a.height(), b.height());
        EXPECT_EQ(a.used_height(), b.used_height());
        EXPECT_TRUE(a.rgba() == b.rgba());
        EXPECT_EQ(a.last_baked(), b.last_baked());
        std::size_t uv_differ = 0;
        for (std::uint32_t f = 0; f < ball.num_faces(); ++f) uv_differ += !(a.uv_texels(f) == b.uv_texels(f));
        EXPECT_EQ(uv_differ, 0u);
    };
    set_parallel_threads(1);
    ASSERT_EQ(one.sync(ball, kSkin, layers, true), PaintBake::Sync::Rebaked);
    set_parallel_threads(2);
    ASSERT_EQ(two.sync(ball, kSkin, layers, true), PaintBake::Sync::Rebaked);
    ASSERT_GT(ball.num_faces(), 2u * 16384);
    ASSERT_GT(one.atlas()->fragment_count(), 1000u);
    same("whole bake");
    set_parallel_threads(1);
    EXPECT_GT(expect_fragment_texels_show(*one.atlas(), *one.field(), 4), 4000);  // a few per fragment
    // A curve's control point dragged: only its faces baked again, the same way on both.
    const std::size_t curve = 6;
    const Vec2 p = layers[curve].curve.control_point(1);
    layers[curve].curve.move_control_point(1, {p.x + 4, p.y + 2});
    rebuild_path(layers[curve], ball, Affine{}, 1.0);
    ASSERT_EQ(one.sync(ball, kSkin, layers, false), PaintBake::Sync::Updated);
    set_parallel_threads(2);
    ASSERT_EQ(two.sync(ball, kSkin, layers, false), PaintBake::Sync::Updated);
    set_parallel_threads(0);
    EXPECT_GT(one.dirty().size(), 32u);
    EXPECT_EQ(one.dirty(), two.dirty());
    same("update");
}
