#include "core/util/geometry.h"

#include <cstdio>
#include <numbers>

#include "core/util/errors.h"

namespace easytoy {

std::string location(Vec3 p) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "around x=%.1f, y=%.1f, z=%.1f mm", p.x, p.y, p.z);
    return buf;
}

Color parse_color(const std::string& text) {
    auto hex = [&](char ch) -> int {
        if (ch >= '0' && ch <= '9') return ch - '0';
        if (ch >= 'a' && ch <= 'f') return ch - 'a' + 10;
        if (ch >= 'A' && ch <= 'F') return ch - 'A' + 10;
        return -1;
    };
    if (text.size() != 7 || text[0] != '#')
        throw InvalidInput("colour \"" + text + "\" is not of the form #rrggbb");
    int v[6];
    for (int i = 0; i < 6; ++i) {
        v[i] = hex(text[i + 1]);
        if (v[i] < 0) throw InvalidInput("colour \"" + text + "\" has a character that is not hexadecimal");
    }
    return Color{static_cast<std::uint8_t>(v[0] * 16 + v[1]), static_cast<std::uint8_t>(v[2] * 16 + v[3]),
                 static_cast<std::uint8_t>(v[4] * 16 + v[5])};
}

std::string to_string(Color c) {
    char buf[8];
    std::snprintf(buf, sizeof buf, "#%02x%02x%02x", c.r, c.g, c.b);
    return buf;
}

double Affine::determinant() const {
    return m[0] * (m[4] * m[8] - m[5] * m[7]) - m[1] * (m[3] * m[8] - m[5] * m[6]) +
           m[2] * (m[3] * m[7] - m[4] * m[6]);
}

Affine Affine::compose(const Affine& o) const {
    Affine r;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            r.m[3 * i + j] = m[3 * i] * o.m[j] + m[3 * i + 1] * o.m[3 + j] + m[3 * i + 2] * o.m[6 + j];
    r.t = apply(o.t);
    return r;
}

Affine Affine::inverse() const {
    const double d = determinant();
    if (!(std::abs(d) > 1e-300)) throw InvalidInput("the transform is singular (a scale of zero?)");
    Affine r;
    r.m = {(m[4] * m[8] - m[5] * m[7]) / d, (m[2] * m[7] - m[1] * m[8]) / d, (m[1] * m[5] - m[2] * m[4]) / d,
           (m[5] * m[6] - m[3] * m[8]) / d, (m[0] * m[8] - m[2] * m[6]) / d, (m[2] * m[3] - m[0] * m[5]) / d,
           (m[3] * m[7] - m[4] * m[6]) / d, (m[1] * m[6] - m[0] * m[7]) / d, (m[0] * m[4] - m[1] * m[3]) / d};
    r.t = -r.apply_linear(t);
    return r;
}

Affine Affine::translation(Vec3 d) {
    Affine a;
    a.t = d;
    return a;
}

Affine Affine::scaling(Vec3 s) {
    Affine a;
    a.m = {s.x, 0, 0, 0, s.y, 0, 0, 0, s.z};
    return a;
}

Affine Affine::rotation_deg(Vec3 angles) {
    const double k = std::numbers::pi / 180.0;
    const double cx = std::cos(angles.x * k), sx = std::sin(angles.x * k);
    const double cy = std::cos(angles.y * k), sy = std::sin(angles.y * k);
    const double cz = std::cos(angles.z * k), sz = std::sin(angles.z * k);
    Affine rx, ry, rz;
    rx.m = {1, 0, 0, 0, cx, -sx, 0, sx, cx};
    ry.m = {cy, 0, sy, 0, 1, 0, -sy, 0, cy};
    rz.m = {cz, -sz, 0, sz, cz, 0, 0, 0, 1};
    return rz.compose(ry.compose(rx));
}

}  // namespace easytoy
