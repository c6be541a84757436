#include "core/mesh/soup_repair.h"

#include <CGAL/Polygon_mesh_processing/border.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/manifoldness.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/refine.h>
#include <CGAL/Polygon_mesh_processing/stitch_borders.h>
#include <CGAL/Polygon_mesh_processing/triangulate_hole.h>
#include <CGAL/boost/graph/helpers.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <numbers>
#include <unordered_map>
#include <unordered_set>

#include "core/util/errors.h"

namespace easytoy {
namespace {

namespace PMP = CGAL::Polygon_mesh_processing;
using Triangle = std::array<std::size_t, 3>;

std::string count_of(std::size_t n, const char* one, const char* many) {
    return std::to_string(n) + " " + (n == 1 ? one : many);
}

std::string millimetres(double v) {
    char buf[48];
    std::snprintf(buf, sizeof buf, v >= 10 ? "%.0f mm" : "%.2g mm", v);
    return buf;
}

struct PositionHash {
    std::size_t operator()(const Vec3& p) const {
        std::uint64_t h = 0x9e3779b97f4a7c15ULL;
        for (int i = 0; i < 3; ++i) {
            const double v = p[i] == 0 ? 0.0 : p[i];
            std::uint64_t bits;
            std::memcpy(&bits, &v, sizeof bits);
            h = (h ^ bits) * 0x100000001b3ULL + (h >> 29);
        }
        return static_cast<std::size_t>(h ^ (h >> 32));
    }
};

struct TriangleHash {
    std::size_t operator()(const Triangle& t) const {
        return (t[0] * 0x9e3779b97f4a7c15ULL) ^ (t[1] * 0xc2b2ae3d27d4eb4fULL) ^ (t[2] * 0x165667b19e3779f9ULL);
    }
};

// Counts the polygons that CGAL's orienter reversed (a polygon may be reversed more than once).
struct FlipVisitor : PMP::Default_orientation_visitor {
    std::vector<char>* flipped = nullptr;
    void polygon_orientation_reversed(std::size_t p) { (*flipped)[p] ^= 1; }
};

// Step 2: a soup that is not an oriented manifold as it stands. `flipped` gets one entry per
// triangle of the result (face i of the mesh is triangle i).
Mesh build_repaired(const TriangleSoup& soup, std::vector<char>& flipped, std::vector<std::string>& warnings) {
    std::vector<Point3> points;
    std::vector<std::size_t> remap(soup.vertices.size(), SIZE_MAX);
    std::unordered_map<Vec3, std::size_t, PositionHash> at;
    std::size_t used = 0;
    std::vector<Triangle> triangles;
    triangles.reserve(soup.triangles.size());
    for (const auto& t : soup.triangles) {
        Triangle r;
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t v = t[static_cast<std::size_t>(k)];
            if (remap[v] == SIZE_MAX) {
                ++used;
                auto [it, inserted] = at.try_emplace(soup.vertices[v], points.size());
                if (inserted) points.push_back(to_point(soup.vertices[v]));
                remap[v] = it->second;
            }
            r[static_cast<std::size_t>(k)] = remap[v];
        }
        triangles.push_back(r);
    }
    if (used > points.size())
        warnings.push_back("merged " + count_of(used - points.size(), "duplicate vertex", "duplicate vertices"));

    std::size_t degenerate = 0, duplicate = 0;
    std::unordered_set<Triangle, TriangleHash> seen;
    std::vector<Triangle> kept;
    kept.reserve(triangles.size());
    for (const Triangle& t : triangles) {
        if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) {
            ++degenerate;
            continue;
        }
        Triangle key = t;
        std::sort(key.begin(), key.end());
        if (!seen.insert(key).second) {
            ++duplicate;
            continue;
        }
        kept.push_back(t);
    }
    if (degenerate > 0)
        warnings.push_back("removed " + count_of(degenerate, "triangle", "triangles") +
                           " that merging made degenerate");
    if (duplicate > 0)
        warnings.push_back("removed " + count_of(duplicate, "duplicate triangle", "duplicate triangles"));
    if (kept.empty()) throw TopologyError("no triangles are left after removing degenerate and duplicate ones");

    flipped.assign(kept.size(), 0);
    FlipVisitor visitor;
    visitor.flipped = &flipped;
    const std::size_t before = points.size();
    PMP::orient_polygon_soup(points, kept, CGAL::parameters::visitor(visitor));
    if (points.size() > before)
        warnings.push_back("split " + count_of(points.size() - before, "non-manifold vertex", "non-manifold vertices") +
                           " (where more than two triangles met at an edge or surfaces touched at a point)");
    if (!PMP::is_polygon_soup_a_polygon_mesh(kept))
        throw TopologyError("the triangles cannot be made into a 2-manifold surface");
    Mesh mesh;
    PMP::polygon_soup_to_polygon_mesh(points, kept, mesh.surface());
    if (mesh.num_faces() != kept.size()) throw TopologyError("the triangles cannot be made into a 2-manifold surface");
    return mesh;
}

