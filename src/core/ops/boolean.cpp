// The one translation unit that instantiates CGAL's corefinement (it takes minutes and GBs to
// compile): merge (union) and the split used by cut both live here.
#include "core/ops/boolean.h"

#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/boost/graph/Face_filtered_graph.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/Polygon_mesh_processing/intersection.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <memory>
#include <optional>
#include <unordered_map>
#include <unordered_set>

#include "core/mesh/canonical_order.h"
#include "core/mesh/polling_points.h"
#include "core/mesh/validate.h"
#include "core/ops/band.h"
#include "core/ops/corefine_nodes.h"
#include "core/ops/curve_loops.h"
#include "core/util/errors.h"
#include "core/util/parallel.h"

namespace easytoy {
namespace PMP = CGAL::Polygon_mesh_processing;

double mesh_volume(const Mesh& mesh) {
    double v = 0;
    for (FaceId f : mesh.surface().faces()) {
        auto c = mesh.corners(f);
        v += dot(mesh.position(c[0]), cross(mesh.position(c[1]), mesh.position(c[2])));
    }
    return v / 6.0;
}

namespace {
const char* kOrigin = "f:_origin";

// Carries a per-face origin tag (which input a face comes from) through the corefinement: faces
// split into sub-faces and faces copied into an output keep their tag.
struct OriginVisitor : PMP::Corefinement::Default_visitor<SurfaceMesh> {
    int current = 0;
    static FaceProperty<int> tags(SurfaceMesh& tm) { return tm.add_property_map<FaceId, int>(kOrigin, 0).first; }
    void before_subface_creations(FaceId f_old, SurfaceMesh& tm) { current = tags(tm)[f_old]; }
    void after_subface_created(FaceId f_new, SurfaceMesh& tm) { tags(tm)[f_new] = current; }
    void after_face_copy(FaceId f_old, const SurfaceMesh& tm_src, FaceId f_new, SurfaceMesh& tm_tgt) {
        auto [src, found] = tm_src.property_map<FaceId, int>(kOrigin);
        tags(tm_tgt)[f_new] = found ? src[f_old] : 0;
    }
};

// Polls a progress callback from the corefinement's step hooks, so that merging or cutting a
// large object can be cancelled mid-way (the corefinement of two 250k-face parts takes seconds).
// OperationCancelled unwinds out of CGAL, which only worked on copies of the inputs. The hooks
// are const in CGAL's visitor concept, hence the mutable counters.
template <typename Base>
struct ProgressVisitor : Base {
    const Progress* progress = nullptr;
    double from = 0, to = 1;  //!< the share of the caller's progress the corefinement stands for
    mutable std::size_t steps = 0, total = 1;
    mutable double at = 0;  //!< fraction of the corefinement done, 0..1

    void poll(double f) const {
        at = std::clamp(f, at, 1.0);
        if (progress && *progress && !(*progress)(from + (to - from) * at)) throw OperationCancelled();
    }
    // Every 256th step: a step is one face or edge, a few microseconds.
    void step(double lo, double hi) const {
        if ((++steps & 255) == 0) poll(lo + (hi - lo) * static_cast<double>(steps) / static_cast<double>(total));
    }
    void start(std::size_t n, double f) const {
        steps = 0;
        total = std::max<std::size_t>(n, 1);
        poll(f);
    }
    void start_filtering_intersections() const { poll(0); }
    void progress_filtering_intersections(double d) const { poll(0.4 * d); }
    void start_handling_edge_face_intersections(std::size_t n) const { start(n, 0.4); }
    void edge_face_intersections_step() const { step(0.4, 0.55); }
    //! Pairs of coplanar faces the corefinement found (union_of_near_faces leaves those to the whole one).
    mutable std::size_t coplanar_pairs = 0;
    void start_handling_intersection_of_coplanar_faces(std::size_t n) const {
        coplanar_pairs = n;
        start(n, 0.55);
    }
    void intersection_of_coplanar_faces_step() const { step(0.55, 0.6); }
    void start_triangulating_faces(std::size_t n) const { start(n, 0.6); }
    void triangulating_faces_step() const { step(0.6, 0.85); }
    //! Faces the output will roughly have (both inputs'), to scale the output phase's progress.
    std::size_t output_faces = 1;
    void start_building_output() const { start(output_faces, 0.85); }
    // The output is built face by face (every face of the result copied or moved): polled too,
    // or a 500k-face merge went seconds without a poll.
    void before_face_copy(FaceId f, const SurfaceMesh& src, SurfaceMesh& tgt) {
        Base::before_face_copy(f, src, tgt);
        step(0.85, 0.99);
    }
    void end_building_output() const { poll(1.0); }
};

// Records the corefinement's crossings for CorefineNodes (corefine_nodes.h: positions that do not
// depend on the order CGAL found them in). CGAL may copy the visitor, so the record is shared.
template <typename Base>
struct NodesVisitor : ProgressVisitor<Base> {
    std::shared_ptr<CorefineNodes> nodes = std::make_shared<CorefineNodes>();

