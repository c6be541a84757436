// src/core/paint/face_table.h — flat per-face geometry of a mesh for the paint module: corner
// positions, unit normals, edge neighbours, and a uniform grid to find the faces near a segment
// without testing all pairs.
//
// Faces are indexed by FaceId::idx() (the anchors' `face`); on a compact mesh that is 0..F-1.
// The table copies the geometry, so the mesh may change afterwards.
#pragma once
#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

#include "core/mesh/mesh.h"

namespace easytoy {

class FaceTable {
public:
    static constexpr std::uint32_t kNone = 0xffffffffu;

    //! O(F). Builds the grid with cells of about twice the mean edge length. The per-face rows
    //! are split over the cores (util/parallel.h); the mean edge length is summed in face order
    //! and the grid built on one thread, so the table is the same whatever the thread count.
    explicit FaceTable(const Mesh& mesh);

    std::size_t size() const { return corner_.size(); }
    bool valid(std::uint32_t f) const { return f < valid_.size() && valid_[f]; }
    const std::array<Vec3, 3>& corners(std::uint32_t f) const { return corner_[f]; }
    const std::array<std::uint32_t, 3>& vertex_ids(std::uint32_t f) const { return vid_[f]; }
    Vec3 normal(std::uint32_t f) const { return normal_[f]; }
    double area(std::uint32_t f) const { return area_[f]; }
    //! The face across edge k (corner k → corner k+1), kNone on a border.
    std::uint32_t adjacent(std::uint32_t f, int k) const { return adjacent_[f][static_cast<std::size_t>(k)]; }
    Vec3 point(std::uint32_t f, Vec3 bary) const;
    //! Centre and radius of a sphere holding the face.
    Vec3 centre(std::uint32_t f) const { return centre_[f]; }
    double radius(std::uint32_t f) const { return radius_[f]; }
    std::size_t vertex_count() const { return vertex_count_; }

    //! Appends to `out` every face whose bounding sphere comes within r of segment [a, b] (a
    //! superset of the faces within r of it). Not thread-safe (uses the table's visit stamps; the
    //! overload below takes the caller's). O(cells + hits).
    void faces_near_segment(Vec3 a, Vec3 b, double r, std::vector<std::uint32_t>& out) const;
    //! The visit stamps of a query, so that threads can query the table at once, each with its own
    //! (sized on first use: O(F)).
    struct Visits {
        std::vector<std::uint32_t> stamp;
        std::uint32_t current = 0;
    };
    //! The same with the caller's stamps: thread-safe for distinct `visits`.
    void faces_near_segment(Vec3 a, Vec3 b, double r, std::vector<std::uint32_t>& out, Visits& visits) const;

private:
    std::vector<std::array<Vec3, 3>> corner_;
    std::vector<std::array<std::uint32_t, 3>> vid_;
    std::vector<std::array<std::uint32_t, 3>> adjacent_;
    std::vector<Vec3> normal_, centre_;
    std::vector<double> area_, radius_;
    std::vector<char> valid_;
    std::size_t vertex_count_ = 0;
    // Uniform grid: cell (i, j, k) lists the faces whose bounding box meets it (CSR).
    Vec3 origin_{};
    double cell_ = 1;
    std::array<int, 3> dims_{1, 1, 1};
    std::vector<std::uint32_t> cell_start_, cell_faces_;
    mutable Visits visits_;
};

//! Distance from p to segment [a, b] and the parameter of the closest point. Inline: the paint
//! field calls it for every texel and segment near it.
inline double point_segment_distance(Vec3 p, Vec3 a, Vec3 b, double* t = nullptr) {
    const Vec3 d = b - a;
    const double dd = dot(d, d);
    double s = dd > 0 ? dot(p - a, d) / dd : 0;
    s = std::clamp(s, 0.0, 1.0);
    if (t) *t = s;
    return norm(p - (a + s * d));
}

}  // namespace easytoy

namespace easytoy {
//! Distance between segment [p, q] and triangle (a, b, c) (0 if they cross). Ericson, Real-Time
//! Collision Detection, 5.1.5 and 5.1.9.
double segment_triangle_distance(Vec3 p, Vec3 q, Vec3 a, Vec3 b, Vec3 c);
//! Distance from p to triangle (a, b, c).
double point_triangle_distance(Vec3 p, Vec3 a, Vec3 b, Vec3 c);
}  // namespace easytoy
