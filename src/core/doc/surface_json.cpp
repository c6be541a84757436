#include "core/doc/surface_json.h"

#include <bit>
#include <cmath>
#include <cstring>

#include "core/curve/curve_json.h"
#include "core/util/errors.h"

namespace easytoy {

namespace {

static_assert(std::endian::native == std::endian::little, "anchor buffers are written little-endian");
constexpr char kAnchorMagic[8] = {'E', 'T', 'A', 'N', 'C', 'H', '1', '\0'};
constexpr std::size_t kAnchorBytes = 4 + 9 * 8;

nlohmann::json points_json(const std::vector<Vec2>& pts) {
    nlohmann::json a = nlohmann::json::array();
    for (Vec2 p : pts) a.push_back({p.x, p.y});
    return a;
}

std::vector<Vec2> points_from(const nlohmann::json& j, const char* field) {
    std::vector<Vec2> pts;
    if (!j.is_array()) throw InvalidInput(std::string("field \"") + field + "\" must be a list of [u, v] points");
    for (const auto& p : j) {
        if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number())
            throw InvalidInput(std::string("field \"") + field + "\" must be a list of [u, v] points");
        Vec2 v{p[0].get<double>(), p[1].get<double>()};
        if (!std::isfinite(v.x) || !std::isfinite(v.y))
            throw InvalidInput(std::string("field \"") + field + "\" has a point that is not a finite number");
        pts.push_back(v);
    }
    return pts;
}

template <typename T>
T get_field(const nlohmann::json& j, const char* field) {
    if (!j.contains(field)) throw InvalidInput(std::string("missing field \"") + field + "\"");
    try {
        return j.at(field).get<T>();
    } catch (const nlohmann::json::exception&) {
        throw InvalidInput(std::string("field \"") + field + "\" has the wrong type");
    }
}

}  // namespace

const char* paint_kind_name(PaintKind k) {
    switch (k) {
        case PaintKind::Curve: return "curve";
        case PaintKind::Stroke: return "stroke";
        case PaintKind::Fill: return "fill";
    }
    return "stroke";
}

PaintKind parse_paint_kind(const std::string& s) {
    if (s == "curve") return PaintKind::Curve;
    if (s == "stroke") return PaintKind::Stroke;
    if (s == "fill") return PaintKind::Fill;
    throw InvalidInput("unknown paint layer kind \"" + s + "\" (curve, stroke or fill)");
}

nlohmann::json paint_layer_to_json(const PaintLayer& l) {
    nlohmann::json j = {{"id", l.id},
                        {"kind", paint_kind_name(l.kind)},
                        {"color", to_string(l.color)},
                        {"width_mm", l.width_mm},
                        {"visible", l.visible},
                        {"view", l.view.to_json()}};
    if (!l.curve.empty()) j["curve"] = l.curve;
    if (!l.points.empty()) j["points"] = points_json(l.points);
    if (l.kit != KitUse::Print) j["kit"] = kit_use_name(l.kit);
    return j;
}

PaintLayer paint_layer_from_json(const nlohmann::json& j) {
    if (!j.is_object()) throw InvalidInput("a paint layer must be a JSON object");
    PaintLayer l;
    l.id = get_field<std::string>(j, "id");
    if (l.id.empty()) throw InvalidInput("a paint layer has an empty id");
    l.kind = parse_paint_kind(get_field<std::string>(j, "kind"));
    l.color = parse_color(get_field<std::string>(j, "color"));
    l.width_mm = j.contains("width_mm") ? get_field<double>(j, "width_mm") : 3.0;
    if (!(l.width_mm > 0) || !std::isfinite(l.width_mm))
        throw InvalidInput("paint layer \"" + l.id + "\": width_mm must be a positive number");
    l.visible = j.contains("visible") ? get_field<bool>(j, "visible") : true;
    if (j.contains("view")) l.view = Camera::from_json(j["view"]);
    if (j.contains("curve")) l.curve = j["curve"].get<BSplineCurve>();
    if (j.contains("points")) l.points = points_from(j["points"], "points");
    if (l.kind == PaintKind::Curve && l.curve.empty())
        throw InvalidInput("paint layer \"" + l.id + "\" is a curve without a \"curve\"");
    if (j.contains("kit")) {
        const std::string kit = get_field<std::string>(j, "kit");
        for (KitUse u : {KitUse::Print, KitUse::AppliqueFelt, KitUse::AppliqueFabric, KitUse::Embroidery})
            if (kit == kit_use_name(u)) l.kit = u;
        if (kit_use_name(l.kit) != kit)
            throw InvalidInput("paint layer \"" + l.id + "\": kit \"" + kit + "\" is not print, felt, fabric or embroidery");
        if (is_applique(l.kit) && l.kind != PaintKind::Fill)
            throw InvalidInput("paint layer \"" + l.id + "\": only a fill can be an appliqué (kit \"" + kit + "\")");
        if (l.kit == KitUse::Embroidery && l.kind == PaintKind::Fill)
            throw InvalidInput("paint layer \"" + l.id + "\": a fill cannot be embroidered (kit \"embroidery\")");
    }
    return l;
}

