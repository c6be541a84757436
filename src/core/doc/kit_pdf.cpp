// src/core/doc/kit_pdf.cpp — see kit_pdf.h for the contract.
#include "core/doc/kit_pdf.h"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "core/doc/materials.h"
#include "core/doc/sewing_order.h"
#include "core/pattern/pattern_pdf.h"
#include "core/pattern/pattern_pdf_pages.h"
#include "core/pattern/pattern_sheet.h"

namespace easytoy {

namespace {

constexpr double kPtPerMm = 72.0 / 25.4;
constexpr double kMarginMm = 15, kTextMm = 3.2, kLineMm = 4.6, kPictureW = 48, kPictureH = 34;

std::string fmt(const char* f, double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, f, v);
    return buf;
}

// Writes instruction text down the pages: wraps, breaks pages, keeps a block on one page.
class Writer {
public:
    Writer(cairo_t* cr, Vec2 paper, bool draw) : cr_(cr), paper_(paper), draw_(draw) {
        cairo_select_font_face(cr_, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
        begin_page();
    }
    int pages() const { return pages_; }
    double width() const { return paper_.x - 2 * kMarginMm; }
    //! Lines of `text` wrapped to `width_mm` at `size` mm.
    std::vector<std::string> wrap(const std::string& text, double width_mm, double size) {
        cairo_set_font_size(cr_, size);
        std::vector<std::string> lines;
        std::istringstream in(text);
        std::string word, line;
        while (in >> word) {
            const std::string next = line.empty() ? word : line + " " + word;
            cairo_text_extents_t e;
            cairo_text_extents(cr_, next.c_str(), &e);
            if (!line.empty() && e.x_advance > width_mm) {
                lines.push_back(line);
                line = word;
            } else {
                line = next;
            }
        }
        if (!line.empty()) lines.push_back(line);
        return lines;
    }
    //! Room for `height` mm on this page, else a new one.
    void need(double height) {
        if (y_ + height > paper_.y - kMarginMm) new_page();
    }
    void new_page() {
        if (draw_) cairo_show_page(cr_);
        begin_page();
    }
    void text(const std::string& s, double size = kTextMm, double indent = 0, bool bold = false, double width_mm = -1) {
        const auto lines = wrap(s, width_mm > 0 ? width_mm : width() - indent, size);
        need(double(lines.size()) * size * 1.45);
        for (const std::string& l : lines) {
            y_ += size * 1.45;
            if (draw_) {
                cairo_select_font_face(cr_, "sans-serif", CAIRO_FONT_SLANT_NORMAL,
                                       bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
                cairo_set_font_size(cr_, size);
                cairo_move_to(cr_, kMarginMm + indent, y_);
                cairo_show_text(cr_, l.c_str());
            }
        }
    }
    void gap(double mm) { y_ += mm; }
    double y() const { return y_; }
    void set_y(double y) { y_ = y; }
    cairo_t* cr() const { return cr_; }
    bool drawing() const { return draw_; }

private:
    void begin_page() {
        ++pages_;
        y_ = kMarginMm;
        if (draw_) {
            cairo_identity_matrix(cr_);
            cairo_scale(cr_, kPtPerMm, kPtPerMm);
            cairo_set_source_rgb(cr_, 0, 0, 0);
        }
    }
    cairo_t* cr_;
    Vec2 paper_;
    bool draw_;
    int pages_ = 0;
    double y_ = kMarginMm;
};

// The pieces of a step's first stretch side by side in a box at (x, y) (top left, y down), the
// seam's edges red, the opening dashed.
void draw_picture(cairo_t* cr, const PatternSet& set, const SewingStep& s, double x, double y) {
    if (s.pieces.empty()) return;
    std::vector<const PatternPiece*> shown;
    for (const std::string& name : {s.pieces[0].first, s.pieces[0].second}) {
        for (const PatternPiece& p : set.pieces)
            if (p.name == name && std::find(shown.begin(), shown.end(), &p) == shown.end()) shown.push_back(&p);
    }
    if (shown.empty()) return;
    // One scale for all, each piece in its own slot.
    const double slot = kPictureW / double(shown.size());
    double scale = 1e300;
    std::vector<std::pair<Vec2, Vec2>> boxes;
    for (const PatternPiece* p : shown) {
        const auto b = bounds(p->outline);
        boxes.push_back(b);
        const Vec2 d = b.second - b.first;
        scale = std::min({scale, (slot - 2) / std::max(d.x, 1e-9), (kPictureH - 2) / std::max(d.y, 1e-9)});
    }
    cairo_save(cr);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    cairo_set_source_rgb(cr, 0.85, 0.85, 0.85);
    cairo_set_line_width(cr, 0.2);
    cairo_rectangle(cr, x, y, kPictureW, kPictureH);
    cairo_stroke(cr);
    for (std::size_t i = 0; i < shown.size(); ++i) {
        const PatternPiece& p = *shown[i];
        const Vec2 lo = boxes[i].first, hi = boxes[i].second;
        const Vec2 centre{x + slot * (double(i) + 0.5), y + kPictureH / 2};
        auto to = [&](Vec2 q) { return Vec2{centre.x + scale * (q.x - 0.5 * (lo.x + hi.x)), centre.y - scale * (q.y - 0.5 * (lo.y + hi.y))}; };
        const Color c = p.color;
        cairo_new_path(cr);
        for (Vec2 q : p.outline) {
            const Vec2 t = to(q);
            cairo_line_to(cr, t.x, t.y);
        }
        cairo_close_path(cr);
        cairo_set_source_rgb(cr, (255 + 0.35 * (c.r - 255.0)) / 255, (255 + 0.35 * (c.g - 255.0)) / 255, (255 + 0.35 * (c.b - 255.0)) / 255);
        cairo_fill_preserve(cr);
        cairo_set_source_rgb(cr, 0.45, 0.45, 0.45);
        cairo_set_line_width(cr, 0.25);
        cairo_stroke(cr);
        // The seam's edges.
        cairo_set_source_rgb(cr, 0.85, 0.05, 0.05);
        cairo_set_line_width(cr, 0.8);
        const std::size_t n = p.outline.size();
        for (std::size_t k = 0; k < n; ++k) {
            if (k >= p.outline_seam.size() || p.outline_seam[k] != s.seam) continue;
            const Vec2 a = to(p.outline[k]), b = to(p.outline[(k + 1) % n]);
            cairo_move_to(cr, a.x, a.y);
            cairo_line_to(cr, b.x, b.y);
        }
        cairo_stroke(cr);
        // The opening, dashed white over it.
        if (s.ends_at_opening) {
            const double dash[] = {0.8, 0.8};
            cairo_set_dash(cr, dash, 2, 0);
            cairo_set_source_rgb(cr, 1, 1, 1);
            cairo_set_line_width(cr, 0.6);
            for (const auto& line : p.opening) {
                for (std::size_t k = 0; k < line.size(); ++k) {
                    const Vec2 t = to(line[k]);
                    if (k == 0) cairo_move_to(cr, t.x, t.y);
                    else cairo_line_to(cr, t.x, t.y);
                }
            }
            cairo_stroke(cr);
            cairo_set_dash(cr, nullptr, 0, 0);
        }
        cairo_set_source_rgb(cr, 0, 0, 0);
        cairo_set_font_size(cr, 2.2);
        cairo_move_to(cr, centre.x - slot / 2 + 1, y + kPictureH - 1);
        cairo_show_text(cr, p.name.c_str());
    }
    cairo_restore(cr);
}

// The materials line of an appliqué colour.
std::string felt_line(const FeltNeed& f) {
    const bool felt = f.use != KitUse::AppliqueFabric;
    return std::string(felt ? "Felt " : "Appliqué fabric ") + to_string(f.color) + ": " + std::to_string(f.pieces) + " appliqué" +
           (f.pieces == 1 ? "" : "s") + ", " + fmt("%.1f", f.cut_area_mm2 / 100) + " cm²" +
           (felt ? " (cut on the line, no allowance)" : " with 3 mm to turn under") + "; a piece " + fmt("%.0f", f.strip_width_mm) +
           " × " + fmt("%.0f", f.strip_length_mm) + " mm holds them.";
}

// One line per appliqué and embroidery line: what goes where.
std::vector<std::string> face_lines(const PatternSet& set) {
    std::vector<std::string> out;
    // A host printed as its twin's mirrored copy is named with the twin it is cut as.
    auto host_name = [&](int h) {
        const PatternPiece& p = set.pieces[std::size_t(h)];
        if (p.duplicate_of < 0) return p.name;
        return p.name + " (cut as the " + (p.mirrored_pair || set.pieces[std::size_t(p.duplicate_of)].mirrored_pair ? "mirrored " : "") +
               "copy of " + set.pieces[std::size_t(p.duplicate_of)].name + ")";
    };
    for (const KitApplique& a : set.kit.appliques)
        out.push_back("Appliqué " + a.piece.name + " (" + (a.use == KitUse::AppliqueFabric ? "fabric" : "felt") + " " +
                      to_string(a.color) + ", " + fmt("%.1f", a.flat_area_mm2 / 100) + " cm²): lay it in its dashed outline on " +
                      host_name(a.host) + " and " +
                      (a.use == KitUse::AppliqueFabric ? "slip-stitch it on, the 3 mm turned under." : "blanket- or whip-stitch round its edge."));
    for (const KitEmbroidery& e : set.kit.embroidery) {
        std::string on;
        for (int h : e.hosts) on += (on.empty() ? "" : " and ") + host_name(h);
        out.push_back("Embroider " + e.object + " " + e.layer + " (" + fmt("%.0f", e.length_mm) + " mm in " + to_string(e.color) +
                      " thread, " + (e.width_mm >= 2 ? "satin stitch" : "back stitch") + ") along the stitch guide on " + on + ".");
    }
    return out;
}

// The instruction pages; returns how many. With draw false only counts.
int instructions(cairo_t* cr, const PatternSet& set, const PatternSettings& settings, Vec2 paper, bool draw) {
    const std::vector<SewingStep> steps = sewing_order(set);
    const KitMaterials m = kit_materials(set, settings, steps);
    Writer w(cr, paper, draw);
    w.text("Sewing kit", 7, 0, true);
    w.text(std::to_string(set.pieces.size()) + " pieces to cut, " + std::to_string(steps.size()) +
           " steps. The pattern pages after these print at 1:1 (actual size, 100 %); check the 50 mm square.");
    w.gap(3);
    w.text("Materials", 5, 0, true);
    // A colour's square at the start of its line.
    auto swatch = [&](const auto& color) {
        w.need(kLineMm * 2);
        if (!draw) return;
        cairo_set_source_rgb(cr, color.r / 255.0, color.g / 255.0, color.b / 255.0);
        cairo_rectangle(cr, kMarginMm, w.y() + 1.2, 4, 4);
        cairo_fill_preserve(cr);
        cairo_set_source_rgb(cr, 0, 0, 0);
        cairo_set_line_width(cr, 0.2);
        cairo_stroke(cr);
    };
    for (const FabricNeed& f : m.fabric) {
        swatch(f.color);
        w.text("Fabric " + to_string(f.color) + ": " + std::to_string(f.pieces) + " piece" + (f.pieces == 1 ? "" : "s") + ", " +
                   fmt("%.0f", f.cut_area_mm2 / 100) + " cm² with the seam allowance; " + fmt("%.0f", f.roll_length_mm) +
                   " mm off a roll " + fmt("%.0f", m.fabric_width_mm) + " mm wide (" + (f.nested ? "pieces nested by their outlines" : "pieces laid out by their bounding boxes") + ").",
               kTextMm, 6);
    }
    for (const FeltNeed& f : m.felt) {
        swatch(f.color);
        w.text(felt_line(f), kTextMm, 6);
    }
    w.text("Thread: " + fmt("%.1f", m.thread_m) + " m (" + fmt("%.0f", m.sewn_length_mm) + " mm of seams × " +
           fmt("%.0f", kThreadFactor) + ").", kTextMm, 6);
    w.text("Stuffing: " + fmt("%.0f", std::ceil(m.stuffing_g)) + " g of polyester fibre fill (" +
           fmt("%.0f", m.volume_mm3 / 1000) + " cm³ stuffed firmly at " + fmt("%.2f", kFibreFillGPerCm3) + " g/cm³).", kTextMm, 6);
    w.text("Time: about " + fmt("%.1f", m.machine_minutes / 60) + " hours by machine (" + fmt("%.0f", m.machine_minutes) +
           " min), " + fmt("%.1f", m.hand_minutes / 60) + " hours by hand (" + fmt("%.0f", m.hand_minutes) + " min). The estimate counts " +
           fmt("%.1f", kCutMinutes) + " min to cut each piece; per dart or seam " + fmt("%.0f", kPinMinutes) +
           " min to pin plus its length at " + fmt("%.0f", kMachineMmPerS) + " mm/s by machine or " + fmt("%.0f", kHandMmPerS) +
           " mm/s by hand; " + fmt("%.0f", kAttachMinutes) + " min to attach a part; " + fmt("%.0f", kStuffMinutes) +
           " min to turn and stuff each part plus its opening ladder-stitched at " + fmt("%.1f", kLadderMmPerS) + " mm/s.",
           kTextMm, 6);
    w.gap(3);
    w.text("Openings (left unsewn to turn and stuff)", 5, 0, true);
    for (const ObjectPattern& op : set.objects) {
        if (op.opening.seam < 0) continue;
        std::string pieces;
        for (int p : op.opening.patches) pieces += (pieces.empty() ? "" : " and ") + op.pieces[std::size_t(p)].name;
        w.text(op.object + ": " + fmt("%.0f", op.opening.length_mm) + " mm of seam " + op.opening.seam_id + ", between the bars marked \"leave open\" on " + pieces + ".", kTextMm, 6);
        for (const std::string& warning : op.opening.warnings) w.text("Note: " + warning, kTextMm, 10);
    }
    if (!set.kit.appliques.empty() || !set.kit.embroidery.empty()) {
        w.gap(3);
        w.text("Appliqué and embroidery (before any seam is sewn)", 5, 0, true);
        for (const std::string& line : face_lines(set)) w.text(line, kTextMm, 6);
        for (const std::string& warning : set.kit.warnings) w.text("Note: " + warning, kTextMm, 10);
    }
    w.gap(3);
    w.text("Sewing order", 5, 0, true);
    for (std::size_t i = 0; i < steps.size(); ++i) {
        const SewingStep& s = steps[i];
        const bool picture = s.kind == SewingStepKind::Dart || s.kind == SewingStepKind::Seam;
        const double text_w = w.width() - 8 - (picture ? kPictureW + 4 : 0);
        const auto lines = w.wrap(s.text, text_w, kTextMm);
        const double h = std::max(double(lines.size()) * kTextMm * 1.45, picture ? kPictureH + 1 : 0.0) + 2.5;
        w.need(h);
        const double top = w.y();
        w.text(std::to_string(i + 1) + ".", kTextMm, 0, true, 8);
        w.set_y(top);
        w.text(s.text, kTextMm, 8, false, text_w);
        if (picture && draw) draw_picture(cr, set, s, kMarginMm + w.width() - kPictureW, top + 1);
        w.set_y(top + h);
    }
    if (draw) cairo_show_page(cr);
    return w.pages();
}

PdfOptions options_of(const PatternSettings& s) {
    PdfOptions o;
    o.paper = s.paper;
    o.one_piece_per_page = s.one_piece_per_page;
    return o;
}

}  // namespace

std::string kit_instructions_html(const PatternSet& set, const PatternSettings& settings) {
    const std::vector<SewingStep> steps = sewing_order(set);
    const KitMaterials m = kit_materials(set, settings, steps);
    std::string h = "<h3>Materials</h3><ul>";
    for (const FabricNeed& f : m.fabric)
        h += "<li><span style=\"background:" + to_string(f.color) + "\">&nbsp;&nbsp;&nbsp;&nbsp;</span> Fabric " + to_string(f.color) + ": " +
             std::to_string(f.pieces) + " pieces, " + fmt("%.0f", f.cut_area_mm2 / 100) + " cm² with the allowance, " +
             fmt("%.0f", f.roll_length_mm) + " mm off a roll " + fmt("%.0f", m.fabric_width_mm) + " mm wide</li>";
    for (const FeltNeed& f : m.felt)
        h += "<li><span style=\"background:" + to_string(f.color) + "\">&nbsp;&nbsp;&nbsp;&nbsp;</span> " + xml_escape(felt_line(f)) + "</li>";
    h += "<li>Thread: " + fmt("%.1f", m.thread_m) + " m (" + fmt("%.0f", m.sewn_length_mm) + " mm of seams × " + fmt("%.0f", kThreadFactor) + ")</li>";
    h += "<li>Stuffing: " + fmt("%.0f", std::ceil(m.stuffing_g)) + " g of polyester fibre fill (" + fmt("%.0f", m.volume_mm3 / 1000) +
         " cm³ at " + fmt("%.2f", kFibreFillGPerCm3) + " g/cm³)</li>";
    h += "<li>Time: about " + fmt("%.0f", m.machine_minutes) + " min by machine, " + fmt("%.0f", m.hand_minutes) + " min by hand</li></ul>";
    h += "<h3>Openings</h3><ul>";
    for (const ObjectPattern& op : set.objects) {
        if (op.opening.seam < 0) continue;
        h += "<li>" + xml_escape(op.object) + ": " + fmt("%.0f", op.opening.length_mm) + " mm of seam " + xml_escape(op.opening.seam_id) +
             " left open";
        for (const std::string& w : op.opening.warnings) h += " — " + xml_escape(w);
        h += "</li>";
    }
    h += "</ul>";
    if (!set.kit.appliques.empty() || !set.kit.embroidery.empty()) {
        h += "<h3>Appliqué and embroidery (before any seam)</h3><ul>";
        for (const std::string& line : face_lines(set)) h += "<li>" + xml_escape(line) + "</li>";
        for (const std::string& warning : set.kit.warnings) h += "<li>Note: " + xml_escape(warning) + "</li>";
        h += "</ul>";
    }
    h += "<h3>Sewing order</h3><ol>";
    for (const SewingStep& s : steps) h += "<li>" + xml_escape(s.text) + "</li>";
    return h + "</ol>";
}

int kit_instruction_pages(const PatternSet& set, const PatternSettings& settings) {
    // Measured on a throwaway surface (text widths need a cairo context).
    cairo_surface_t* surface = cairo_recording_surface_create(CAIRO_CONTENT_COLOR_ALPHA, nullptr);
    cairo_t* cr = cairo_create(surface);
    cairo_scale(cr, kPtPerMm, kPtPerMm);
    const int n = instructions(cr, set, settings, paper_size_mm(options_of(settings)), false);
    cairo_destroy(cr);
    cairo_surface_destroy(surface);
    return n;
}

std::string kit_pdf(const PatternSet& set, const PatternSettings& settings) {
    const PdfOptions o = options_of(settings);
    std::string bytes;
    cairo_surface_t* surface = pdf_surface(bytes, o);
    cairo_t* cr = cairo_create(surface);
    instructions(cr, set, settings, paper_size_mm(o), true);
    cairo_identity_matrix(cr);
    const std::vector<PatternPiece> printed = printed_pieces(set);
    draw_pattern_pages(cr, printed, printed_layout(set, printed), o);
    finish_pdf(cr, surface);
    return bytes;
}

}  // namespace easytoy
