// src/core/pattern/arap_rest.cpp — see arap_rest.h.
#include "core/pattern/arap_rest.h"

namespace easytoy {

std::vector<RestTriangle> rest_shapes(const Patch& p) {
    std::vector<RestTriangle> out(p.triangles.size());
    for (std::size_t f = 0; f < p.triangles.size(); ++f) {
        const auto& t = p.triangles[f];
        const Vec3 a = p.positions[t[0]], b = p.positions[t[1]], c = p.positions[t[2]];
        const Vec3 e1 = normalized(b - a);
        const Vec3 nrm = cross(b - a, c - a);
        const Vec3 e2 = normalized(cross(normalized(nrm), e1));
        const double q[3][2] = {{0, 0}, {norm(b - a), 0}, {dot(c - a, e1), dot(c - a, e2)}};
        RestTriangle& r = out[f];
        for (int k = 0; k < 3; ++k) {
            const int i = (k + 1) % 3, j = (k + 2) % 3;
            r.x[k][0] = q[j][0] - q[i][0];
            r.x[k][1] = q[j][1] - q[i][1];
        }
        const double area2 = norm(nrm);
        const double scale = dot(b - a, b - a) + dot(c - a, c - a) + dot(c - b, c - b);
        for (int k = 0; k < 3; ++k) {
            // cot of corner k = (u·v)/|u×v| with u, v the edges leaving it (|u×v| = 2·area):
            // t[k] → t[k+1] is x[k+2], t[k] → t[k+2] is −x[k+1].
            const double* u = r.x[(k + 2) % 3];
            const double* v = r.x[(k + 1) % 3];
            const double d = -(u[0] * v[0] + u[1] * v[1]);
            // A degenerate triangle (a seam cut close to a vertex) carries no stiffness.
            r.w[k] = area2 > 1e-12 * scale ? 0.5 * d / area2 : 0.0;
        }
    }
    return out;
}

}  // namespace easytoy
