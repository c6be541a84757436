// src/core/doc/commands/pattern_commands.cpp — the patterns op: sets how the sewing patterns are
// made and printed (seam allowance, paper, strain target…) and checks at once that every object
// with seams can be cut into flat pieces, so a seam layout that cannot be flattened is refused
// here with the place a seam is missing, not later when exporting.
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/doc/command_registry.h"
#include "core/doc/commands/object_commands.h"
#include "core/doc/pattern_build.h"
#include "core/doc/pattern_cache.h"
#include "core/doc/preview_build.h"
#include "core/pattern/auto_darts.h"
#include "core/pattern/pattern_check.h"
#include "core/doc/surface_json.h"
#include "core/util/errors.h"
#include "core/util/text.h"

namespace easytoy {

namespace {

class SetPatternSettingsCommand : public Command {
public:
    SetPatternSettingsCommand(PatternSettings before, PatternSettings after, nlohmann::json step)
        : before_(std::move(before)), after_(std::move(after)), step_(std::move(step)) {}
    std::string op() const override { return "patterns"; }
    std::string label() const override { return "Pattern settings"; }
    void apply(Document& doc) override { doc.set_pattern_settings(after_); }
    void revert(Document& doc) override { doc.set_pattern_settings(before_); }
    nlohmann::json to_json() const override { return step_; }

private:
    PatternSettings before_, after_;
    nlohmann::json step_;
};

// The dart Suggest cut proposes for piece `piece` of `o` (built as `op`), named `id`
// (pattern/auto_darts.h, suggested_dart).
// \throw InvalidInput when the piece has no dart to suggest or it is shorter than 0.1 mm
Seam dart_seam(const SceneObject& o, const ObjectPattern& op, std::size_t piece, std::string id, const Camera& view,
               double* length = nullptr) {
    Seam dart;
    try {
        dart = suggested_dart(*o.mesh, o.seams, op.cut.patches[piece], op.flats[piece], length);
    } catch (const InvalidInput& e) {
        throw InvalidInput("suggest_cut: piece " + std::to_string(piece + 1) + " of " + in_quotes(o.id) + ": " + e.what());
    }
    dart.id = std::move(id);
    dart.view = view;
    return dart;
}

// Where a point of object `op` (object-local) lies on the toy, in words, then in the object's
// millimetres: "at the bottom front left (around x=…, y=…, z=… mm)" (place_name over the bounds
// of every object's pieces, world coordinates). The maker finds the place on the model.
class ToyPlaces {
public:
    explicit ToyPlaces(const PatternSet& set) {
        for (const ObjectPattern& op : set.objects)
            for (const Patch& p : op.cut.patches) bounds_.add(p.positions, op.transform);
    }
    PlaceText of(const ObjectPattern& op) const {
        return [this, &op](Vec3 p) {
            return "at the " + place_name(op.transform.apply(p), bounds_.lo, bounds_.hi) + " (" + location(p) + ")";
        };
    }

private:
    WorldBounds bounds_;
};

// The problems the stage checks find in a built pattern set, at most kMaxProblemsPerObject an
// object (then how many more), pieces named as printed.
std::vector<std::string> pattern_problems(const PatternSet& set) {
    constexpr std::size_t kMaxProblemsPerObject = 4;
    std::vector<std::string> out;
    auto add = [&](const StageCheck& c, std::size_t& shown, std::size_t& more) {
        for (const std::string& p : c.problems) {
            if (shown == kMaxProblemsPerObject) {
                ++more;
                continue;
            }
            ++shown;
            out.push_back(p);
        }
    };
    const ToyPlaces places(set);
    for (const ObjectPattern& op : set.objects) {
        std::size_t shown = 0, more = 0;
        add(check_patches(op.cut.patches, {}, op.object, places.of(op)), shown, more);
        add(check_flats(op.cut.patches, op.flats, {}, op.object, places.of(op)), shown, more);
        add(check_pairs(op.cut.patches, op.flats, {}, op.object, op.options.seam_names), shown, more);
        if (more) out.push_back(op.object + ": and " + std::to_string(more) + " more problem" + (more == 1 ? "" : "s"));
    }
    std::size_t shown = 0, more = 0;
    add(check_sheets(set.pieces, set.layout), shown, more);
    if (more) out.push_back("layout: and " + std::to_string(more) + " more problem" + (more == 1 ? "" : "s"));
    return out;
}

// auto_darts on `o` (pattern/auto_darts.h): the object with the kept darts, named with the
// scene's free letters and drawn in `view`; says per piece what was reached.
SceneObject add_auto_darts(const SceneObject& o, const Document& doc, const std::vector<SceneObject>& pending,
                           const PatternSettings& settings, const Camera& view, const StepContext& ctx) {
    AutoDartsOptions options;
    options.max_strain = settings.max_strain;
    options.progress = [&ctx](double f) { return !ctx.progress || ctx.progress(f); };
    AutoDartsResult r;
    try {
        r = auto_darts(*o.mesh, o.seams, options);
    } catch (const OperationCancelled&) {
        throw;
    } catch (const TopologyError& e) {
        throw TopologyError("object " + in_quotes(o.id) + ": " + e.what());
    }
    SceneObject cur = o;
    for (std::size_t k = o.seams.size(); k < r.seams.size(); ++k) {
        Seam s = r.seams[k];
        s.id = doc.free_seam_label(cur, pending);
        s.view = view;
        cur.seams.push_back(std::move(s));
    }
    for (std::size_t i = 0; i < r.pieces.size(); ++i) {
        const AutoDartsPiece& p = r.pieces[i];
        if (!(p.strain_before > settings.max_strain)) continue;
        const int darts = static_cast<int>(p.darts.size());
        char buf[160];
        std::snprintf(buf, sizeof buf, "auto_darts: %s %zu: mean strain %.1f %% -> %.1f %% with %d dart%s", o.id.c_str(),
                      i + 1, 100 * p.strain_before, 100 * p.strain_after, darts, darts == 1 ? "" : "s");
        std::string msg = buf;
        if (darts) {
            msg += " (";
            for (std::size_t d = 0; d < p.darts.size(); ++d) msg += (d ? ", " : "") + cur.seams[p.darts[d]].id;
            msg += ")";
        }
        if (p.strain_after > settings.max_strain) {
            std::snprintf(buf, sizeof buf, ", still over the %.1f %% target", 100 * settings.max_strain);
            msg += buf;
            const std::string why = p.mirrors >= 0 ? "its darts mirror those of " + o.id + " " + std::to_string(p.mirrors + 1)
                                    : !p.why_stopped.empty() ? p.why_stopped
                                    : darts == options.max_darts_per_piece
                                        ? std::to_string(options.max_darts_per_piece) + " darts is the most added"
                                        : std::string("the darts of a piece beside it moved it");
            msg += ": " + why;
        }
        ctx.warn(msg);
    }
    return cur;
}

// A piece whose mean strain is over this is too far from flat for darts to help much (a
// hemisphere is at about 10 %, and its darts bring it to 3 %; the elephant's front piece, with
// the trunk inside it, was at 96 % and its darts made it worse).
constexpr double kDartsCanHelp = 0.15;

// The patterns step: the settings and, with auto_darts, the darts it added, as one undo step.
class PatternsCommand : public Command {
public:
    PatternsCommand(PatternSettings before, PatternSettings after, nlohmann::json step,
                    std::vector<SceneObject> objects_before, std::vector<SceneObject> objects_after)
        : settings_(std::move(before), std::move(after), step), step_(step) {
        if (!objects_after.empty())
            darts_ = std::make_unique<ReplaceObjectsCommand>(std::move(objects_before), std::move(objects_after), step,
                                                             "Pattern settings");
    }
    std::string op() const override { return "patterns"; }
    std::string label() const override { return darts_ ? "Pattern settings and darts" : "Pattern settings"; }
    void apply(Document& doc) override {
        if (darts_) darts_->apply(doc);
        try {
            settings_.apply(doc);
        } catch (...) {
            if (darts_) darts_->revert(doc);
            throw;
        }
    }
    void revert(Document& doc) override {
        settings_.revert(doc);
        try {
            if (darts_) darts_->revert(doc);
        } catch (...) {
            settings_.apply(doc);
            throw;
        }
    }
    nlohmann::json to_json() const override { return step_; }
    void held_meshes(std::vector<const Mesh*>& out) const override {
        if (darts_) darts_->held_meshes(out);
    }
    std::size_t extra_bytes() const override { return 256 + (darts_ ? darts_->extra_bytes() : 0); }

private:
    SetPatternSettingsCommand settings_;
    std::unique_ptr<ReplaceObjectsCommand> darts_;
    nlohmann::json step_;
};

std::unique_ptr<Command> make_patterns(const StepArgs& a, const Document& doc, const StepContext& ctx) {
    a.allow_only({"seam_allowance_mm", "seam_allowance_by_seam", "seam_allowance_by_piece", "paper", "max_strain",
                  "auto_darts", "fabric_width_mm", "one_piece_per_page", "print_texture"});
    nlohmann::json merged = pattern_settings_to_json(doc.pattern_settings());
    for (const auto& [k, v] : a.json().items())
        if (k != "op") merged[k] = v;
    const PatternSettings after = pattern_settings_from_json(merged);
    // auto_darts runs when this step asks for it (not on every later settings change, which would
    // add darts each time): the darts it keeps are ordinary seams of this undo step.
    std::vector<SceneObject> objects_before, objects_after;
    const bool add_darts = a.has("auto_darts") && after.auto_darts;
    if (add_darts) {
        for (const SceneObject& o : doc.objects()) {
            if (!o.visible || !o.mesh || o.seams.empty()) continue;
            SceneObject darted = add_auto_darts(o, doc, objects_after, after, doc.camera(), ctx);
            if (darted.seams.size() == o.seams.size()) continue;
            objects_before.push_back(o);
            objects_after.push_back(std::move(darted));
        }
    }
    // Built with the new settings, so that the exports that follow find them in the document's
    // pattern cache (pattern_cache.h) and do not build them again; a refusal (a patch that is
    // not a disk) comes here, with the place a seam is missing. With new darts the scene this
    // step leaves is built (the exports after it build it again once: the cache holds the
    // document as it is now).
    std::shared_ptr<const PatternSet> set;
    if (objects_after.empty()) {
        set = cached_patterns(doc, after, ctx.progress);
    } else {
        std::vector<SceneObject> scene = doc.objects();
        for (SceneObject& o : scene)
            for (const SceneObject& d : objects_after)
                if (d.id == o.id) o = d;
        set = std::make_shared<const PatternSet>(build_patterns(scene, after, ctx.progress));
    }
    // What the maker needs to hear: which pieces will not lie as the model does (how many to cut
    // is printed on each piece), and where on the toy they strain most.
    const ToyPlaces places(*set);
    for (std::size_t i = 0; i < set->pieces.size(); ++i) {
        const PatternPiece& p = set->pieces[i];
        const auto [object, patch] = set->piece_source[i];
        const double strain = set->objects[object].flats[patch].mean_edge_strain;
        if (p.duplicate_of >= 0 || !(strain > after.max_strain)) continue;
        char buf[64];
        std::snprintf(buf, sizeof buf, "mean strain %.1f %% exceeds the %.1f %% target", 100 * strain,
                      100 * after.max_strain);
        const Patch& patch_3d = set->objects[object].cut.patches[patch];
        const FlatPatch& flat = set->objects[object].flats[patch];
        std::size_t peak = 0;
        for (std::size_t t = 1; t < flat.face_strain.size(); ++t)
            if (flat.face_strain[t] > flat.face_strain[peak]) peak = t;
        std::string where;
        if (peak < patch_3d.triangles.size()) {
            const auto& tri = patch_3d.triangles[peak];
            const Vec3 c = (1.0 / 3) * (patch_3d.positions[tri[0]] + patch_3d.positions[tri[1]] + patch_3d.positions[tri[2]]);
            where = ", straining most " + places.of(set->objects[object])(c);
        }
        // Far from flat (a deep pocket, a limb inside the piece): darts only nibble at that. Where
        // it strains most is where a seam is missing.
        if (strain <= kDartsCanHelp)
            ctx.warn(p.name + ": " + buf + where + ": add darts or seams (Suggest cut in the Patterns dock)");
        else
            ctx.warn(p.name + ": " + buf + where + ": too far from flat for darts; it needs seams (Suggest seams in the "
                     "Patterns dock, or the Seam tool)");
    }
    // And what would make a piece hard to cut or sew: each stage's check (pattern_check.h).
    for (const std::string& problem : pattern_problems(*set)) ctx.warn(problem);
    // And an opening too short to turn the toy through (pattern/opening_place.h).
    for (const ObjectPattern& op : set->objects)
        for (const std::string& w : op.opening.warnings) ctx.warn(w);
    // And an appliqué cut off at a seam, an embroidery line across one (doc/applique_build.h).
    for (const std::string& w : set->kit.warnings) ctx.warn(w);
    return std::make_unique<PatternsCommand>(doc.pattern_settings(), after, a.json(), std::move(objects_before),
                                             std::move(objects_after));
}

// suggest_cut {object, [piece]}: the dart "Suggest cut" proposes for a piece (pattern/
// suggest_cut.h; default: the object's piece with the highest mean strain), added as an open
// seam from the piece's border to the tip (dart_seam).
std::unique_ptr<Command> make_suggest_cut(const StepArgs& a, const Document& doc, const StepContext& ctx) {
    a.allow_only({"object", "piece", "id"});
    const SceneObject& o = doc.object(a.string("object"));
    if (o.seams.empty())
        throw InvalidInput("suggest_cut: object " + in_quotes(o.id) + " has no seams: a dart starts on a piece's border "
                           "(add a seam first, e.g. {\"op\": \"seam\", \"outline\": " + in_quotes(o.id) + "})");
    const PatternSet set = build_patterns(std::vector<SceneObject>{o}, doc.pattern_settings(), ctx.progress);
    const ObjectPattern& op = set.objects.at(0);
    std::size_t piece = 0;
    if (a.has("piece")) {
        const long long k = a.integer_or("piece", 1);
        if (k < 1 || static_cast<std::size_t>(k) > op.cut.patches.size())
            throw InvalidInput("suggest_cut: object " + in_quotes(o.id) + " has pieces 1 to " +
                               std::to_string(op.cut.patches.size()) + ", not " + std::to_string(k));
        piece = static_cast<std::size_t>(k - 1);
    } else {
        for (std::size_t i = 1; i < op.flats.size(); ++i)
            if (op.flats[i].mean_edge_strain > op.flats[piece].mean_edge_strain) piece = i;
    }
    const std::string id = a.has("id") ? a.string("id") : doc.free_seam_label(o);
    if (std::any_of(o.seams.begin(), o.seams.end(), [&](const Seam& sm) { return sm.id == id; }))
        throw InvalidInput("suggest_cut: object " + in_quotes(o.id) + " already has a seam named " + in_quotes(id));
    double length = 0;
    Seam dart = dart_seam(o, op, piece, id, doc.camera(), &length);
    char buf[128];
    std::snprintf(buf, sizeof buf, "dart %s on %s %zu: %.1f mm into the strain peak", dart.id.c_str(), o.id.c_str(),
                  piece + 1, length);
    ctx.warn(buf);
    SceneObject after = o;
    const std::string label = "Dart " + dart.id + " on " + o.id;
    after.seams.push_back(std::move(dart));
    std::vector<SceneObject> b{o}, c{std::move(after)};
    return std::make_unique<ReplaceObjectsCommand>(std::move(b), std::move(c), a.json(), label);
}

}  // namespace

void register_pattern_commands(CommandRegistry& r) {
    r.add("patterns", make_patterns);
    r.add("suggest_cut", make_suggest_cut);
}

}  // namespace easytoy
