// src/core/util/geometry.h — small value types shared by every module (no CGAL here, so that
// headers that only pass points around stay cheap to include).
#pragma once
#include <array>
#include <cmath>
#include <cstdint>
#include <string>

namespace easytoy {

struct Vec2 {
    double x = 0, y = 0;
    friend Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
    friend Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
    friend Vec2 operator*(double s, Vec2 a) { return {s * a.x, s * a.y}; }
    friend bool operator==(Vec2 a, Vec2 b) = default;
};
inline double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
inline double cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }
inline double norm(Vec2 a) { return std::sqrt(dot(a, a)); }

struct Vec3 {
    double x = 0, y = 0, z = 0;
    double& operator[](int i) { return i == 0 ? x : (i == 1 ? y : z); }
    double operator[](int i) const { return i == 0 ? x : (i == 1 ? y : z); }
    friend Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
    friend Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
    friend Vec3 operator-(Vec3 a) { return {-a.x, -a.y, -a.z}; }
    friend Vec3 operator*(double s, Vec3 a) { return {s * a.x, s * a.y, s * a.z}; }
    friend Vec3 operator*(Vec3 a, double s) { return {s * a.x, s * a.y, s * a.z}; }
    friend bool operator==(Vec3 a, Vec3 b) = default;
};
inline double dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline Vec3 cross(Vec3 a, Vec3 b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline double norm(Vec3 a) { return std::sqrt(dot(a, a)); }
inline Vec3 normalized(Vec3 a) {
    const double n = norm(a);
    return n > 0 ? (1.0 / n) * a : Vec3{};
}

//! An sRGB colour, 8 bits per channel. Text form "#rrggbb".
struct Color {
    std::uint8_t r = 200, g = 200, b = 200;
    friend bool operator==(Color, Color) = default;
};
//! Parses "#rrggbb"; throws InvalidInput naming the text otherwise.
Color parse_color(const std::string& text);
std::string to_string(Color c);

//! Affine map x -> M x + t with M a 3x3 matrix (row-major). Identity by default.
struct Affine {
    std::array<double, 9> m{1, 0, 0, 0, 1, 0, 0, 0, 1};
    Vec3 t{};
    Vec3 apply(Vec3 p) const {
        return {m[0] * p.x + m[1] * p.y + m[2] * p.z + t.x, m[3] * p.x + m[4] * p.y + m[5] * p.z + t.y,
                m[6] * p.x + m[7] * p.y + m[8] * p.z + t.z};
    }
    Vec3 apply_linear(Vec3 p) const {
        return {m[0] * p.x + m[1] * p.y + m[2] * p.z, m[3] * p.x + m[4] * p.y + m[5] * p.z,
                m[6] * p.x + m[7] * p.y + m[8] * p.z};
    }
    bool is_identity() const { return *this == Affine{}; }
    double determinant() const;
    //! this ∘ other: first other, then this.
    Affine compose(const Affine& other) const;
    //! Throws InvalidInput if the map is singular.
    Affine inverse() const;
    static Affine translation(Vec3 d);
    static Affine scaling(Vec3 s);
    //! Rotation by Euler angles in degrees, applied about x, then y, then z (world axes).
    static Affine rotation_deg(Vec3 angles);
    friend bool operator==(const Affine&, const Affine&) = default;
};

//! "around x=1.0, y=-2.5, z=30.2 mm" (one decimal): where something is, for messages.
std::string location(Vec3 p);

}  // namespace easytoy
