// src/core/pattern/opening.h — what the `opening` op saves with an object: the stretch of one of
// its seams left open to turn the sewn toy right side out and stuff it (issue 24). Where it lands
// on the pieces, and the default when none is saved: pattern/opening_place.h.
#pragma once
#include <string>

namespace easytoy {

//! What the `opening` op saves with an object (empty seam: the default rule).
struct SeamOpening {
    std::string seam;      //!< Seam::id
    double at = 0.5;       //!< the centre, as a fraction 0..1 of the seam's length from its first vertex
    double length_mm = 0;  //!< along the seam, > 0
    friend bool operator==(const SeamOpening&, const SeamOpening&) = default;
};

}  // namespace easytoy
