// src/core/pattern/pattern_cairo.cpp — see pattern_cairo.h for the contract.
#include "core/pattern/pattern_cairo.h"

#include <cairo.h>

#include <numbers>

#include "core/pattern/guide_ink.h"

namespace easytoy {

void draw_text(cairo_t* cr, double x, double y, double angle, double size_mm, const std::string& text) {
    if (text.empty()) return;
    cairo_save(cr);
    cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr, size_mm / 0.7);
    cairo_translate(cr, x, y);
    cairo_rotate(cr, angle);
    cairo_text_extents_t e;
    cairo_text_extents(cr, text.c_str(), &e);
    cairo_move_to(cr, -(e.x_bearing + e.width / 2), 0);
    cairo_show_text(cr, text.c_str());
    cairo_restore(cr);
}

void draw_sheet(cairo_t* cr, const Sheet& sheet) {
    const double h = sheet.height_mm;
    auto to = [&](Vec2 p) { return Vec2{p.x, h - p.y}; };
    auto path = [&](const std::vector<Vec2>& pts) {
        cairo_new_path(cr);
        for (Vec2 p : pts) {
            const Vec2 q = to(p);
            cairo_line_to(cr, q.x, q.y);
        }
        cairo_close_path(cr);
    };
    auto open_path = [&](const std::vector<Vec2>& pts) {
        for (std::size_t i = 0; i < pts.size(); ++i) {
            const Vec2 q = to(pts[i]);
            if (i == 0) cairo_move_to(cr, q.x, q.y);
            else cairo_line_to(cr, q.x, q.y);
        }
    };
    cairo_save(cr);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
    for (const SheetPiece& p : sheet.pieces) {
        const Color fill = lighten(p.color, 0.35);
        path(p.cutting);
        cairo_set_source_rgb(cr, fill.r / 255.0, fill.g / 255.0, fill.b / 255.0);
        cairo_fill(cr);
        if (!p.texture.empty()) {
            // The paint inside the sewing line: one Gouraud-shaded patch per flat triangle, all
            // in one mesh pattern so that neighbouring triangles show no hairline between them.
            cairo_pattern_t* mesh = cairo_pattern_create_mesh();
            for (std::size_t t = 0; t < p.texture.size(); ++t) {
                cairo_mesh_pattern_begin_patch(mesh);
                for (int k = 0; k < 3; ++k) {
                    const Vec2 q = to(p.texture[t][k]);
                    if (k == 0) cairo_mesh_pattern_move_to(mesh, q.x, q.y);
                    else cairo_mesh_pattern_line_to(mesh, q.x, q.y);
                }
                for (int k = 0; k < 4; ++k) {
                    const Color c = p.texture_colors[t][k % 3];
                    cairo_mesh_pattern_set_corner_color_rgb(mesh, static_cast<unsigned>(k), c.r / 255.0, c.g / 255.0, c.b / 255.0);
                }
                cairo_mesh_pattern_end_patch(mesh);
            }
            path(p.sewing);
            cairo_set_source(cr, mesh);
            cairo_fill(cr);
            cairo_pattern_destroy(mesh);
        }
        cairo_set_source_rgb(cr, 0, 0, 0);
        path(p.cutting);
        cairo_set_line_width(cr, 0.6);
        cairo_stroke(cr);
        // The sewing line, with a gap where the toy is left open (SheetPiece::sewing_runs).
        if (p.sewing_runs.empty()) {
            path(p.sewing);
        } else {
            cairo_new_path(cr);
            for (const auto& run : p.sewing_runs) open_path(run);
        }
        cairo_set_line_width(cr, 0.3);
        cairo_stroke(cr);
        for (const auto& segments : {p.notches, p.grain, p.opening_marks})
            for (const auto& [a, b] : segments) {
                const Vec2 qa = to(a), qb = to(b);
                cairo_move_to(cr, qa.x, qa.y);
                cairo_line_to(cr, qb.x, qb.y);
            }
        cairo_stroke(cr);
        // Appliqué placements dashed, embroidery as a running stitch with a dot at each end, in
        // their colour (a light one darkened to show on the fabric's fill).
        for (const PieceGuide& g : p.guides) {
            const Color c = guide_ink(g.color);
            cairo_set_source_rgb(cr, c.r / 255.0, c.g / 255.0, c.b / 255.0);
            if (g.closed) path(g.points);
            else {
                cairo_new_path(cr);
                open_path(g.points);
            }
            const bool stitch = g.kind == PieceGuide::Kind::Stitch;
            // Over a white line a little wider, so that a dark mark shows on a dark fabric too.
            cairo_set_source_rgb(cr, 1, 1, 1);
            cairo_set_line_width(cr, stitch ? 0.8 : 0.65);
            cairo_stroke_preserve(cr);
            cairo_set_source_rgb(cr, c.r / 255.0, c.g / 255.0, c.b / 255.0);
            const double dashes[2] = {stitch ? 1.6 : 2.5, stitch ? 1.0 : 1.5};
            cairo_set_dash(cr, dashes, 2, 0);
            cairo_set_line_width(cr, stitch ? 0.5 : 0.35);
            cairo_stroke(cr);
            cairo_set_dash(cr, nullptr, 0, 0);
            if (stitch && g.points.size() >= 2)
                for (Vec2 end : {g.points.front(), g.points.back()}) {
                    const Vec2 q = to(end);
                    cairo_new_sub_path(cr);
                    cairo_arc(cr, q.x, q.y, 0.6, 0, 2 * std::numbers::pi);
                    cairo_fill(cr);
                }
        }
        cairo_set_source_rgb(cr, 0, 0, 0);
        for (const SheetText& t : p.texts) {
            const Vec2 q = to(t.at);
            draw_text(cr, q.x, q.y, -t.angle, t.size_mm, t.text);
        }
    }
    cairo_restore(cr);
}

}  // namespace easytoy
