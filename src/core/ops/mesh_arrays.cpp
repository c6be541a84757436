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
    // Outgoing halfedges grouped by source vertex, with their targets beside them so that the
    // search for an opposite reads one short contiguous row.
    std::vector<std::uint32_t> start(nv + 1, 0);
    for (const auto& t : m.tri)
        for (std::uint32_t i : t) {
            if (i >= nv) throw TopologyError("a triangle refers to vertex " + std::to_string(i) + " of " + std::to_string(nv));
            ++start[i + 1];
        }
    for (std::size_t v = 0; v < nv; ++v) start[v + 1] += start[v];
    std::vector<std::uint32_t> out_h(nh), out_to(nh);
    {
        std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
        for (std::uint32_t f = 0; f < m.tri.size(); ++f) {
            const auto& t = m.tri[f];
            for (std::uint32_t k = 0; k < 3; ++k) {
                const std::uint32_t slot = fill[t[k]]++;
                out_h[slot] = 3 * f + k;
                out_to[slot] = t[k == 2 ? 0 : k + 1];
            }
        }
    }
    std::vector<std::uint32_t> opp(nh);
    for (std::uint32_t a = 0; a < nv; ++a)
        for (std::uint32_t s = start[a]; s < start[a + 1]; ++s) {
            const std::uint32_t b = out_to[s];
            std::uint32_t found = kNone;
            int count = 0;
            for (std::uint32_t k = start[b]; k < start[b + 1]; ++k)
                if (out_to[k] == a) {
                    found = out_h[k];
                    ++count;
                }
            if (count == 0) throw TopologyError("the surface is open at " + edge_name(m, out_h[s]));
            if (count > 1) throw TopologyError("more than two triangles share " + edge_name(m, out_h[s]));
            opp[out_h[s]] = found;
        }
    for (std::uint32_t h = 0; h < nh; ++h)
        if (opp[opp[h]] != h)
            throw TopologyError("more than two triangles share " + edge_name(m, h) + " (or it is used twice in one direction)");
    return opp;
}

Mesh to_mesh(const MeshArrays& m) { return to_mesh(m, opposite_halfedges(m)); }

Mesh to_mesh(const MeshArrays& m, std::vector<std::uint32_t> opp) {
    Mesh mesh;
    SurfaceMesh& sm = mesh.surface();
    const std::size_t nv = m.pos.size(), nf = m.tri.size(), nh = opp.size();
    if (nh >= (std::size_t{1} << 31)) throw InvalidInput("a mesh of more than 700 million faces is refused");
    // Halfedges 2e and 2e+1 are the two sides of edge e (Surface_mesh's layout). `opp` is turned
    // into that numbering in place (marked by the top bit while both kinds are present), and the
    // arrays are sized once and filled, without add_face's searches or per-element push_backs.
    constexpr std::uint32_t kDone = 1u << 31;
    std::uint32_t edges = 0;
    for (std::uint32_t h = 0; h < nh; ++h) {
        if (opp[h] & kDone) continue;
        const std::uint32_t o = opp[h];
        opp[h] = kDone | (2 * edges);
        opp[o] = kDone | (2 * edges + 1);
        ++edges;
    }
    std::vector<std::uint32_t>& he = opp;
    for (std::uint32_t& x : he) x &= ~kDone;
    sm.resize(static_cast<SurfaceMesh::size_type>(nv), static_cast<SurfaceMesh::size_type>(edges),
              static_cast<SurfaceMesh::size_type>(nf));
    for (std::uint32_t v = 0; v < nv; ++v) sm.point(VertexId(v)) = Point3(m.pos[v].x, m.pos[v].y, m.pos[v].z);
    for (std::uint32_t f = 0; f < nf; ++f) {
        const FaceId face(f);
        const auto& t = m.tri[f];
        const HalfedgeId h0(he[3 * f]), h1(he[3 * f + 1]), h2(he[3 * f + 2]);
        sm.set_halfedge(face, h0);
        sm.set_next(h0, h1);
        sm.set_next(h1, h2);
        sm.set_next(h2, h0);
        sm.set_face(h0, face);
        sm.set_face(h1, face);
        sm.set_face(h2, face);
        sm.set_target(h0, VertexId(t[1]));
        sm.set_target(h1, VertexId(t[2]));
        sm.set_target(h2, VertexId(t[0]));
        sm.set_halfedge(VertexId(t[1]), h0);
        sm.set_halfedge(VertexId(t[2]), h1);
        sm.set_halfedge(VertexId(t[0]), h2);
    }
    // Vertices no triangle uses carry nothing.
    bool isolated = false;
    for (std::uint32_t v = 0; v < nv; ++v)
        if (sm.halfedge(VertexId(v)) == SurfaceMesh::null_halfedge()) {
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
