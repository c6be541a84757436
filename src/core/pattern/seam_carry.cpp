// src/core/pattern/seam_carry.cpp — see seam_carry.h.
#include "core/pattern/seam_carry.h"

#include <algorithm>
#include <cmath>

#include "core/mesh/normals.h"
#include "core/ops/band.h"
#include "core/pattern/seam_anchor.h"
#include "core/util/errors.h"

namespace easytoy {

std::vector<Seam> carried(std::vector<Seam> seams, const Mesh& to, const std::vector<Vec3>& to_normals,
                          const MeshPicker& picker) {
    for (Seam& s : seams)
        for (SurfaceAnchor& a : s.path) a = anchor_on_face(to, to_normals, picker.closest_point(a.point).face, a.point);
    return seams;
}

namespace {

// An end this close to a seam (in the copy's mean edges) is put on it: seam_cut takes a vertex
// within 5 % of an edge, so the copy's cut had joined it there.
constexpr double kJoinFraction = 0.06;
// Anchors of a proposal closer than this (in the mesh's mean edges) are one (as suggest_seams'
// own kMinAnchorGap).
constexpr double kThinFraction = 0.1;

// A proposal of the coarse search ending on an existing seam ends at an anchor of that seam's
// coarse copy: it gets the seam's own anchor back, so that it ends exactly on the seam.
void snap_ends_to(std::vector<Seam>& proposals, const std::vector<Seam>& existing_coarse,
                  const std::vector<Seam>& existing) {
    for (Seam& p : proposals) {
        if (p.closed || p.path.empty()) continue;
        for (SurfaceAnchor* end : {&p.path.front(), &p.path.back()})
            for (std::size_t i = 0; i < existing.size(); ++i)
                for (std::size_t k = 0; k < existing_coarse[i].path.size(); ++k)
                    if (existing_coarse[i].path[k].point == end->point) *end = existing[i].path[k];
    }
}

// Seam ends that the coarse cut joined to a seam passing within a fraction of a coarse edge of
// them (seam_cut takes a vertex or an edge that close: a dart's tip 0.07 mm from a seam closed a
// piece off there) are put on that seam here, where the finer mesh would leave the gap open and
// the pieces joined: the end moves to its nearest point on the other seam's polyline, which gets
// that anchor too (or the end takes the seam's own anchor when one is as close). The first `fixed`
// seams (the user's) are not changed: an end joins them at their nearer anchor.
void join_near_ends(std::vector<Seam>& seams, std::size_t fixed, double gap, const Mesh& mesh,
                    const std::vector<Vec3>& normals, const MeshPicker& picker) {
    for (std::size_t k = fixed; k < seams.size(); ++k) {
        if (seams[k].closed || seams[k].path.size() < 2) continue;
        for (int which = 0; which < 2; ++which) {
            const SurfaceAnchor end = which ? seams[k].path.back() : seams[k].path.front();
            std::size_t best_seam = seams.size(), best_segment = 0;
            double best_d = gap, best_t = 0;
            bool on_anchor = false;
            for (std::size_t j = 0; j < seams.size() && !on_anchor; ++j) {
                if (j == k) continue;
                const auto& path = seams[j].path;
                const std::size_t n = path.size(), segments = seams[j].closed ? n : n - 1;
                on_anchor = std::find(path.begin(), path.end(), end) != path.end();
                for (std::size_t i = 0; i < segments && !on_anchor; ++i) {
                    const Vec3 o = path[i].point, e = path[(i + 1) % n].point - o;
                    const double t = std::clamp(dot(end.point - o, e) / std::max(dot(e, e), 1e-300), 0.0, 1.0);
                    if (const double d = norm(o + t * e - end.point); d < best_d)
                        best_d = d, best_seam = j, best_segment = i, best_t = t;
                }
            }
            if (on_anchor || best_seam == seams.size()) continue;
            auto& path = seams[best_seam].path;
            const std::size_t n = path.size();
            const SurfaceAnchor& a = path[best_segment];
            const SurfaceAnchor& b = path[(best_segment + 1) % n];
            SurfaceAnchor joint;
            if (best_seam < fixed) {
                joint = best_t < 0.5 ? a : b;
            } else if (best_t * norm(b.point - a.point) < 0.1 * gap) {
                joint = a;
            } else if ((1 - best_t) * norm(b.point - a.point) < 0.1 * gap) {
                joint = b;
            } else {
                const Vec3 q = a.point + best_t * (b.point - a.point);
                joint = anchor_on_face(mesh, normals, picker.closest_point(q).face, q);
                path.insert(path.begin() + static_cast<std::ptrdiff_t>(best_segment + 1), joint);
            }
            (which ? seams[k].path.back() : seams[k].path.front()) = joint;
        }
    }
}

// Anchors of the proposals (seams `fixed` on) closer than `gap` to the one kept before them are
// dropped, as drop_close_anchors does, except where a seam ends (a junction), which is kept and
// its too-close neighbour dropped instead. Two crossings of a coarse edge a hair apart (the
// section passing by a coarse vertex) came back 0.09 mm apart on the mesh, with a dart ending on
// one of them: the seam cut there left a stretch of 0.014 mm between pieces, "3.3 % apart".
void thin_anchors(std::vector<Seam>& seams, std::size_t fixed, double gap) {
    std::vector<SurfaceAnchor> ends;
    for (const Seam& s : seams)
        if (!s.closed && !s.path.empty()) ends.push_back(s.path.front()), ends.push_back(s.path.back());
    auto junction = [&ends](const SurfaceAnchor& a) { return std::find(ends.begin(), ends.end(), a) != ends.end(); };
    for (std::size_t k = fixed; k < seams.size(); ++k) {
        Seam& s = seams[k];
        if (s.path.size() < 3) continue;
        std::vector<SurfaceAnchor> kept{s.path.front()};
        for (std::size_t i = 1; i < s.path.size(); ++i) {
            const SurfaceAnchor& a = s.path[i];
            const bool last = i + 1 == s.path.size(), held = last || junction(a);
            if (norm(a.point - kept.back().point) >= gap) {
                kept.push_back(a);
            } else if (held && kept.size() > 1 && !junction(kept.back())) {
                kept.back() = a;
            } else if (held) {
                kept.push_back(a);  // two junctions (or an end) that close: both stay
            }
        }
        if (s.closed && kept.size() > 3 && norm(kept.back().point - kept.front().point) < gap && !junction(kept.back()))
            kept.pop_back();
        if (kept.size() >= (s.closed ? 3u : 2u)) s.path = std::move(kept);
    }
}

}  // namespace

Mesh coarse_copy(const Mesh& mesh, std::size_t faces, double crease_angle_deg) {
    double area = 0;
    for (FaceId f : mesh.surface().faces()) {
        const auto c = mesh.corners(f);
        area += 0.5 * norm(cross(mesh.position(c[1]) - mesh.position(c[0]), mesh.position(c[2]) - mesh.position(c[0])));
    }
    const double edge = std::sqrt(4 * area / (std::sqrt(3.0) * static_cast<double>(faces)));
    Mesh coarse = mesh;
    const std::vector<FaceId> all(coarse.surface().faces().begin(), coarse.surface().faces().end());
    try {
        if (!remesh_patch(coarse, all, edge, 3, nullptr, crease_angle_deg)) return {};
    } catch (const Error&) {
        return {};
    }
    coarse.compact();
    return coarse;
}


std::vector<Seam> carry_back(const std::vector<Seam>& proposals, const Mesh& coarse,
                             const std::vector<Seam>& existing_coarse, const std::vector<Seam>& existing,
                             const Mesh& mesh) {
    const std::vector<Vec3> normals = vertex_normals(mesh);
    const MeshPicker picker(mesh);
    std::vector<Seam> moved = carried(proposals, mesh, normals, picker);
    snap_ends_to(moved, existing_coarse, existing);
    std::vector<Seam> all = existing;
    all.insert(all.end(), moved.begin(), moved.end());
    join_near_ends(all, existing.size(), kJoinFraction * mean_edge_length(coarse), mesh, normals, picker);
    thin_anchors(all, existing.size(), kThinFraction * mean_edge_length(mesh));
    return {all.begin() + static_cast<std::ptrdiff_t>(existing.size()), all.end()};
}

}  // namespace easytoy
