#include "core/ops/deform_articulate.h"

#include "core/ops/deform_articulate_phases.h"

#include <cmath>
#include <cstdint>
#include <limits>

#include "core/ops/deform_disk.h"
#include "core/ops/geodesic.h"
#include "core/util/errors.h"

namespace easytoy {

double articulate_angle(Vec2 joint, Vec2 bone_end, Vec2 to) {
    const Vec2 a = bone_end - joint, b = to - joint;
    if (!(norm(a) > 0) || !(norm(b) > 0)) return 0;
    return std::atan2(cross(a, b), dot(a, b));
}

double articulate_weight(double s, double band) {
    if (!(band > 0)) return s > 0 ? 1.0 : 0.0;
    const double t = s / band + 0.5;
    if (t <= 0) return 0;
    if (t >= 1) return 1;
    return t * t * t * (t * (6 * t - 15) + 10);  // C² smoothstep
}

namespace articulate_detail {

std::vector<double> along_bone(const Mesh& mesh, const Affine& to_view, Vec2 joint, Vec2 dir) {
    const SurfaceMesh& sm = mesh.surface();
    std::vector<double> s(sm.num_vertices(), -std::numeric_limits<double>::infinity());
    for (VertexId v : sm.vertices()) {
        const Vec3 p = to_view.apply(mesh.position(v));
        s[v.idx()] = dot(Vec2{p.x, p.y} - joint, dir);
    }
    return s;
}

std::vector<VertexId> part_beyond_joint(const Mesh& mesh, const Affine& to_view, const std::vector<double>& s,
                                        double band, Vec2 bone_end, std::optional<VertexId> seed) {
    const SurfaceMesh& sm = mesh.surface();
    const std::size_t n = sm.num_vertices();
    const double lower = -0.5 * band;
    std::vector<VertexId> out;
    VertexId start;
    bool have_start = seed && seed->idx() < n && !sm.is_removed(*seed) && s[seed->idx()] > lower;
    if (have_start) start = *seed;
    else {
        double best = std::numeric_limits<double>::infinity();
        for (VertexId v : sm.vertices()) {
            if (!(s[v.idx()] > lower)) continue;
            const Vec3 p = to_view.apply(mesh.position(v));
            const double d = norm(Vec2{p.x, p.y} - bone_end);
            if (d < best) best = d, start = v, have_start = true;
        }
    }
    if (!have_start) throw InvalidInput("no part of the object lies beyond the joint in the bone's direction");
    std::vector<std::uint8_t> seen(n, 0);
    seen[start.idx()] = 1;
    out.push_back(start);
    for (std::size_t i = 0; i < out.size(); ++i) {
        if (sm.is_isolated(out[i])) continue;
        for (VertexId w : CGAL::vertices_around_target(sm.halfedge(out[i]), sm))
            if (!seen[w.idx()] && s[w.idx()] > lower) {
                seen[w.idx()] = 1;
                out.push_back(w);
            }
    }
    return out;
}

double width_at_joint(const Mesh& mesh, const Affine& to_view, const std::vector<VertexId>& part,
                      const std::vector<double>& s, double band, Vec2 joint, Vec2 dir) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    const Vec2 across{-dir.y, dir.x};
    for (VertexId v : part)
        if (std::abs(s[v.idx()]) <= 0.5 * band) {
            const Vec3 p = to_view.apply(mesh.position(v));
            const double t = dot(Vec2{p.x, p.y} - joint, across);
            lo = std::min(lo, t), hi = std::max(hi, t);
        }
    return hi - lo;
}

std::vector<VertexId> checked_selection(const Mesh& mesh, const std::vector<VertexId>& selection) {
    const SurfaceMesh& sm = mesh.surface();
    for (VertexId v : selection)
        if (v.idx() >= sm.num_vertices() || sm.is_removed(v))
            throw InvalidInput("the selection names vertex " + std::to_string(v.idx()) + ", which is not in the mesh");
    return selection;
}

std::vector<double> rim_fade(const Mesh& mesh, const std::vector<VertexId>& part, double band, const Affine& to_view) {
    const SurfaceMesh& sm = mesh.surface();
    const std::size_t n = sm.num_vertices();
    std::vector<std::uint8_t> chosen(n, 0);
    for (VertexId v : part) chosen[v.idx()] = 1;
    std::vector<VertexId> rim;
    for (VertexId v : part) {
        if (sm.is_isolated(v)) continue;
        bool on_rim = false;
        for (VertexId w : CGAL::vertices_around_target(sm.halfedge(v), sm)) on_rim = on_rim || !chosen[w.idx()];
        if (on_rim) rim.push_back(v);
    }
    std::vector<double> fade;
    if (rim.empty()) return fade;
    fade.assign(n, 1.0);
    // View coordinates are the world's, turned: the same millimetres.
    const GeodesicDisk near_rim = geodesic_disk(mesh, rim, band, to_view);
    for (std::size_t i = 0; i < near_rim.vertices.size(); ++i)
        fade[near_rim.vertices[i].idx()] = articulate_weight(near_rim.distances[i] - 0.5 * band, band);
    return fade;
}

bool is_similarity(const Affine& a) {
    const auto& l = a.m;
    const Vec3 c0{l[0], l[3], l[6]}, c1{l[1], l[4], l[7]}, c2{l[2], l[5], l[8]};
    const double k = dot(c0, c0), tol = 1e-12 * k;
    return std::abs(dot(c1, c1) - k) <= tol && std::abs(dot(c2, c2) - k) <= tol && std::abs(dot(c0, c1)) <= tol &&
           std::abs(dot(c0, c2)) <= tol && std::abs(dot(c1, c2)) <= tol;
}

}  // namespace articulate_detail

