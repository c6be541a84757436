// src/core/pattern/layout.cpp — see layout.h for the contract.
#include "core/pattern/layout.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/util/errors.h"

// stb_rect_pack's skyline packer, private to this file.
#define STBRP_STATIC
#define STB_RECT_PACK_IMPLEMENTATION
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wshadow"
#include <stb/stb_rect_pack.h>
#pragma GCC diagnostic pop

namespace easytoy {

namespace {
// The packer works in integers: 0.1 mm units.
constexpr double kUnitsPerMm = 10;
}  // namespace

Vec2 Placement::apply_linear(Vec2 d) const {
    const int quarter = static_cast<int>(std::lround(rotation_deg / 90)) & 3;
    switch (quarter) {
        case 1: return {-d.y, d.x};
        case 2: return {-d.x, -d.y};
        case 3: return {d.y, -d.x};
        default: return d;
    }
}

Vec2 Placement::apply(Vec2 p) const { return apply_linear(p) + offset; }

std::pair<Vec2, Vec2> bounds(const std::vector<Vec2>& points) {
    Vec2 lo{1e300, 1e300}, hi{-1e300, -1e300};
    for (Vec2 p : points) {
        lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)};
        hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
    }
    return {lo, hi};
}

Layout layout_pieces(const std::vector<PatternPiece>& pieces, const LayoutOptions& options) {
    if (!(options.fabric_width_mm > 0) || !(options.page_length_mm >= 0) || !(options.gap_mm >= 0))
        throw InvalidInput("layout: fabric width " + std::to_string(options.fabric_width_mm) + " mm, page length " +
                           std::to_string(options.page_length_mm) + " mm and gap " + std::to_string(options.gap_mm) +
                           " mm must be positive");
    Layout layout;
    layout.width_mm = options.fabric_width_mm;
    const int width = static_cast<int>(std::floor(options.fabric_width_mm * kUnitsPerMm));
    const bool paged = options.page_length_mm > 0;
    const int page = paged ? static_cast<int>(std::floor(options.page_length_mm * kUnitsPerMm)) : 0;

    struct Item {
        int piece;
        bool turned;
        int w, h;
    };
    std::vector<Item> items;
    long long total_height = 0;
    for (std::size_t i = 0; i < pieces.size(); ++i) {
        const PatternPiece& p = pieces[i];
        if (p.duplicate_of >= 0 && !options.include_duplicates) continue;
        const auto [lo, hi] = bounds(p.allowance.empty() ? p.outline : p.allowance);
        const int w = static_cast<int>(std::ceil((hi.x - lo.x + 2 * options.gap_mm) * kUnitsPerMm));
        const int h = static_cast<int>(std::ceil((hi.y - lo.y + 2 * options.gap_mm) * kUnitsPerMm));
        auto fits = [&](int a, int b) { return a <= width && (!paged || b <= page); };
        Item item{static_cast<int>(i), false, w, h};
        if (!fits(w, h)) {
            if (options.allow_90 && fits(h, w)) item = {static_cast<int>(i), true, h, w};
            else
                throw InvalidInput("layout: piece \"" + p.name + "\" (" + std::to_string((hi.x - lo.x)) + " × " +
                                   std::to_string(hi.y - lo.y) + " mm with allowance) does not fit " +
                                   (paged ? "a page of " + std::to_string(options.fabric_width_mm) + " × " +
                                                std::to_string(options.page_length_mm) + " mm"
                                          : "the fabric width of " + std::to_string(options.fabric_width_mm) + " mm"));
        }
        total_height += item.h;
        items.push_back(item);
    }

    std::vector<bool> placed(items.size(), false);
    std::size_t left = items.size();
    double used_length = 0;
    for (int sheet = 0; left > 0; ++sheet) {
        const int height = paged ? page : static_cast<int>(std::min<long long>(total_height + 1, 2'000'000'000));
        std::vector<stbrp_node> nodes(static_cast<std::size_t>(width));
        stbrp_context ctx;
        stbrp_init_target(&ctx, width, height, nodes.data(), width);
        std::vector<stbrp_rect> rects;
        for (std::size_t k = 0; k < items.size(); ++k)
            if (!placed[k]) rects.push_back({static_cast<int>(k), items[k].w, items[k].h, 0, 0, 0});
        stbrp_pack_rects(&ctx, rects.data(), static_cast<int>(rects.size()));
        bool any = false;
        for (const stbrp_rect& r : rects) {
            if (!r.was_packed) continue;
            any = true;
            const Item& item = items[static_cast<std::size_t>(r.id)];
            placed[static_cast<std::size_t>(r.id)] = true;
            --left;
            const PatternPiece& p = pieces[static_cast<std::size_t>(item.piece)];
            Placement pl{item.piece, sheet, item.turned ? 90.0 : 0.0, {}};
            const auto [lo, hi] = bounds(pl.rotation_deg == 0 ? (p.allowance.empty() ? p.outline : p.allowance)
                                                              : [&] {
                                                                    std::vector<Vec2> t;
                                                                    for (Vec2 q : p.allowance.empty() ? p.outline : p.allowance)
                                                                        t.push_back(pl.apply_linear(q));
                                                                    return t;
                                                                }());
            // The box's lower-left corner plus the gap is where the rotated piece's bounds start.
            pl.offset = Vec2{r.x / kUnitsPerMm + options.gap_mm - lo.x, r.y / kUnitsPerMm + options.gap_mm - lo.y};
            used_length = std::max(used_length, (r.y + r.h) / kUnitsPerMm);
            layout.placements.push_back(pl);
        }
        if (!any) throw InvalidInput("layout: the pieces could not be packed");  // unreachable: every piece fits alone
        layout.sheets = sheet + 1;
    }
    layout.length_mm = paged ? options.page_length_mm : used_length;
    return layout;
}

}  // namespace easytoy
