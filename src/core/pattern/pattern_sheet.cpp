// src/core/pattern/pattern_sheet.cpp — see pattern_sheet.h for the contract.
#include "core/pattern/pattern_sheet.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/pattern/piece_shape.h"

namespace easytoy {

namespace {

constexpr double kNotchMm = 4;
constexpr double kAdvancePerCap = 0.71;  // mean character width over cap height (sans)

SheetPiece draw_piece(const PatternPiece& p, const Placement& pl) {
    SheetPiece s;
    s.name = p.name;
    s.color = p.color;
    for (const auto& t : p.texture) s.texture.push_back({pl.apply(t[0]), pl.apply(t[1]), pl.apply(t[2])});
    s.texture_colors = p.texture_colors;
    for (Vec2 q : p.outline) s.sewing.push_back(pl.apply(q));
    for (Vec2 q : p.allowance) s.cutting.push_back(pl.apply(q));
    // Keep text readable: baselines point rightwards (within ±90°).
    auto readable = [](double a) {
        while (a > std::numbers::pi / 2) a -= std::numbers::pi;
        while (a <= -std::numbers::pi / 2) a += std::numbers::pi;
        return a;
    };
    // Ticks stay inside the narrowest allowance of the piece (4 mm in a zero allowance).
    double tick = kNotchMm;
    for (double w : p.edge_allowance_mm)
        if (w > 0) tick = std::min(tick, 0.8 * w);
    for (const Notch& n : p.notches) {
        const double len = tick;
        const Vec2 a = pl.apply(n.position), d = pl.apply_linear(n.normal);
        s.notches.push_back({a, a + len * d});
        s.texts.push_back({a - 3.5 * d, readable(std::atan2(d.x, -d.y)), 2.5, n.label});
    }
    for (const SeamLabel& l : p.seam_labels) {
        const Vec2 d = pl.apply_linear(l.direction);
        s.texts.push_back({pl.apply(l.position), readable(std::atan2(d.y, d.x)), 3.5, l.label});
    }
    // The name and count at the centroid, smaller on a small piece so that they stay inside it
    // (a text's width is about 0.71 of its cap height a character) and never run over the next.
    const Vec2 c = pl.apply(polygon_centroid(p.outline));
    double x0 = 1e300, x1 = -1e300;
    for (Vec2 q : s.sewing) x0 = std::min(x0, q.x), x1 = std::max(x1, q.x);
    auto fitted = [&](double size, const std::string& text) {
        const double room = 0.8 * std::max(x1 - x0, 0.0);
        return std::clamp(room / (kAdvancePerCap * std::max<std::size_t>(text.size(), 1)), 1.0, size);
    };
    const double name_size = fitted(6, p.name), count_size = fitted(4, p.count_text);
    s.texts.push_back({c + Vec2{0, 0.7 * name_size}, 0, name_size, p.name});
    s.texts.push_back({c + Vec2{0, -0.6 * name_size - count_size}, 0, count_size, p.count_text});
    const Vec2 from = pl.apply(p.grain.from), to = pl.apply(p.grain.to);
    const Vec2 dir = norm(to - from) > 0 ? (1.0 / norm(to - from)) * (to - from) : Vec2{0, 1};
    const Vec2 side{-dir.y, dir.x};
    const double head = std::min(6.0, 0.3 * norm(to - from));
    s.grain = {{from, to}, {to, to - head * dir + 0.5 * head * side}, {to, to - head * dir - 0.5 * head * side}};
    // Written near the tail, clear of the name and count at the centroid.
    s.texts.push_back({from + 0.15 * (to - from) + 2.5 * side, readable(std::atan2(dir.y, dir.x)), 3, "grain"});
    return s;
}

}  // namespace

std::vector<Sheet> make_sheets(const std::vector<PatternPiece>& pieces, const Layout& layout) {
    std::vector<Sheet> sheets(static_cast<std::size_t>(std::max(layout.sheets, 1)));
    for (Sheet& s : sheets) s.width_mm = layout.width_mm, s.height_mm = layout.length_mm;
    for (const Placement& pl : layout.placements) {
        SheetPiece sp = draw_piece(pieces[static_cast<std::size_t>(pl.piece)], pl);
        sp.piece = pl.piece;
        sheets[static_cast<std::size_t>(pl.sheet)].pieces.push_back(std::move(sp));
    }
    return sheets;
}

std::vector<Sheet> piece_sheets(const std::vector<PatternPiece>& pieces, double margin_mm) {
    std::vector<Sheet> sheets;
    for (std::size_t i = 0; i < pieces.size(); ++i) {
        const PatternPiece& p = pieces[i];
        if (p.duplicate_of >= 0) continue;
        const auto [lo, hi] = bounds(p.allowance.empty() ? p.outline : p.allowance);
        Placement pl{static_cast<int>(i), 0, 0, Vec2{margin_mm - lo.x, margin_mm - lo.y}};
        Sheet s{hi.x - lo.x + 2 * margin_mm, hi.y - lo.y + 2 * margin_mm, {draw_piece(p, pl)}};
        s.pieces.back().piece = static_cast<int>(i);
        sheets.push_back(std::move(s));
    }
    return sheets;
}

Color lighten(Color c, double t) {
    auto mix = [t](std::uint8_t v) { return static_cast<std::uint8_t>(std::lround(255 + t * (v - 255.0))); };
    return {mix(c.r), mix(c.g), mix(c.b)};
}

std::string xml_escape(const std::string& text) {
    std::string out;
    for (char ch : text) {
        switch (ch) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            default: out += ch;
        }
    }
    return out;
}

}  // namespace easytoy