ArticulateSelection::ArticulateSelection(const Mesh& mesh, const Affine& to_view, Vec2 joint, Vec2 bone_end,
                                         std::optional<VertexId> seed, const std::vector<VertexId>* selection,
                                         const ArticulateOptions& options)
    : joint_(joint), bone_end_(bone_end), to_view_(to_view), from_view_(to_view.inverse()) {
    using namespace articulate_detail;
    const Vec2 bone = bone_end - joint;
    const double length = norm(bone);
    if (!(length > 1e-6))
        throw InvalidInput("the bone is too short: its end must be away from the joint");
    if (!(options.band_mm >= 0) || !std::isfinite(options.band_mm))
        throw InvalidInput("the blending band must be zero or a positive width (mm)");
    band_ = options.band_mm > 0 ? options.band_mm : 0.4 * length;
    const Vec2 dir = (1.0 / length) * bone;

    std::vector<VertexId> part;
    if (selection) {
        part = checked_selection(mesh, *selection);
    } else {
        // The side beyond the joint: the vertices past the band's near edge, and of those only the
        // piece of surface connected to the bone end (not the other arm that the line also cuts).
        const std::vector<double> s = along_bone(mesh, to_view_, joint, dir);
        part = part_beyond_joint(mesh, to_view_, s, band_, bone_end, seed);
        // A band much narrower than the limb folds its inner side: by default the band is at
        // least as wide as the part is thick where the joint cuts it (on the screen).
        if (!(options.band_mm > 0)) {
            const double width = width_at_joint(mesh, to_view_, part, s, band_, joint, dir);
            if (width > band_) {
                band_ = width;
                part = part_beyond_joint(mesh, to_view_, s, band_, bone_end, seed);
            }
        }
    }
    // An explicit selection may end beyond the band: its vertices then fade in over one band width
    // of geodesic distance from its rim, so the turn does not fold the surface there either.
    const std::vector<double> fade = selection && band_ > 0 ? rim_fade(mesh, part, band_, to_view_) : std::vector<double>{};
    weigh(mesh, part, dir, fade);
    split_normals(mesh);
}

