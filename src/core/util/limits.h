// src/core/util/limits.h — the sizes EasyToy accepts, so an extreme number in a recipe or a file
// is refused with the limit instead of overflowing somewhere inside an algorithm (docs/recipes.md,
// "Limits"). World units are millimetres.
#pragma once
#include <cstdio>
#include <string>

namespace easytoy {

inline constexpr double kMaxPartSizeMm = 10'000;     //!< a part's extent along any axis: 10 m
inline constexpr double kMaxCoordinateMm = 100'000;  //!< a point or centre, from the origin: 100 m
inline constexpr double kMinEdgeMm = 0.01;           //!< the finest mesh edge asked for
inline constexpr double kMinPartSizeMm = 1;          //!< a primitive's size, an import's scale_to_mm
inline constexpr double kMinBlendRadiusMm = 0.5;     //!< merge's fillet (re-meshed at half of it)

//! A limit as a message shows it: "10000 mm", "0.01 mm".
inline std::string format_mm(double mm) {
    char text[32];
    std::snprintf(text, sizeof text, "%g mm", mm);
    return text;
}

}  // namespace easytoy
