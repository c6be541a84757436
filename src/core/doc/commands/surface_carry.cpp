#include "core/doc/commands/surface_carry.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "core/paint/anchor.h"

namespace easytoy {

namespace {

bool has_surface_data(const SceneObject& o) { return !o.paint.empty() || !o.seams.empty() || !o.joins.empty(); }

void reanchor_seams(std::vector<Seam>& seams, const Mesh& before, const Mesh& after, double tol) {
    std::vector<std::vector<SurfaceAnchor>*> paths;
    for (Seam& s : seams) paths.push_back(&s.path);
    reanchor_paths(paths, before, after, tol);
    seams.erase(std::remove_if(seams.begin(), seams.end(),
                               [](const Seam& s) { return s.path.size() < (s.closed ? 3u : 2u); }),
                seams.end());
}

// "join 1", "join 2"… in their order.
void name_joins(std::vector<Seam>& joins) {
    for (std::size_t i = 0; i < joins.size(); ++i) joins[i].id = "join " + std::to_string(i + 1);
}

// Joins are kept whole or not at all: a loop that lost any anchor (a later merge or cut over it)
// no longer goes round where two parts meet.
void reanchor_joins(std::vector<Seam>& joins, const Mesh& before, const Mesh& after, double tol) {
    std::vector<std::size_t> sizes;
    std::vector<std::vector<SurfaceAnchor>*> paths;
    for (Seam& j : joins) {
        sizes.push_back(j.path.size());
        paths.push_back(&j.path);
    }
    reanchor_paths(paths, before, after, tol);
    std::size_t k = 0;
    joins.erase(std::remove_if(joins.begin(), joins.end(),
                               [&](const Seam& j) { return j.path.size() != sizes[k++] || j.path.size() < 3; }),
                joins.end());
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
    reanchor_joins(after.joins, *before.mesh, *after.mesh, tol);
    name_joins(after.joins);
}

void carry_merged(const SceneObject& kept, const SceneObject& other, const Affine& other_to_kept, SceneObject& merged) {
    merged.paint = kept.paint;
    merged.seams = kept.seams;
    merged.joins = kept.joins;
    const double tol = carry_tolerance(*merged.mesh);
    reanchor_layers(merged.paint, *kept.mesh, *merged.mesh, tol);
    reanchor_seams(merged.seams, *kept.mesh, *merged.mesh, tol);
    reanchor_joins(merged.joins, *kept.mesh, *merged.mesh, tol);
    name_joins(merged.joins);
    if (!has_surface_data(other)) return;
    Mesh moved = *other.mesh;
    moved.transform(other_to_kept);
    std::vector<Seam> joins = other.joins;
    for (Seam& j : joins) transform_path(j.path, other_to_kept);
    reanchor_joins(joins, moved, *merged.mesh, tol);
    for (Seam& j : joins) merged.joins.push_back(std::move(j));
    name_joins(merged.joins);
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

std::size_t carry_mirrored(const SceneObject& before, Vec3 point, Vec3 normal, SceneObject& after) {
    after.paint = before.paint;
    after.seams = before.seams;
    after.joins = before.joins;
    if (!has_surface_data(before)) return 0;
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

    // Joins: a loop on the kept side stays and gets its mirror image; a loop across the plane (a
    // trunk on the middle of a head) becomes its kept arc closed by that arc's mirror image.
    std::vector<Seam> joins, join_mirrors;
    std::size_t crossing_more = 0;  // joins across the plane more than twice: no one loop to make
    for (const Seam& j : before.joins) {
        std::vector<SurfaceAnchor> p = j.path;
        auto kept = [&](const SurfaceAnchor& a) { return dot(a.point - point, n) >= -1e-6; };
        const std::size_t n_kept = static_cast<std::size_t>(std::count_if(p.begin(), p.end(), kept));
        if (n_kept == p.size()) {
            Seam m = j;
            transform_path(m.path, mirror);
            std::reverse(m.path.begin(), m.path.end());
            joins.push_back(j);
            join_mirrors.push_back(std::move(m));
            continue;
        }
        if (n_kept < 2) continue;  // on the other side: its mirror image comes from this side
        // Start at the first kept anchor after a dropped one: the kept arc is then one run.
        std::size_t first = 0;
        for (std::size_t i = 0; i < p.size(); ++i)
            if (kept(p[i]) && !kept(p[(i + p.size() - 1) % p.size()])) first = i;
        std::rotate(p.begin(), p.begin() + static_cast<std::ptrdiff_t>(first), p.end());
        const std::size_t run = static_cast<std::size_t>(std::find_if_not(p.begin(), p.end(), kept) - p.begin());
        if (run != n_kept) {
            ++crossing_more;
            continue;
        }
        p.resize(run);
        std::vector<SurfaceAnchor> arc = p;
        transform_path(arc, mirror);
        p.insert(p.end(), arc.rbegin(), arc.rend());
        Seam whole = j;
        whole.path = std::move(p);
        joins.push_back(std::move(whole));
    }
    for (Seam& m : join_mirrors) joins.push_back(std::move(m));
    const std::size_t carried = joins.size();
    reanchor_joins(joins, *before.mesh, *after.mesh, tol);
    name_joins(joins);
    const std::size_t lost = crossing_more + (carried - joins.size());  // across more than twice, or cut
    after.joins = std::move(joins);
    return lost;
}

std::size_t add_merge_joins(SceneObject& merged, const std::vector<std::vector<Vec3>>& curves, double blend_radius_mm,
                            double spacing_mm) {
    std::vector<Seam> joins;
    for (const std::vector<Vec3>& c : curves) {
        Seam j;
        j.closed = true;
        // Resampled every spacing_mm along the loop (the curve's own points bunch where it crosses
        // the parts' edges), then put on the merged surface: the blend moved it a little.
        double total = 0;
        for (std::size_t i = 0; i < c.size(); ++i) total += norm(c[(i + 1) % c.size()] - c[i]);
        // The last sample at least half a spacing before the first (no closing segment of ~0).
        const double end = total - 0.5 * spacing_mm;
        double next = 0, start = 0;  // arc length of the next sample and of the segment's start
        for (std::size_t i = 0; i < c.size(); ++i) {
            const Vec3 a = c[i], b = c[(i + 1) % c.size()];
            const double len = norm(b - a);
            for (; next < start + len && next < end; next += spacing_mm) {
                SurfaceAnchor at;
                at.point = a + ((next - start) / len) * (b - a);
                j.path.push_back(at);
            }
            start += len;
        }
        if (j.path.size() >= 3) joins.push_back(std::move(j));
    }
    reanchor_joins(joins, Mesh{}, *merged.mesh, std::max(blend_radius_mm, carry_tolerance(*merged.mesh)));
    const std::size_t kept = joins.size();
    for (Seam& j : joins) merged.joins.push_back(std::move(j));
    name_joins(merged.joins);
    return curves.size() - kept;
}

}  // namespace easytoy
