#include "core/doc/pick_color.h"

#include <stb/stb_image.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include "core/doc/commands/boolean_commands.h"
#include "core/paint/paint_field.h"
#include "core/util/errors.h"

namespace easytoy {

Color pick_background_color(const Document& doc, Vec2 at) {
    const Background* bg = doc.background();
    if (!bg)
        throw InvalidInput(doc.backgrounds().empty() ? "there is no reference image to pick a colour from"
                                                     : "there is no reference image in this view to pick a colour from");
    // As the window draws it: the image centre is `center` from the world origin's projection.
    const Vec2 c = bg->center + doc.camera().to_view({0, 0, 0});
    int w = 0, h = 0, channels = 0;
    std::unique_ptr<unsigned char, void (*)(void*)> pixels(
        stbi_load_from_memory(bg->bytes.data(), static_cast<int>(bg->bytes.size()), &w, &h, &channels, 3), stbi_image_free);
    if (!pixels || w <= 0 || h <= 0) throw InvalidInput("the reference image " + bg->file_name + " cannot be decoded");
    const double width_mm = bg->width_mm, height_mm = width_mm * h / w;
    const double x = ((at.x - c.x) / width_mm + 0.5) * w, y = (0.5 - (at.y - c.y) / height_mm) * h;
    if (!(x >= 0 && x < w && y >= 0 && y < h)) {
        char buf[160];
        std::snprintf(buf, sizeof buf, "the point (%.1f, %.1f) mm is outside the reference image", at.x, at.y);
        throw InvalidInput(buf);
    }
    const unsigned char* p = pixels.get() + 3 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x));
    return Color{p[0], p[1], p[2]};
}

Color pick_surface_color(const Document& doc, Vec2 at) {
    const auto hit = pick_object(doc, at);
    if (!hit) {
        char buf[160];
        std::snprintf(buf, sizeof buf, "there is no object under the point (%.1f, %.1f) mm to pick a colour from", at.x, at.y);
        throw InvalidInput(buf);
    }
    const SceneObject& o = doc.object(hit->id);
    if (o.paint.empty()) return o.base_color;
    const PaintField field(*o.mesh, o.base_color, o.paint, 0.25);
    return field.color_at(static_cast<std::uint32_t>(hit->hit.face.idx()), hit->hit.barycentric);
}

}  // namespace easytoy

namespace easytoy {

std::optional<PaintLayerHit> paint_layer_at(const Document& doc, Vec2 at) {
    const auto hit = pick_object(doc, at);
    if (!hit) return std::nullopt;
    const SceneObject& o = doc.object(hit->id);
    const auto face = static_cast<std::uint32_t>(hit->hit.face.idx());
    // From the top: the first visible layer that changes the colour here. Each candidate is
    // evaluated alone over a base colour it cannot have (its own colour inverted).
    for (auto it = o.paint.rbegin(); it != o.paint.rend(); ++it) {
        if (!it->visible) continue;
        const Color probe{std::uint8_t(255 - it->color.r), std::uint8_t(255 - it->color.g), std::uint8_t(255 - it->color.b)};
        const std::vector<PaintLayer> one{*it};
        const PaintField field(*o.mesh, probe, one, 0.25);
        const auto& touched = field.faces_touched(0);
        if (!std::binary_search(touched.begin(), touched.end(), face)) continue;
        const Color c = field.color_at(face, hit->hit.barycentric);
        const int diff = std::abs(c.r - probe.r) + std::abs(c.g - probe.g) + std::abs(c.b - probe.b);
        const int full = std::abs(it->color.r - probe.r) + std::abs(it->color.g - probe.g) + std::abs(it->color.b - probe.b);
        if (2 * diff >= full) return PaintLayerHit{o.id, it->id};  // at least half covered
    }
    return std::nullopt;
}

}  // namespace easytoy
