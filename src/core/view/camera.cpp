#include "core/view/camera.h"

#include <nlohmann/json.hpp>

#include <numbers>

#include "core/util/errors.h"

namespace easytoy {

ViewPreset parse_view_preset(const std::string& name) {
    if (name == "front") return ViewPreset::Front;
    if (name == "back") return ViewPreset::Back;
    if (name == "left") return ViewPreset::Left;
    if (name == "right") return ViewPreset::Right;
    if (name == "top") return ViewPreset::Top;
    if (name == "bottom") return ViewPreset::Bottom;
    throw InvalidInput("unknown view preset \"" + name + "\" (front, back, left, right, top or bottom)");
}

std::string to_string(ViewPreset preset) {
    switch (preset) {
        case ViewPreset::Front: return "front";
        case ViewPreset::Back: return "back";
        case ViewPreset::Left: return "left";
        case ViewPreset::Right: return "right";
        case ViewPreset::Top: return "top";
        case ViewPreset::Bottom: return "bottom";
    }
    return "front";
}

namespace {
// Rotates p about the unit axis a by angle (radians), right-handed (Rodrigues).
Vec3 rotate(Vec3 p, Vec3 a, double angle) {
    const double c = std::cos(angle), s = std::sin(angle);
    return c * p + s * cross(a, p) + (1 - c) * dot(a, p) * a;
}
}  // namespace

void Camera::frame(Vec3& u, Vec3& v, Vec3& w) const {
    switch (preset) {
        case ViewPreset::Front: u = {1, 0, 0}, v = {0, 1, 0}; break;
        case ViewPreset::Back: u = {-1, 0, 0}, v = {0, 1, 0}; break;
        case ViewPreset::Right: u = {0, 0, -1}, v = {0, 1, 0}; break;
        case ViewPreset::Left: u = {0, 0, 1}, v = {0, 1, 0}; break;
        case ViewPreset::Top: u = {1, 0, 0}, v = {0, 0, -1}; break;
        case ViewPreset::Bottom: u = {1, 0, 0}, v = {0, 0, 1}; break;
    }
    const double k = std::numbers::pi / 180.0;
    if (yaw_deg != 0) {
        u = rotate(u, {0, 1, 0}, yaw_deg * k);
        v = rotate(v, {0, 1, 0}, yaw_deg * k);
    }
    if (pitch_deg != 0) {
        // Rotating by −pitch about u moves w towards +v: the camera rises and looks down.
        v = rotate(v, u, -pitch_deg * k);
    }
    w = cross(u, v);
}

Vec3 Camera::u_axis() const {
    Vec3 u, v, w;
    frame(u, v, w);
    return u;
}
Vec3 Camera::v_axis() const {
    Vec3 u, v, w;
    frame(u, v, w);
    return v;
}
Vec3 Camera::w_axis() const {
    Vec3 u, v, w;
    frame(u, v, w);
    return w;
}

Vec3 Camera::to_world(Vec2 uv, double d) const {
    Vec3 u, v, w;
    frame(u, v, w);
    return target + uv.x * u + uv.y * v + d * w;
}

Vec2 Camera::to_view(Vec3 p) const {
    Vec3 u, v, w;
    frame(u, v, w);
    const Vec3 d = p - target;
    return {dot(d, u), dot(d, v)};
}

double Camera::depth(Vec3 p) const { return dot(p - target, w_axis()); }

Ray Camera::ray(Vec2 uv) const { return {to_world(uv, kEyeDistanceMm), -w_axis()}; }

nlohmann::json Camera::to_json() const {
    return {{"preset", to_string(preset)}, {"yaw_deg", yaw_deg}, {"pitch_deg", pitch_deg},
            {"zoom", zoom},                {"target", {target.x, target.y, target.z}}};
}

Camera Camera::from_json(const nlohmann::json& j) {
    Camera c;
    try {
        c.preset = parse_view_preset(j.at("preset").get<std::string>());
        c.yaw_deg = j.value("yaw_deg", 0.0);
        c.pitch_deg = j.value("pitch_deg", 0.0);
        c.zoom = j.value("zoom", 1.0);
        if (j.contains("target")) {
            auto t = j.at("target").get<std::vector<double>>();
            if (t.size() != 3) throw InvalidInput("camera target must have 3 numbers");
            c.target = {t[0], t[1], t[2]};
        }
    } catch (const nlohmann::json::exception& e) {
        throw InvalidInput(std::string("bad camera: ") + e.what());
    }
    if (!(c.zoom > 0) || !std::isfinite(c.zoom)) throw InvalidInput("camera zoom must be a positive number");
    return c;
}

}  // namespace easytoy
