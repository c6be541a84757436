#include "core/model/primitive.h"

#include <CGAL/Polygon_mesh_processing/detect_features.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>

#include <array>
#include <cmath>
#include <map>
#include <numbers>

#include "core/mesh/polling_points.h"
#include "core/util/errors.h"
#include "core/util/limits.h"

namespace easytoy {
namespace PMP = CGAL::Polygon_mesh_processing;

PrimitiveShape parse_primitive_shape(const std::string& name) {
    if (name == "sphere") return PrimitiveShape::Sphere;
    if (name == "cylinder") return PrimitiveShape::Cylinder;
    if (name == "cube") return PrimitiveShape::Cube;
    if (name == "cone") return PrimitiveShape::Cone;
    throw InvalidInput("unknown shape \"" + name + "\" (sphere, cylinder, cube or cone)");
}

std::string to_string(PrimitiveShape shape) {
    switch (shape) {
        case PrimitiveShape::Sphere: return "sphere";
        case PrimitiveShape::Cylinder: return "cylinder";
        case PrimitiveShape::Cube: return "cube";
        case PrimitiveShape::Cone: return "cone";
    }
    return "sphere";
}

namespace {

constexpr double kPi = std::numbers::pi;
// The cube's starting grid, in target edges: coarse enough for the remeshing to find its own
// triangles (finer grids keep more faces and remesh slower), fine enough to need no long fans.
constexpr double kBoxGridCells = 3;
// What the progress callback is told while the remeshing and the self-intersection test run.
constexpr double kRemeshShare = 0.1, kCheckShare = 0.8;

// Unit icosphere subdivided `levels` times (radius 1, centred at the origin).
TriangleSoup icosphere(int levels) {
    const double t = (1.0 + std::sqrt(5.0)) / 2.0;
    TriangleSoup s;
    s.vertices = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                  {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
    for (Vec3& v : s.vertices) v = normalized(v);
    s.triangles = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                   {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                   {3, 8, 9},  {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
    for (int l = 0; l < levels; ++l) {
        std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> mid;
        auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
            auto key = std::minmax(a, b);
            auto it = mid.find(key);
            if (it != mid.end()) return it->second;
            s.vertices.push_back(normalized(0.5 * (s.vertices[a] + s.vertices[b])));
            auto id = static_cast<std::uint32_t>(s.vertices.size() - 1);
            mid.emplace(key, id);
            return id;
        };
        std::vector<std::array<std::uint32_t, 3>> next;
        for (auto [a, b, c] : s.triangles) {
            auto ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
            next.push_back({a, ab, ca});
            next.push_back({b, bc, ab});
            next.push_back({c, ca, bc});
            next.push_back({ab, bc, ca});
        }
        s.triangles = std::move(next);
    }
    return s;
}

// Ramanujan's approximation of an ellipse's perimeter (semi-axes a, b).
double ellipse_perimeter(double a, double b) {
    const double h = (a - b) * (a - b) / ((a + b) * (a + b));
    return kPi * (a + b) * (1 + 3 * h / (10 + std::sqrt(4 - 3 * h)));
}

// A prism (cone when apex) over an n-gon in the xz plane, radii (a, b), from y0 to y1, with
// centre vertices in both caps (the cone has only the base cap).
TriangleSoup prism(int n, double a, double b, double y0, double y1, bool apex) {
    TriangleSoup s;
    for (int i = 0; i < n; ++i) {
        const double phi = 2 * kPi * i / n;
        s.vertices.push_back({a * std::cos(phi), y0, -b * std::sin(phi)});
    }
    const auto base_centre = static_cast<std::uint32_t>(s.vertices.size());
    s.vertices.push_back({0, y0, 0});
    const auto un = static_cast<std::uint32_t>(n);
    if (apex) {
        const auto top = static_cast<std::uint32_t>(s.vertices.size());
        s.vertices.push_back({0, y1, 0});
        for (std::uint32_t i = 0; i < un; ++i) {
            const std::uint32_t j = (i + 1) % un;
            s.triangles.push_back({i, j, top});
            s.triangles.push_back({j, i, base_centre});
        }
        return s;
    }
    const auto ring1 = static_cast<std::uint32_t>(s.vertices.size());
    for (int i = 0; i < n; ++i) {
        const double phi = 2 * kPi * i / n;
        s.vertices.push_back({a * std::cos(phi), y1, -b * std::sin(phi)});
    }
    const auto top_centre = static_cast<std::uint32_t>(s.vertices.size());
    s.vertices.push_back({0, y1, 0});
    for (std::uint32_t i = 0; i < un; ++i) {
        const std::uint32_t j = (i + 1) % un;
        s.triangles.push_back({i, j, ring1 + j});
        s.triangles.push_back({i, ring1 + j, ring1 + i});
        s.triangles.push_back({j, i, base_centre});
        s.triangles.push_back({ring1 + i, ring1 + j, top_centre});
    }
    return s;
}

// The box's six sides, each a grid of about `cell` × `cell` squares split along one diagonal, with
// the vertices of the box's edges shared by the two sides meeting there. Starting the remeshing
// from this instead of two triangles a side matters: splitting a side's two triangles down to the
// target edge fans thousands of edges into the eight corners, and every collapse next to a corner
// then walks that fan (3.6 s instead of 0.37 s for a 40 mm cube of 1 mm edges, 28k faces).
TriangleSoup box_grid(Vec3 h, double cell) {
    std::array<int, 3> n{};
    for (int a = 0; a < 3; ++a) n[a] = std::max(1, static_cast<int>(std::lround(2 * h[a] / cell)));
    TriangleSoup s;
    std::map<std::array<int, 3>, std::uint32_t> ids;  // grid coordinates of the surface points
    auto vertex = [&](const std::array<int, 3>& c) {
        const auto [it, added] = ids.emplace(c, static_cast<std::uint32_t>(s.vertices.size()));
        if (added) {
            Vec3 p;
            for (int a = 0; a < 3; ++a) p[a] = c[a] == n[a] ? h[a] : -h[a] + 2 * h[a] * c[a] / n[a];
            s.vertices.push_back(p);
        }
        return it->second;
    };
    for (int a = 0; a < 3; ++a)
        for (int top = 0; top < 2; ++top) {
            // (u, v, a) is right-handed, so (u, v) turns counter-clockwise seen from +a.
            const int u = (a + 1) % 3, v = (a + 2) % 3;
            for (int i = 0; i < n[u]; ++i)
                for (int j = 0; j < n[v]; ++j) {
                    auto corner = [&](int di, int dj) {
                        std::array<int, 3> c{};
                        c[a] = top ? n[a] : 0;
                        c[u] = i + di;
                        c[v] = j + dj;
                        return vertex(c);
                    };
                    const std::uint32_t p00 = corner(0, 0), p10 = corner(1, 0), p11 = corner(1, 1), p01 = corner(0, 1);
                    if (top) {
                        s.triangles.push_back({p00, p10, p11});
                        s.triangles.push_back({p00, p11, p01});
                    } else {
                        s.triangles.push_back({p00, p11, p10});
                        s.triangles.push_back({p00, p01, p11});
                    }
                }
        }
    return s;
}

// Isotropic remeshing to `edge`, keeping sharp creases (> 60°) and the flagged vertices fixed.
// CGAL reads the positions through a PollingPointMap, so `progress` is polled all along (the mesh
// is the primitive's own scratch mesh: a cancel may leave it half remeshed, it is thrown away).
void remesh(Mesh& mesh, double edge, const std::vector<VertexId>& fixed, const Progress* progress) {
    SurfaceMesh& sm = mesh.surface();
    {
        // Typed flags with no name, for this block only (CGAL's dynamic property maps: nothing
        // can look them up by a string, and they are removed when the block ends).
        auto crease = get(CGAL::dynamic_edge_property_t<bool>(), sm);
        auto pinned = get(CGAL::dynamic_vertex_property_t<bool>(), sm);
        for (VertexId v : fixed) put(pinned, v, true);
        PMP::detect_sharp_edges(sm, 60.0, crease);
        std::vector<EdgeId> creases;
        for (EdgeId e : sm.edges())
            if (get(crease, e)) creases.push_back(e);
        if (!creases.empty()) PMP::split_long_edges(creases, edge, sm, CGAL::parameters::edge_is_constrained_map(crease));
        PMP::isotropic_remeshing(faces(sm), edge, sm,
                                 CGAL::parameters::number_of_iterations(6)
                                     .edge_is_constrained_map(crease)
                                     .vertex_is_constrained_map(pinned)
                                     .protect_constraints(true)
                                     .vertex_point_map(PollingPointMap(sm, progress, kRemeshShare)));
    }
    sm.collect_garbage();
}

// The target edge after checking the inputs (InvalidInput says which is wrong).
double checked_edge(Vec3 center, Vec3 size, const PrimitiveOptions& options) {
    for (int i = 0; i < 3; ++i)
        if (!(size[i] > 0) || !std::isfinite(size[i]))
            throw InvalidInput("a primitive's size must be three positive numbers (mm)");
    if (!std::isfinite(center.x) || !std::isfinite(center.y) || !std::isfinite(center.z))
        throw InvalidInput("a primitive's centre must be three finite numbers (mm)");
    for (int i = 0; i < 3; ++i)
        if (size[i] > kMaxPartSizeMm || size[i] < kMinPartSizeMm)
            throw InvalidInput("a primitive's size must be from " + format_mm(kMinPartSizeMm) + " to " +
                               format_mm(kMaxPartSizeMm) + " along each axis");
    if (std::max({std::abs(center.x), std::abs(center.y), std::abs(center.z)}) > kMaxCoordinateMm)
        throw InvalidInput("a primitive's centre (\"center\") must lie within " + format_mm(kMaxCoordinateMm) + " of the origin");
    const double largest = std::max({size.x, size.y, size.z});
    const double edge = options.edge_mm > 0 ? options.edge_mm : largest / 40.0;
    if (!std::isfinite(edge) || options.edge_mm < 0) throw InvalidInput("edge_mm must be a positive number");
    if (options.edge_mm > 0 && options.edge_mm < kMinEdgeMm)
        throw InvalidInput("edge_mm must be at least " + format_mm(kMinEdgeMm));
    return edge;
}

// About how many triangles of edge `edge` the shape needs: the area of the box around it over the
// area of one equilateral triangle.
double face_estimate(Vec3 size, double edge) {
    const double area = 2 * (size.x * size.y + size.y * size.z + size.x * size.z);
    return area / (0.433 * edge * edge);
}

Mesh build_primitive(PrimitiveShape shape, Vec3 center, Vec3 size, double edge, const Progress* progress);

}  // namespace

Mesh make_primitive(PrimitiveShape shape, Vec3 center, Vec3 size, const PrimitiveOptions& options) {
    const double edge = checked_edge(center, size, options);
    const double estimate = face_estimate(size, edge);
    if (estimate > static_cast<double>(options.max_faces))
        throw InvalidInput("the primitive would need about " + std::to_string(static_cast<long long>(estimate)) +
                           " triangles (limit " + std::to_string(options.max_faces) + "): use a larger edge_mm");
    const Progress* progress = options.progress ? &options.progress : nullptr;
    auto poll = [&](double fraction) {
        if (progress && !(*progress)(fraction)) throw OperationCancelled();
    };

    // Putting the vertices of a coarse remesh back on a strongly curved (or squashed) surface can
    // fold triangles through each other, near a cone's apex for instance: then a finer mesh is
    // made, at most three times.
    double try_edge = edge;
    for (int attempt = 0; attempt < 4; ++attempt, try_edge *= 0.6) {
        if (attempt > 0 && face_estimate(size, try_edge) > static_cast<double>(options.max_faces)) break;
        poll(0);
        Mesh mesh = build_primitive(shape, center, size, try_edge, progress);
        poll(kCheckShare);
        const bool crossed = PMP::does_self_intersect(
            mesh.surface(), CGAL::parameters::vertex_point_map(PollingPointMap(mesh.surface(), progress, kCheckShare)));
        if (!crossed) return mesh;
    }
    throw TopologyError("could not make a primitive of this shape without self-intersections: "
                        "use a smaller edge_mm or a less flattened size");
}

namespace {

Mesh build_primitive(PrimitiveShape shape, Vec3 center, Vec3 size, double edge, const Progress* progress) {
    const double largest = std::max({size.x, size.y, size.z});
    const Vec3 h = 0.5 * size;
    Mesh mesh;
    std::vector<VertexId> fixed;
    switch (shape) {
        case PrimitiveShape::Sphere: {
            TriangleSoup s = icosphere(3);
            for (Vec3& v : s.vertices) v = {v.x * h.x, v.y * h.y, v.z * h.z};
            mesh = Mesh::from_soup(s);
            break;
        }
        case PrimitiveShape::Cube: mesh = Mesh::from_soup(box_grid(h, kBoxGridCells * edge)); break;
        case PrimitiveShape::Cylinder:
        case PrimitiveShape::Cone: {
            const int n = std::max(12, static_cast<int>(std::lround(ellipse_perimeter(h.x, h.z) / edge)));
            const bool cone = shape == PrimitiveShape::Cone;
            mesh = Mesh::from_soup(prism(n, h.x, h.z, -h.y, h.y, cone));
            if (cone)
                for (VertexId v : mesh.surface().vertices())
                    if (mesh.position(v).y == h.y) fixed.push_back(v);
            break;
        }
    }
    remesh(mesh, edge, fixed, progress);

    // Put every vertex back on the analytic surface (remeshing works on the coarse facets).
    for (VertexId v : mesh.surface().vertices()) {
        Vec3 p = mesh.position(v);
        switch (shape) {
            case PrimitiveShape::Sphere: {
                const double r = norm(Vec3{p.x / h.x, p.y / h.y, p.z / h.z});
                if (r > 0) p = (1.0 / r) * p;
                break;
            }
            case PrimitiveShape::Cube: break;
            case PrimitiveShape::Cylinder:
            case PrimitiveShape::Cone: {
                // Cap vertices stay in their planes (the rim vertices are the n-gon's, already on
                // the circle, and protected); side vertices move radially onto the surface.
                const bool cone = shape == PrimitiveShape::Cone;
                const double tol = 1e-9 * largest;
                const bool on_cap = std::abs(p.y + h.y) < tol || (!cone && std::abs(p.y - h.y) < tol);
                const double scale = cone ? (h.y - p.y) / size.y : 1.0;  // 0 at the apex, 1 at the base
                const double r = std::hypot(p.x / h.x, p.z / h.z);
                if (!on_cap && r > 0 && scale > 0) {
                    p.x *= scale / r;
                    p.z *= scale / r;
                }
                break;
            }
        }
        mesh.set_position(v, p + center);
    }
    return mesh;
}

}  // namespace

}  // namespace easytoy
