#include "core/ops/symmetrize.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "core/mesh/validate.h"
#include "core/ops/band.h"
#include "core/util/errors.h"

namespace easytoy {

namespace {

// An orthonormal frame with x along the plane's normal: the mirror is x → −x, exact in doubles.
struct PlaneFrame {
    Vec3 origin, n, e1, e2;
    explicit PlaneFrame(const MirrorPlane& plane) : origin(plane.point), n(normalized(plane.normal)) {
        const Vec3 helper = std::abs(n.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
        e1 = normalized(cross(n, helper));
        e2 = cross(n, e1);
    }
    Vec3 to_frame(Vec3 p) const {
        const Vec3 d = p - origin;
        return {dot(d, n), dot(d, e1), dot(d, e2)};
    }
    Vec3 to_world(Vec3 q) const { return origin + q.x * n + q.y * e1 + q.z * e2; }
};

Vec3 mirrored(Vec3 q) { return {-q.x, q.y, q.z}; }

// Makes the soup exactly symmetric: each pair is set to the mean of itself and its partner's
// mirror image; vertices that are their own mirror lie on the plane.
void symmetrize_positions(Mesh& m, const std::vector<VertexId>& mirror) {
    for (VertexId v : m.surface().vertices()) {
        const VertexId w = mirror[v.idx()];
        if (w == v) {
            Vec3 p = m.position(v);
            p.x = 0;
            m.set_position(v, p);
        } else if (v.idx() < w.idx()) {
            const Vec3 p = m.position(v), q = mirrored(m.position(w));
            const Vec3 mean = 0.5 * (p + q);
            m.set_position(v, mean);
            m.set_position(w, mirrored(mean));
        }
    }
}

}  // namespace

namespace {

// One try with vertices within `eps` of the plane pushed off it; throws TopologyError when the
// result is not a clean solid.
SymmetrizeResult mirror_half(const Mesh& mesh, const PlaneFrame& frame, double edge, double eps,
                             const SymmetrizeOptions& options) {
    const SurfaceMesh& sm = mesh.surface();
    // 1. Positions in the plane's frame; vertices near the plane are pushed off it.
    std::vector<Vec3> q(sm.num_vertices());
    std::size_t positive = 0;
    for (VertexId v : sm.vertices()) {
        Vec3 p = frame.to_frame(mesh.position(v));
        if (std::abs(p.x) < eps) p.x = p.x < 0 ? -eps : eps;
        q[v.idx()] = p;
        if (p.x > 0) ++positive;
    }
    if (positive == 0)
        throw TopologyError("nothing of " + options.name + " is on the side to keep — click the side to keep on the object");
    if (positive == sm.number_of_vertices())
        throw TopologyError("the mirror plane does not cross " + options.name + " — draw the line through the object");

    // 2. The kept half as a soup: crossing edges split exactly on the plane.
    TriangleSoup soup;
    std::vector<std::uint32_t> index(sm.num_vertices(), UINT32_MAX);
    for (VertexId v : sm.vertices())
        if (q[v.idx()].x > 0) {
            index[v.idx()] = static_cast<std::uint32_t>(soup.vertices.size());
            soup.vertices.push_back(q[v.idx()]);
        }
    const auto kept = static_cast<std::uint32_t>(soup.vertices.size());
    std::unordered_map<std::uint64_t, std::uint32_t> split;
    auto on_plane = [&](VertexId a, VertexId b) {
        const std::uint64_t key = (static_cast<std::uint64_t>(std::min(a.idx(), b.idx())) << 32) | std::max(a.idx(), b.idx());
        auto it = split.find(key);
        if (it != split.end()) return it->second;
        const Vec3 pa = q[a.idx()], pb = q[b.idx()];
        const double t = pa.x / (pa.x - pb.x);
        Vec3 p = pa + t * (pb - pa);
        p.x = 0;
        const auto i = static_cast<std::uint32_t>(soup.vertices.size());
        soup.vertices.push_back(p);
        split.emplace(key, i);
        return i;
    };
    for (FaceId f : sm.faces()) {
        auto c = mesh.corners(f);
        int pos = 0;
        for (VertexId v : c) pos += q[v.idx()].x > 0;
        if (pos == 0) continue;
        if (pos == 3) {
            soup.triangles.push_back({index[c[0].idx()], index[c[1].idx()], index[c[2].idx()]});
            continue;
        }
        // Rotate so that c[0] is the odd one out (alone on its side), keeping the orientation.
        const bool lone_positive = pos == 1;
        while ((q[c[0].idx()].x > 0) != lone_positive) std::rotate(c.begin(), c.begin() + 1, c.end());
        const std::uint32_t s01 = on_plane(c[0], c[1]), s20 = on_plane(c[2], c[0]);
        if (lone_positive) {
            soup.triangles.push_back({index[c[0].idx()], s01, s20});
        } else {
            // Quad c1, c2, s20, s01: split along its shorter diagonal.
            const std::uint32_t i1 = index[c[1].idx()], i2 = index[c[2].idx()];
            const double d1 = norm(soup.vertices[i1] - soup.vertices[s20]);
            const double d2 = norm(soup.vertices[i2] - soup.vertices[s01]);
            if (d1 <= d2) {
                soup.triangles.push_back({i1, i2, s20});
                soup.triangles.push_back({i1, s20, s01});
            } else {
                soup.triangles.push_back({i1, i2, s01});
                soup.triangles.push_back({i2, s20, s01});
            }
        }
    }

    // 3. The mirrored half: kept vertices are duplicated, vertices on the plane are shared.
    const auto total = static_cast<std::uint32_t>(soup.vertices.size());
    for (std::uint32_t i = 0; i < kept; ++i) soup.vertices.push_back(mirrored(soup.vertices[i]));
    const std::size_t half_faces = soup.triangles.size();
    auto image = [&](std::uint32_t i) { return i < kept ? total + i : i; };
    for (std::size_t k = 0; k < half_faces; ++k) {
        const auto t = soup.triangles[k];
        soup.triangles.push_back({image(t[0]), image(t[2]), image(t[1])});
    }
    SymmetrizeResult result;
    Mesh joined = Mesh::from_soup(soup);  // vertex order is the soup's: every vertex is used
    result.mirror.resize(joined.surface().num_vertices());
    for (std::uint32_t i = 0; i < soup.vertices.size(); ++i) {
        std::uint32_t m = i < kept ? total + i : (i < total ? i : i - total);
        result.mirror[i] = VertexId(m);
    }

    // 4. The seam: fair a symmetric band across the plane, then make it exactly symmetric again.
    Mesh sharp = joined;
    if (options.smooth_seam) {
        double radius = options.seam_radius_mm > 0 ? options.seam_radius_mm : 2.0 * edge;
        double reach = 0;
        for (const Vec3& p : soup.vertices) reach = std::max(reach, std::abs(p.x));
        radius = std::min(radius, 0.5 * reach);
        std::vector<VertexId> band;
        for (VertexId v : joined.surface().vertices())
            if (std::abs(joined.position(v).x) < radius) band.push_back(v);
        if (fair_vertices(joined, band)) {
            symmetrize_positions(joined, result.mirror);
            ValidateOptions vo;
            vo.progress = options.progress;
            if (validate(joined, vo).ok) result.seam_smoothed = true;
            else result.notes.push_back("the seam was left sharp: smoothing it would fold the surface");
        } else {
            result.notes.push_back("the seam was left sharp: fairing the band failed");
        }
        if (!result.seam_smoothed) joined = sharp;
    }
    if (!result.seam_smoothed) {
        ValidateOptions vo;
        vo.progress = options.progress;
        const MeshReport r = validate(joined, vo);
        if (!r.ok)
            throw TopologyError("the mirrored " + options.name + " is not a clean solid (" +
                                (r.problems.empty() ? std::string("invalid") : r.problems.front()) +
                                ") — does it intersect itself? Smooth it first");
    }

    result.mesh = std::move(joined);
    return result;
}

}  // namespace

SymmetrizeResult symmetrize(const Mesh& mesh, const MirrorPlane& plane, const SymmetrizeOptions& options) {
    if (!(norm(plane.normal) > 0) || !std::isfinite(norm(plane.normal)) || !std::isfinite(norm(plane.point)))
        throw InvalidInput("the mirror plane needs a non-zero normal");
    if (options.seam_radius_mm < 0 || !std::isfinite(options.seam_radius_mm))
        throw InvalidInput("the seam radius must be a non-negative number of mm");
    if (mesh.empty()) throw InvalidInput(options.name + " has no surface");
    if (options.progress && !options.progress(0)) throw OperationCancelled();
    {
        ValidateOptions vo;
        vo.check_self_intersections = false;
        const MeshReport r = validate(mesh, vo);
        if (!r.closed || !r.manifold)
            throw TopologyError(options.name + " is not a closed 2-manifold, so it cannot be mirrored — repair it first");
    }
    const PlaneFrame frame(plane);
    const double edge = mean_edge_length(mesh);

    // A push of 5% of an edge keeps the split pieces well shaped; where vertices lie much closer
    // together than that (a seam of an earlier cut or mirror on this very plane) it could fold
    // the surface, so smaller pushes are tried before giving up.
    SymmetrizeResult result;
    for (double fraction : {0.05, 1e-3, 1e-5}) {
        try {
            result = mirror_half(mesh, frame, edge, fraction * edge, options);
            break;
        } catch (const TopologyError&) {
            if (fraction == 1e-5) throw;
        }
    }
    Mesh& joined = result.mesh;
    // Back to the mesh's coordinates.
    for (VertexId v : joined.surface().vertices()) joined.set_position(v, frame.to_world(joined.position(v)));
    return result;
}

}  // namespace easytoy
