// src/core/pattern/pattern_png.cpp — see pattern_png.h for the contract.
#include "core/pattern/pattern_png.h"

#include <cairo.h>

#include <algorithm>
#include <cmath>

#include "core/pattern/pattern_cairo.h"
#include "core/util/atomic_file.h"
#include "core/util/errors.h"

namespace easytoy {

namespace {

constexpr double kSheetGapMm = 20;
constexpr int kMaxSide = 20000;

cairo_status_t append(void* closure, const unsigned char* data, unsigned int length) {
    static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
    return CAIRO_STATUS_SUCCESS;
}

}  // namespace

std::string pattern_png(const std::vector<Sheet>& sheets, double px_per_mm) {
    double width = 0, height = 0;
    for (const Sheet& s : sheets) width = std::max(width, s.width_mm), height += s.height_mm;
    if (sheets.size() > 1) height += kSheetGapMm * static_cast<double>(sheets.size() - 1);
    if (!(px_per_mm > 0) || width * px_per_mm > kMaxSide || height * px_per_mm > kMaxSide)
        throw InvalidInput("png preview: " + std::to_string(px_per_mm) + " px/mm for " + std::to_string(width) + " × " +
                           std::to_string(height) + " mm (at most " + std::to_string(kMaxSide) + " px a side)");
    const int w = std::max(1, static_cast<int>(std::ceil(width * px_per_mm)));
    const int h = std::max(1, static_cast<int>(std::ceil(height * px_per_mm)));
    cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, w, h);
    cairo_t* cr = cairo_create(surface);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    cairo_scale(cr, px_per_mm, px_per_mm);
    double top = 0;
    for (const Sheet& s : sheets) {
        cairo_save(cr);
        cairo_translate(cr, 0, top);
        draw_sheet(cr, s);
        cairo_restore(cr);
        top += s.height_mm + kSheetGapMm;
    }
    cairo_destroy(cr);
    std::string bytes;
    const cairo_status_t status = cairo_surface_write_to_png_stream(surface, append, &bytes);
    cairo_surface_destroy(surface);
    if (status != CAIRO_STATUS_SUCCESS) throw IoError(std::string("png preview: cairo failed: ") + cairo_status_to_string(status));
    return bytes;
}

void write_pattern_png(const std::string& path, const std::vector<Sheet>& sheets, double px_per_mm) {
    write_file_atomically(path, pattern_png(sheets, px_per_mm));
}

}  // namespace easytoy
