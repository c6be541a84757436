// src/core/doc/applique_build.cpp — see applique_build.h for the contract.
#include "core/doc/applique_build.h"

#include <polyclipping/clipper.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "core/paint/paint_field.h"
#include "core/pattern/piece_shape.h"
#include "core/util/barycentric.h"
#include "core/util/errors.h"
#include "core/util/text.h"

namespace easytoy {

namespace {

constexpr double kClipperScale = 1e4;   // Clipper works on integers: 0.1 µm units
constexpr double kArcToleranceMm = 0.002;
constexpr double kInsideToleranceMm = 0.05;
// Two neighbouring outline points farther apart flat than twice their 3D distance plus this lie
// on the two sides of a seam inside one piece.
constexpr double kJumpMm = 1.0;

// Where a surface point lands on the pieces: its patch and its position in the piece's
// coordinates (patch -1: not found).
struct FlatPoint {
    int patch = -1;
    Vec2 at{};
};

// The map from the object's surface to the flat pieces, through the cut mesh.
class FlatMap {
public:
    FlatMap(const SeamCut& cut, const std::vector<FlatPatch>& flats, const std::vector<PatternPiece>& pieces,
            std::size_t original_faces)
        : cut_(cut), flats_(flats), pieces_(pieces), cut_faces_(original_faces), local_(cut.original_face.size(), {-1, -1}) {
        for (std::size_t f = 0; f < cut.original_face.size(); ++f)
            if (cut.original_face[f] < original_faces) cut_faces_[cut.original_face[f]].push_back(std::uint32_t(f));
        for (std::size_t p = 0; p < cut.patches.size(); ++p)
            for (std::size_t t = 0; t < cut.patches[p].source_face.size(); ++t)
                local_[cut.patches[p].source_face[t]] = {int(p), int(t)};
    }

    // The anchor's point in the cut face (of its original face) it lies in, carried to the flat
    // patch by its barycentric weights there.
    FlatPoint map(const SurfaceAnchor& a) const {
        if (a.face >= cut_faces_.size()) return {};
        double best = std::numeric_limits<double>::infinity();
        FlatPoint out;
        for (std::uint32_t f : cut_faces_[a.face]) {
            const auto [p, t] = local_[f];
            if (p < 0) continue;
            const Patch& patch = cut_.patches[std::size_t(p)];
            const auto& tri = patch.triangles[std::size_t(t)];
            Vec3 w = barycentric_weights(patch.positions[tri[0]], patch.positions[tri[1]], patch.positions[tri[2]], a.point);
            const double outside = -std::min({w.x, w.y, w.z, 0.0});
            if (outside >= best) continue;
            best = outside;
            w = {std::max(w.x, 0.0), std::max(w.y, 0.0), std::max(w.z, 0.0)};
            const double s = w.x + w.y + w.z;
            w = (1.0 / s) * w;
            const auto& uv = flats_[std::size_t(p)].uv;
            const Vec2 flat = w.x * uv[tri[0]] + w.y * uv[tri[1]] + w.z * uv[tri[2]];
            out = {p, pieces_[std::size_t(p)].from_flat(flat)};
        }
        return out;
    }

