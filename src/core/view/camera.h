// src/core/view/camera.h — the parallel-projection camera and the one exact mapping between the
// view plane and the world that every tool, command and recipe step uses.
//
// View-plane coordinates (u, v) are millimetres on the screen plane, origin at the view centre
// (the camera's target), u to the right, v up. w = u × v points from the scene towards the viewer.
// Presets, as (u, v) in world axes: front (x, y) looking along −z; back (−x, y); right (−z, y),
// camera on +x; left (z, y), camera on −x; top (x, −z), camera on +y; bottom (x, z), camera on −y.
// yaw_deg turns the camera about the world y axis (positive: counter-clockwise seen from above),
// then pitch_deg about its own u axis (positive: the camera rises and looks down), both after the
// preset. Zoom only changes how many pixels a millimetre takes on screen, never the mapping.
#pragma once
#include <nlohmann/json_fwd.hpp>

#include <string>

#include "core/util/geometry.h"

namespace easytoy {

enum class ViewPreset { Front, Back, Left, Right, Top, Bottom };

//! "front"... -> preset; throws InvalidInput naming the text otherwise.
ViewPreset parse_view_preset(const std::string& name);
std::string to_string(ViewPreset preset);

struct Ray {
    Vec3 origin;
    Vec3 direction;  //!< unit length
};

class Camera {
public:
    ViewPreset preset = ViewPreset::Front;
    double yaw_deg = 0;
    double pitch_deg = 0;
    double zoom = 1;  //!< magnification; at 1 the viewport shows kDefaultViewHeightMm vertically
    Vec3 target{};    //!< world point at the view centre

    static constexpr double kDefaultViewHeightMm = 300.0;
    //! Distance from the target to the ray origins: far outside any toy.
    static constexpr double kEyeDistanceMm = 1.0e5;

    Vec3 u_axis() const;  //!< screen right, in world coordinates (unit)
    Vec3 v_axis() const;  //!< screen up (unit)
    Vec3 w_axis() const;  //!< towards the viewer (unit); the view direction is −w

    //! World point at view-plane (u, v) and depth w (along w_axis, 0 = the target's plane).
    Vec3 to_world(Vec2 uv, double depth = 0) const;
    //! View-plane coordinates of a world point (its orthogonal projection).
    Vec2 to_view(Vec3 p) const;
    //! Signed distance of p along w from the target's plane (larger = nearer the viewer).
    double depth(Vec3 p) const;
    //! The picking ray through (u, v): starts far in front of the scene, goes along −w.
    Ray ray(Vec2 uv) const;

    //! Visible height of the view in mm at the current zoom.
    double view_height_mm() const { return kDefaultViewHeightMm / zoom; }

    nlohmann::json to_json() const;
    //! Reads what to_json() writes; throws InvalidInput on bad fields.
    static Camera from_json(const nlohmann::json& j);
    friend bool operator==(const Camera&, const Camera&) = default;

private:
    void frame(Vec3& u, Vec3& v, Vec3& w) const;
};

}  // namespace easytoy
