#include "core/ops/deform_normals.h"

#include <cmath>
#include <numbers>

#include "core/util/angle.h"
#include "core/util/parallel.h"

namespace easytoy {

namespace {
// Faces (or vertices) a thread takes at least: below this one thread is faster than starting two.
constexpr std::size_t kMinChunk = 8192;
}  // namespace

std::vector<VertexId> with_one_ring(const Mesh& mesh, const std::vector<VertexId>& vertices) {
    const SurfaceMesh& sm = mesh.surface();
    std::vector<std::uint8_t> mark(sm.num_vertices(), 0);
    for (VertexId v : vertices) mark[v.idx()] = 1;
    std::vector<VertexId> out = vertices;
    for (VertexId v : vertices) {
        if (sm.is_isolated(v)) continue;
        for (VertexId w : CGAL::vertices_around_target(sm.halfedge(v), sm))
            if (!mark[w.idx()]) {
                mark[w.idx()] = 1;
                out.push_back(w);
            }
    }
    return out;
}

NormalPatch::NormalPatch(const Mesh& mesh, std::vector<VertexId> vertices) : vertices_(std::move(vertices)) {
    const SurfaceMesh& sm = mesh.surface();
    std::vector<std::int32_t> slot(sm.num_vertices(), -1);
    for (std::size_t i = 0; i < vertices_.size(); ++i) slot[vertices_[i].idx()] = static_cast<std::int32_t>(i);
    std::vector<std::uint8_t> seen(sm.num_faces(), 0);
    std::vector<std::array<std::int32_t, 3>> slots;
    faces_.reserve(2 * vertices_.size() + 16);  // a closed surface has about two faces a vertex
    slots.reserve(faces_.capacity());
    for (VertexId v : vertices_) {
        if (sm.is_isolated(v)) continue;
        for (FaceId f : CGAL::faces_around_target(sm.halfedge(v), sm)) {
            if (f == SurfaceMesh::null_face() || seen[f.idx()]) continue;
            seen[f.idx()] = 1;
            const auto c = mesh.corners(f);
            faces_.push_back(c);
            slots.push_back({slot[c[0].idx()], slot[c[1].idx()], slot[c[2].idx()]});
        }
    }
    // Each vertex's corners, in face order (the order the sums run in).
    first_.assign(vertices_.size() + 1, 0);
    for (const auto& s : slots)
        for (std::int32_t i : s)
            if (i >= 0) ++first_[static_cast<std::size_t>(i) + 1];
    for (std::size_t i = 0; i < vertices_.size(); ++i) first_[i + 1] += first_[i];
    corners_.resize(first_.back());
    std::vector<std::uint32_t> next(first_.begin(), first_.end() - 1);
    const std::size_t nf = faces_.size();
    for (std::size_t k = 0; k < nf; ++k)
        for (std::size_t i = 0; i < 3; ++i)
            if (const std::int32_t s = slots[k][i]; s >= 0)
                corners_[next[static_cast<std::size_t>(s)]++] = static_cast<std::uint32_t>(i * nf + k);
    // The scratch arrays of update() are sized by its first call, not here (a selection that is
    // never dragged does not pay for them).
}

void NormalPatch::update(const Mesh& mesh, std::vector<Vec3>& normals) const {
    if (normals.size() < mesh.surface().num_vertices()) normals.resize(mesh.surface().num_vertices());
    const std::size_t nf = faces_.size();
    if (unit_.size() != nf) {
        unit_.resize(nf);
        cosine_.resize(3 * nf);
        angle_.resize(3 * nf);
    }
    // Phase 1, each face writing only its own: its unit normal, twice its area and the dot
    // products at two corners; |e1 × e2| is twice the area at every corner, so the angle there is
    // atan2(2A, e1 · e2). Then the angles, corner 2's from the other two (they sum to π). A
    // degenerate face (or one with a coordinate not a number) adds nothing: zero normal, angles 0.
    const std::span<double> cosine(cosine_), angle(angle_);
    parallel_ranges(nf, kMinChunk, [&](std::size_t begin, std::size_t end) {
        for (std::size_t k = begin; k < end; ++k) {
            const auto& c = faces_[k];
            const Vec3 p0 = mesh.position(c[0]), p1 = mesh.position(c[1]), p2 = mesh.position(c[2]);
            const Vec3 n = cross(p1 - p0, p2 - p0);
            const double twice_area = norm(n);
            const bool degenerate = !(twice_area > 0) || !std::isfinite(twice_area);
            unit_[k] = degenerate ? Vec3{} : (1.0 / twice_area) * n;
            cosine_[k] = degenerate ? 1 : dot(p1 - p0, p2 - p0);
            cosine_[nf + k] = degenerate ? 1 : dot(p2 - p1, p0 - p1);
            cosine_[2 * nf + k] = degenerate ? 0 : twice_area;
        }
        const std::size_t m = end - begin;
        const std::span<const double> twice_area = cosine.subspan(2 * nf + begin, m);
        corner_angles(twice_area, cosine.subspan(begin, m), angle.subspan(begin, m));
        corner_angles(twice_area, cosine.subspan(nf + begin, m), angle.subspan(nf + begin, m));
        for (std::size_t k = begin; k < end; ++k) angle_[2 * nf + k] = std::numbers::pi - angle_[k] - angle_[nf + k];
    });
    // Phase 2: each vertex sums its corners (each vertex writes only its own normal).
    parallel_ranges(vertices_.size(), kMinChunk, [&](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i) {
            Vec3 sum{};
            for (std::uint32_t j = first_[i]; j < first_[i + 1]; ++j) {
                const std::uint32_t c = corners_[j];
                const std::uint32_t f = c - (c >= nf ? static_cast<std::uint32_t>(nf) : 0u) - (c >= 2 * nf ? static_cast<std::uint32_t>(nf) : 0u);
                sum = sum + angle_[c] * unit_[f];
            }
            normals[vertices_[i].idx()] = normalized(sum);
        }
    });
}

}  // namespace easytoy
