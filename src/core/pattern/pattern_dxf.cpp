// src/core/pattern/pattern_dxf.cpp — see pattern_dxf.h for the contract.
#include "core/pattern/pattern_dxf.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <sstream>

#include "core/util/atomic_file.h"

namespace easytoy {

namespace {

constexpr double kSheetGapMm = 20;

// DXF is pairs of lines: a group code, then its value.
class Writer {
public:
    void pair(int code, const std::string& value) { o_ << code << '\n' << value << '\n'; }
    void pair(int code, int value) { pair(code, std::to_string(value)); }
    void real(int code, double v) {
        char buf[32];
        std::snprintf(buf, sizeof buf, "%.6f", v);
        pair(code, buf);
    }
    void point(Vec2 p, int base = 10) {
        real(base, p.x);
        real(base + 10, p.y);
        real(base + 20, 0);
    }
    std::string str() const { return o_.str(); }

private:
    std::ostringstream o_;
};

}  // namespace

std::string dxf_layer_name(int piece, const std::string& name) {
    // Appended piecewise: GCC 12 at -O3 warns falsely (stringop-overflow) on "P" + to_string(…).
    std::string s(1, 'P');
    s.append(std::to_string(piece));
    s.push_back('_');
    for (char c : name) s.push_back((std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-') ? c : '_');
    return s;
}

std::string pattern_dxf(const std::vector<Sheet>& sheets) {
    Writer w;
    w.pair(0, "SECTION");
    w.pair(2, "HEADER");
    w.pair(9, "$ACADVER");
    w.pair(1, "AC1009");
    w.pair(9, "$INSUNITS");
    w.pair(70, 4);
    w.pair(9, "$MEASUREMENT");
    w.pair(70, 1);
    w.pair(0, "ENDSEC");

    std::vector<std::string> layers;
    for (const Sheet& s : sheets)
        for (const SheetPiece& p : s.pieces) layers.push_back(dxf_layer_name(p.piece, p.name));
    w.pair(0, "SECTION");
    w.pair(2, "TABLES");
    w.pair(0, "TABLE");
    w.pair(2, "LTYPE");
    w.pair(70, 1);
    w.pair(0, "LTYPE");
    w.pair(2, "CONTINUOUS");
    w.pair(70, 0);
    w.pair(3, "Solid line");
    w.pair(72, 65);
    w.pair(73, 0);
    w.real(40, 0);
    w.pair(0, "ENDTAB");
    w.pair(0, "TABLE");
    w.pair(2, "LAYER");
    w.pair(70, static_cast<int>(layers.size()) + 1);
    auto layer = [&](const std::string& name) {
        w.pair(0, "LAYER");
        w.pair(2, name);
        w.pair(70, 0);
        w.pair(62, 7);
        w.pair(6, "CONTINUOUS");
    };
    layer("0");
    for (const auto& l : layers) layer(l);
    w.pair(0, "ENDTAB");
    w.pair(0, "ENDSEC");

    w.pair(0, "SECTION");
    w.pair(2, "ENTITIES");
    double left = 0;
    for (const Sheet& sheet : sheets) {
        const Vec2 shift{left, 0};
        for (const SheetPiece& p : sheet.pieces) {
            const std::string name = dxf_layer_name(p.piece, p.name);
            auto polyline = [&](const std::vector<Vec2>& pts, int color, bool closed = true) {
                w.pair(0, "POLYLINE");
                w.pair(8, name);
                w.pair(62, color);
                w.pair(66, 1);
                w.point({0, 0});
                w.pair(70, closed ? 1 : 0);  // closed
                for (Vec2 q : pts) {
                    w.pair(0, "VERTEX");
                    w.pair(8, name);
                    w.point(q + shift);
                }
                w.pair(0, "SEQEND");
                w.pair(8, name);
            };
            auto line = [&](Vec2 a, Vec2 b) {
                w.pair(0, "LINE");
                w.pair(8, name);
                w.point(a + shift, 10);
                w.point(b + shift, 11);
            };
            polyline(p.cutting, 1);
            // The sewing line, with a gap where the toy is left open (SheetPiece::sewing_runs).
            if (p.sewing_runs.empty()) polyline(p.sewing, 7);
            for (const auto& run : p.sewing_runs) polyline(run, 7, false);
            for (const auto& [a, b] : p.notches) line(a, b);
            for (const auto& [a, b] : p.opening_marks) line(a, b);
            for (const auto& [a, b] : p.grain) line(a, b);
            // Appliqué placements and embroidery lines: marks to draw, not to cut (colour 5, blue).
            for (const PieceGuide& g : p.guides) polyline(g.points, 5, g.closed);
            for (const SheetText& t : p.texts) {
                if (t.text.empty()) continue;
                w.pair(0, "TEXT");
                w.pair(8, name);
                w.point(t.at + shift, 10);
                w.real(40, t.size_mm);
                w.pair(1, t.text);
                w.real(50, t.angle * 180 / std::numbers::pi);
                w.pair(72, 1);  // centred on the alignment point
                w.point(t.at + shift, 11);
            }
        }
        left += sheet.width_mm + kSheetGapMm;
    }
    w.pair(0, "ENDSEC");
    w.pair(0, "EOF");
    return w.str();
}

void write_pattern_dxf(const std::string& path, const std::vector<Sheet>& sheets) {
    write_file_atomically(path, pattern_dxf(sheets));
}

}  // namespace easytoy
