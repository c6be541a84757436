#include "core/doc/pattern_overlay.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace easytoy {

std::vector<double> strain_per_face(const ObjectPattern& pattern, const Mesh& mesh) {
    const SurfaceMesh& sm = mesh.surface();
    // By face index (removed faces keep their index, so the slots run past number_of_faces()).
    std::vector<double> by_index(sm.number_of_faces() + sm.number_of_removed_faces(), 0);
    const SeamCut& cut = pattern.cut;
    for (std::size_t p = 0; p < cut.patches.size() && p < pattern.flats.size(); ++p) {
        const Patch& patch = cut.patches[p];
        const FlatPatch& flat = pattern.flats[p];
        for (std::size_t t = 0; t < patch.source_face.size() && t < flat.face_strain.size(); ++t) {
            const std::uint32_t cut_face = patch.source_face[t];
            if (cut_face >= cut.original_face.size()) continue;
            const std::uint32_t f = cut.original_face[cut_face];
            if (f < by_index.size()) by_index[f] = std::max(by_index[f], flat.face_strain[t]);
        }
    }
    std::vector<double> strain;
    strain.reserve(sm.number_of_faces());
    for (FaceId f : sm.faces()) strain.push_back(by_index[f.idx()]);
    return strain;
}

std::optional<VertexFrame> vertex_frame(const std::vector<Vec3>& positions,
                                        const std::vector<std::array<std::uint32_t, 3>>& triangles,
                                        std::uint32_t vertex) {
    if (vertex >= positions.size()) return std::nullopt;
    Vec3 n{};
    for (const auto& t : triangles)
        if (t[0] == vertex || t[1] == vertex || t[2] == vertex)
            n = n + cross(positions[t[1]] - positions[t[0]], positions[t[2]] - positions[t[0]]);
    if (!(norm(n) > 0)) return std::nullopt;
    n = (1 / norm(n)) * n;
    const Vec3 away = std::abs(n.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
    Vec3 u = cross(n, away);
    u = (1 / norm(u)) * u;
    return VertexFrame{n, u, cross(n, u)};
}

std::vector<Vec3> deviation_ring(const ObjectPreview& preview, int segments) {
    const std::vector<Vec3>& pos = preview.result.positions;
    const std::uint32_t w = preview.result.deviation.worst_vertex;
    const std::optional<VertexFrame> frame = vertex_frame(pos, preview.shell.triangles, w);
    if (!frame || segments < 1) return {};
    Vec3 lo = pos[0], hi = pos[0];
    for (const Vec3& q : pos)
        lo = {std::min(lo.x, q.x), std::min(lo.y, q.y), std::min(lo.z, q.z)},
        hi = {std::max(hi.x, q.x), std::max(hi.y, q.y), std::max(hi.z, q.z)};
    const double r = 0.05 * norm(hi - lo);
    std::vector<Vec3> ring;
    ring.reserve(std::size_t(segments));
    for (int k = 0; k < segments; ++k) {
        const double a = 2 * std::numbers::pi * k / segments;
        ring.push_back(preview.transform.apply(pos[w] + r * std::cos(a) * frame->u + r * std::sin(a) * frame->v));
    }
    return ring;
}

}  // namespace easytoy
