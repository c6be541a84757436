#include "core/paint/anchor.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include "core/mesh/faces_under.h"
#include "core/mesh/near_faces.h"
#include "core/util/errors.h"
#include "core/util/polygon.h"

namespace easytoy {
namespace {

// How far beyond a stroke's points the faces under it are looked for (rounding only: a sample
// lies on the polyline, and a ray meets only the faces whose projection holds it).
constexpr double kUnderMarginMm = 1e-3;

Vec3 face_normal(const Mesh& mesh, FaceId f) {
    const auto c = mesh.corners(f);
    const Vec3 a = mesh.position(c[0]), b = mesh.position(c[1]), d = mesh.position(c[2]);
    return normalized(cross(b - a, d - a));
}

Vec3 face_point(const Mesh& mesh, FaceId f, Vec3 w) {
    const auto c = mesh.corners(f);
    return w.x * mesh.position(c[0]) + w.y * mesh.position(c[1]) + w.z * mesh.position(c[2]);
}

}  // namespace

std::vector<SurfaceAnchor> project_to_surface(const Mesh& mesh, const MeshPicker& picker, const Affine& to_world,
                                              const Camera& view, std::span<const Vec2> points, double spacing_mm,
                                              bool closed) {
    if (!(spacing_mm > 0) || !std::isfinite(spacing_mm))
        throw InvalidInput("paint: the sample spacing must be a positive number of mm");
    if (points.size() < (closed ? 3u : 2u))
        throw InvalidInput(closed ? "paint: a fill needs a closed path of at least 3 points"
                                  : "paint: a stroke needs at least 2 points");
    for (const Vec2& p : points)
        if (!std::isfinite(p.x) || !std::isfinite(p.y)) throw InvalidInput("paint: a stroke point is not finite");
    (void)to_world;  // the picker already places the mesh; hits carry local barycentrics
    const std::vector<Vec2> samples = subdivide_segments(points, closed, spacing_mm);
    std::vector<SurfaceAnchor> out;
    std::vector<Vec2> kept;
    out.reserve(samples.size());
    for (const Vec2& s : samples) {
        auto hit = picker.first_hit(view.ray(s));
        if (!hit) continue;
        SurfaceAnchor a;
        a.face = static_cast<std::uint32_t>(hit->face.idx());
        a.barycentric = hit->barycentric;
        a.point = face_point(mesh, hit->face, a.barycentric);
        a.normal = face_normal(mesh, hit->face);
        out.push_back(a);
        kept.push_back(s);
    }
    const std::size_t need = closed ? 3 : 2;
    if (out.size() < need)
        throw InvalidInput(out.empty() ? "paint: the stroke does not touch the surface"
                                       : "paint: too little of the stroke touches the surface");
    if (closed) {
        double area2 = 0;
        for (std::size_t i = 0; i < kept.size(); ++i) area2 += cross(kept[i], kept[(i + 1) % kept.size()]);
        if (area2 == 0) throw InvalidInput("paint: the fill's closed path encloses no area");
        if (area2 < 0) std::reverse(out.begin(), out.end());
    }
    return out;
}

std::vector<SurfaceAnchor> project_to_surface(const Mesh& mesh, const Affine& to_world, const Camera& view,
                                              std::span<const Vec2> points, double spacing_mm, bool closed) {
    if (mesh.empty()) throw InvalidInput("paint: the object has no surface");
    // Only the faces under the stroke can be hit: the samples lie on its polyline, inside the
    // bounding box of its points (the margin covers rounding).
    const MeshPicker picker(mesh, faces_under_points(mesh, to_world, view, points, kUnderMarginMm), to_world);
    return project_to_surface(mesh, picker, to_world, view, points, spacing_mm, closed);
}

std::vector<Vec2> layer_source_polyline(const PaintLayer& layer, bool* closed) {
    bool c = layer.kind == PaintKind::Fill;
    std::vector<Vec2> pts;
    if (layer.kind == PaintKind::Curve) {
        if (layer.curve.empty()) throw InvalidInput("paint layer '" + layer.id + "': the curve has no control points");
        c = layer.curve.is_closed();
        pts = layer.curve.polyline(0.05);
    } else {
        pts = layer.points;
    }
    if (closed) *closed = c;
    return pts;
}

void rebuild_path(PaintLayer& layer, const Mesh& mesh, const MeshPicker& picker, const Affine& to_world,
                  double spacing_mm) {
    bool closed = false;
    const std::vector<Vec2> pts = layer_source_polyline(layer, &closed);
    try {
        layer.path = project_to_surface(mesh, picker, to_world, layer.view, pts, spacing_mm, closed);
    } catch (const InvalidInput& e) {
        throw InvalidInput("paint layer '" + layer.id + "': " + e.what());
    }
}

void rebuild_path(PaintLayer& layer, const Mesh& mesh, const Affine& to_world, double spacing_mm) {
    if (mesh.empty()) throw InvalidInput("paint layer '" + layer.id + "': the object has no surface");
    const std::vector<Vec2> source = layer_source_polyline(layer);
    const MeshPicker picker(mesh, faces_under_points(mesh, to_world, layer.view, source, kUnderMarginMm), to_world);
    rebuild_path(layer, mesh, picker, to_world, spacing_mm);
}

bool same_connectivity(const Mesh& before, const Mesh& after) {
    const SurfaceMesh &a = before.surface(), &b = after.surface();
    if (a.number_of_faces() != b.number_of_faces() || a.number_of_vertices() != b.number_of_vertices() ||
        a.num_faces() != b.num_faces())
        return false;
    for (FaceId f : a.faces()) {
        if (b.is_removed(f)) return false;
        if (before.corners(f) != after.corners(f)) return false;
    }
    return true;
}

namespace {

std::size_t reanchor_with(std::vector<SurfaceAnchor>& path, const Mesh& after, bool same, const MeshPicker* picker,
                          double max_distance) {
    std::size_t dropped = 0;
    std::vector<SurfaceAnchor> out;
    out.reserve(path.size());
    for (SurfaceAnchor a : path) {
        const Vec3 old = a.point;
        if (same) {
            const FaceId f(static_cast<SurfaceMesh::size_type>(a.face));
            a.point = face_point(after, f, a.barycentric);
            a.normal = face_normal(after, f);
            // A deformation moves the anchor with the surface: that is not a loss.
            out.push_back(a);
            continue;
        }
        const SurfaceHit hit = picker->closest_point(old);
        if (hit.distance > max_distance) {
            ++dropped;
            continue;
        }
        a.face = static_cast<std::uint32_t>(hit.face.idx());
        a.barycentric = hit.barycentric;
        a.point = hit.point;
        a.normal = face_normal(after, hit.face);
        out.push_back(a);
    }
    path = std::move(out);
    return dropped;
}

}  // namespace

std::size_t reanchor_paths(std::span<std::vector<SurfaceAnchor>* const> paths, const Mesh& before, const Mesh& after,
                           double max_distance_mm) {
    std::size_t dropped = 0;
    if (after.empty()) {
        for (std::vector<SurfaceAnchor>* path : paths) {
            dropped += path->size();
            path->clear();
        }
        return dropped;
    }
    std::vector<Vec3> points;
    for (const std::vector<SurfaceAnchor>* path : paths)
        for (const SurfaceAnchor& a : *path) points.push_back(a.point);
    if (points.empty()) return 0;
    const bool same = same_connectivity(before, after);
    std::unique_ptr<MeshPicker> picker;
    if (!same) {
        const std::vector<FaceId> near = faces_near_points(after, points, max_distance_mm);
        if (near.empty()) {  // every anchor was cut away
            for (std::vector<SurfaceAnchor>* path : paths) path->clear();
            return points.size();
        }
        picker = std::make_unique<MeshPicker>(after, near);
    }
    for (std::vector<SurfaceAnchor>* path : paths) dropped += reanchor_with(*path, after, same, picker.get(), max_distance_mm);
    return dropped;
}

std::size_t reanchor(std::vector<SurfaceAnchor>& path, const Mesh& before, const Mesh& after, double max_distance_mm) {
    std::vector<SurfaceAnchor>* one[] = {&path};
    return reanchor_paths(one, before, after, max_distance_mm);
}

std::size_t reanchor_layers(std::vector<PaintLayer>& layers, const Mesh& before, const Mesh& after,
                            double max_distance_mm) {
    std::vector<std::vector<SurfaceAnchor>*> paths;
    for (PaintLayer& l : layers) paths.push_back(&l.path);
    reanchor_paths(paths, before, after, max_distance_mm);
    std::size_t removed = 0;
    std::vector<PaintLayer> kept;
    kept.reserve(layers.size());
    for (PaintLayer& l : layers) {
        if (l.path.size() < (l.kind == PaintKind::Fill ? 3u : 2u)) {
            ++removed;
            continue;
        }
        kept.push_back(std::move(l));
    }
    layers = std::move(kept);
    return removed;
}

void transform_layers(std::vector<PaintLayer>& layers, const Affine& a) {
    const Affine inv = a.inverse();
    // Normals go by the inverse transpose.
    auto map_normal = [&](Vec3 n) {
        const auto& m = inv.m;
        return normalized(Vec3{m[0] * n.x + m[3] * n.y + m[6] * n.z, m[1] * n.x + m[4] * n.y + m[7] * n.z,
                               m[2] * n.x + m[5] * n.y + m[8] * n.z});
    };
    const bool flip = a.determinant() < 0;
    for (PaintLayer& l : layers) {
        for (SurfaceAnchor& s : l.path) {
            s.point = a.apply(s.point);
            s.normal = map_normal(s.normal);
        }
        if (flip) std::reverse(l.path.begin(), l.path.end());
    }
}

}  // namespace easytoy
