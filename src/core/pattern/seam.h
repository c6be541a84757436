// src/core/pattern/seam.h — a sewing line drawn on an object's surface.
//
// Like a paint layer, a seam keeps what the user drew (points on the view plane of `view`, or
// the object whose silhouette it follows) and its `path` on the surface, which re-anchors after
// geometry changes. Patches and flat pieces are derived from an object's seams.
#pragma once
#include <string>
#include <vector>

#include "core/mesh/surface_anchor.h"
#include "core/util/geometry.h"
#include "core/view/camera.h"

namespace easytoy {

struct Seam {
    std::string id;      //!< unique within the object; also its label on the pieces ("A", "B", …)
    bool closed = false; //!< a loop (its path does not repeat the first anchor)
    std::vector<Vec2> points;  //!< as drawn, on the view plane of `view` (mm); empty for an outline
    Camera view;               //!< the camera it was drawn with
    bool outline = false;      //!< the object's silhouette seen from `view` (front/back split)
    std::vector<SurfaceAnchor> path;  //!< the surface polyline, object-local
};

//! The n-th seam label (n from 0): A, B, … Z, AA, AB, … — the one home of the naming scheme.
inline std::string seam_label(std::size_t n) {
    std::string s;
    for (std::size_t k = n + 1; k > 0; k = (k - 1) / 26) s.insert(s.begin(), static_cast<char>('A' + (k - 1) % 26));
    return s;
}

}  // namespace easytoy