nlohmann::json seam_to_json(const Seam& s) {
    nlohmann::json j = {{"id", s.id}, {"closed", s.closed}, {"view", s.view.to_json()}, {"outline", s.outline}};
    if (!s.points.empty()) j["points"] = points_json(s.points);
    return j;
}

Seam seam_from_json(const nlohmann::json& j) {
    if (!j.is_object()) throw InvalidInput("a seam must be a JSON object");
    Seam s;
    s.id = get_field<std::string>(j, "id");
    if (s.id.empty()) throw InvalidInput("a seam has an empty id");
    s.closed = j.contains("closed") ? get_field<bool>(j, "closed") : false;
    s.outline = j.contains("outline") ? get_field<bool>(j, "outline") : false;
    if (j.contains("view")) s.view = Camera::from_json(j["view"]);
    if (j.contains("points")) s.points = points_from(j["points"], "points");
    return s;
}

nlohmann::json pattern_settings_to_json(const PatternSettings& s) {
    return {{"seam_allowance_mm", s.seam_allowance_mm},
            {"seam_allowance_by_seam", s.seam_allowance_by_seam},
            {"seam_allowance_by_piece", s.seam_allowance_by_piece},
            {"paper", paper_name(s.paper)},
            {"max_strain", s.max_strain},
            {"auto_darts", s.auto_darts},
            {"fabric_width_mm", s.fabric_width_mm},
            {"one_piece_per_page", s.one_piece_per_page},
            {"print_texture", s.print_texture == PrintPaint::WhenPainted ? nlohmann::json("when_painted")
                                                                         : nlohmann::json(s.print_texture == PrintPaint::Always)}};
}

PatternSettings pattern_settings_from_json(const nlohmann::json& j) {
    if (!j.is_object()) throw InvalidInput("the pattern settings must be a JSON object");
    PatternSettings s;
    auto positive = [&](const char* field, double& out, double max) {
        if (!j.contains(field)) return;
        out = get_field<double>(j, field);
        if (!(out >= 0) || !std::isfinite(out) || out > max)
            throw InvalidInput(std::string("field \"") + field + "\" must be a number from 0 to " +
                               std::to_string(int(max)));
    };
    positive("seam_allowance_mm", s.seam_allowance_mm, 100);
    positive("fabric_width_mm", s.fabric_width_mm, 10000);
    if (j.contains("fabric_width_mm") && s.fabric_width_mm < 50)
        throw InvalidInput("field \"fabric_width_mm\" must be at least 50");
    if (j.contains("max_strain")) {
        s.max_strain = get_field<double>(j, "max_strain");
        if (!(s.max_strain > 0 && s.max_strain < 1))
            throw InvalidInput("field \"max_strain\" must be a fraction between 0 and 1 (0.03 = 3 %)");
    }
    if (j.contains("paper")) s.paper = parse_paper(get_field<std::string>(j, "paper"));
    if (j.contains("auto_darts")) s.auto_darts = get_field<bool>(j, "auto_darts");
    if (j.contains("one_piece_per_page")) s.one_piece_per_page = get_field<bool>(j, "one_piece_per_page");
    if (j.contains("print_texture")) {
        const nlohmann::json& v = j["print_texture"];
        if (v.is_boolean()) s.print_texture = v.get<bool>() ? PrintPaint::Always : PrintPaint::Never;
        else if (v == "when_painted") s.print_texture = PrintPaint::WhenPainted;
        else throw InvalidInput("field \"print_texture\" must be true, false or \"when_painted\", not " + v.dump());
    }
    for (const char* field : {"seam_allowance_by_seam", "seam_allowance_by_piece"}) {
        if (!j.contains(field)) continue;
        auto m = get_field<std::map<std::string, double>>(j, field);
        for (const auto& [k, v] : m)
            if (!(v >= 0 && v <= 1000))
                throw InvalidInput(std::string("field \"") + field + "\": the width for \"" + k + "\" must be from 0 to 1000");
        (std::string(field) == "seam_allowance_by_seam" ? s.seam_allowance_by_seam : s.seam_allowance_by_piece) = m;
    }
    return s;
}