void ArticulateSelection::weigh(const Mesh& mesh, const std::vector<VertexId>& part, Vec2 dir,
                                const std::vector<double>& fade) {
    for (VertexId v : part) {
        const Vec3 p = to_view_.apply(mesh.position(v));
        const double w = articulate_weight(dot(Vec2{p.x, p.y} - joint_, dir), band_) * (fade.empty() ? 1.0 : fade[v.idx()]);
        if (!(w > 0)) continue;
        vertices_.push_back(v);
        weights_.push_back(w);
        original_view_.push_back(p);
    }
    if (vertices_.empty()) throw InvalidInput("no vertex of the selection lies beyond the joint");
}

void ArticulateSelection::split_normals(const Mesh& mesh) {
    // A vertex turning rigidly with its whole one-ring keeps its normal turned; every other vertex
    // touched by the move is recomputed from its faces. That needs the turn to be rigid in local
    // coordinates too: L a similarity (Lᵀ L = k I), as it is for unscaled or uniformly scaled
    // objects; otherwise angles change and all recompute.
    const SurfaceMesh& sm = mesh.surface();
    const bool similar = articulate_detail::is_similarity(to_view_);
    std::vector<std::uint8_t> full(sm.num_vertices(), 0);
    for (std::size_t i = 0; i < vertices_.size(); ++i)
        if (similar && weights_[i] == 1.0) full[vertices_[i].idx()] = 1;
    std::vector<VertexId> others;
    for (VertexId v : with_one_ring(mesh, vertices_)) {
        bool rigid = full[v.idx()] && !sm.is_isolated(v);
        if (rigid)
            for (VertexId w : CGAL::vertices_around_target(sm.halfedge(v), sm)) rigid = rigid && full[w.idx()];
        if (rigid) {
            rigid_.push_back(v);
            rigid_normals_.push_back(vertex_normal(mesh, v));
        } else {
            others.push_back(v);
        }
    }
    blended_normals_ = NormalPatch(mesh, std::move(others));
}

void ArticulateSelection::update_normals(const Mesh& mesh, double angle, std::vector<Vec3>& normals) const {
    blended_normals_.update(mesh, normals);
    // The local map of a rigid vertex is x ↦ L⁻¹ R L x (L: local → view, R: the turn about the
    // view's depth axis); normals map by its inverse transpose, Lᵀ R L⁻ᵀ (R is orthogonal).
    const double c = std::cos(angle), s = std::sin(angle);
    const auto& l = to_view_.m;      // rows of L
    const auto& li = from_view_.m;   // rows of L⁻¹
    auto apply_n = [&](Vec3 n) {
        // y = L⁻ᵀ n (columns of L⁻¹ dotted with n), then R y, then Lᵀ (R y).
        const Vec3 y{li[0] * n.x + li[3] * n.y + li[6] * n.z, li[1] * n.x + li[4] * n.y + li[7] * n.z,
                     li[2] * n.x + li[5] * n.y + li[8] * n.z};
        const Vec3 r{c * y.x - s * y.y, s * y.x + c * y.y, y.z};
        return normalized(Vec3{l[0] * r.x + l[3] * r.y + l[6] * r.z, l[1] * r.x + l[4] * r.y + l[7] * r.z,
                               l[2] * r.x + l[5] * r.y + l[8] * r.z});
    };
    if (normals.size() < mesh.surface().num_vertices()) normals.resize(mesh.surface().num_vertices());
    for (std::size_t i = 0; i < rigid_.size(); ++i) normals[rigid_[i].idx()] = apply_n(rigid_normals_[i]);
}

void ArticulateSelection::apply(Mesh& mesh, double angle) const {
    for (std::size_t i = 0; i < vertices_.size(); ++i) {
        const Vec3 p = original_view_[i];
        const double a = weights_[i] * angle;
        const double c = std::cos(a), s = std::sin(a);
        const double x = p.x - joint_.x, y = p.y - joint_.y;
        const Vec3 q{joint_.x + c * x - s * y, joint_.y + s * x + c * y, p.z};
        mesh.set_position(vertices_[i], from_view_.apply(q));
    }
}

}  // namespace easytoy
