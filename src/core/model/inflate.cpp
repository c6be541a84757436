#include "core/model/inflate.h"

#include "core/model/inflate_phases.h"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Delaunay_mesh_size_criteria_2.h>
#include <CGAL/Delaunay_mesh_vertex_base_2.h>
#include <CGAL/Delaunay_mesher_2.h>
#include <CGAL/Polygon_2_algorithms.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/boost/graph/selection.h>

#include <cmath>
#include <list>
#include <unordered_map>

#include "core/curve/stroke_loops.h"
#include "core/mesh/validate.h"
#include "core/model/round_section.h"
#include "core/util/errors.h"
#include "core/util/limits.h"
#include "core/util/polygon.h"

namespace easytoy {
namespace PMP = CGAL::Polygon_mesh_processing;

namespace {

using K = Kernel;
using Point2 = K::Point_2;
using Vb = CGAL::Delaunay_mesh_vertex_base_2<K>;
using Fb = CGAL::Delaunay_mesh_face_base_2<K>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using CDT = CGAL::Constrained_Delaunay_triangulation_2<K, Tds>;
using Criteria = CGAL::Delaunay_mesh_size_criteria_2<CDT>;

void check_polygon(const std::vector<Vec2>& p, const char* what) {
    if (p.size() < 3) throw InvalidInput(std::string(what) + " needs at least 3 points");
    Vec2 lo{p[0]}, hi{p[0]};
    for (Vec2 q : p) {
        if (!std::isfinite(q.x) || !std::isfinite(q.y)) throw InvalidInput(std::string(what) + " has a non-finite point");
        if (std::max(std::abs(q.x), std::abs(q.y)) > kMaxCoordinateMm)
            throw InvalidInput(std::string(what) + " has a point farther than " + format_mm(kMaxCoordinateMm) + " from the view centre");
        lo = {std::min(lo.x, q.x), std::min(lo.y, q.y)};
        hi = {std::max(hi.x, q.x), std::max(hi.y, q.y)};
    }
    if (std::max(hi.x - lo.x, hi.y - lo.y) > kMaxPartSizeMm)
        throw InvalidInput(std::string(what) + " is larger than " + format_mm(kMaxPartSizeMm) + ": draw it smaller");
}

// Nesting depth of every finite face: 0 outside, 1 inside the outline, 2 inside a hole, …
// (flood fill that increments the depth each time it crosses a constraint).
std::unordered_map<CDT::Face_handle, int> nesting(const CDT& cdt) {
    std::unordered_map<CDT::Face_handle, int> depth;
    std::list<std::pair<CDT::Face_handle, int>> border{{cdt.infinite_face(), 0}};
    std::unordered_map<CDT::Face_handle, int> all;
    while (!border.empty()) {
        auto [start, level] = border.front();
        border.pop_front();
        if (all.count(start)) continue;
        std::list<CDT::Face_handle> queue{start};
        all[start] = level;
        while (!queue.empty()) {
            CDT::Face_handle f = queue.front();
            queue.pop_front();
            for (int i = 0; i < 3; ++i) {
                CDT::Face_handle n = f->neighbor(i);
                if (all.count(n)) continue;
                if (cdt.is_constrained({f, i})) border.emplace_back(n, level + 1);
                else {
                    all[n] = level;
                    queue.push_back(n);
                }
            }
        }
    }
    for (auto& [f, d] : all)
        if (!cdt.is_infinite(f)) depth[f] = d;
    return depth;
}

}  // namespace

double default_inflate_edge(const InflateRegion& region) {
    double area = std::abs(signed_area(region.outer));
    for (const auto& h : region.holes) area -= std::abs(signed_area(h));
    return std::max(std::sqrt(std::max(area, 0.0)) / 28.0, 1e-3);
}

namespace inflate_detail {

double inflate_edge_length(const InflateRegion& region, const InflateOptions& options) {
    check_polygon(region.outer, "the outline");
    for (const auto& h : region.holes) check_polygon(h, "a hole");
    if (!(options.thickness > 0) || !std::isfinite(options.thickness))
        throw InvalidInput("the thickness must be a positive number");
    const double area_outer = std::abs(signed_area(region.outer));
    if (!(area_outer > 1.0)) throw InvalidInput("the curve encloses almost nothing (less than 1 mm²): draw it larger");
    for (const auto& h : region.holes) {
        if (!polygon_contains(region.outer, h[0])) throw InvalidInput("a hole lies outside the outline");
        for (const auto& other : region.holes)
            if (&other != &h && polygon_contains(other, h[0])) throw InvalidInput("a hole lies inside another hole");
    }
    const double edge = options.edge_mm > 0 ? options.edge_mm : default_inflate_edge(region);
    if (!std::isfinite(edge) || options.edge_mm < 0) throw InvalidInput("edge_mm must be a positive number");
    if (options.edge_mm > 0 && options.edge_mm < kMinEdgeMm) throw InvalidInput("edge_mm must be at least " + format_mm(kMinEdgeMm));
    const double estimate = 4.0 * area_outer / (0.433 * edge * edge);
    if (estimate > static_cast<double>(options.max_faces))
        throw InvalidInput("inflating at " + std::to_string(edge) + " mm would make about " +
                           std::to_string(static_cast<long long>(estimate)) + " triangles: use a larger edge_mm");
    return edge;
}

struct RegionTriangulation::Cdt {
    CDT cdt;
    std::unordered_map<CDT::Face_handle, int> in_domain;  // nesting depth, odd inside the region
    CDT::Face_handle hint;                                // contains(): the face found last
    bool inside(CDT::Face_handle f) const {
        auto d = in_domain.find(f);
        return d != in_domain.end() && d->second % 2 != 0;
    }
};

RegionTriangulation::RegionTriangulation(const InflateRegion& region, double edge) : cdt_(std::make_unique<Cdt>()) {
    CDT& cdt = cdt_->cdt;
    const double size = std::sqrt(std::abs(signed_area(region.outer)));
    std::size_t inserted = 0;
    auto insert_loop = [&](const std::vector<Vec2>& loop) {
        // Equal arc-length steps of about `edge` (at least 8): every boundary edge as long.
        const double length = arc_lengths(loop, true).back();
        const int count = static_cast<int>(std::max(8.0, std::round(length / edge)));
        std::vector<Vec2> pts = resample_equal_arc(loop, true, count);
        if (std::abs(signed_area(pts)) < 1e-12 * size * size) throw InvalidInput("a curve encloses no area");
        std::vector<Point2> cg;
        for (Vec2 q : pts) cg.emplace_back(q.x, q.y);
        if (!CGAL::is_simple_2(cg.begin(), cg.end(), K()))
            throw InvalidInput("the curve crosses itself: draw the outline without loops");
        cdt.insert_constraint(cg.begin(), cg.end(), true);
        inserted += cg.size();
        loops_.push_back(std::move(pts));
    };
    insert_loop(region.outer);
    for (const auto& h : region.holes) insert_loop(h);
    if (cdt.number_of_vertices() != inserted)
        throw InvalidInput("the curves cross or touch each other: a hole must lie strictly inside the outline");

    // The maps below are keyed by handles (addresses): whatever is built from iterating them is
    // sorted first, so that the same curve gives the same mesh, byte for byte, in every run.
    std::vector<Point2> seeds;  // points in the regions not to mesh (outside and holes)
    for (auto& [f, d] : nesting(cdt))
        if (d % 2 == 0) seeds.push_back(CGAL::centroid(f->vertex(0)->point(), f->vertex(1)->point(), f->vertex(2)->point()));
    std::sort(seeds.begin(), seeds.end());
    CGAL::refine_Delaunay_mesh_2(cdt, seeds.begin(), seeds.end(), Criteria(0.125, edge), false);

    // An edge inside the region whose two ends are on a boundary (across a sharp tip or a narrow
    // neck) would lie at z = 0 on both sides, shared by four triangles: split it. Insertions keep
    // the constraints, so the domain is found again by nesting depth afterwards.
    auto& in_domain = cdt_->in_domain;
    in_domain = nesting(cdt);
    auto on_boundary = [&](CDT::Vertex_handle v) { return cdt.are_there_incident_constraints(v); };
    for (int pass = 0; pass < 6; ++pass) {
        std::vector<Point2> extra;
        for (auto& [f, d] : in_domain) {
            if (d % 2 == 0) continue;
            for (int i = 0; i < 3; ++i) {
                auto a = f->vertex(CDT::cw(i)), b = f->vertex(CDT::ccw(i));
                if (!cdt.is_constrained({f, i}) && on_boundary(a) && on_boundary(b) && a->point() < b->point())
                    extra.push_back(CGAL::midpoint(a->point(), b->point()));
                else if (!cdt.is_constrained({f, i}) && on_boundary(a) && on_boundary(b)) {
                    // Counted from the other side when that face is in the domain too.
                    auto g = f->neighbor(i);
                    auto it = in_domain.find(g);
                    if (it == in_domain.end() || it->second % 2 == 0) extra.push_back(CGAL::midpoint(a->point(), b->point()));
                }
            }
        }
        if (extra.empty()) break;
        std::sort(extra.begin(), extra.end());
        extra.erase(std::unique(extra.begin(), extra.end()), extra.end());
        for (const Point2& q : extra) cdt.insert(q);
        in_domain = nesting(cdt);
    }

    // The triangles of the domain, their vertices numbered in the order the faces first use them.
    std::unordered_map<CDT::Vertex_handle, int> index;
    for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
        if (!cdt_->inside(f)) continue;
        std::array<int, 3> t{};
        for (int i = 0; i < 3; ++i) {
            auto v = f->vertex(i);
            auto [it, fresh] = index.emplace(v, static_cast<int>(vertices_.size()));
            if (fresh) {
                vertices_.push_back({v->point().x(), v->point().y()});
                on_boundary_.push_back(cdt.are_there_incident_constraints(v));
            }
            t[static_cast<std::size_t>(i)] = it->second;
        }
        triangles_.push_back(t);
    }
}

RegionTriangulation::~RegionTriangulation() = default;

bool RegionTriangulation::contains(Vec2 q) const {
    CDT::Face_handle f = cdt_->cdt.locate(Point2(q.x, q.y), cdt_->hint);
    if (f == nullptr || cdt_->cdt.is_infinite(f) || !cdt_->inside(f)) return false;
    cdt_->hint = f;
    return true;
}

std::vector<double> section_heights(const RegionTriangulation& region, const RoundSection& section) {
    const std::size_t n = region.vertices().size();
    std::vector<double> h(n, 0.0);
    for (std::size_t i = 0; i < n; ++i)
        if (!region.on_boundary()[i]) h[i] = section.height_squared(region.vertices()[i]);
    return h;
}

Mesh front_and_back(const RegionTriangulation& region, const std::vector<double>& h, double r) {
    const std::size_t n = region.vertices().size();
    const std::vector<bool>& boundary = region.on_boundary();
    TriangleSoup soup;
    std::vector<std::uint32_t> front(n), back(n);
    for (std::size_t i = 0; i < n; ++i) {
        const Vec2 p = region.vertices()[i];
        const double z = r * std::sqrt(h[i]);
        front[i] = static_cast<std::uint32_t>(soup.vertices.size());
        soup.vertices.push_back({p.x, p.y, boundary[i] ? 0.0 : z});
        if (boundary[i]) {
            back[i] = front[i];
        } else {
            back[i] = static_cast<std::uint32_t>(soup.vertices.size());
            soup.vertices.push_back({p.x, p.y, -z});
        }
    }
    auto at = [](const std::vector<std::uint32_t>& side, int i) { return side[static_cast<std::size_t>(i)]; };
    for (const auto& t : region.triangles()) {
        // CDT faces are counter-clockwise in (u, v): outward on the front (facing +z).
        soup.triangles.push_back({at(front, t[0]), at(front, t[1]), at(front, t[2])});
        soup.triangles.push_back({at(back, t[0]), at(back, t[2]), at(back, t[1])});
    }
    // A triangle with all three corners on the boundary lies flat at z = 0 on both sides: the two
    // copies would coincide. Mesh_2 splits such faces away except in slivers of the region; the
    // remeshing of phase 4 reshapes what is left.
    try {
        return Mesh::from_soup(soup);
    } catch (const TopologyError&) {
        throw InvalidInput("the region is too thin somewhere to inflate at this resolution: draw it wider or use a smaller edge_mm");
    }
}

void remesh_silhouette_band(Mesh& mesh, double edge) {
    SurfaceMesh& sm = mesh.surface();
    {
        // Typed flags with no name, for this block only (CGAL's dynamic property maps: nothing
        // can look them up by a string, and they are removed when the block ends).
        auto silhouette = get(CGAL::dynamic_edge_property_t<bool>(), sm);
        for (EdgeId e : sm.edges())
            put(silhouette, e, sm.point(sm.vertex(e, 0)).z() == 0.0 && sm.point(sm.vertex(e, 1)).z() == 0.0);
        auto selected = get(CGAL::dynamic_face_property_t<bool>(), sm);
        std::vector<FaceId> band;
        for (FaceId f : sm.faces()) {
            auto c = mesh.corners(f);
            for (int k = 0; k < 3; ++k)
                if (norm(mesh.position(c[static_cast<std::size_t>(k)]) - mesh.position(c[static_cast<std::size_t>((k + 1) % 3)])) > 1.4 * edge) {
                    band.push_back(f);
                    put(selected, f, true);
                    break;
                }
        }
        CGAL::expand_face_selection(band, sm, 1, selected, std::back_inserter(band));
        if (!band.empty())
            PMP::isotropic_remeshing(band, edge, sm,
                                     CGAL::parameters::number_of_iterations(3)
                                         .edge_is_constrained_map(silhouette)
                                         .protect_constraints(false)
                                         .face_patch_map(CGAL::Constant_property_map<FaceId, int>(0)));
    }
    sm.collect_garbage();
}

bool SectionSurface::lift(Mesh& mesh, VertexId v, Vec2 q) const {
    Vec3 p = mesh.position(v);
    if (p.z == 0.0) return true;  // the silhouette
    if (!region_.contains(q)) return false;
    const double hh = section_.height_squared(q);
    if (hh < 0) return false;
    mesh.set_position(v, {q.x, q.y, (p.z > 0 ? 1.0 : -1.0) * r_ * std::sqrt(hh)});
    return true;
}

void lift_onto_section(Mesh& mesh, const SectionSurface& surface) {
    for (VertexId v : mesh.surface().vertices()) surface.lift(mesh, v, {mesh.position(v).x, mesh.position(v).y});
}

bool folded_over(const Mesh& mesh, FaceId f) {
    auto c = mesh.corners(f);
    const Vec3 a = mesh.position(c[0]), b = mesh.position(c[1]), d = mesh.position(c[2]);
    const double side = a.z + b.z + d.z;
    const double area = cross(Vec2{b.x - a.x, b.y - a.y}, Vec2{d.x - a.x, d.y - a.y});
    return side > 0 ? area <= 0 : (side < 0 ? area >= 0 : false);
}

void unfold_halves(Mesh& mesh, const SectionSurface& surface) {
    const SurfaceMesh& sm = mesh.surface();
    for (int pass = 0; pass < 20; ++pass) {
        std::vector<VertexId> move;
        for (FaceId f : sm.faces())
            if (folded_over(mesh, f))
                for (VertexId v : mesh.corners(f))
                    if (mesh.position(v).z != 0.0) move.push_back(v);
        if (move.empty()) break;
        bool improved = false;
        for (VertexId v : move) {
            auto folds_around = [&] {
                int folds = 0;
                for (FaceId f : CGAL::faces_around_target(sm.halfedge(v), sm))
                    if (f != SurfaceMesh::null_face() && folded_over(mesh, f)) ++folds;
                return folds;
            };
            const int before = folds_around();
            if (before == 0) continue;
            Vec2 mean{};
            int count = 0;
            for (VertexId w : CGAL::vertices_around_target(sm.halfedge(v), sm)) {
                mean = mean + Vec2{mesh.position(w).x, mesh.position(w).y};
                ++count;
            }
            const Vec3 old = mesh.position(v);
            if (count == 0 || !surface.lift(mesh, v, (1.0 / count) * mean)) continue;
            if (folds_around() >= before) mesh.set_position(v, old);  // no better: keep it
            else improved = true;
        }
        if (!improved) break;
    }
}

}  // namespace inflate_detail

