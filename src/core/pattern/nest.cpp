// src/core/pattern/nest.cpp — see nest.h.
#include "core/pattern/nest.h"

#include <polyclipping/clipper.hpp>

#include <cmath>
#include <stdexcept>

#include "core/pattern/nest_backend.h"
#include "core/util/errors.h"

namespace easytoy {

namespace {

// Whether a piece's cutting line, at some quarter turn, fits a page with the gap all round.
bool fits(const std::vector<Vec2>& cutting, const NestOptions& o) {
    const auto [lo, hi] = bounds(cutting);
    const double w = hi.x - lo.x + 3 * o.gap_mm, h = hi.y - lo.y + 3 * o.gap_mm;
    return (w <= o.page_w_mm && h <= o.page_h_mm) || (h <= o.page_w_mm && w <= o.page_h_mm);
}

// A piece's cutting line where its placement puts it on the page.
std::vector<Vec2> placed_cutting(const PatternPiece& piece, const Placement& at) {
    std::vector<Vec2> out;
    out.reserve(piece.allowance.size());
    for (Vec2 p : piece.allowance) out.push_back(at.apply(p));
    return out;
}

ClipperLib::Path clipper_path(const std::vector<Vec2>& polygon) {
    ClipperLib::Path path;
    for (Vec2 p : polygon) path.push_back({ClipperLib::cInt(std::llround(p.x * 1000)), ClipperLib::cInt(std::llround(p.y * 1000))});
    return path;
}

}  // namespace

Nesting nest_on_pages(const std::vector<PatternPiece>& pieces, const NestOptions& o) {
    if (!(o.page_w_mm > 0) || !(o.page_h_mm > 0) || !(o.first_page_box_mm >= 0) ||
        !(o.first_page_box_mm + 3 * o.gap_mm <= std::min(o.page_w_mm, o.page_h_mm)) ||
        !(o.gap_mm > 0))
        throw InvalidInput("nest: pages of " + std::to_string(o.page_w_mm) + " × " + std::to_string(o.page_h_mm) +
                           " mm (a free square of " + std::to_string(o.first_page_box_mm) + " mm on the first), gap " +
                           std::to_string(o.gap_mm) + " mm: sizes must be positive");
    Nesting out;
    out.layout.width_mm = o.page_w_mm;
    out.layout.length_mm = o.page_h_mm;
    std::vector<int> index;
    std::vector<std::vector<std::array<double, 2>>> polygons;
    for (std::size_t i = 0; i < pieces.size(); ++i) {
        if (pieces[i].duplicate_of >= 0) continue;
        if (!fits(pieces[i].allowance, o)) {
            out.too_large.push_back(int(i));
            continue;
        }
        index.push_back(int(i));
        auto& poly = polygons.emplace_back();
        for (Vec2 p : pieces[i].allowance) poly.push_back({p.x, p.y});
    }
    const double edge = o.gap_mm;
    // The free square goes in as one more polygon; its page becomes the first.
    const double s = o.first_page_box_mm;
    if (s > 0) polygons.push_back({{0, 0}, {s, 0}, {s, s}, {0, s}});
    std::vector<nest_backend::Placed> placed;
    if (!polygons.empty()) {
        try {
            // The nester keeps only roughly to its bin's edge (pieces came out 0.5 mm over it): it
            // gets a bin smaller by a gap all round, and the result is shifted back.
            // The free square first, so that it is on a page with pieces (last, it got a page of
            // its own when the pieces filled theirs).
            placed = nest_backend::nest(polygons, o.page_w_mm - 2 * edge, o.page_h_mm - 2 * edge, o.gap_mm,
                                        s > 0 ? int(polygons.size()) - 1 : -1);
            for (nest_backend::Placed& p : placed) p.offset = {p.offset[0] + edge, p.offset[1] + edge};
        } catch (const std::runtime_error& e) {
            throw SolverError(std::string("the pattern pieces could not be nested on pages: ") + e.what());
        }
    }
    if (s > 0) {
        const nest_backend::Placed box = placed.back();
        placed.pop_back();
        if (box.bin < 0) throw SolverError("the pattern pieces could not be nested on pages: no room for the test square");
        for (nest_backend::Placed& p : placed)  // swap the box's page with the first
            if (p.bin == box.bin) p.bin = 0;
            else if (p.bin == 0) p.bin = box.bin;
        Placement at;
        at.rotation_deg = 90.0 * box.quarter_turns;
        at.offset = {box.offset[0], box.offset[1]};
        out.box_at = bounds({at.apply({0, 0}), at.apply({s, 0}), at.apply({s, s}), at.apply({0, s})}).first;
    }
    int pages = 1;
    for (std::size_t k = 0; k < placed.size(); ++k) {
        if (placed[k].bin < 0) {  // libnest2d found no room even on a page of its own
            out.too_large.push_back(index[k]);
            continue;
        }
        Placement p;
        p.piece = index[k];
        p.sheet = placed[k].bin;
        p.rotation_deg = 90.0 * placed[k].quarter_turns;
        p.offset = {placed[k].offset[0], placed[k].offset[1]};
        out.layout.placements.push_back(p);
        pages = std::max(pages, p.sheet + 1);
    }
    out.layout.sheets = pages;
    if (const std::string bad = check_nest(pieces, out, o); !bad.empty())
        throw SolverError("the pattern pieces could not be nested on pages: " + bad);
    return out;
}

std::string check_nest(const std::vector<PatternPiece>& pieces, const Nesting& n, const NestOptions& o) {
    std::vector<int> seen(pieces.size(), 0);
    for (int i : n.too_large)
        if (i >= 0 && std::size_t(i) < pieces.size()) ++seen[std::size_t(i)];
    std::vector<std::vector<std::pair<int, std::vector<Vec2>>>> on_page(std::size_t(std::max(n.layout.sheets, 1)));
    const double slack = 1e-3;  // mm: the nester's integer coordinates (1e-6 mm) and rounding
    if (n.box_at.x >= 0) {  // the free square: nothing may cover it
        const double s = o.first_page_box_mm;
        on_page[0].emplace_back(-1, std::vector<Vec2>{n.box_at, n.box_at + Vec2{s, 0}, n.box_at + Vec2{s, s}, n.box_at + Vec2{0, s}});
    }
    for (const Placement& p : n.layout.placements) {
        if (p.piece < 0 || std::size_t(p.piece) >= pieces.size() || p.sheet < 0 || p.sheet >= n.layout.sheets)
            return "a placement names piece " + std::to_string(p.piece) + " on page " + std::to_string(p.sheet + 1);
        const PatternPiece& piece = pieces[std::size_t(p.piece)];
        ++seen[std::size_t(p.piece)];
        std::vector<Vec2> cut = placed_cutting(piece, p);
        const auto [lo, hi] = bounds(cut);
        if (lo.x < -slack || lo.y < -slack || hi.x > o.page_w_mm + slack || hi.y > o.page_h_mm + slack)
            return piece.name + " runs off page " + std::to_string(p.sheet + 1) + " (" + std::to_string(lo.x) + ", " +
                   std::to_string(lo.y) + ")-(" + std::to_string(hi.x) + ", " + std::to_string(hi.y) + ") mm on " +
                   std::to_string(o.page_w_mm) + " × " + std::to_string(o.page_h_mm);
        on_page[std::size_t(p.sheet)].emplace_back(p.piece, std::move(cut));
    }
    for (std::size_t i = 0; i < pieces.size(); ++i)
        if (pieces[i].duplicate_of < 0 && seen[i] != 1)
            return pieces[i].name + (seen[i] ? " is placed more than once" : " is not placed");
    for (std::size_t page = 0; page < on_page.size(); ++page)
        for (std::size_t a = 0; a < on_page[page].size(); ++a)
            for (std::size_t b = a + 1; b < on_page[page].size(); ++b) {
                ClipperLib::Clipper c;
                c.AddPath(clipper_path(on_page[page][a].second), ClipperLib::ptSubject, true);
                c.AddPath(clipper_path(on_page[page][b].second), ClipperLib::ptClip, true);
                ClipperLib::Paths common;
                c.Execute(ClipperLib::ctIntersection, common, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
                double area = 0;
                for (const auto& path : common) area += std::abs(ClipperLib::Area(path)) / 1e6;  // µm² -> mm²
                const double allowed = 0.01;  // mm²: touching outlines, rounded
                auto name = [&](int i) { return i < 0 ? std::string("the test square") : pieces[std::size_t(i)].name; };
                if (area > allowed)
                    return name(on_page[page][a].first) + " and " + name(on_page[page][b].first) + " overlap on page " +
                           std::to_string(page + 1) + " (" + std::to_string(area) + " mm²)";
            }
    return {};
}

}  // namespace easytoy
