// src/core/pattern/pattern_sheet.cpp — see pattern_sheet.h for the contract.
#include "core/pattern/pattern_sheet.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "core/pattern/label_fit.h"
#include "core/pattern/piece_shape.h"

namespace easytoy {

namespace {

constexpr double kNotchMm = 4;
constexpr double kMinLabelScale = 0.3;   // the name at 1.8 mm, the count at 1.2 mm at the least
constexpr double kMinGrainMm = 15;       // a grain line shorter than this shows no direction
constexpr double kOpeningBarInMm = 3;    // an opening's end bar reaches this far inside the sewing line

// Where q lies along the closed outline: edge k plus the fraction along it (k + t).
double outline_param(const std::vector<Vec2>& outline, Vec2 q) {
    const std::size_t n = outline.size();
    double best = std::numeric_limits<double>::infinity(), at = 0;
    for (std::size_t k = 0; k < n; ++k) {
        const Vec2 a = outline[k], d = outline[(k + 1) % n] - a;
        const double dd = dot(d, d);
        const double t = dd > 0 ? std::clamp(dot(q - a, d) / dd, 0.0, 1.0) : 0.0;
        const double dist = norm(q - (a + t * d));
        if (dist < best) best = dist, at = double(k) + t;
    }
    return at;
}

// The closed outline from parameter x forwards (CCW) to y, as an open polyline.
std::vector<Vec2> outline_run(const std::vector<Vec2>& outline, double x, double y) {
    const std::size_t n = outline.size();
    const double N = double(n);
    if (y <= x) y += N;
    auto point = [&](double u) {
        u = std::fmod(u, N);
        const std::size_t k = std::min(n - 1, static_cast<std::size_t>(u));
        const Vec2 a = outline[k], b = outline[(k + 1) % n];
        return a + (u - double(k)) * (b - a);
    };
    std::vector<Vec2> run{point(x)};
    for (double v = std::floor(x) + 1; v < y; v += 1) run.push_back(outline[static_cast<std::size_t>(v) % n]);
    run.push_back(point(y));
    return run;
}

// The sewing line without the openings (PatternPiece::opening, each along the outline in its
// order): the runs between them, in piece coordinates.
std::vector<std::vector<Vec2>> sewing_without(const std::vector<Vec2>& outline, const std::vector<std::vector<Vec2>>& openings) {
    std::vector<std::pair<double, double>> gaps;  // (start, end) parameters
    for (const auto& o : openings)
        if (o.size() >= 2) gaps.emplace_back(outline_param(outline, o.front()), outline_param(outline, o.back()));
    std::sort(gaps.begin(), gaps.end());
    std::vector<std::vector<Vec2>> runs;
    for (std::size_t i = 0; i < gaps.size(); ++i)
        runs.push_back(outline_run(outline, gaps[i].second, gaps[(i + 1) % gaps.size()].first));
    return runs;
}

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
    // Seam letters, then notch labels, each placed only where it clears those placed before (a
    // darted muzzle has five darts' letters and notches within 20 mm): one that does not is tried
    // at 70 %, then left out, except a seam's first letter on the piece, which is always written
    // (the notch ticks stay, a label or two fewer is still a pattern; one over another is not).
    std::vector<LabelBox> placed;
    std::vector<std::string> letters;
    // The appliqué placements and stitch guides first, so that the labels keep off them.
    for (const PieceGuide& g : p.guides) {
        std::vector<Vec2> on;
        for (Vec2 q : g.points) on.push_back(pl.apply(q));
        if (on.empty()) continue;
        const auto [lo, hi] = bounds(on);
        placed.push_back({lo, hi});
    }
    auto place = [&](SheetText t, bool must) {
        for (double k : {1.0, 0.7}) {
            const LabelBox b = text_box(t.at, t.angle, t.size_mm * k, t.text.size());
            const bool clear = std::none_of(placed.begin(), placed.end(), [&](const LabelBox& q) { return overlap(q, b); });
            if (clear || (must && k < 1)) {
                t.size_mm *= k;
                placed.push_back(b);
                s.texts.push_back(std::move(t));
                return;
            }
        }
    };
    for (const SeamLabel& l : p.seam_labels) {
        const Vec2 d = pl.apply_linear(l.direction);
        const bool first = std::find(letters.begin(), letters.end(), l.label) == letters.end();
        if (first) letters.push_back(l.label);
        place({pl.apply(l.position), readable(std::atan2(d.y, d.x)), 3.5, l.label}, first);
    }
    // The opening: the sewing line drawn without it, a bar across the seam at each end, and
    // its words along it, inside.
    if (!p.opening.empty()) {
        for (const auto& run : sewing_without(p.outline, p.opening)) {
            s.sewing_runs.emplace_back();
            for (Vec2 q : run) s.sewing_runs.back().push_back(pl.apply(q));
        }
        for (const auto& line : p.opening) {
            if (line.size() < 2) continue;
            for (const auto& [end, next] : {std::pair{line.front(), line[1]}, std::pair{line.back(), line[line.size() - 2]}}) {
                const Vec2 d = pl.apply_linear(next - end);
                const Vec2 t = norm(d) > 0 ? (1.0 / norm(d)) * d : Vec2{1, 0};
                // CCW outline: the outward normal of the walking direction; either way the bar
                // crosses the line from kOpeningBarInMm inside to the notch length outside.
                Vec2 out{t.y, -t.x};
                const Vec2 at = pl.apply(end);
                const Vec2 mid = pl.apply(0.5 * (line.front() + line.back()));
                if (dot(out, mid - at) > 0 && norm(mid - at) > 1e-9) out = -1.0 * out;
                s.opening_marks.push_back({at - kOpeningBarInMm * out, at + tick * out});
            }
            // The words at the middle of the gap, a few mm inside.
            double total = 0;
            for (std::size_t i = 0; i + 1 < line.size(); ++i) total += norm(line[i + 1] - line[i]);
            double walked = 0;
            for (std::size_t i = 0; i + 1 < line.size(); ++i) {
                const double len = norm(line[i + 1] - line[i]);
                if (walked + len >= 0.5 * total && len > 0) {
                    const Vec2 q = line[i] + ((0.5 * total - walked) / len) * (line[i + 1] - line[i]);
                    const Vec2 d = pl.apply_linear((1.0 / len) * (line[i + 1] - line[i]));
                    const Vec2 inward{-d.y, d.x};  // CCW: the inside is on the left
                    place({pl.apply(q) + 5.0 * inward, readable(std::atan2(d.y, d.x)), 3.0, "leave open"}, true);
                    break;
                }
                walked += len;
            }
        }
    }
    // Appliqué placements and embroidery lines (PatternPiece::guides), each with its layer's
    // name beside it where that is clear of the other labels.
    for (const PieceGuide& g : p.guides) {
        PieceGuide placed_guide = g;
        for (Vec2& q : placed_guide.points) q = pl.apply(q);
        if (placed_guide.points.empty()) continue;
        const auto [lo, hi] = bounds(placed_guide.points);
        const Vec2 at = g.kind == PieceGuide::Kind::Placement
                            ? Vec2{0.5 * (lo.x + hi.x), lo.y - 3.0}
                            : placed_guide.points[placed_guide.points.size() / 2] + Vec2{0, -3.0};
        place({at, 0, 2.0, g.label}, false);
        s.guides.push_back(std::move(placed_guide));
    }
    for (const Notch& n : p.notches) {
        const double len = tick;
        const Vec2 a = pl.apply(n.position), d = pl.apply_linear(n.normal);
        s.notches.push_back({a, a + len * d});
        place({a - 3.5 * d, readable(std::atan2(d.x, -d.y)), 2.5, n.label}, false);
    }
    // The name over the count, as large as fits inside the piece clear of the notch and seam
    // labels (pattern/label_fit), down to kMinLabelScale of full size on a small or crowded piece.
    std::vector<LabelBox> avoid;
    for (const SheetText& t : s.texts) avoid.push_back(text_box(t.at, t.angle, t.size_mm, t.text.size()));
    for (const PieceGuide& g : s.guides) {
        const auto [lo, hi] = bounds(g.points);
        avoid.push_back({lo - Vec2{1, 1}, hi + Vec2{1, 1}});
    }
    constexpr double kName = 6, kCount = 4;
    const double width = kTextAdvancePerCap *
                         std::max(kName * static_cast<double>(std::max<std::size_t>(p.name.size(), 1)),
                                  kCount * static_cast<double>(p.count_text.size()));
    const double height = 1.25 * kName + 0.5 * kName + 1.25 * kCount;  // name, gap, count
    // The grain line through the piece's middle, shortened to the longer of its parts beside the
    // name when it would cross it and that part is long enough to show a direction; else the
    // name makes way for the whole line.
    Vec2 from = pl.apply(p.grain.from), to = pl.apply(p.grain.to);
    LabelFit fit = fit_label(s.sewing, avoid, {}, width, height, kMinLabelScale);
    auto box_half = [&](const LabelFit& f) {
        return f.vertical ? Vec2{0.5 * height * f.scale + 1.5, 0.5 * width * f.scale + 1.5}
                          : Vec2{0.5 * width * f.scale + 1.5, 0.5 * height * f.scale + 1.5};
    };
    {
        const Vec2 half = box_half(fit);
        const auto [t0, t1] = segment_in_box(from, to, {fit.center - half, fit.center + half});
        const double len = norm(to - from);
        if (t0 <= t1) {
            if (std::max(t0, 1 - t1) * len >= kMinGrainMm) {
                if (t0 >= 1 - t1) to = from + t0 * (to - from);
                else from = from + t1 * (to - from);
            } else {
                fit = fit_label(s.sewing, avoid, {{from, to}}, width, height, kMinLabelScale);
            }
        }
    }
    if (p.applique) {
        // An appliqué is small (an eye: 6 mm): its name and count go under it on one small line
        // (label_fit.h), in the room the band of appliqués keeps for it.
        const auto [lo, hi] = bounds(s.cutting);
        s.texts.push_back({applique_label_at(lo, hi), 0, kAppliqueLabelMm, applique_label(p.name, p.count_text)});
        return s;
    }
    const double k = fit.scale, angle = fit.vertical ? std::numbers::pi / 2 : 0.0;
    const Vec2 up = fit.vertical ? Vec2{-1, 0} : Vec2{0, 1};
    s.texts.push_back({fit.center + (0.5 * height - kName) * k * up, angle, kName * k, p.name});
    s.texts.push_back({fit.center + (0.5 * height - 1.75 * kName - kCount) * k * up, angle, kCount * k, p.count_text});
    avoid.push_back({fit.center - box_half(fit), fit.center + box_half(fit)});
    const Vec2 dir = norm(to - from) > 0 ? (1.0 / norm(to - from)) * (to - from) : Vec2{0, 1};
    const Vec2 side{-dir.y, dir.x};
    const double head = std::min(6.0, 0.3 * norm(to - from));
    s.grain = {{from, to}, {to, to - head * dir + 0.5 * head * side}, {to, to - head * dir - 0.5 * head * side}};
    // Its word beside the shaft, near the tail if that is clear of the other marks.
    std::vector<Vec2> spots;
    for (double t : {0.15, 0.3, 0.5, 0.7, 0.85})
        for (double sd : {2.5, -5.5}) spots.push_back(from + t * (to - from) + sd * side);
    const double grain_angle = readable(std::atan2(dir.y, dir.x));
    s.texts.push_back({free_spot(s.sewing, avoid, spots, grain_angle, 3, 5), grain_angle, 3, "grain"});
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

std::vector<Sheet> piece_sheets(const std::vector<PatternPiece>& pieces, double margin_mm, const std::vector<int>* only) {
    std::vector<Sheet> sheets;
    for (std::size_t i = 0; i < pieces.size(); ++i) {
        const PatternPiece& p = pieces[i];
        if (p.duplicate_of >= 0) continue;
        if (only && std::find(only->begin(), only->end(), int(i)) == only->end()) continue;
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