    // The point of patch p's border nearest to q (3D), in the piece's coordinates. The two sides
    // of a seam inside one piece (a dart, a tube's side seam) lie at the same 3D place: of those,
    // the one nearest `hint` on the piece.
    Vec2 nearest_on_border(int p, Vec3 q, Vec2 hint) const {
        const Patch& patch = cut_.patches[std::size_t(p)];
        const auto& uv = flats_[std::size_t(p)].uv;
        const PatternPiece& piece = pieces_[std::size_t(p)];
        struct Candidate {
            double dist;
            Vec2 at;
        };
        std::vector<Candidate> all;
        double best = std::numeric_limits<double>::infinity();
        for (const auto& loop : patch.boundary_loops)
            for (std::size_t i = 0; i < loop.size(); ++i) {
                const std::uint32_t va = loop[i], vb = loop[(i + 1) % loop.size()];
                const Vec3 a = patch.positions[va], d = patch.positions[vb] - a;
                const double dd = dot(d, d);
                const double t = dd > 0 ? std::clamp(dot(q - a, d) / dd, 0.0, 1.0) : 0.0;
                const double dist = norm(q - (a + t * d));
                best = std::min(best, dist);
                all.push_back({dist, piece.from_flat(uv[va] + t * (uv[vb] - uv[va]))});
            }
        Vec2 at{};
        double nearest = std::numeric_limits<double>::infinity();
        for (const Candidate& c : all)
            if (c.dist <= best + 1e-6 && norm(c.at - hint) < nearest) nearest = norm(c.at - hint), at = c.at;
        return at;
    }

private:
    const SeamCut& cut_;
    const std::vector<FlatPatch>& flats_;
    const std::vector<PatternPiece>& pieces_;
    std::vector<std::vector<std::uint32_t>> cut_faces_;  // per original face
    std::vector<std::pair<int, int>> local_;             // per cut face: (patch, triangle)
};

std::string layer_name(const SceneObject& o, const PaintLayer& l) {
    return "layer " + in_quotes(l.id) + " of object " + in_quotes(o.id);
}

// Consecutive points closer than 1 µm are one (the border clamp repeats points).
void drop_repeats(std::vector<Vec2>& loop) {
    std::vector<Vec2> out;
    for (Vec2 q : loop)
        if (out.empty() || norm(q - out.back()) > 1e-3) out.push_back(q);
    while (out.size() > 1 && norm(out.front() - out.back()) <= 1e-3) out.pop_back();
    loop = std::move(out);
}

std::vector<Vec2> offset_loop(const std::vector<Vec2>& loop, double mm) {
    ClipperLib::Path path;
    for (Vec2 q : loop)
        path.push_back({ClipperLib::cInt(std::llround(q.x * kClipperScale)), ClipperLib::cInt(std::llround(q.y * kClipperScale))});
    ClipperLib::ClipperOffset offset(2.0, kArcToleranceMm * kClipperScale);
    offset.AddPath(path, ClipperLib::jtRound, ClipperLib::etClosedPolygon);
    ClipperLib::Paths out;
    offset.Execute(out, mm * kClipperScale);
    const ClipperLib::Path* best = nullptr;
    double best_area = 0;
    for (const auto& p : out)
        if (const double a = std::abs(ClipperLib::Area(p)); a > best_area) best_area = a, best = &p;
    if (!best) return loop;
    std::vector<Vec2> result;
    for (const auto& q : *best) result.push_back({double(q.X) / kClipperScale, double(q.Y) / kClipperScale});
    if (polygon_area(result) < 0) std::reverse(result.begin(), result.end());
    return result;
}

// Phase: an appliqué fill's loop on its host piece.
void add_applique(const SceneObject& o, const PaintLayer& l, const FlatMap& map, std::vector<PatternPiece>& pieces,
                  KitPaint& kit) {
    if (l.path.size() < 3)
        throw InvalidInput(layer_name(o, l) + " has no painted region left on the surface: it cannot be cut as an appliqué");
    std::vector<FlatPoint> flat;
    std::map<int, int> votes;
    for (const SurfaceAnchor& a : l.path) {
        flat.push_back(map.map(a));
        if (flat.back().patch >= 0) ++votes[flat.back().patch];
    }
    if (votes.empty()) throw InvalidInput(layer_name(o, l) + ": its outline lies on none of the object's pieces");
    const int host = std::max_element(votes.begin(), votes.end(), [](const auto& x, const auto& y) { return x.second < y.second; })->first;
    // The loop's longest stretch that the host's flattening keeps in one piece: on the host, and
    // no step jumping across a seam inside it (a dart, a tube's side seam: flat, the two
    // neighbours land on the seam's two sides, far apart). The rest is put on the host's border,
    // next to where the loop left it.
    const std::size_t n = flat.size();
    auto jumps = [&](std::size_t i, std::size_t j) {
        return norm(flat[j].at - flat[i].at) > 2 * norm(l.path[j].point - l.path[i].point) + kJumpMm;
    };
    std::vector<bool> breaks(n);  // between i and i + 1
    std::size_t break_count = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t j = (i + 1) % n;
        breaks[i] = flat[i].patch != host || flat[j].patch != host || jumps(i, j);
        break_count += breaks[i];
    }
    std::vector<bool> keep(n, break_count == 0);
    std::size_t start = 0;
    if (break_count > 0) {
        std::size_t best_len = 0, best_from = 0;
        for (std::size_t i = 0; i < n; ++i) {
            if (!breaks[(i + n - 1) % n] || flat[i].patch != host) continue;  // a stretch starts at i
            std::size_t len = 1;
            while (len < n && !breaks[(i + len - 1) % n]) ++len;
            if (len > best_len) best_len = len, best_from = i;
        }
        if (best_len == 0) throw InvalidInput(layer_name(o, l) + ": its outline lies on none of the object's pieces");
        for (std::size_t k = 0; k < best_len; ++k) keep[(best_from + k) % n] = true;
        start = best_from;
    }
    std::vector<Vec2> loop;
    std::size_t off_host = 0;
    for (std::size_t k = 0; k < n; ++k) {
        const std::size_t i = (start + k) % n;
        if (keep[i]) {
            loop.push_back(flat[i].at);
        } else {
            loop.push_back(map.nearest_on_border(host, l.path[i].point, loop.back()));
            ++off_host;
        }
    }
    drop_repeats(loop);
    if (loop.size() < 3 || std::abs(polygon_area(loop)) < 1e-6)
        throw InvalidInput(layer_name(o, l) + ": its outline flattens to no area on piece " + in_quotes(pieces[std::size_t(host)].name));
    if (polygon_area(loop) < 0) std::reverse(loop.begin(), loop.end());
    if (off_host)
        kit.warnings.push_back("appliqué " + in_quotes(l.id) + " of " + o.id + " crosses a seam of " +
                               pieces[std::size_t(host)].name + ": it is cut off there (" + std::to_string(off_host) +
                               " of its " + std::to_string(flat.size()) + " outline points lie beyond it)");
    KitApplique ap;
    ap.object = o.id;
    ap.layer = l.id;
    ap.use = l.kit;
    ap.color = l.color;
    ap.host = host;
    ap.allowance_mm = l.kit == KitUse::AppliqueFabric ? kAppliqueFabricAllowanceMm : 0.0;
    ap.flat_area_mm2 = polygon_area(loop);
    PatternPiece& p = ap.piece;
    p.name = o.id + " " + l.id;
    p.patch = -1;
    p.applique = true;
    p.outline = loop;
    p.outline_seam.assign(loop.size(), -1);
    p.edge_allowance_mm.assign(loop.size(), ap.allowance_mm);
    p.allowance = ap.allowance_mm > 0 ? offset_loop(loop, ap.allowance_mm) : loop;
    p.count_text = l.kit == KitUse::AppliqueFabric ? "cut 1 in fabric, 3 mm to turn under" : "cut 1 in felt";
    p.color = l.color;
    p.area_mm2 = ap.flat_area_mm2;
    const Vec2 c = polygon_centroid(loop);
    p.grain = {c, c};
    pieces[std::size_t(host)].guides.push_back({PieceGuide::Kind::Placement, loop, true, l.color, l.id});
    kit.appliques.push_back(std::move(ap));
}

// Phase: an embroidery line, in runs per piece.
void add_embroidery(const SceneObject& o, const PaintLayer& l, const FlatMap& map, std::vector<PatternPiece>& pieces,
                    KitPaint& kit) {
    if (l.path.size() < 2)
        throw InvalidInput(layer_name(o, l) + " has no painted line left on the surface: it cannot be embroidered");
    KitEmbroidery e;
    e.object = o.id;
    e.layer = l.id;
    e.color = l.color;
    e.width_mm = l.width_mm;
    const bool closed = path_is_closed(l);
    const std::size_t n = l.path.size(), segments = closed ? n : n - 1;
    for (std::size_t i = 0; i < segments; ++i) e.length_mm += norm(l.path[(i + 1) % n].point - l.path[i].point);
    std::vector<FlatPoint> flat;
    std::vector<Vec3> at3;
    for (const SurfaceAnchor& a : l.path) {
        flat.push_back(map.map(a));
        at3.push_back(a.point);
    }
    if (closed) {
        flat.push_back(flat.front());
        at3.push_back(at3.front());
    }
    PieceGuide run;
    int run_patch = -1, runs = 0;
    auto finish = [&] {
        if (run_patch >= 0 && run.points.size() >= 2) {
            run.kind = PieceGuide::Kind::Stitch;
            run.color = l.color;
            run.label = l.id;
            pieces[std::size_t(run_patch)].guides.push_back(run);
            ++runs;
            if (std::find(e.hosts.begin(), e.hosts.end(), run_patch) == e.hosts.end()) e.hosts.push_back(run_patch);
        }
        run = {};
    };
    // A new run on another piece, or where the line crosses a seam inside its piece (the two
    // neighbours far apart flat: see add_applique).
    for (std::size_t i = 0; i < flat.size(); ++i) {
        const FlatPoint& q = flat[i];
        const bool jump = i > 0 && q.patch == run_patch &&
                          norm(q.at - flat[i - 1].at) > 2 * norm(at3[i] - at3[i - 1]) + kJumpMm;
        if (q.patch != run_patch || jump) {
            finish();
            run_patch = q.patch;
        }
        if (q.patch >= 0) run.points.push_back(q.at);
    }
    finish();
    if (e.hosts.empty()) throw InvalidInput(layer_name(o, l) + ": its line lies on none of the object's pieces");
    std::sort(e.hosts.begin(), e.hosts.end());
    if (runs > 1)
        kit.warnings.push_back("embroidery " + in_quotes(l.id) + " of " + o.id + " crosses a seam: stitch it after that seam is sewn");
    kit.embroidery.push_back(std::move(e));
}

// Distance from q to the closed polygon's boundary, and whether q is inside (even-odd).
std::pair<double, bool> to_polygon(const std::vector<Vec2>& poly, Vec2 q) {
    double best = std::numeric_limits<double>::infinity();
    bool inside = false;
    for (std::size_t i = 0, n = poly.size(); i < n; ++i) {
        const Vec2 a = poly[i], b = poly[(i + 1) % n], d = b - a;
        const double dd = dot(d, d);
        const double t = dd > 0 ? std::clamp(dot(q - a, d) / dd, 0.0, 1.0) : 0.0;
        best = std::min(best, norm(q - (a + t * d)));
        if ((a.y > q.y) != (b.y > q.y) && q.x < a.x + (q.y - a.y) / (b.y - a.y) * d.x) inside = !inside;
    }
    return {best, inside};
}

bool segments_cross(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
    auto side = [](Vec2 p, Vec2 q, Vec2 r) { return (q.x - p.x) * (r.y - p.y) - (q.y - p.y) * (r.x - p.x); };
    const double s1 = side(a, b, c), s2 = side(a, b, d), s3 = side(c, d, a), s4 = side(c, d, b);
    return ((s1 > 0 && s2 < 0) || (s1 < 0 && s2 > 0)) && ((s3 > 0 && s4 < 0) || (s3 < 0 && s4 > 0));
}

}  // namespace