bool has_border(const SurfaceMesh& sm) {
    for (HalfedgeId h : sm.halfedges())
        if (sm.is_border(h)) return true;
    return false;
}

// Step 4. The exhaustive hole triangulation takes O(n³) time and O(n²) memory in the boundary size.
constexpr std::size_t kMaxHoleEdges = 200;

void fill_small_holes(SurfaceMesh& sm, double fraction, std::vector<std::string>& warnings) {
    std::vector<HalfedgeId> cycles;
    PMP::extract_boundary_cycles(sm, std::back_inserter(cycles));
    if (cycles.empty()) return;
    struct Hole {
        HalfedgeId h;
        double length = 0;
        std::size_t edges = 0;
        bool touches_itself = false;  // two boundary vertices at one position
    };
    std::vector<Hole> holes;
    std::vector<Vec3> corners;
    for (HalfedgeId start : cycles) {
        Hole hole{start};
        HalfedgeId h = start;
        corners.clear();
        do {
            hole.length += std::sqrt(CGAL::squared_distance(sm.point(sm.source(h)), sm.point(sm.target(h))));
            corners.push_back(to_vec3(sm.point(sm.target(h))));
            ++hole.edges;
            h = sm.next(h);
        } while (h != start && hole.edges <= sm.number_of_halfedges());
        std::sort(corners.begin(), corners.end(),
                  [](Vec3 a, Vec3 b) { return a.x != b.x ? a.x < b.x : (a.y != b.y ? a.y < b.y : a.z < b.z); });
        hole.touches_itself = std::adjacent_find(corners.begin(), corners.end()) != corners.end();
        holes.push_back(hole);
    }
    const double area = PMP::area(sm);
    const double limit = fraction * area;
    for (const Hole& hole : holes) {
        // CGAL's hole filling takes coincident boundary points for a closed polyline and then reads
        // past its arrays (an assertion in debug builds, found by fuzzing): refuse such holes.
        if (hole.touches_itself)
            throw TopologyError("the mesh has a hole whose boundary touches itself (boundary " +
                                millimetres(hole.length) + "), which cannot be filled safely");
        if (hole.edges > kMaxHoleEdges)
            throw TopologyError("the mesh has a hole with " + count_of(hole.edges, "edge", "edges") + " (boundary " +
                                millimetres(hole.length) + "), more than the " + std::to_string(kMaxHoleEdges) +
                                " that can be filled safely");
        const double spans = hole.length * hole.length / (4 * std::numbers::pi);
        if (!(spans <= limit)) {
            const double max_length = std::sqrt(std::max(limit, 0.0) * 4 * std::numbers::pi);
            throw TopologyError("the mesh has a hole too large to fill safely (boundary " + millimetres(hole.length) +
                                ", " + count_of(hole.edges, "edge", "edges") + "; holes up to " +
                                millimetres(max_length) + " of boundary are filled)");
        }
    }
    std::size_t added = 0;
    for (const Hole& hole : holes) {
        // triangulate_and_refine_hole in two steps, so that a failed triangulation (CGAL can leave
        // a polygon behind for a boundary whose projection overlaps itself) is caught before
        // refine(), whose precondition it would break. An n-gon takes exactly n - 2 triangles.
        const std::string failed = "a hole with " + count_of(hole.edges, "edge", "edges") + " (boundary " +
                                   millimetres(hole.length) + ") could not be filled";
        if (hole.edges < 3) throw TopologyError(failed);
        std::vector<FaceId> patch, faces;
        std::vector<VertexId> vertices;
        std::vector<HalfedgeId> boundary;
        for (HalfedgeId h : CGAL::halfedges_around_face(hole.h, sm)) boundary.push_back(h);
        // Only the exhaustive (cubic) search: CGAL 5.5's Delaunay-based variants trip internal
        // assertions on some self-overlapping boundaries (found by fuzzing), and in a Release
        // build those are compiled out.
        PMP::triangulate_hole(
            sm, hole.h, std::back_inserter(patch),
            CGAL::parameters::use_delaunay_triangulation(false).use_2d_constrained_delaunay_triangulation(false));
        bool closed_by_triangles = patch.size() == hole.edges - 2;
        for (HalfedgeId h : boundary)
            closed_by_triangles = closed_by_triangles && !sm.is_border(h) && sm.next(sm.next(sm.next(h))) == h;
        if (!closed_by_triangles) throw TopologyError(failed);
        PMP::refine(sm, patch, std::back_inserter(faces), std::back_inserter(vertices));
        added += patch.size() + faces.size();
    }
    warnings.push_back("filled " + count_of(holes.size(), "hole", "holes") + " (" +
                       count_of(added, "triangle", "triangles") + ")");
}

