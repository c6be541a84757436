// The one translation unit that instantiates CGAL's corefinement (it takes minutes and GBs to
// compile): merge (union) and the split used by cut both live here.
#include "core/ops/boolean.h"

#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Polygon_mesh_processing/intersection.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>

#include "core/mesh/canonical_order.h"
#include "core/mesh/polling_points.h"
#include "core/mesh/validate.h"
#include "core/ops/band.h"
#include "core/ops/corefine_nodes.h"
#include "core/util/errors.h"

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
    void start_handling_intersection_of_coplanar_faces(std::size_t n) const { start(n, 0.55); }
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
    if (options.check_whole_inputs) {
        check_solid(a, na);
        check_solid(b, nb);
    } else {
        check_closed_solid(a, na);
        check_closed_solid(b, nb);
    }
    MergeResult result;
    result.volume_a = mesh_volume(a);
    result.volume_b = mesh_volume(b);
    const std::string apart = "Wrong placement: " + na + " and " + nb + " do not meet — move one so they overlap";
    if (!boxes_overlap(a, b)) throw TopologyError(apart);

    poll_progress(options.progress, 0.1);
    SurfaceMesh ca = a.surface(), cb = b.surface();
    auto curve = ca.add_property_map<EdgeId, bool>("e:_curve", false).first;
    bool manifold = false;
    NodesVisitor<PMP::Corefinement::Default_visitor<SurfaceMesh>> visitor;
    visitor.progress = &options.progress;
    visitor.output_faces = a.num_faces() + b.num_faces();
    visitor.from = 0.15;
    visitor.to = 0.75;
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
    const std::string touch = "Wrong placement: " + na + " and " + nb + " only touch — move one so they overlap";
    if (!manifold) throw TopologyError(touch);
    poll_progress(options.progress, 0.75);
    ca.collect_garbage();
    poll_progress(options.progress, 0.77);
    Mesh& u = result.mesh;
    u.surface() = std::move(ca);
    visitor.nodes->snap(u);
    auto ucurve = u.surface().property_map<EdgeId, bool>("e:_curve").first;
    std::vector<VertexId> on_curve = curve_vertices(u, ucurve, result.curve_edges);
    // The corefinement numbers the union's elements in an order that depends on memory addresses
    // (canonical_order.h): renumbered, the blend below walks the same mesh in every run.
    const Renumbering renumber = canonical_order(u);
    for (VertexId& v : on_curve) v = VertexId(renumber.vertex[v.idx()]);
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
    }
    if (!raw_clean && !result.blended)
        throw TopologyError("Wrong placement: " + na + " and " + nb +
                            " meet tangentially, so their union has no clean surface (" + why +
                            ") — move one so they cross clearly");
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