    // `type` is the simplex of tm2 that edge h_1 of tm1 crosses (h_2 on it); a crossing at an end
    // of h_1 (coplanar) or at a vertex of tm2 is an input vertex, exact already.
    void intersection_point_detected(std::size_t node, int type, HalfedgeId h_1, HalfedgeId h_2, const SurfaceMesh& tm1,
                                     const SurfaceMesh& tm2, bool target_coplanar, bool source_coplanar) {
        Base::intersection_point_detected(node, type, h_1, h_2, tm1, tm2, target_coplanar, source_coplanar);
        if (target_coplanar || source_coplanar) return nodes->set_point(node, std::nullopt);
        const auto at = [](const SurfaceMesh& tm, VertexId v) { return to_vec3(tm.point(v)); };
        const Vec3 p = at(tm1, tm1.source(h_1)), q = at(tm1, tm1.target(h_1));
        if (type == PMP::Corefinement::ON_FACE)
            nodes->set_point(node, canonical_edge_face_point(p, q, at(tm2, tm2.source(h_2)), at(tm2, tm2.target(h_2)),
                                                              at(tm2, tm2.target(tm2.next(h_2)))));
        else if (type == PMP::Corefinement::ON_EDGE)
            nodes->set_point(node, canonical_edge_edge_point(p, q, at(tm2, tm2.source(h_2)), at(tm2, tm2.target(h_2))));
        else
            nodes->set_point(node, std::nullopt);
    }
    void new_vertex_added(std::size_t node, VertexId v, const SurfaceMesh& tm) {
        Base::new_vertex_added(node, v, tm);
        nodes->vertex_added(node, to_vec3(tm.point(v)));
    }
};

void poll_progress(const Progress& progress, double f) {
    if (progress && !progress(f)) throw OperationCancelled();
}

std::string fmt(const char* format, double value) {
    char buf[64];
    std::snprintf(buf, sizeof buf, format, value);
    return buf;
}

bool boxes_overlap(const Mesh& a, const Mesh& b) {
    auto [la, ha] = a.bounds();
    auto [lb, hb] = b.bounds();
    for (int i = 0; i < 3; ++i)
        if (ha[i] < lb[i] || hb[i] < la[i]) return false;
    return true;
}

// The vertices on constrained edges (the intersection curve).
std::vector<VertexId> curve_vertices(const Mesh& mesh, const SurfaceMesh::Property_map<EdgeId, bool>& curve,
                                     std::size_t& edges) {
    const SurfaceMesh& sm = mesh.surface();
    std::vector<bool> seen(sm.num_vertices(), false);
    std::vector<VertexId> out;
    edges = 0;
    for (EdgeId e : sm.edges()) {
        if (!curve[e]) continue;
        ++edges;
        for (int k = 0; k < 2; ++k) {
            VertexId v = sm.vertex(e, k);
            if (!seen[v.idx()]) {
                seen[v.idx()] = true;
                out.push_back(v);
            }
        }
    }
    return out;
}

// Faces with a corner within `reach` of the curve (grown from `seeds`, vertices on it): where the
// corefinement (rounding the exact intersection points) or the blend changed the surface.
std::vector<FaceId> faces_near(const Mesh& m, const std::vector<Vec3>& curve, double reach,
                               const std::vector<VertexId>& seeds) {
    return faces_around(m, band_vertices(m, curve, reach, seeds));
}

// No degenerate face and no self-intersection among `near`. Elsewhere the surface is the inputs'
// own; closed and 2-manifold are guaranteed by the corefinement (it says when the union would not
// be a 2-manifold) and by the re-meshing (it keeps the patch border).
bool clean(const Mesh& m, const std::vector<FaceId>& near, std::string& why) {
    const ValidateOptions defaults;
    for (FaceId f : near) {
        auto c = m.corners(f);
        const Vec3 a = m.position(c[0]);
        if (!(0.5 * norm(cross(m.position(c[1]) - a, m.position(c[2]) - a)) > defaults.degenerate_area_mm2)) {
            why = "it would have degenerate faces";
            return false;
        }
    }
    if (PMP::does_self_intersect(near, m.surface())) {
        why = "it crosses itself where the parts meet";
        return false;
    }
    return true;
}

// Blends the band around the intersection curve: re-mesh (the corefinement leaves slivers along
// the curve), then fair. Returns false (mesh untouched) if the faired band is not a clean solid.
// `progress` is polled between the phases (each is O(band) or one pass over the mesh).
bool blend(Mesh& mesh, const std::vector<Vec3>& curve, const std::vector<VertexId>& on_curve, double radius,
           double edge, std::vector<std::string>& notes, const Progress& progress) {
    Mesh work = mesh;
    poll_progress(progress, 0.87);
    edge = std::min(edge, 0.5 * radius);
    std::vector<VertexId> patch;
    const std::vector<FaceId> near = faces_near(work, curve, radius, on_curve);
    poll_progress(progress, 0.88);
    if (!remesh_patch(work, near, edge, 3, &patch)) {
        notes.push_back("the blend was skipped: the band around the intersection could not be re-meshed");
        return false;
    }
    poll_progress(progress, 0.91);
    const std::vector<VertexId> band = band_vertices(work, curve, radius, patch);
    std::vector<Vec3> before;
    for (VertexId v : band) before.push_back(work.position(v));
    if (!fair_vertices(work, band)) {
        notes.push_back("the blend was skipped: fairing the band failed; the union is sharp");
        return false;
    }
    poll_progress(progress, 0.94);
    double moved = 0;
    for (std::size_t i = 0; i < band.size(); ++i) moved = std::max(moved, norm(work.position(band[i]) - before[i]));
    std::string why;
    if (!clean(work, faces_near(work, curve, radius + 2 * moved + 2 * edge, patch), why)) {
        notes.push_back("the blend was skipped: the parts are too thin here for a fillet of " + fmt("%.3g", radius) +
                        " mm; the union is sharp");
        return false;
    }
    poll_progress(progress, 0.97);
    work.compact();
    mesh = std::move(work);
    return true;
}

void check_closed_solid(const Mesh& mesh, const std::string& name) {
    if (mesh.empty()) throw InvalidInput(name + " has no surface");
    ValidateOptions vo;
    vo.check_self_intersections = false;
    const MeshReport r = validate(mesh, vo);
    if (r.border_edges)
        throw TopologyError(name + " is not closed (" + std::to_string(r.boundary_loops) +
                            " holes): only closed solids can be merged or cut — close it first");
    if (!r.manifold) throw TopologyError(name + " is not a 2-manifold: repair it before merging or cutting");
    if (!r.outward) throw TopologyError(name + " is oriented inward: flip it (a negative scale) first");
    if (r.degenerate_faces)
        throw TopologyError(name + " has " + std::to_string(r.degenerate_faces) +
                            " degenerate faces: refine or smooth it first");
}

std::string self_intersecting(const std::string& name) {
    return name + " intersects itself: smooth it or undo the edit that folded it, then try again";
}

// The merge's input checks and the inputs' volumes. Without check_whole_inputs, the two parts are
// checked at once on two cores (parallel.h); an error in the first part is reported before one
// in the second, as when they run one after the other. The whole-input check polls the progress
// callback, which must stay on the calling thread: it runs there, one part after the other.
void check_inputs(const Mesh& a, const Mesh& b, const MergeOptions& options, MergeResult& result) {
    const std::array<const Mesh*, 2> parts{&a, &b};
    if (options.check_whole_inputs) {
        for (std::size_t i = 0; i < 2; ++i) check_solid(*parts[i], options.names[i]);
        result.volume_a = mesh_volume(a);
        result.volume_b = mesh_volume(b);
        return;
    }
    std::array<std::exception_ptr, 2> error;
    std::array<double, 2> volume{};
    parallel_ranges(2, 1, [&](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i) try {
                check_closed_solid(*parts[i], options.names[i]);
                volume[i] = mesh_volume(*parts[i]);
            } catch (...) {
                error[i] = std::current_exception();
            }
    });
    for (const std::exception_ptr& e : error)
        if (e) std::rethrow_exception(e);
    result.volume_a = volume[0];
    result.volume_b = volume[1];
}

// ---- The union from the faces near the other part (issue 25) ----
// CGAL's corefinement looks for crossings among all faces and edges of both parts and builds its
// output over all of them: 390 of the 620 ms of merging two 130k-triangle parts, though only 3k
// faces of each can meet the other. So only the faces that can meet the other part (the near
// faces) are copied and corefined. Each piece of those (faces joined across edges off the
// intersection curve) lies on one side of the other part: it is kept when outside, by an exact
// ray parity. A far face does not meet the other part, so its far region (far faces joined
// across far edges) lies on one side too, the side of the pieces it joins across its seam. (CGAL
// 5.5's union of the two open near surfaces would do the classifying, but refuses: its
// consistency check for open surfaces reads the first mesh's bits for the second's patches.)
// Wherever this might not hold, the caller falls back on the whole corefinement: faces coplanar
// with the other part, a point where the parts only touch, a piece with no clear side, a far
// region with no seam or seams of both fates, a result that is not a closed 2-manifold.

// A uniform grid over the overlap of two boxes (about a million cells, each side at most 2000).
struct NearGrid {
    std::array<double, 3> lo{};
    std::array<int, 3> n{};
    double cell = 1;
    std::vector<char> marked;

