#include "core/mesh/symmetry_plane.h"

#include <algorithm>
#include <vector>

#include "core/mesh/pick.h"

namespace easytoy {

std::vector<SymmetryPlane> find_symmetry_planes(const Mesh& mesh, double tolerance_mm, double fraction) {
    const SurfaceMesh& sm = mesh.surface();
    if (sm.number_of_faces() == 0) return {};
    std::vector<Vec3> points;
    for (VertexId v : sm.vertices()) points.push_back(mesh.position(v));
    if (!(tolerance_mm > 0)) {
        double sum = 0;
        std::size_t n = 0;
        for (EdgeId e : sm.edges()) sum += norm(mesh.position(sm.vertex(e, 0)) - mesh.position(sm.vertex(e, 1))), ++n;
        tolerance_mm = n ? 0.5 * sum / static_cast<double>(n) : 0.0;
    }
    const std::size_t step = std::max<std::size_t>(1, points.size() / 500);
    const MeshPicker picker(mesh);
    std::vector<SymmetryPlane> found;
    auto bounds = mesh.bounds();
    for (int axis = 0; axis < 3; ++axis) {
        std::vector<double> c;
        double mean = 0;
        for (const Vec3& p : points) c.push_back(p[axis]), mean += p[axis];
        mean /= static_cast<double>(points.size());
        std::nth_element(c.begin(), c.begin() + static_cast<long>(c.size() / 2), c.end());
        const double lo = bounds.first[axis], hi = bounds.second[axis];
        std::vector<double> offsets{c[c.size() / 2], mean, 0.5 * (lo + hi)};
        if (lo < 0 && hi > 0) offsets.push_back(0.0);  // symmetrize's plane through the origin
        double best_on_axis = -1;
        for (const double offset : offsets) {
            SymmetryPlane plane{axis, offset, 0};
            std::size_t on = 0, tried = 0;
            for (std::size_t i = 0; i < points.size(); i += step, ++tried) {
                const Vec3 m = plane.mirror(points[i]);
                if (norm(picker.closest_point(m).point - m) <= tolerance_mm) ++on;
            }
            plane.fraction = static_cast<double>(on) / static_cast<double>(std::max<std::size_t>(tried, 1));
            if (plane.fraction >= fraction) {
                if (!(plane.fraction > best_on_axis)) continue;
                best_on_axis = plane.fraction;
                if (!found.empty() && found.back().axis == axis) found.back() = plane;
                else found.push_back(plane);
            }
        }
    }
    std::stable_sort(found.begin(), found.end(), [](const SymmetryPlane& a, const SymmetryPlane& b) { return a.fraction > b.fraction; });
    return found;
}

std::optional<SymmetryPlane> find_symmetry_plane(const Mesh& mesh, double tolerance_mm, double fraction) {
    const std::vector<SymmetryPlane> found = find_symmetry_planes(mesh, tolerance_mm, fraction);
    if (found.empty()) return std::nullopt;
    return found.front();
}

}  // namespace easytoy