std::string anchors_to_bytes(const std::vector<const std::vector<SurfaceAnchor>*>& paths) {
    std::size_t total = 16;
    for (const auto* p : paths) total += 8 + p->size() * kAnchorBytes;
    std::string out(total, '\0');
    char* w = out.data();
    std::memcpy(w, kAnchorMagic, 8);
    const std::uint64_t np = paths.size();
    std::memcpy(w + 8, &np, 8);
    w += 16;
    for (const auto* p : paths) {
        const std::uint64_t n = p->size();
        std::memcpy(w, &n, 8);
        w += 8;
        for (const SurfaceAnchor& a : *p) {
            std::memcpy(w, &a.face, 4);
            const double d[9] = {a.barycentric.x, a.barycentric.y, a.barycentric.z, a.point.x, a.point.y,
                                 a.point.z,       a.normal.x,      a.normal.y,      a.normal.z};
            std::memcpy(w + 4, d, sizeof d);
            w += kAnchorBytes;
        }
    }
    return out;
}

std::vector<std::vector<SurfaceAnchor>> anchors_from_bytes(std::string_view bytes, std::size_t expected_paths,
                                                           std::size_t face_count, const std::string& where) {
    if (bytes.size() < 16 || std::memcmp(bytes.data(), kAnchorMagic, 8) != 0)
        throw InvalidInput(where + ": not an EasyToy anchor buffer");
    std::uint64_t np = 0;
    std::memcpy(&np, bytes.data() + 8, 8);
    if (np != expected_paths)
        throw InvalidInput(where + ": the anchor buffer holds " + std::to_string(np) + " paths, the document lists " +
                           std::to_string(expected_paths));
    std::vector<std::vector<SurfaceAnchor>> paths;
    std::size_t at = 16;
    for (std::uint64_t i = 0; i < np; ++i) {
        if (bytes.size() - at < 8) throw InvalidInput(where + ": the anchor buffer ends early");
        std::uint64_t n = 0;
        std::memcpy(&n, bytes.data() + at, 8);
        at += 8;
        if (n > (bytes.size() - at) / kAnchorBytes) throw InvalidInput(where + ": the anchor buffer ends early");
        std::vector<SurfaceAnchor> path(n);
        for (SurfaceAnchor& a : path) {
            std::memcpy(&a.face, bytes.data() + at, 4);
            double d[9];
            std::memcpy(d, bytes.data() + at + 4, sizeof d);
            at += kAnchorBytes;
            for (double x : d)
                if (!std::isfinite(x)) throw InvalidInput(where + ": an anchor has a number that is not finite");
            if (a.face >= face_count)
                throw InvalidInput(where + ": an anchor lies on face " + std::to_string(a.face) + " of a mesh with " +
                                   std::to_string(face_count) + " faces");
            a.barycentric = {d[0], d[1], d[2]};
            a.point = {d[3], d[4], d[5]};
            a.normal = {d[6], d[7], d[8]};
        }
        paths.push_back(std::move(path));
    }
    if (at != bytes.size()) throw InvalidInput(where + ": the anchor buffer has extra bytes at the end");
    return paths;
}

}  // namespace easytoy
