#include "core/doc/commands/surface_carry.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "core/paint/anchor.h"

namespace easytoy {

namespace {

bool has_surface_data(const SceneObject& o) { return !o.paint.empty() || !o.seams.empty(); }

void reanchor_seams(std::vector<Seam>& seams, const Mesh& before, const Mesh& after, double tol) {
    std::vector<std::vector<SurfaceAnchor>*> paths;
    for (Seam& s : seams) paths.push_back(&s.path);
    reanchor_paths(paths, before, after, tol);
    seams.erase(std::remove_if(seams.begin(), seams.end(),
                               [](const Seam& s) { return s.path.size() < (s.closed ? 3u : 2u); }),
                seams.end());
}

void transform_path(std::vector<SurfaceAnchor>& path, const Affine& m) {
    // Normals go with the inverse transpose of the linear part.
    const Affine inv = m.inverse();
    for (SurfaceAnchor& a : path) {
        a.point = m.apply(a.point);
        const Vec3 q = a.normal;
        const Vec3 n{inv.m[0] * q.x + inv.m[3] * q.y + inv.m[6] * q.z, inv.m[1] * q.x + inv.m[4] * q.y + inv.m[7] * q.z,
                     inv.m[2] * q.x + inv.m[5] * q.y + inv.m[8] * q.z};
        const double len = norm(n);
        if (len > 0) a.normal = (1.0 / len) * n;
    }
}

std::string fresh_id(const std::string& id, const std::set<std::string>& taken) {
    if (!taken.count(id)) return id;
    for (int i = 2;; ++i)
        if (!taken.count(id + "_" + std::to_string(i))) return id + "_" + std::to_string(i);
}

}  // namespace

double carry_tolerance(const Mesh& mesh) {
    auto [lo, hi] = mesh.bounds();
    return std::max(0.5, 0.015 * norm(hi - lo));
}

void carry_surface(const SceneObject& before, SceneObject& after) {
    if (!has_surface_data(after) || !before.mesh || !after.mesh || before.mesh == after.mesh) return;
    const double tol = carry_tolerance(*after.mesh);
    reanchor_layers(after.paint, *before.mesh, *after.mesh, tol);
    reanchor_seams(after.seams, *before.mesh, *after.mesh, tol);
}

void carry_merged(const SceneObject& kept, const SceneObject& other, const Affine& other_to_kept, SceneObject& merged) {
    merged.paint = kept.paint;
    merged.seams = kept.seams;
    const double tol = carry_tolerance(*merged.mesh);
    reanchor_layers(merged.paint, *kept.mesh, *merged.mesh, tol);
    reanchor_seams(merged.seams, *kept.mesh, *merged.mesh, tol);
    if (!has_surface_data(other)) return;
    Mesh moved = *other.mesh;
    moved.transform(other_to_kept);
    std::vector<PaintLayer> layers = other.paint;
    transform_layers(layers, other_to_kept);
    reanchor_layers(layers, moved, *merged.mesh, tol);
    std::set<std::string> taken;
    for (const PaintLayer& l : merged.paint) taken.insert(l.id);
    for (PaintLayer& l : layers) {
        l.id = fresh_id(l.id, taken);
        taken.insert(l.id);
        merged.paint.push_back(std::move(l));
    }
    std::vector<Seam> seams = other.seams;
    for (Seam& s : seams) transform_path(s.path, other_to_kept);
    reanchor_seams(seams, moved, *merged.mesh, tol);
    taken.clear();
    for (const Seam& s : merged.seams) taken.insert(s.id);
    for (Seam& s : seams) {
        s.id = fresh_id(s.id, taken);
        taken.insert(s.id);
        merged.seams.push_back(std::move(s));
    }
}

void carry_mirrored(const SceneObject& before, Vec3 point, Vec3 normal, SceneObject& after) {
    after.paint = before.paint;
    after.seams = before.seams;
    if (!has_surface_data(before)) return;
    const Vec3 n = (1.0 / norm(normal)) * normal;
    // Reflection x' = x − 2((x − p)·n) n as an Affine.
    Affine mirror;
    const double nn[3] = {n.x, n.y, n.z};
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) mirror.m[static_cast<std::size_t>(3 * r + c)] = (r == c ? 1.0 : 0.0) - 2 * nn[r] * nn[c];
    mirror.t = (2 * dot(point, n)) * n;
    const double tol = carry_tolerance(*after.mesh);
    auto kept_part = [&](std::vector<SurfaceAnchor>& path) {
        const std::size_t total = path.size();
        path.erase(std::remove_if(path.begin(), path.end(),
                                  [&](const SurfaceAnchor& a) { return dot(a.point - point, n) < -1e-6; }),
                   path.end());
        return path.size() == total;  // wholly on the kept side
    };
    // Paint: the kept part of every layer, plus a mirrored copy of each layer wholly kept.
    std::vector<PaintLayer> layers, mirrored;
    std::set<std::string> taken;
    for (PaintLayer l : before.paint) {
        const bool whole = kept_part(l.path);
        if (l.path.size() < (l.kind == PaintKind::Fill ? 3u : 2u)) continue;
        if (whole) {
            PaintLayer m = l;
            // A mirror image is not editable through the original's view: it keeps only its path.
            m.kind = l.kind == PaintKind::Fill ? PaintKind::Fill : PaintKind::Stroke;
            m.curve = {};
            m.points.clear();
            m.id = l.id + "_mirror";
            std::vector<PaintLayer> one{m};
            transform_layers(one, mirror);
            mirrored.push_back(std::move(one.front()));
        }
        taken.insert(l.id);
        layers.push_back(std::move(l));
    }
    for (PaintLayer& m : mirrored) {
        m.id = fresh_id(m.id, taken);
        taken.insert(m.id);
        layers.push_back(std::move(m));
    }
    // The paths are anchored on the old mesh; reanchor by closest point on the new one.
    reanchor_layers(layers, *before.mesh, *after.mesh, tol);
    after.paint = std::move(layers);

    std::vector<Seam> seams, seam_mirrors;
    taken.clear();
    for (Seam s : before.seams) {
        const bool whole = kept_part(s.path);
        if (s.path.size() < 2) continue;
        if (whole) {
            Seam m = s;
            m.id = s.id + "'";
            m.points.clear();
            m.outline = false;
            transform_path(m.path, mirror);
            std::reverse(m.path.begin(), m.path.end());  // a mirror turns the loop's orientation
            seam_mirrors.push_back(std::move(m));
        } else if (s.closed) {
            s.closed = false;  // cut open where it crossed the mirror plane
        }
        taken.insert(s.id);
        seams.push_back(std::move(s));
    }
    for (Seam& m : seam_mirrors) {
        m.id = fresh_id(m.id, taken);
        taken.insert(m.id);
        seams.push_back(std::move(m));
    }
    reanchor_seams(seams, *before.mesh, *after.mesh, tol);
    after.seams = std::move(seams);
}

}  // namespace easytoy