    NearGrid(const CGAL::Bbox_3& p, const CGAL::Bbox_3& q) {
        std::array<double, 3> hi{};
        double volume = 1, longest = 0;
        for (int i = 0; i < 3; ++i) {
            lo[i] = std::max(p.min(i), q.min(i));
            hi[i] = std::min(p.max(i), q.max(i));
            volume *= std::max(hi[i] - lo[i], 0.0);
            longest = std::max(longest, hi[i] - lo[i]);
        }
        cell = std::max({std::cbrt(volume / 1e6), longest / 2000, 1e-9});
        for (int i = 0; i < 3; ++i) n[i] = static_cast<int>((hi[i] - lo[i]) / cell) + 1;
        marked.assign(static_cast<std::size_t>(n[0]) * n[1] * n[2], 0);
    }
    // The cells a box covers, clamped to the grid; false when it misses the grid.
    bool cells(const CGAL::Bbox_3& box, std::array<int, 3>& from, std::array<int, 3>& to) const {
        for (int i = 0; i < 3; ++i) {
            from[i] = static_cast<int>(std::floor((box.min(i) - lo[i]) / cell));
            to[i] = static_cast<int>(std::floor((box.max(i) - lo[i]) / cell));
            if (to[i] < 0 || from[i] >= n[i]) return false;
            from[i] = std::max(from[i], 0);
            to[i] = std::min(to[i], n[i] - 1);
        }
        return true;
    }
    // Marks the box's cells (mark) or says whether one of them is marked.
    bool visit(const CGAL::Bbox_3& box, bool mark) {
        std::array<int, 3> from{}, to{};
        if (!cells(box, from, to)) return false;
        for (int x = from[0]; x <= to[0]; ++x)
            for (int y = from[1]; y <= to[1]; ++y)
                for (int z = from[2]; z <= to[2]; ++z) {
                    char& c = marked[(static_cast<std::size_t>(x) * n[1] + y) * n[2] + z];
                    if (mark) c = 1;
                    else if (c) return true;
                }
        return false;
    }
};

CGAL::Bbox_3 face_box(const SurfaceMesh& m, FaceId f) {
    const HalfedgeId h = m.halfedge(f);
    return m.point(m.source(h)).bbox() + m.point(m.target(h)).bbox() + m.point(m.target(m.next(h))).bbox();
}

CGAL::Bbox_3 mesh_box(const SurfaceMesh& m) {
    CGAL::Bbox_3 box;
    for (VertexId v : m.vertices()) box += m.point(v).bbox();
    return box;
}

// The faces of `m` whose box shares a cell with the box of a face of `other`: among them every
// face that meets `other` (two overlapping boxes share the cell of a common point). O(n).
std::vector<FaceId> faces_near_other(const SurfaceMesh& m, const SurfaceMesh& other) {
    NearGrid grid(mesh_box(m), mesh_box(other));
    for (FaceId f : other.faces()) grid.visit(face_box(other, f), true);
    std::vector<FaceId> near;
    for (FaceId f : m.faces())
        if (grid.visit(face_box(m, f), false)) near.push_back(f);
    return near;
}

// Whether point p is inside the closed surface `solid`, by the parity of the crossings of a
// segment from p to a point outside the solid's box, with exact predicates; nullopt when p is on
// the surface or every segment tried meets an edge or a vertex. O(n) (about 5 ms for 137k faces).
std::optional<bool> inside_solid(const SurfaceMesh& solid, const CGAL::Bbox_3& box, const Point3& p) {
    const double reach = 2 * std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                                       CGAL::square(box.zmax() - box.zmin())) + 1;
    // Along +x first: a triangle whose y or z range misses p's, or that ends before p's x, is
    // passed by without a predicate. Then two slanted directions, should that ray meet an edge.
    static constexpr std::array<std::array<double, 3>, 3> kDirections{
        {{1, 0, 0}, {0.8506508, 0.4472136, 0.2763932}, {-0.3090170, 0.8090170, -0.5}}};
    for (const auto& d : kDirections) {
        const bool along_x = d[1] == 0 && d[2] == 0;
        const Point3 q(p.x() + reach * d[0], p.y() + reach * d[1], p.z() + reach * d[2]);
        bool odd = false, degenerate = false;
        for (FaceId f : solid.faces()) {
            const HalfedgeId h = solid.halfedge(f);
            const Point3 &a = solid.point(solid.source(h)), &b = solid.point(solid.target(h)),
                         &c = solid.point(solid.target(solid.next(h)));
            if (along_x && (std::max({a.y(), b.y(), c.y()}) < p.y() || std::min({a.y(), b.y(), c.y()}) > p.y() ||
                            std::max({a.z(), b.z(), c.z()}) < p.z() || std::min({a.z(), b.z(), c.z()}) > p.z() ||
                            std::max({a.x(), b.x(), c.x()}) < p.x()))
                continue;
            const CGAL::Orientation op = CGAL::orientation(a, b, c, p), oq = CGAL::orientation(a, b, c, q);
            if (op == oq && op != CGAL::COPLANAR) continue;  // both ends on one side of the plane
            const CGAL::Orientation s1 = CGAL::orientation(p, q, a, b), s2 = CGAL::orientation(p, q, b, c),
                                    s3 = CGAL::orientation(p, q, c, a);
            if ((s1 == CGAL::POSITIVE || s2 == CGAL::POSITIVE || s3 == CGAL::POSITIVE) &&
                (s1 == CGAL::NEGATIVE || s2 == CGAL::NEGATIVE || s3 == CGAL::NEGATIVE))
                continue;  // the segment's line passes beside the triangle
            if (op == CGAL::COPLANAR) return std::nullopt;  // p on the triangle
            if (s1 == CGAL::COPLANAR || s2 == CGAL::COPLANAR || s3 == CGAL::COPLANAR || oq == CGAL::COPLANAR) {
                degenerate = true;  // through an edge or a vertex: another direction
                break;
            }
            odd = !odd;
        }
        if (!degenerate) return odd;
    }
    return std::nullopt;
}

