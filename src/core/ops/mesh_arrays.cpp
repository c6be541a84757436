#include "core/ops/mesh_arrays.h"

#include <limits>
#include <string>

namespace easytoy {

namespace {
constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

std::string edge_name(const MeshArrays& m, std::uint32_t h) {
    const auto& t = m.tri[h / 3];
    return "edge " + std::to_string(t[h % 3]) + "-" + std::to_string(t[(h % 3 + 1) % 3]) + " of triangle " +
           std::to_string(h / 3);
}
}  // namespace

MeshArrays to_arrays(const Mesh& mesh) {
    const SurfaceMesh& sm = mesh.surface();
    MeshArrays m;
    m.pos.reserve(sm.number_of_vertices());
    m.tri.reserve(sm.number_of_faces());
    const bool compact = !sm.has_garbage();
    std::vector<std::uint32_t> index;
    if (!compact) index.assign(sm.num_vertices(), kNone);
    for (VertexId v : sm.vertices()) {
        if (!compact) index[v.idx()] = static_cast<std::uint32_t>(m.pos.size());
        const Point3& p = sm.point(v);
        m.pos.push_back({p.x(), p.y(), p.z()});
    }
    for (FaceId f : sm.faces()) {
        const HalfedgeId h = sm.halfedge(f);
        const HalfedgeId n = sm.next(h);
        std::array<std::uint32_t, 3> t{static_cast<std::uint32_t>(sm.source(h).idx()),
                                       static_cast<std::uint32_t>(sm.target(h).idx()),
                                       static_cast<std::uint32_t>(sm.target(n).idx())};
        if (!compact)
            for (auto& i : t) i = index[i];
        m.tri.push_back(t);
    }
    return m;
}

std::vector<std::uint32_t> opposite_halfedges(const MeshArrays& m) {
    const std::size_t nv = m.pos.size(), nh = 3 * m.tri.size();
    // Outgoing halfedges grouped by source vertex.
    std::vector<std::uint32_t> start(nv + 1, 0), out(nh);
    for (const auto& t : m.tri)
        for (std::uint32_t i : t) {
            if (i >= nv) throw TopologyError("a triangle refers to vertex " + std::to_string(i) + " of " + std::to_string(nv));
            ++start[i + 1];
        }
    for (std::size_t v = 0; v < nv; ++v) start[v + 1] += start[v];
    {
        std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
        for (std::uint32_t h = 0; h < nh; ++h) out[fill[m.tri[h / 3][h % 3]]++] = h;
    }
    std::vector<std::uint32_t> opp(nh, kNone);
    for (std::uint32_t h = 0; h < nh; ++h) {
        const std::uint32_t a = m.tri[h / 3][h % 3], b = m.tri[h / 3][(h % 3 + 1) % 3];
        std::uint32_t found = kNone;
        int count = 0;
        for (std::uint32_t k = start[b]; k < start[b + 1]; ++k) {
            const std::uint32_t g = out[k];
            if (m.tri[g / 3][(g % 3 + 1) % 3] == a) {
                found = g;
                ++count;
            }
        }
        if (count == 0) throw TopologyError("the surface is open at " + edge_name(m, h));
        if (count > 1) throw TopologyError("more than two triangles share " + edge_name(m, h));
        opp[h] = found;
    }
    for (std::uint32_t h = 0; h < nh; ++h)
        if (opp[opp[h]] != h)
            throw TopologyError("more than two triangles share " + edge_name(m, h) + " (or it is used twice in one direction)");
    return opp;
}

Mesh to_mesh(const MeshArrays& m) {
    const std::vector<std::uint32_t> opp = opposite_halfedges(m);
    Mesh mesh;
    SurfaceMesh& sm = mesh.surface();
    const auto nv = static_cast<SurfaceMesh::size_type>(m.pos.size());
    const auto nf = static_cast<SurfaceMesh::size_type>(m.tri.size());
    sm.reserve(nv, nf * 3 / 2, nf);
    for (const Vec3& p : m.pos) sm.add_vertex(Point3(p.x, p.y, p.z));
    const std::size_t nh = opp.size();
    std::vector<HalfedgeId> he(nh);
    for (std::uint32_t h = 0; h < nh; ++h) {
        if (opp[h] < h) continue;
        const std::uint32_t a = m.tri[h / 3][h % 3], b = m.tri[h / 3][(h % 3 + 1) % 3];
        const HalfedgeId g = sm.add_edge(VertexId(a), VertexId(b));
        he[h] = g;
        he[opp[h]] = sm.opposite(g);
    }
    for (std::uint32_t f = 0; f < nf; ++f) {
        const FaceId face = sm.add_face();
        sm.set_halfedge(face, he[3 * f]);
        for (std::uint32_t k = 0; k < 3; ++k) {
            const HalfedgeId h = he[3 * f + k];
            sm.set_next(h, he[3 * f + (k + 1) % 3]);
            sm.set_face(h, face);
            sm.set_halfedge(VertexId(m.tri[f][(k + 1) % 3]), h);
        }
    }
    // Vertices no triangle uses carry nothing.
    bool isolated = false;
    std::vector<char> used(m.pos.size(), 0);
    for (const auto& t : m.tri)
        for (std::uint32_t i : t) used[i] = 1;
    for (std::uint32_t v = 0; v < nv; ++v)
        if (!used[v]) {
            sm.set_halfedge(VertexId(v), SurfaceMesh::null_halfedge());
            sm.remove_vertex(VertexId(v));
            isolated = true;
        }
    if (isolated) sm.collect_garbage();
    return mesh;
}

VertexAdjacency vertex_adjacency(const MeshArrays& m) {
    // On a closed manifold every edge has two halfedges: the targets of the outgoing halfedges of
    // v are exactly its neighbours, each once.
    const std::size_t nv = m.pos.size();
    VertexAdjacency a;
    a.offset.assign(nv + 1, 0);
    for (const auto& t : m.tri)
        for (std::uint32_t i : t) ++a.offset[i + 1];
    for (std::size_t v = 0; v < nv; ++v) a.offset[v + 1] += a.offset[v];
    a.neighbour.resize(a.offset[nv]);
    std::vector<std::uint32_t> fill(a.offset.begin(), a.offset.end() - 1);
    for (const auto& t : m.tri)
        for (int k = 0; k < 3; ++k) a.neighbour[fill[t[k]]++] = t[(k + 1) % 3];
    return a;
}

std::vector<char> face_mask(std::size_t face_count, const std::vector<std::uint32_t>& faces) {
    std::vector<char> mask(face_count, faces.empty() ? 1 : 0);
    for (std::uint32_t f : faces) {
        if (f >= face_count)
            throw InvalidInput("the region names face " + std::to_string(f) + ", but the mesh has only " +
                               std::to_string(face_count));
        mask[f] = 1;
    }
    return mask;
}

}  // namespace easytoy