namespace {
// One try of inflate(): the phases of inflate_phases.h in order.
Mesh inflate_once(const InflateRegion& region, const InflateOptions& options) {
    using namespace inflate_detail;
    const double edge = inflate_edge_length(region, options);
    const RegionTriangulation triangulation(region, edge);
    const RoundSection section(triangulation.loops());
    Mesh mesh = front_and_back(triangulation, section_heights(triangulation, section), options.thickness);
    // A draft keeps the plane triangulation: front_and_back put every vertex on the surface
    // already, and its faces are the plane's, so none is folded over (phases 5 and 6 are for the
    // remeshed band).
    if (options.draft) return mesh;
    remesh_silhouette_band(mesh, edge);
    const SectionSurface surface(triangulation, section, options.thickness);
    lift_onto_section(mesh, surface);
    unfold_halves(mesh, surface);
    return mesh;
}
}  // namespace

Mesh inflate(const InflateRegion& region, const InflateOptions& options) {
    // Now and then an outline gives a zero-area triangle (three nearly collinear points of the
    // remeshed cross-section, found by the soak test): the mesh would not be a valid solid. A
    // slightly shorter edge meshes the region differently; after three tries it is refused.
    InflateOptions o = options;
    for (int attempt = 0;; ++attempt) {
        Mesh mesh = inflate_once(region, o);
        ValidateOptions vo;
        vo.check_self_intersections = false;
        const MeshReport r = validate(mesh, vo);
        if (r.degenerate_faces == 0) return mesh;
        if (attempt == 3)
            throw TopologyError("inflating this curve gives " + std::to_string(r.degenerate_faces) +
                                " degenerate triangles: change edge_mm a little or move a control point");
        o.edge_mm = 0.97 * (o.edge_mm > 0 ? o.edge_mm : default_inflate_edge(region));
    }
}

void rescale_thickness(Mesh& mesh, double r_old, double r_new) {
    if (!(r_old > 0) || !(r_new > 0) || !std::isfinite(r_old) || !std::isfinite(r_new))
        throw InvalidInput("the thickness must be a positive number");
    const double s = r_new / r_old;
    for (VertexId v : mesh.surface().vertices()) {
        Point3& p = mesh.surface().point(v);
        p = Point3(p.x(), p.y(), p.z() * s);
    }
}

}  // namespace easytoy
