// src/core/pattern/guide_ink.h — the colour a piece guide (pattern/piece_guide.h) is drawn in on
// the sheets: its paint colour, darkened when it is light (luminance over 0.55) so that a pale
// appliqué's placement still shows on the fabric's light fill.
#pragma once
#include <cstdint>

#include "core/util/geometry.h"

namespace easytoy {

inline Color guide_ink(Color c) {
    const double y = (0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b) / 255.0;
    if (y <= 0.55) return c;
    const double k = 0.55 / y;  // the same hue, darker
    auto dim = [k](std::uint8_t v) { return static_cast<std::uint8_t>(v * k * 0.8); };
    return {dim(c.r), dim(c.g), dim(c.b)};
}

}  // namespace easytoy