// Per vertex of `m`: 1 on an edge of the curve.
std::vector<char> curve_vertex_flags(const SurfaceMesh& m, const SurfaceMesh::Property_map<EdgeId, bool>& curve) {
    std::vector<char> on_curve(m.num_vertices(), 0);
    for (EdgeId e : m.edges())
        if (curve[e]) on_curve[m.vertex(e, 0).idx()] = on_curve[m.vertex(e, 1).idx()] = 1;
    return on_curve;
}

// Per piece of the corefined near faces `m` (faces joined across edges off the curve): whether
// the union keeps it (it lies outside `other`). `piece` receives each face's piece. nullopt when
// a piece has no vertex off the other surface whose side is clear.
std::optional<std::vector<char>> kept_pieces(const SurfaceMesh& m, const SurfaceMesh::Property_map<EdgeId, bool>& curve,
                                             FaceProperty<std::size_t>& piece, const SurfaceMesh& other,
                                             const CGAL::Bbox_3& other_box) {
    const std::size_t pieces = PMP::connected_components(m, piece, CGAL::parameters::edge_is_constrained_map(curve));
    // The curve's vertices are rounded crossings, off the other surface by a rounding: not asked.
    const std::vector<char> on_curve = curve_vertex_flags(m, curve);
    std::vector<char> kept(pieces, 2);  // 2: not decided yet
    std::vector<int> tries(pieces, 0);
    std::size_t left = pieces;
    for (FaceId f : m.faces()) {
        const std::size_t k = piece[f];
        const VertexId v = m.target(m.halfedge(f));
        if (kept[k] != 2 || tries[k] >= 4 || on_curve[v.idx()]) continue;
        ++tries[k];
        if (const std::optional<bool> in = inside_solid(other, other_box, m.point(v))) {
            kept[k] = !*in;
            if (--left == 0) break;
        }
    }
    if (left) return std::nullopt;
    return kept;
}