// Step 5. `flipped[f]` says whether face f (f < flipped.size()) was reversed by step 2.
void orient_outward(SurfaceMesh& sm, const std::vector<char>& flipped, std::vector<std::string>& warnings) {
    auto component = sm.add_property_map<FaceId, std::size_t>("f:easytoy_repair_cc", 0).first;
    const std::size_t n = PMP::connected_components(sm, component);
    std::vector<double> volume(n, 0.0);
    for (FaceId f : sm.faces()) {
        const HalfedgeId h = sm.halfedge(f);
        const Vec3 a = to_vec3(sm.point(sm.source(h))), b = to_vec3(sm.point(sm.target(h))),
                   c = to_vec3(sm.point(sm.target(sm.next(h))));
        volume[component[f]] += dot(a, cross(b, c)) / 6;
    }
    std::vector<char> turn(n);
    std::vector<FaceId> to_reverse;
    for (FaceId f : sm.faces())
        if (volume[component[f]] < 0) to_reverse.push_back(f);
    for (std::size_t c = 0; c < n; ++c) turn[c] = volume[c] < 0;
    if (!to_reverse.empty()) PMP::reverse_face_orientations(to_reverse, sm);

    // Net change per original face: reversed by the orienter, by the turn, or both (= unchanged).
    // A component most of whose faces changed was inside out (with a few faces the other way).
    std::vector<std::size_t> total(n, 0), changed(n, 0);
    for (FaceId f : sm.faces()) {
        if (f.idx() >= flipped.size()) continue;  // a face that filled a hole
        const std::size_t c = component[f];
        ++total[c];
        if ((flipped[f.idx()] != 0) != (turn[c] != 0)) ++changed[c];
    }
    std::size_t reoriented = 0, turned = 0;
    for (std::size_t c = 0; c < n; ++c) {
        if (2 * changed[c] > total[c]) {
            ++turned;
            reoriented += total[c] - changed[c];
        } else {
            reoriented += changed[c];
        }
    }
    sm.remove_property_map(component);
    if (reoriented > 0)
        warnings.push_back("reoriented " + count_of(reoriented, "face", "faces") + " to agree with their neighbours");
    if (turned > 0)
        warnings.push_back(turned == n
                               ? std::string("turned the surface outward")
                               : "turned " + std::to_string(turned) + " of " + std::to_string(n) + " parts outward");
}

}  // namespace

Mesh repair_soup(TriangleSoup soup, const SoupRepairOptions& options, std::vector<std::string>& warnings) {
    if (soup.triangles.empty()) throw TopologyError("the mesh has no triangles");
    for (std::size_t i = 0; i < soup.triangles.size(); ++i)
        for (std::uint32_t v : soup.triangles[i])
            if (v >= soup.vertices.size())
                throw TopologyError("triangle " + std::to_string(i) + " refers to vertex " + std::to_string(v) +
                                    ", but there are only " + std::to_string(soup.vertices.size()));
    if (!options.repair) return Mesh::from_soup(soup);

    // 1.
    const std::size_t before = soup.triangles.size();
    std::erase_if(soup.triangles, [](const auto& t) { return t[0] == t[1] || t[1] == t[2] || t[0] == t[2]; });
    if (soup.triangles.size() < before)
        warnings.push_back("removed " + count_of(before - soup.triangles.size(), "triangle", "triangles") +
                           " with a repeated corner");
    if (soup.triangles.empty()) throw TopologyError("the mesh has no proper triangles");

    // 2.
    std::vector<char> flipped(soup.triangles.size(), 0);
    Mesh mesh;
    bool as_is = true;
    try {
        mesh = Mesh::from_soup(soup);
    } catch (const TopologyError&) {
        as_is = false;
    }
    if (!as_is) mesh = build_repaired(soup, flipped, warnings);
    SurfaceMesh& sm = mesh.surface();

    // 3.
    if (has_border(sm)) {
        const std::size_t stitched = PMP::stitch_borders(sm);
        if (stitched > 0) warnings.push_back("stitched " + count_of(stitched, "border edge", "border edges"));
        const std::size_t split = PMP::duplicate_non_manifold_vertices(sm);
        if (split > 0)
            warnings.push_back("split " + count_of(split, "non-manifold vertex", "non-manifold vertices") +
                               " that stitching left");
    }
    // 4.
    if (has_border(sm)) fill_small_holes(sm, options.max_hole_fill_fraction, warnings);
    if (!CGAL::is_closed(sm)) throw TopologyError("the surface is still open after repair");
    // 5.
    orient_outward(sm, flipped, warnings);

    for (VertexId v : sm.vertices())
        if (sm.is_isolated(v)) sm.remove_vertex(v);
    sm.collect_garbage();
    return mesh;
}

}  // namespace easytoy
