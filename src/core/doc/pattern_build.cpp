#include "core/doc/pattern_build.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <map>

#include "core/doc/materials.h"
#include "core/doc/sewing_order.h"
#include "core/doc/surface_json.h"
#include "core/util/barycentric.h"
#include "core/util/progress.h"
#include "core/pattern/flatten_patches.h"
#include "core/paint/paint_field.h"
#include "core/pattern/label_fit.h"
#include "core/pattern/pattern_dxf.h"
#include "core/pattern/pattern_pdf.h"
#include "core/pattern/pattern_png.h"
#include "core/pattern/pattern_report.h"
#include "core/pattern/pattern_sheet.h"
#include "core/pattern/piece_shape.h"
#include "core/pattern/pattern_svg.h"
#include "core/util/atomic_file.h"
#include "core/util/errors.h"
#include "core/util/text.h"

namespace easytoy {

namespace {

// The barycentric weights of q in the original face `of` (which the cut face holding q lies in).
Vec3 weights_in(const Mesh& mesh, std::uint32_t of, Vec3 q) {
    const auto oc = mesh.corners(FaceId(of));
    return barycentric_weights(mesh.position(oc[0]), mesh.position(oc[1]), mesh.position(oc[2]), q);
}

// The paint printed inside each piece (PatternSettings::print_texture): every flat triangle of
// its patch, in the piece's coordinates (mirrored and turned like the outline), with the
// paint colours of its 3D corners, read in the original face its cut face lies in.
void add_textures(const SceneObject& o, const PaintField* field, const SeamCut& cut, std::vector<PatternPiece>& pieces,
                  const std::vector<FlatPatch>& flats) {
    for (std::size_t i = 0; i < pieces.size(); ++i) {
        const Patch& patch = cut.patches[i];
        PatternPiece& piece = pieces[i];
        piece.texture.reserve(patch.triangles.size());
        piece.texture_colors.reserve(patch.triangles.size());
        for (std::size_t f = 0; f < patch.triangles.size(); ++f) {
            const auto& t = patch.triangles[f];
            const std::uint32_t of = cut.original_face[patch.source_face[f]];
            std::array<Vec2, 3> corners;
            std::array<Color, 3> colors;
            for (int k = 0; k < 3; ++k) {
                corners[k] = piece.from_flat(flats[i].uv[t[k]]);
                colors[k] = field ? field->color_at(of, weights_in(*o.mesh, of, patch.positions[t[k]])) : o.base_color;
            }
            piece.texture.push_back(corners);
            piece.texture_colors.push_back(colors);
        }
    }
}

// The colour that covers most of each patch (area-weighted over its faces' centres).
std::map<int, Color> patch_colors(const SceneObject& o, const PaintField* field, const SeamCut& cut) {
    std::map<int, Color> colors;
    const Mesh& m = cut.mesh;
    std::vector<std::map<std::uint32_t, double>> votes(cut.patches.size());
    for (FaceId f : m.surface().faces()) {
        const auto c = m.corners(f);
        const Vec3 a = m.position(c[0]), b = m.position(c[1]), d = m.position(c[2]);
        const double area = 0.5 * norm(cross(b - a, d - a));
        Color col = o.base_color;
        if (field) {
            // The cut face lies inside its original face: the colour at its centre there.
            const std::uint32_t of = cut.original_face[f.idx()];
            col = field->color_at(of, weights_in(*o.mesh, of, (1.0 / 3) * (a + b + d)));
        }
        const std::uint32_t key = (std::uint32_t(col.r) << 16) | (std::uint32_t(col.g) << 8) | col.b;
        votes[cut.patch_of_face[f.idx()]][key] += area;
    }
    for (std::size_t p = 0; p < votes.size(); ++p) {
        if (votes[p].empty()) continue;
        auto best = std::max_element(votes[p].begin(), votes[p].end(),
                                     [](const auto& x, const auto& y) { return x.second < y.second; });
        colors[int(p)] = Color{std::uint8_t(best->first >> 16), std::uint8_t(best->first >> 8), std::uint8_t(best->first)};
    }
    return colors;
}

PdfOptions pdf_options(const PatternSettings& s) {
    PdfOptions o;
    o.paper = s.paper;
    o.one_piece_per_page = s.one_piece_per_page;
    return o;
}

}  // namespace

PatternSet build_patterns(const Document& doc, const Progress& progress) {
    return build_patterns(doc.objects(), doc.pattern_settings(), progress);
}

PatternSet build_patterns(const std::vector<SceneObject>& objects, const PatternSettings& settings,
                          const Progress& progress) {
    std::vector<const SceneObject*> sewn;
    for (const SceneObject& o : objects)
        if (o.visible && o.mesh && !o.seams.empty()) sewn.push_back(&o);
    if (sewn.empty())
        throw InvalidInput("no object has seams: draw the sewing lines first (Seam tool, or the seam op; "
                           "\"outline\" gives the front/back split)");
    std::size_t total_faces = 0, done_faces = 0;
    for (const SceneObject* o : sewn) total_faces += o->mesh->num_faces();
    // Progress in faces done: `within` is how far into the current object, in faces.
    auto report = [&](double within) {
        if (progress && !progress((double(done_faces) + within) / double(std::max<std::size_t>(1, total_faces))))
            throw OperationCancelled();
    };
    PatternSet set;
    for (const SceneObject* o : sewn) {
        report(0);
        ObjectPattern op;
        op.object = o->id;
        op.transform = o->transform;
        try {
            op.cut = cut_along_seams(*o->mesh, o->seams);
        } catch (const Error& e) {
            throw TopologyError("object " + in_quotes(o->id) + ": " + e.what());
        }
        for (const DiskCheck& t : op.cut.topology)
            if (!t.is_disk) throw TopologyError("object " + in_quotes(o->id) + ": " + t.message);
        const std::size_t n = op.cut.patches.size();
        const double faces = double(o->mesh->num_faces());
        FlattenOptions flat_options;
        flat_options.progress = [&](double f) {
            report(faces * f);
            return true;
        };
        // All patches together: the two sides of every seam come out the same length.
        op.flats = flatten_patches(op.cut.patches, flat_options);
        // Piece options from the document: seam names and allowances, names, colours, up.
        for (std::size_t s = 0; s < o->seams.size(); ++s) {
            op.options.seam_names[int(s)] = o->seams[s].id;
            if (auto it = settings.seam_allowance_by_seam.find(o->seams[s].id); it != settings.seam_allowance_by_seam.end())
                op.options.seam_allowance_mm[int(s)] = it->second;
        }
        op.options.allowance_mm = settings.seam_allowance_mm;
        for (std::size_t p = 0; p < n; ++p) {
            const std::string name = o->id + " " + std::to_string(p + 1);
            op.options.piece_names[int(p)] = name;
            if (auto it = settings.seam_allowance_by_piece.find(name); it != settings.seam_allowance_by_piece.end())
                op.options.piece_allowance_mm[int(p)] = it->second;
        }
        // The fabric's colours and printed paint: the layers sewn on instead (appliqués,
        // embroidery: paint/kit_use.h) are left out.
        std::vector<PaintLayer> printed;
        for (const PaintLayer& l : o->paint)
            if (l.kit == KitUse::Print) printed.push_back(l);
        std::unique_ptr<PaintField> field;
        if (!printed.empty()) field = std::make_unique<PaintField>(*o->mesh, o->base_color, printed, 0.5);
        op.options.colors = patch_colors(*o, field.get(), op.cut);
        // The world's up in the object's local frame (normals and directions: the transpose of
        // the inverse is not needed for a direction, the inverse's linear part is).
        const Affine inv = o->transform.inverse();
        op.options.up = normalized(inv.apply_linear({0, 1, 0}));
        // Printed textures and the opening take part in telling twins apart, so duplicates are
        // marked after them.
        const bool print_paint = settings.prints_paint(!o->paint.empty());
        op.options.detect_duplicates = false;
        op.pieces = build_pieces(op.cut.patches, op.flats, op.options);
        if (print_paint) add_textures(*o, field.get(), op.cut, op.pieces, op.flats);
        op.opening = place_opening(o->id, op.cut, o->seams, op.flats, op.pieces, o->opening, o->transform);
        KitPaint kit = kit_paint(*o, op.cut, op.flats, op.pieces);
        if (const std::string bad = check_kit_paint(kit, op.pieces); !bad.empty())
            throw SolverError("object " + in_quotes(o->id) + ": " + bad);
        mark_duplicates(op.pieces);
        op.options.detect_duplicates = true;
        const int object_index = int(set.objects.size());
        const int offset = int(set.pieces.size());
        for (std::size_t p = 0; p < op.pieces.size(); ++p) {
            PatternPiece piece = op.pieces[p];
            if (piece.duplicate_of >= 0) piece.duplicate_of += offset;
            set.pieces.push_back(std::move(piece));
            set.piece_source.emplace_back(object_index, int(p));
        }
        for (KitApplique& a : kit.appliques) {
            a.host += offset;
            set.kit.appliques.push_back(std::move(a));
        }
        for (KitEmbroidery& e : kit.embroidery) {
            for (int& h : e.hosts) h += offset;
            set.kit.embroidery.push_back(std::move(e));
        }
        set.kit.warnings.insert(set.kit.warnings.end(), kit.warnings.begin(), kit.warnings.end());
        done_faces += o->mesh->num_faces();
        set.objects.push_back(std::move(op));
    }
    LayoutOptions lo;
    lo.fabric_width_mm = settings.fabric_width_mm;
    set.layout = layout_pieces(set.pieces, lo);
    report(0);
    return set;
}

std::vector<PatternPiece> printed_pieces(const PatternSet& set) {
    std::vector<PatternPiece> all = set.pieces;
    for (const KitApplique& a : set.kit.appliques) all.push_back(a.piece);
    return all;
}

Layout printed_layout(const PatternSet& set, const std::vector<PatternPiece>& printed) {
    Layout layout = set.layout;
    if (set.kit.appliques.empty()) return layout;
    // The appliqués in a band of their own after the fabric's pieces (they are cut from felt).
    // Each takes the room of its cutting line and of its name written under it (label_fit.h: one
    // line, often wider than the eye it names), so no name runs over a neighbour: the band is laid
    // out with those boxes as the pieces' outlines, unturned (the name is always written under).
    std::vector<PatternPiece> small(printed.begin() + std::ptrdiff_t(set.pieces.size()), printed.end());
    for (PatternPiece& p : small) {
        const auto [lo, hi] = bounds(p.allowance.empty() ? p.outline : p.allowance);
        const LabelBox room = applique_room(lo, hi, applique_label(p.name, p.count_text), false);
        p.allowance = {room.lo, {room.hi.x, room.lo.y}, room.hi, {room.lo.x, room.hi.y}};
    }
    LayoutOptions lo;
    lo.fabric_width_mm = layout.width_mm;
    lo.allow_180 = false;
    const Layout band = layout_pieces(small, lo);
    const double gap = 10;
    for (Placement pl : band.placements) {
        pl.piece += int(set.pieces.size());
        pl.offset = pl.offset + Vec2{0, layout.length_mm + gap};
        layout.placements.push_back(pl);
    }
    layout.length_mm += gap + band.length_mm;
    return layout;
}

nlohmann::json pattern_set_report(const PatternSet& set, const PatternSettings& settings) {
    nlohmann::json objects = nlohmann::json::array();
    nlohmann::json pieces = nlohmann::json::array(), seams = nlohmann::json::array(), pairs = nlohmann::json::array();
    nlohmann::json openings = nlohmann::json::array();
    for (const ObjectPattern& op : set.objects) {
        if (op.opening.seam >= 0) {
            nlohmann::json names = nlohmann::json::array();
            for (int p : op.opening.patches) names.push_back(op.pieces[static_cast<std::size_t>(p)].name);
            const Vec3 c = op.transform.apply(op.opening.center);
            openings.push_back({{"object", op.object},
                                {"seam", op.opening.seam_id},
                                {"at", op.opening.at},
                                {"length_mm", op.opening.length_mm},
                                {"seam_length_mm", op.opening.seam_length_mm},
                                {"default", op.opening.is_default},
                                {"pieces", names},
                                {"center_mm", {c.x, c.y, c.z}},
                                {"warnings", op.opening.warnings}});
        }
        nlohmann::json r = pattern_report(op.cut.patches, op.flats, op.pieces, op.options);
        if (r.contains("pieces"))
            for (auto& p : r["pieces"]) {
                p["object"] = op.object;
                pieces.push_back(p);
            }
        if (r.contains("seams"))
            for (auto& s : r["seams"]) {
                s["object"] = op.object;
                seams.push_back(s);
            }
        if (r.contains("pairs"))
            for (auto& q : r["pairs"]) {
                q["object"] = op.object;
                pairs.push_back(q);
            }
    }
    nlohmann::json appliques = nlohmann::json::array(), embroidery = nlohmann::json::array();
    for (const KitApplique& a : set.kit.appliques) {
        nlohmann::json outline = nlohmann::json::array();
        for (Vec2 q : a.piece.outline) outline.push_back({q.x, q.y});
        appliques.push_back({{"object", a.object},
                             {"layer", a.layer},
                             {"name", a.piece.name},
                             {"material", a.use == KitUse::AppliqueFabric ? "fabric" : "felt"},
                             {"color", to_string(a.color)},
                             {"piece", set.pieces[std::size_t(a.host)].name},
                             {"area_mm2", a.flat_area_mm2},
                             {"allowance_mm", a.allowance_mm},
                             {"outline_mm", outline}});
    }
    for (const KitEmbroidery& e : set.kit.embroidery) {
        nlohmann::json on = nlohmann::json::array();
        for (int h : e.hosts) on.push_back(set.pieces[std::size_t(h)].name);
        embroidery.push_back({{"object", e.object},
                              {"layer", e.layer},
                              {"color", to_string(e.color)},
                              {"width_mm", e.width_mm},
                              {"length_mm", e.length_mm},
                              {"pieces", on}});
    }
    const std::vector<SewingStep> steps = sewing_order(set);
    return {{"easytoy_pattern_report", 1},
            {"units", "mm"},
            {"settings", pattern_settings_to_json(settings)},
            {"pieces", pieces},
            {"seams", seams},
            {"pairs", pairs},
            {"opening", openings},
            {"appliques", appliques},
            {"embroidery", embroidery},
            {"kit_warnings", set.kit.warnings},
            {"assembly", sewing_order_json(steps)},
            {"materials", kit_materials_json(kit_materials(set, settings, steps))},
            {"layout", {{"fabric_width_mm", set.layout.width_mm}, {"length_mm", set.layout.length_mm}}}};
}

std::string describe_pattern_file(const PatternSet& set, const PatternSettings& settings, const std::string& extension) {
    std::string ext = extension;
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    auto plural = [](std::size_t n, const char* one, const char* many) { return std::to_string(n) + " " + (n == 1 ? one : many); };
    const std::size_t printed = std::size_t(
        std::count_if(set.pieces.begin(), set.pieces.end(), [](const PatternPiece& p) { return p.duplicate_of < 0; }));
    const bool paint = std::any_of(set.pieces.begin(), set.pieces.end(), [](const PatternPiece& p) { return !p.texture.empty(); });
    std::string pieces = plural(set.pieces.size(), "piece", "pieces") + " to cut";
    if (printed != set.pieces.size()) pieces += " (" + std::to_string(printed) + " printed, the rest are copies)";
    if (!set.kit.appliques.empty()) pieces += " and " + plural(set.kit.appliques.size(), "appliqué", "appliqués");
    const std::string with_paint = paint ? ", with the paint" : ", without the paint";
    if (ext == ".pdf") {
        const PdfOptions o = pdf_options(settings);
        const std::vector<PatternPiece> all = printed_pieces(set);
        return plural(std::size_t(pdf_page_count(pdf_sheets(all, printed_layout(set, all), o), o)), "page", "pages") + " of " + paper_name(settings.paper) +
               " at 1:1 (print at actual size, 100 %; check the 50 mm square on page 1), " + pieces + with_paint + ".";
    }
    if (ext == ".svg") return "An SVG drawing in millimetres at 1:1, " + pieces + with_paint + ".";
    if (ext == ".dxf") return "A DXF R12 drawing in millimetres at 1:1 for a cutter: cutting and sewing lines, " + pieces + ".";
    if (ext == ".png") return "A PNG picture of the layout at 4 pixels a millimetre (not for printing to scale), " + pieces + with_paint + ".";
    if (ext == ".json") return "The pattern report: each piece's area and strain, the seams and which pieces sew together.";
    return "Not a pattern format: use .pdf, .svg, .dxf, .png or .json.";
}

void write_pattern_file(const PatternSet& set, const PatternSettings& settings, const std::filesystem::path& path) {
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    std::string bytes;
    if (ext == ".json") {
        bytes = pattern_set_report(set, settings).dump(2) + "\n";
    } else if (ext == ".pdf") {
        const std::vector<PatternPiece> printed = printed_pieces(set);
        bytes = pattern_pdf(printed, printed_layout(set, printed), pdf_options(settings));
    } else {
        const std::vector<PatternPiece> printed = printed_pieces(set);
        const std::vector<Sheet> sheets = settings.one_piece_per_page && ext != ".dxf"
                                              ? piece_sheets(printed)
                                              : make_sheets(printed, printed_layout(set, printed));
        if (ext == ".svg") bytes = pattern_svg(sheets);
        else if (ext == ".dxf") bytes = pattern_dxf(sheets);
        else if (ext == ".png") bytes = pattern_png(sheets, 4);
        else throw InvalidInput("cannot write a pattern to \"" + path.string() + "\": use .svg, .pdf, .dxf, .png or .json");
    }
    write_file_atomically(path, bytes);
}

}  // namespace easytoy