KitPaint kit_paint(const SceneObject& object, const SeamCut& cut, const std::vector<FlatPatch>& flats,
                   std::vector<PatternPiece>& pieces) {
    KitPaint kit;
    if (!object.mesh) return kit;
    const bool any = std::any_of(object.paint.begin(), object.paint.end(),
                                 [](const PaintLayer& l) { return l.visible && l.kit != KitUse::Print; });
    if (!any) return kit;
    const FlatMap map(cut, flats, pieces, object.mesh->num_faces());
    for (const PaintLayer& l : object.paint) {
        if (!l.visible) continue;
        if (is_applique(l.kit)) add_applique(object, l, map, pieces, kit);
        else if (l.kit == KitUse::Embroidery) add_embroidery(object, l, map, pieces, kit);
    }
    return kit;
}

std::string check_kit_paint(const KitPaint& kit, const std::vector<PatternPiece>& pieces) {
    for (const KitApplique& a : kit.appliques) {
        const std::string what = "appliqué " + in_quotes(a.layer) + " of " + a.object;
        const auto& loop = a.piece.outline;
        if (loop.size() < 3 || !(polygon_area(loop) > 0)) return what + ": its outline has no area";
        for (std::size_t i = 0, n = loop.size(); i < n; ++i)
            for (std::size_t j = i + 2; j < n; ++j) {
                if (i == 0 && j == n - 1) continue;
                if (segments_cross(loop[i], loop[i + 1], loop[j], loop[(j + 1) % n]))
                    return what + ": its outline crosses itself near x=" + std::to_string(loop[i].x) + ", y=" + std::to_string(loop[i].y);
            }
        if (a.host < 0 || std::size_t(a.host) >= pieces.size()) return what + ": it has no host piece";
        const auto& host = pieces[std::size_t(a.host)].outline;
        for (Vec2 q : loop) {
            const auto [dist, inside] = to_polygon(host, q);
            if (!inside && dist > kInsideToleranceMm)
                return what + ": its outline leaves its piece " + pieces[std::size_t(a.host)].name + " by " +
                       std::to_string(dist) + " mm";
        }
    }
    return "";
}

}  // namespace easytoy
