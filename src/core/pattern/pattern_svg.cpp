// src/core/pattern/pattern_svg.cpp — see pattern_svg.h for the contract.
#include "core/pattern/pattern_svg.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <sstream>

#include "core/pattern/guide_ink.h"
#include "core/util/atomic_file.h"

namespace easytoy {

namespace {

constexpr double kSheetGapMm = 20;

std::string num(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.4f", v);
    std::string s = buf;
    while (!s.empty() && s.back() == '0') s.pop_back();
    if (!s.empty() && s.back() == '.') s.pop_back();
    return s == "-0" ? "0" : s;
}

std::string rgb(Color c) { return to_string(c); }

}  // namespace

std::string pattern_svg(const std::vector<Sheet>& sheets) {
    double width = 0, height = 0;
    for (const Sheet& s : sheets) width = std::max(width, s.width_mm), height += s.height_mm;
    if (sheets.size() > 1) height += kSheetGapMm * static_cast<double>(sheets.size() - 1);
    std::ostringstream o;
    o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" << num(width) << "mm\" height=\""
      << num(height) << "mm\" viewBox=\"0 0 " << num(width) << ' ' << num(height) << "\">\n"
      << "<style>.sewing{fill:none;stroke:#000;stroke-width:0.3}.cutting{fill:none;stroke:#000;stroke-width:0.6}"
         ".notch{stroke:#000;stroke-width:0.3}.grain{fill:none;stroke:#000;stroke-width:0.3}"
         "text{font-family:sans-serif;text-anchor:middle;fill:#000}</style>\n";
    double top = 0;
    for (const Sheet& sheet : sheets) {
        auto X = [](Vec2 p) { return num(p.x); };
        auto Y = [&](Vec2 p) { return num(top + sheet.height_mm - p.y); };
        auto path = [&](const std::vector<Vec2>& pts) {
            std::string d;
            for (std::size_t i = 0; i < pts.size(); ++i) d += (i ? " L" : "M") + X(pts[i]) + ' ' + Y(pts[i]);
            return d + " Z";
        };
        for (const SheetPiece& p : sheet.pieces) {
            o << "<g class=\"piece\" id=\"piece-" << p.piece << "\">\n";
            o << "<path class=\"fill\" fill=\"" << rgb(lighten(p.color, 0.35)) << "\" stroke=\"none\" d=\"" << path(p.cutting) << "\"/>\n";
            if (!p.texture.empty()) {
                // The paint: flat triangles (SVG has no Gouraud shading), one path per colour,
                // stroked in that colour so that neighbours leave no hairline between them.
                std::map<std::string, std::string> by_color;
                for (std::size_t t = 0; t < p.texture.size(); ++t) {
                    const auto& c = p.texture_colors[t];
                    const Color mean{static_cast<std::uint8_t>((c[0].r + c[1].r + c[2].r + 1) / 3),
                                     static_cast<std::uint8_t>((c[0].g + c[1].g + c[2].g + 1) / 3),
                                     static_cast<std::uint8_t>((c[0].b + c[1].b + c[2].b + 1) / 3)};
                    by_color[rgb(mean)] += path({p.texture[t][0], p.texture[t][1], p.texture[t][2]}) + ' ';
                }
                o << "<g class=\"texture\">\n";
                for (const auto& [c, d] : by_color)
                    o << "<path fill=\"" << c << "\" stroke=\"" << c << "\" stroke-width=\"0.05\" d=\"" << d << "\"/>\n";
                o << "</g>\n";
            }
            o << "<path class=\"cutting\" d=\"" << path(p.cutting) << "\"/>\n";
            // The sewing line, with a gap where the toy is left open (SheetPiece::sewing_runs).
            std::string sewing;
            if (p.sewing_runs.empty()) {
                sewing = path(p.sewing);
            } else {
                for (const auto& run : p.sewing_runs) {
                    std::string d = path(run);
                    d.resize(d.size() - 2);  // open: without the " Z"
                    sewing += (sewing.empty() ? "" : " ") + d;
                }
            }
            o << "<path class=\"sewing\" d=\"" << sewing << "\"/>\n";
            for (const auto& [a, b] : p.opening_marks)
                o << "<line class=\"notch opening\" x1=\"" << X(a) << "\" y1=\"" << Y(a) << "\" x2=\"" << X(b) << "\" y2=\"" << Y(b) << "\"/>\n";
            for (const auto& [a, b] : p.notches)
                o << "<line class=\"notch\" x1=\"" << X(a) << "\" y1=\"" << Y(a) << "\" x2=\"" << X(b) << "\" y2=\"" << Y(b) << "\"/>\n";
            for (const PieceGuide& g : p.guides) {
                // Appliqué placements dashed, embroidery as a running stitch (pattern_cairo's marks).
                std::string d = path(g.points);
                if (!g.closed) d.resize(d.size() - 2);
                const bool stitch = g.kind == PieceGuide::Kind::Stitch;
                // Over a white line a little wider, so that a dark mark shows on a dark fabric too.
                o << "<path fill=\"none\" stroke=\"#ffffff\" stroke-width=\"" << (stitch ? "0.8" : "0.65") << "\" d=\"" << d << "\"/>\n";
                o << "<path class=\"" << (stitch ? "embroidery" : "applique") << "\" fill=\"none\" stroke=\""
                  << rgb(guide_ink(g.color)) << "\" stroke-width=\"" << (stitch ? "0.5" : "0.35")
                  << "\" stroke-dasharray=\"" << (stitch ? "1.6 1" : "2.5 1.5") << "\" d=\"" << d << "\"/>\n";
            }
            o << "<path class=\"grain\" d=\"";
            for (const auto& [a, b] : p.grain) o << 'M' << X(a) << ' ' << Y(a) << " L" << X(b) << ' ' << Y(b) << ' ';
            o << "\"/>\n";
            for (const SheetText& t : p.texts) {
                // SVG angles are clockwise on screen (y down).
                o << "<text x=\"" << X(t.at) << "\" y=\"" << Y(t.at) << "\" font-size=\"" << num(t.size_mm / 0.7)
                  << "\" transform=\"rotate(" << num(-t.angle * 180 / std::numbers::pi) << ' ' << X(t.at) << ' '
                  << Y(t.at) << ")\">" << xml_escape(t.text) << "</text>\n";
            }
            o << "</g>\n";
        }
        top += sheet.height_mm + kSheetGapMm;
    }
    o << "</svg>\n";
    return o.str();
}

void write_pattern_svg(const std::string& path, const std::vector<Sheet>& sheets) {
    write_file_atomically(path, pattern_svg(sheets));
}

}  // namespace easytoy