using PointKey = std::array<double, 3>;
struct PointKeyHash {
    std::size_t operator()(const PointKey& p) const {
        std::size_t h = 0;
        for (double d : p) h = h * 1000003u ^ std::hash<double>()(d);
        return h;
    }
};
struct SegmentKeyHash {
    std::size_t operator()(const std::pair<PointKey, PointKey>& s) const {
        return PointKeyHash()(s.first) * 31u ^ PointKeyHash()(s.second);
    }
};
PointKey key(const Point3& p) { return {p.x(), p.y(), p.z()}; }

// The far faces of `m` (those not in `near`) that the union keeps: a far region (far faces joined
// across far edges) goes with the near pieces it joins across its seam edges, `seam_kept(source,
// target)` saying for each (1 kept, 2 dropped). nullopt when a region has no seam edge or joins
// pieces of both fates.
template <class SeamKept>
std::optional<std::vector<FaceId>> kept_far_faces(const SurfaceMesh& m, const std::vector<FaceId>& near,
                                                  const SeamKept& seam_kept) {
    std::vector<char> is_near(m.num_faces(), 0);
    for (FaceId f : near) is_near[f.idx()] = 1;
    std::vector<std::uint32_t> region(m.num_faces(), UINT32_MAX);
    std::vector<char> fate;  // per region: 1 kept, 2 dropped, 3 both (or unknown)
    std::vector<FaceId> stack;
    for (FaceId start : m.faces()) {
        if (is_near[start.idx()] || region[start.idx()] != UINT32_MAX) continue;
        const auto r = static_cast<std::uint32_t>(fate.size());
        fate.push_back(0);
        region[start.idx()] = r;
        stack.push_back(start);
        while (!stack.empty()) {
            const FaceId f = stack.back();
            stack.pop_back();
            for (HalfedgeId h : m.halfedges_around_face(m.halfedge(f))) {
                const FaceId g = m.face(m.opposite(h));
                if (is_near[g.idx()]) {
                    fate[r] |= seam_kept(m.point(m.source(h)), m.point(m.target(h)));
                } else if (region[g.idx()] == UINT32_MAX) {
                    region[g.idx()] = r;
                    stack.push_back(g);
                }
            }
        }
    }
    for (char c : fate)
        if (c != 1 && c != 2) return std::nullopt;
    std::vector<FaceId> kept;
    for (FaceId f : m.faces())
        if (!is_near[f.idx()] && fate[region[f.idx()]] == 1) kept.push_back(f);
    return kept;
}

