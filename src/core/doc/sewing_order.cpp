// src/core/doc/sewing_order.cpp — see sewing_order.h for the contract.
#include "core/doc/sewing_order.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <set>
#include <tuple>

#include "core/pattern/sewing_pairs.h"

namespace easytoy {

namespace {

// One seam of one object, as sewn: its stretches and what the step needs to say.
struct SeamWork {
    int seam = -1;
    bool dart = true;  // every stretch joins a piece to itself
    std::vector<std::pair<int, int>> stretches;  // patch pairs
    double length_mm = 0;
};

std::vector<SeamWork> seam_work(const ObjectPattern& op) {
    std::map<int, SeamWork> by_seam;
    for (const SewingPair& p : sewing_pairs(op.cut.patches, op.flats)) {
        SeamWork& w = by_seam[p.seam];
        w.seam = p.seam;
        w.dart = w.dart && p.patch_a == p.patch_b;
        w.stretches.emplace_back(p.patch_a, p.patch_b);
        w.length_mm += 0.5 * (p.flat_a_mm + p.flat_b_mm);
    }
    std::vector<SeamWork> out;
    for (auto& [s, w] : by_seam) out.push_back(std::move(w));
    return out;
}

// The first and last notch of a seam on the object's pieces, by their number ("A1" … "A6").
std::pair<std::string, std::string> notch_range(const ObjectPattern& op, int seam) {
    int lo = std::numeric_limits<int>::max(), hi = -1;
    std::string first, last;
    for (const PatternPiece& p : op.pieces)
        for (const Notch& n : p.notches) {
            if (n.seam != seam) continue;
            std::size_t digits = n.label.size();
            while (digits > 0 && std::isdigit(static_cast<unsigned char>(n.label[digits - 1]))) --digits;
            if (digits == n.label.size()) continue;
            const int k = std::stoi(n.label.substr(digits));
            if (k < lo) lo = k, first = n.label;
            if (k > hi) hi = k, last = n.label;
        }
    return {first, last};
}

std::string piece_name(const ObjectPattern& op, int patch) { return op.pieces[static_cast<std::size_t>(patch)].name; }

std::string mm(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.0f mm", v);
    return buf;
}

SewingStep seam_step(const ObjectPattern& op, const SeamWork& w) {
    SewingStep s;
    s.kind = w.dart ? SewingStepKind::Dart : SewingStepKind::Seam;
    s.object = op.object;
    s.seam = w.seam;
    s.seam_label = seam_name(op.options, w.seam);
    s.length_mm = w.length_mm;
    std::set<std::pair<int, int>> seen;
    for (auto [a, b] : w.stretches) {
        if (a > b) std::swap(a, b);
        if (seen.insert({a, b}).second) s.pieces.emplace_back(piece_name(op, a), piece_name(op, b));
    }
    std::tie(s.from_notch, s.to_notch) = notch_range(op, w.seam);
    s.ends_at_opening = op.opening.seam == w.seam;
    // Notches are numbered along each stretch (pattern/piece.h): a seam of several stretches
    // says so rather than naming a range that repeats on each.
    const std::string span = s.from_notch.empty()       ? std::string("end to end")
                             : s.pieces.size() > 1        ? "matching the notches of each stretch (" + s.from_notch +
                                                              (s.from_notch == s.to_notch ? std::string() : " to " + s.to_notch) + ")"
                             : s.from_notch == s.to_notch ? "through notch " + s.from_notch
                                                          : "from notch " + s.from_notch + " to " + s.to_notch;
    if (w.dart) {
        std::string on;
        for (const auto& [a, b] : s.pieces) on += (on.empty() ? "" : " and ") + a;
        s.text = "Sew dart " + s.seam_label + " on " + on + ": fold it right sides together along its middle and sew " +
                 "from the edge to its point, " + span + ".";
        return s;
    }
    std::string pairs;
    for (std::size_t i = 0; i < s.pieces.size(); ++i)
        pairs += (i == 0 ? "" : i + 1 == s.pieces.size() ? " and " : ", ") + s.pieces[i].first + " to " + s.pieces[i].second;
    s.text = "Sew seam " + s.seam_label + ": " + pairs + ", right sides together, " + span;
    if (s.ends_at_opening)
        s.text += ", leaving the opening (" + mm(op.opening.length_mm) + ", between the bars marked \"leave open\") unsewn";
    s.text += ".";
    return s;
}

// Shortest first, the opening's seam last.
void order_seams(std::vector<SewingStep>& steps) {
    std::stable_sort(steps.begin(), steps.end(), [](const SewingStep& a, const SewingStep& b) {
        if (a.ends_at_opening != b.ends_at_opening) return b.ends_at_opening;
        return a.length_mm < b.length_mm;
    });
}

Vec3 world_centroid(const ObjectPattern& op) {
    Vec3 sum{};
    double n = 0;
    for (VertexId v : op.cut.mesh.surface().vertices()) {
        sum = sum + op.transform.apply(op.cut.mesh.position(v));
        n += 1;
    }
    return n > 0 ? (1.0 / n) * sum : sum;
}

// The body's piece nearest to a world point (by its patch's vertices), and that distance.
int nearest_piece(const ObjectPattern& body, Vec3 world) {
    int best = 0;
    double d = std::numeric_limits<double>::infinity();
    for (const Patch& p : body.cut.patches)
        for (Vec3 q : p.positions) {
            const double e = norm(body.transform.apply(q) - world);
            if (e < d) d = e, best = p.index;
        }
    return best;
}

SewingStep close_step(const ObjectPattern& op, bool body) {
    SewingStep s;
    s.kind = SewingStepKind::Close;
    s.object = op.object;
    if (op.opening.seam >= 0) {
        s.ends_at_opening = true;
        s.text = "Turn " + op.object + " right side out through the opening in seam " + op.opening.seam_id +
                 ", stuff it, and close the opening with a ladder stitch.";
    } else {
        s.text = "Turn " + op.object + " right side out and stuff it; its open edge " +
                 (body ? std::string("is") : std::string("goes onto the body when it is attached")) + " left as it is.";
    }
    return s;
}

}  // namespace

const char* sewing_step_kind_name(SewingStepKind kind) {
    switch (kind) {
        case SewingStepKind::Dart: return "dart";
        case SewingStepKind::Seam: return "seam";
        case SewingStepKind::Close: return "close";
        case SewingStepKind::Attach: return "attach";
    }
    return "seam";
}

double world_volume(const ObjectPattern& op) {
    const Mesh& m = op.cut.mesh;
    double v = 0;
    for (FaceId f : m.surface().faces()) {
        const auto c = m.corners(f);
        const Vec3 a = op.transform.apply(m.position(c[0])), b = op.transform.apply(m.position(c[1])),
                   d = op.transform.apply(m.position(c[2]));
        v += dot(a, cross(b, d)) / 6.0;
    }
    return v;
}

int body_object(const PatternSet& set) {
    int best = -1;
    double best_volume = -1, best_area = -1;
    bool best_closed = false;
    for (std::size_t i = 0; i < set.objects.size(); ++i) {
        const ObjectPattern& op = set.objects[i];
        const bool closed = is_closed_sewn(op.cut);
        double area = 0;
        for (const PatternPiece& p : op.pieces) area += p.area_mm2;
        const double volume = closed ? std::abs(world_volume(op)) : 0.0;
        const bool better = best < 0 || (closed && !best_closed) ||
                            (closed == best_closed && (closed ? volume > best_volume : area > best_area));
        if (better) best = int(i), best_volume = volume, best_area = area, best_closed = closed;
    }
    return best;
}

std::vector<SewingStep> sewing_order(const PatternSet& set) {
    std::vector<SewingStep> steps;
    const int body = body_object(set);
    if (body < 0) return steps;
    // The objects in sewing order: small parts in scene order, the body last.
    std::vector<int> order;
    for (std::size_t i = 0; i < set.objects.size(); ++i)
        if (int(i) != body) order.push_back(int(i));
    order.push_back(body);
    std::vector<std::vector<SewingStep>> seams(set.objects.size());
    // Phase 1: the darts, first of all.
    for (int i : order) {
        std::vector<SewingStep> darts;
        for (const SeamWork& w : seam_work(set.objects[std::size_t(i)])) {
            SewingStep s = seam_step(set.objects[std::size_t(i)], w);
            (w.dart ? darts : seams[std::size_t(i)]).push_back(std::move(s));
        }
        std::stable_sort(darts.begin(), darts.end(), [](const SewingStep& a, const SewingStep& b) { return a.seam < b.seam; });
        steps.insert(steps.end(), darts.begin(), darts.end());
    }
    const ObjectPattern& b = set.objects[std::size_t(body)];
    // Phase 2: each small part closed, then attached.
    for (int i : order) {
        if (i == body) continue;
        const ObjectPattern& op = set.objects[std::size_t(i)];
        order_seams(seams[std::size_t(i)]);
        steps.insert(steps.end(), seams[std::size_t(i)].begin(), seams[std::size_t(i)].end());
        steps.push_back(close_step(op, false));
        const Vec3 c = world_centroid(op);
        const int host = nearest_piece(b, c);
        SewingStep s;
        s.kind = SewingStepKind::Attach;
        s.object = op.object;
        s.pieces.emplace_back(op.object, piece_name(b, host));
        char at[96];
        std::snprintf(at, sizeof at, "around x=%.0f, y=%.0f, z=%.0f mm", c.x, c.y, c.z);
        s.text = "Attach " + op.object + " to " + piece_name(b, host) + " where the model shows it (" + at +
                 "): pin it on and sew it on all round with a ladder stitch.";
        steps.push_back(std::move(s));
    }
    // Phase 3: the body's seams, the one with the opening last; then turn, stuff and close.
    order_seams(seams[std::size_t(body)]);
    steps.insert(steps.end(), seams[std::size_t(body)].begin(), seams[std::size_t(body)].end());
    steps.push_back(close_step(b, true));
    return steps;
}

nlohmann::json sewing_order_json(const std::vector<SewingStep>& steps) {
    nlohmann::json out = nlohmann::json::array();
    for (std::size_t i = 0; i < steps.size(); ++i) {
        const SewingStep& s = steps[i];
        nlohmann::json pieces = nlohmann::json::array();
        for (const auto& [a, b] : s.pieces) pieces.push_back({a, b});
        out.push_back({{"step", i + 1},
                       {"kind", sewing_step_kind_name(s.kind)},
                       {"object", s.object},
                       {"seam", s.seam >= 0 ? nlohmann::json(s.seam_label) : nlohmann::json()},
                       {"pieces", pieces},
                       {"from_notch", s.from_notch},
                       {"to_notch", s.to_notch},
                       {"length_mm", s.length_mm},
                       {"ends_at_opening", s.ends_at_opening},
                       {"text", s.text}});
    }
    return out;
}

}  // namespace easytoy
