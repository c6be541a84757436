#include "core/ops/region.h"

#include <algorithm>
#include <cmath>

#include "core/mesh/pick.h"
#include "core/ops/mesh_arrays.h"
#include "core/util/errors.h"

namespace easytoy {

Region select_region(const Mesh& mesh, const Affine& to_world, const Camera& view, const std::vector<Vec2>& stroke,
                     const RegionOptions& options) {
    if (stroke.size() < 3) throw InvalidInput("a region needs a closed stroke of at least 3 points");
    double area2 = 0;
    Vec2 lo = stroke[0], hi = stroke[0];
    for (std::size_t i = 0; i < stroke.size(); ++i) {
        const Vec2 a = stroke[i], b = stroke[(i + 1) % stroke.size()];
        if (!std::isfinite(a.x) || !std::isfinite(a.y)) throw InvalidInput("a region stroke point is not a finite number");
        area2 += cross(a, b);
        lo = {std::min(lo.x, a.x), std::min(lo.y, a.y)};
        hi = {std::max(hi.x, a.x), std::max(hi.y, a.y)};
    }
    if (!(std::abs(area2) > 1e-9)) throw InvalidInput("the region stroke encloses no area");

    const MeshArrays m = to_arrays(mesh);
    const bool mirrored = to_world.determinant() < 0;
    const Vec3 w = view.w_axis();
    std::vector<Vec3> world(m.pos.size());
    for (std::size_t i = 0; i < m.pos.size(); ++i) world[i] = to_world.apply(m.pos[i]);

    std::vector<std::uint32_t> candidates;
    for (std::uint32_t f = 0; f < m.tri.size(); ++f) {
        const auto& t = m.tri[f];
        const Vec3 c = (1.0 / 3.0) * (world[t[0]] + world[t[1]] + world[t[2]]);
        const Vec2 uv = view.to_view(c);
        if (uv.x < lo.x || uv.x > hi.x || uv.y < lo.y || uv.y > hi.y) continue;
        if (!polygon_contains(stroke, uv)) continue;
        if (!options.through) {
            Vec3 n = cross(world[t[1]] - world[t[0]], world[t[2]] - world[t[0]]);
            if (mirrored) n = -n;
            if (!(dot(n, w) > 0)) continue;
        }
        candidates.push_back(f);
    }
    Region region;
    if (options.through || candidates.empty()) {
        region.faces = std::move(candidates);
    } else {
        // A front-facing face is hidden when the ray through its centroid meets the surface first
        // somewhere clearly nearer the viewer.
        const MeshPicker picker(mesh, to_world);
        auto [blo, bhi] = mesh.bounds();
        const double eps = 1e-6 * std::max(1.0, norm(bhi - blo));
        const auto face_ids = [&] {
            std::vector<FaceId> ids;
            ids.reserve(m.tri.size());
            for (FaceId f : mesh.surface().faces()) ids.push_back(f);
            return ids;
        }();
        for (std::uint32_t f : candidates) {
            const auto& t = m.tri[f];
            const Vec3 c = (1.0 / 3.0) * (world[t[0]] + world[t[1]] + world[t[2]]);
            const Ray ray = view.ray(view.to_view(c));
            const auto hit = picker.first_hit(ray);
            if (!hit || hit->face == face_ids[f] || hit->distance >= dot(c - ray.origin, ray.direction) - eps)
                region.faces.push_back(f);
        }
    }
    if (region.faces.empty())
        throw InvalidInput(options.through ? "the region stroke encloses no face of the object"
                                           : "the region stroke encloses no visible face of the object (draw it over "
                                             "the object, or select \"through\")");
    return region;
}

std::vector<std::uint8_t> region_vertex_classes(const Mesh& mesh, const Region& region) {
    const MeshArrays m = to_arrays(mesh);
    const std::vector<char> in = face_mask(m.tri.size(), region.faces);
    std::vector<std::uint8_t> has_in(m.pos.size(), 0), has_out(m.pos.size(), 0);
    for (std::size_t f = 0; f < m.tri.size(); ++f)
        for (std::uint32_t v : m.tri[f]) (in[f] ? has_in : has_out)[v] = 1;
    std::vector<std::uint8_t> cls(m.pos.size(), 0);
    for (std::size_t v = 0; v < cls.size(); ++v) cls[v] = has_in[v] ? (has_out[v] ? 1 : 2) : 0;
    return cls;
}

}  // namespace easytoy