// The union of a and b with its intersection curve marked ("e:_curve"), from the faces near the
// other part only (see above); nullopt when the whole corefinement must decide. `visitor`
// records the crossings (corefine_nodes.h) and polls the progress. O(n) besides the corefinement
// of the near faces; both parts' near faces are found at once on two cores.
template <class Visitor>
std::optional<Mesh> union_of_near_faces(const Mesh& a, const Mesh& b, Visitor& visitor) {
    const std::array<const SurfaceMesh*, 2> part{&a.surface(), &b.surface()};
    std::array<std::vector<FaceId>, 2> near;
    parallel_ranges(2, 1, [&](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i) near[i] = faces_near_other(*part[i], *part[1 - i]);
    });
    // Between the phases below (each O(n), ~0.1 s at 500k faces) a Cancel is answered too.
    const auto poll = [&visitor] {
        if (visitor.progress) poll_progress(*visitor.progress, visitor.to);
    };
    poll();
    for (std::size_t i = 0; i < 2; ++i)
        if (near[i].empty() || 2 * near[i].size() > part[i]->number_of_faces()) return std::nullopt;
    std::array<SurfaceMesh, 2> piece;
    std::array<std::vector<VertexId>, 2> to_piece;  // a part's vertex -> its copy (null: far)
    for (std::size_t i = 0; i < 2; ++i) {
        to_piece[i].assign(part[i]->num_vertices(), VertexId());
        CGAL::copy_face_graph(CGAL::Face_filtered_graph<SurfaceMesh>(*part[i], near[i]), piece[i],
                              CGAL::parameters::vertex_to_vertex_map(CGAL::make_property_map(to_piece[i])));
    }
    auto curve = piece[0].add_property_map<EdgeId, bool>("e:_curve", false).first;
    auto curve_b = piece[1].add_property_map<EdgeId, bool>("e:_curve", false).first;
    const std::array<std::size_t, 2> copied{piece[0].num_vertices(), piece[1].num_vertices()};
    try {
        PMP::corefine(piece[0], piece[1],
                      CGAL::parameters::throw_on_self_intersection(true).visitor(visitor).edge_is_constrained_map(curve),
                      CGAL::parameters::edge_is_constrained_map(curve_b));
    } catch (const PMP::Corefinement::Self_intersection_exception&) {
        return std::nullopt;  // the whole corefinement says which part
    }
    if (visitor.coplanar_pairs > 0) return std::nullopt;
    // Every vertex the corefinement added (a fresh copy's are appended) must be on the curve: one
    // off it is a point where the parts only touch, which the whole corefinement judges.
    for (std::size_t i = 0; i < 2; ++i) {
        const std::vector<char> on_curve = curve_vertex_flags(piece[i], i == 0 ? curve : curve_b);
        for (std::size_t v = copied[i]; v < piece[i].num_vertices(); ++v)
            if (!on_curve[v]) return std::nullopt;
    }
    // Each piece kept when outside the other part; each far region goes with its seam's pieces.
    const std::array<CGAL::Bbox_3, 2> box{mesh_box(*part[0]), mesh_box(*part[1])};
    std::array<std::vector<char>, 2> kept;
    std::array<FaceProperty<std::size_t>, 2> piece_of;
    std::array<std::vector<FaceId>, 2> far;
    const std::array<const SurfaceMesh::Property_map<EdgeId, bool>*, 2> curves{&curve, &curve_b};
    for (std::size_t i = 0; i < 2; ++i) {
        piece_of[i] = piece[i].add_property_map<FaceId, std::size_t>("f:_piece", 0).first;
        auto k = kept_pieces(piece[i], *curves[i], piece_of[i], *part[1 - i], box[1 - i]);
        if (!k) return std::nullopt;
        kept[i] = std::move(*k);
        poll();
    }
    for (std::size_t i = 0; i < 2; ++i) {
        // The seam: the near faces' border halfedges (a far face's edge seen from the far side).
        std::unordered_map<std::pair<PointKey, PointKey>, char, SegmentKeyHash> seam;
        const SurfaceMesh& m = piece[i];
        for (HalfedgeId h : m.halfedges())
            if (m.is_border(h))
                seam.emplace(std::make_pair(key(m.point(m.source(h))), key(m.point(m.target(h)))),
                             kept[i][piece_of[i][m.face(m.opposite(h))]] ? 1 : 2);
        auto kept_far = kept_far_faces(*part[i], near[i], [&](const Point3& s, const Point3& t) -> char {
            const auto it = seam.find({key(s), key(t)});
            return it == seam.end() ? 3 : it->second;
        });
        if (!kept_far) return std::nullopt;
        far[i] = std::move(*kept_far);
        poll();
    }
    // The crossings at their recomputed points (corefine_nodes.h), in both pieces alike.
    for (SurfaceMesh& m : piece) {
        Mesh moved;
        moved.surface() = std::move(m);
        visitor.nodes->snap(moved);
        m = std::move(moved.surface());
    }
    // One soup: the pieces kept and the far faces kept. A far face's vertex on the seam is its
    // copy's; a crossing is one vertex of both pieces (the same point in both).
    TriangleSoup soup;
    soup.vertices.reserve(a.num_vertices() + b.num_vertices());
    std::array<std::vector<std::uint32_t>, 2> piece_index, part_index;
    std::array<std::vector<char>, 2> crossing;
    std::unordered_map<PointKey, std::uint32_t, PointKeyHash> crossing_index;
    const auto add = [&](const Point3& p) {
        soup.vertices.push_back(to_vec3(p));
        return static_cast<std::uint32_t>(soup.vertices.size() - 1);
    };
    const auto piece_vertex = [&](std::size_t i, VertexId w) {
        std::uint32_t& slot = piece_index[i][w.idx()];
        if (slot == UINT32_MAX) {
            const Point3& p = piece[i].point(w);
            if (crossing[i][w.idx()]) {
                const auto [it, added] = crossing_index.emplace(key(p), 0);
                if (added) it->second = add(p);
                slot = it->second;
            } else {
                slot = add(p);
            }
        }
        return slot;
    };
    for (std::size_t i = 0; i < 2; ++i) {
        piece_index[i].assign(piece[i].num_vertices(), UINT32_MAX);
        part_index[i].assign(part[i]->num_vertices(), UINT32_MAX);
        crossing[i] = curve_vertex_flags(piece[i], *curves[i]);
        const SurfaceMesh& m = piece[i];
        for (FaceId f : m.faces()) {
            if (!kept[i][piece_of[i][f]]) continue;
            const HalfedgeId h = m.halfedge(f);
            soup.triangles.push_back({piece_vertex(i, m.source(h)), piece_vertex(i, m.target(h)),
                                      piece_vertex(i, m.target(m.next(h)))});
        }
        const SurfaceMesh& whole = *part[i];
        const auto part_vertex = [&](VertexId v) {
            if (const VertexId w = to_piece[i][v.idx()]; w != VertexId()) return piece_vertex(i, w);
            std::uint32_t& slot = part_index[i][v.idx()];
            if (slot == UINT32_MAX) slot = add(whole.point(v));
            return slot;
        };
        for (FaceId f : far[i]) {
            const HalfedgeId h = whole.halfedge(f);
            soup.triangles.push_back({part_vertex(whole.source(h)), part_vertex(whole.target(h)),
                                      part_vertex(whole.target(whole.next(h)))});
        }
    }
    // Renumbered as canonical_order would (merge then skips it), or nullopt if not a closed
    // 2-manifold (the parts only touch somewhere, say).
    poll();
    std::vector<std::uint32_t> new_index;
    std::optional<Mesh> out = canonical_mesh(soup, &new_index);
    if (!out) return std::nullopt;
    SurfaceMesh& sm = out->surface();
    auto marked = sm.add_property_map<EdgeId, bool>("e:_curve", false).first;
    const SurfaceMesh& cut = piece[0];
    for (EdgeId e : cut.edges()) {
        if (!curve[e]) continue;
        const std::uint32_t u = piece_index[0][cut.vertex(e, 0).idx()], v = piece_index[0][cut.vertex(e, 1).idx()];
        if (u == UINT32_MAX || v == UINT32_MAX) return std::nullopt;
        const HalfedgeId h = sm.halfedge(VertexId(new_index[u]), VertexId(new_index[v]));
        if (h == SurfaceMesh::null_halfedge()) return std::nullopt;
        marked[sm.edge(h)] = true;
    }
    return out;
}

}  // namespace

void check_solid(const Mesh& mesh, const std::string& name, const CheckSolidOptions& options) {
    check_closed_solid(mesh, name);
    const PollingPointMap points(mesh.surface(), &options.progress);
    if (PMP::does_self_intersect(mesh.surface(), CGAL::parameters::vertex_point_map(points)))
        throw TopologyError(self_intersecting(name));
}

MergeResult merge(const Mesh& a, const Mesh& b, const MergeOptions& options) {
    if (options.blend_radius_mm < 0 || !std::isfinite(options.blend_radius_mm))
        throw InvalidInput("the blend radius must be a non-negative number of mm");
    const std::string& na = options.names[0];
    const std::string& nb = options.names[1];
    poll_progress(options.progress, 0);
    MergeResult result;
    check_inputs(a, b, options, result);
    const std::string apart = "Wrong placement: " + na + " and " + nb + " do not meet — move one so they overlap";
    if (!boxes_overlap(a, b)) throw TopologyError(apart);

    poll_progress(options.progress, 0.1);
    using Visitor = NodesVisitor<PMP::Corefinement::Default_visitor<SurfaceMesh>>;
    const auto make_visitor = [&](double from, double to) {
        Visitor v;
        v.progress = &options.progress;
        v.output_faces = a.num_faces() + b.num_faces();
        v.from = from;
        v.to = to;
        return v;
    };
    // The near faces' union first (0.15-0.2 of the progress); when it cannot decide, the whole
    // corefinement (up to 0.75), so the fractions reported only grow.
    Visitor visitor = make_visitor(0.15, 0.2);
    std::optional<Mesh> near = options.whole_corefinement ? std::nullopt : union_of_near_faces(a, b, visitor);
    SurfaceMesh ca;
    bool manifold = true;
    if (!near) {
        // Everything else: CGAL's corefinement of the whole parts, with a fresh record of crossings.
        visitor = make_visitor(0.2, 0.75);
        ca = a.surface();
        SurfaceMesh cb = b.surface();
        // A part from an earlier merge that kept its curve marks would have them found again.
        if (auto [old, found] = ca.property_map<EdgeId, bool>("e:_curve"); found) ca.remove_property_map(old);
        auto curve = ca.add_property_map<EdgeId, bool>("e:_curve", false).first;
        try {
            // The corefinement checks the faces near the intersection for self-intersections itself.
            manifold = PMP::corefine_and_compute_union(ca, cb, ca,
                                                       CGAL::parameters::throw_on_self_intersection(true).visitor(visitor),
                                                       CGAL::parameters::default_values(),
                                                       CGAL::parameters::edge_is_constrained_map(curve));
        } catch (const PMP::Corefinement::Self_intersection_exception&) {
            const bool a_bad = PMP::does_self_intersect(a.surface());
            throw TopologyError("Wrong placement: " + self_intersecting(a_bad ? na : nb));
        }
    }
    const std::string touch = "Wrong placement: " + na + " and " + nb + " only touch — move one so they overlap";
    if (!manifold) throw TopologyError(touch);
    poll_progress(options.progress, 0.77);
    Mesh& u = result.mesh;
    if (near) {
        u = std::move(*near);  // snapped and in canonical order already
    } else {
        u.surface() = std::move(ca);
        visitor.nodes->snap(u);
    }
    auto ucurve = u.surface().property_map<EdgeId, bool>("e:_curve").first;
    std::vector<VertexId> on_curve = curve_vertices(u, ucurve, result.curve_edges);
    std::vector<std::vector<std::uint32_t>> loops = curve_loops(u.surface(), ucurve);
    // The corefinement numbers the union's elements in an order that depends on memory addresses
    // (canonical_order.h): renumbered, the blend below walks the same mesh in every run.
    if (!near) {
        const Renumbering renumber = canonical_order(u);
        for (VertexId& v : on_curve) v = VertexId(renumber.vertex[v.idx()]);
        for (std::vector<std::uint32_t>& loop : loops)
            for (std::uint32_t& v : loop) v = renumber.vertex[v];
        canonical_loops(loops);
    }
    for (const std::vector<std::uint32_t>& loop : loops) {
        std::vector<Vec3>& c = result.curves.emplace_back();
        for (std::uint32_t v : loop) c.push_back(u.position(VertexId(v)));
    }
    std::sort(on_curve.begin(), on_curve.end());
    poll_progress(options.progress, 0.79);
    std::vector<Vec3> points;
    for (VertexId v : on_curve) points.push_back(u.position(v));
    result.volume_union = mesh_volume(u);
    result.volume_overlap = result.volume_a + result.volume_b - result.volume_union;
    const double smaller = std::min(result.volume_a, result.volume_b);
    if (result.curve_edges == 0) {
        // The surfaces do not cross: apart, touching at points, one wholly inside the other, or
        // the same solid twice.
        if (std::abs(result.volume_a - result.volume_b) <= 1e-9 * smaller &&
            std::abs(result.volume_overlap - smaller) <= 1e-9 * smaller)
            throw TopologyError("Wrong placement: " + na + " and " + nb +
                                " are the same shape in the same place — move one so they overlap only partly");
        if (result.volume_overlap > 0.5 * smaller)
            throw TopologyError("Wrong placement: " + (result.volume_a < result.volume_b ? na : nb) +
                                " lies entirely inside " + (result.volume_a < result.volume_b ? nb : na) +
                                " — move it so its surface crosses the other's");
        throw TopologyError(PMP::do_intersect(a.surface(), b.surface()) ? touch : apart);
    }
    if (result.volume_overlap < options.min_overlap_fraction * smaller) throw TopologyError(touch);
    // The parts' own resolution (the edges at the curve are cut short by the corefinement).
    const double edge = std::min(mean_edge_length(a), mean_edge_length(b));
    std::string why;
    poll_progress(options.progress, 0.81);
    // Slivers of zero area along the curve are rounding artefacts where the curve passes (almost)
    // through input vertices, e.g. two equal fine spheres placed symmetrically: the blend re-meshes
    // that band, and checks the band it made, so only an unblended union must be clean as it is.
    const bool raw_clean = clean(u, faces_near(u, points, 2 * edge, on_curve), why);
    poll_progress(options.progress, 0.85);
    if (options.blend) {
        const double radius = options.blend_radius_mm > 0 ? options.blend_radius_mm : 3.0 * edge;
        result.blended = blend(u, points, on_curve, radius, edge, result.notes, options.progress);
        if (result.blended) result.blend_radius_mm = radius;
    }
    if (!raw_clean && !result.blended)
        throw TopologyError("Wrong placement: " + na + " and " + nb +
                            " meet tangentially, so their union has no clean surface (" + why +
                            ") — move one so they cross clearly");
    // The marks are this merge's (result.curves has them); a later merge of the union makes its own.
    if (auto [marks, found] = u.surface().property_map<EdgeId, bool>("e:_curve"); found) u.surface().remove_property_map(marks);
    return result;
}

Mesh intersect(const Mesh& a, const Mesh& b) {
    SurfaceMesh ca = a.surface(), cb = b.surface();
    Mesh out;
    bool manifold = false;
    NodesVisitor<PMP::Corefinement::Default_visitor<SurfaceMesh>> visitor;
    try {
        manifold = PMP::corefine_and_compute_intersection(ca, cb, out.surface(),
                                                          CGAL::parameters::throw_on_self_intersection(true).visitor(visitor));
    } catch (const PMP::Corefinement::Self_intersection_exception&) {
        throw TopologyError("a solid intersects itself where they meet");
    }
    if (!manifold) throw TopologyError("the intersection is not a 2-manifold: the solids only touch");
    out.compact();
    visitor.nodes->snap(out);
    return out;
}

SolidSplit split_by_solid(const Mesh& solid, const Mesh& cutter, const SplitOptions& options) {
    SurfaceMesh cs = solid.surface(), cc = cutter.surface();
    OriginVisitor::tags(cs);
    auto cutter_tags = OriginVisitor::tags(cc);
    for (FaceId f : cc.faces()) cutter_tags[f] = 1;
    SurfaceMesh inside, outside;
    OriginVisitor::tags(inside);
    OriginVisitor::tags(outside);
    std::array<boost::optional<SurfaceMesh*>, 4> out;
    out[PMP::Corefinement::INTERSECTION] = &inside;
    out[PMP::Corefinement::TM1_MINUS_TM2] = &outside;
    std::array<bool, 4> ok{};
    NodesVisitor<OriginVisitor> visitor;
    visitor.progress = &options.progress;
    visitor.output_faces = solid.num_faces() + cutter.num_faces();
    try {
        ok = PMP::corefine_and_compute_boolean_operations(
            cs, cc, out, CGAL::parameters::throw_on_self_intersection(true).visitor(visitor),
            CGAL::parameters::default_values(),
            std::make_tuple(CGAL::parameters::default_values(), CGAL::parameters::default_values(),
                            CGAL::parameters::default_values(), CGAL::parameters::default_values()));
    } catch (const PMP::Corefinement::Self_intersection_exception&) {
        throw TopologyError("the object intersects itself where the cut crosses it — smooth it first");
    }
    if (!ok[PMP::Corefinement::INTERSECTION] || !ok[PMP::Corefinement::TM1_MINUS_TM2])
        throw TopologyError("the cut only grazes the object, so a side would not be a clean solid — draw the stroke "
                            "clearly across it");
    SolidSplit split;
    // Each side renumbered (canonical_order.h: the corefinement's order depends on addresses),
    // its cap faces (those that came from the cutter) marked "f:cap".
    // The crossings at their recomputed points (corefine_nodes.h).
    auto finish = [&visitor](SurfaceMesh& sm, Mesh& into) {
        sm.collect_garbage();
        auto tags = sm.property_map<FaceId, int>(kOrigin).first;
        std::vector<std::uint32_t> caps;
        for (FaceId f : sm.faces())
            if (tags[f] == 1) caps.push_back(static_cast<std::uint32_t>(f.idx()));
        into.surface() = std::move(sm);
        visitor.nodes->snap(into);
        const Renumbering renumber = canonical_order(into);
        auto cap = into.surface().add_property_map<FaceId, bool>("f:cap", false).first;
        for (std::uint32_t f : caps) cap[FaceId(renumber.face[f])] = true;
    };
    finish(inside, split.inside);
    finish(outside, split.outside);
    return split;
}

}  // namespace easytoy
