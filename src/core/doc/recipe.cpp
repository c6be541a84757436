#include "core/doc/recipe.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>

#include "core/doc/command_registry.h"
#include "core/doc/document.h"
#include "core/doc/pattern_build.h"
#include "core/doc/kit_pdf.h"
#include "core/doc/pattern_cache.h"
#include "core/doc/pick_color.h"
#include "core/doc/preview_build.h"
#include "core/util/atomic_file.h"
#include "core/doc/project_file.h"
#include "core/doc/scene_export.h"
#include "core/mesh/io.h"

namespace easytoy {

RecipeError::RecipeError(int step, std::string op, const std::string& reason)
    : InvalidInput(step == 0 ? reason : "step " + std::to_string(step) + " (" + op + "): " + reason),
      step_(step),
      op_(std::move(op)),
      reason_(reason) {}

nlohmann::json parse_recipe(const std::string& text, const std::string& source) {
    nlohmann::json j;
    try {
        j = nlohmann::json::parse(text);
    } catch (const nlohmann::json::exception& e) {
        throw RecipeError(0, "", source + ": not valid JSON (" + e.what() + ")");
    }
    if (!j.is_object()) throw RecipeError(0, "", source + ": a recipe is a JSON object");
    if (!j.contains("easytoy_recipe") || j["easytoy_recipe"] != 1)
        throw RecipeError(0, "", source + ": not an EasyToy recipe (it needs \"easytoy_recipe\": 1)");
    if (!j.contains("steps") || !j["steps"].is_array())
        throw RecipeError(0, "", source + ": a recipe needs a list \"steps\"");
    return j;
}

std::filesystem::path resolve_output_path(const std::filesystem::path& out_dir, const std::string& path) {
    if (path.empty()) throw InvalidInput("the output path is empty");
    const std::filesystem::path p(path);
    if (p.is_absolute() || p.has_root_name() || p.has_root_directory())
        throw InvalidInput("output path \"" + path + "\" is absolute; outputs are written inside the --out folder");
    for (const auto& part : p)
        if (part == "..")
            throw InvalidInput("output path \"" + path + "\" uses \"..\"; outputs stay inside the --out folder");
    if (!p.has_filename()) throw InvalidInput("output path \"" + path + "\" names no file");
    return out_dir / p.lexically_normal();
}

namespace {

// The ops that are not document edits: they read or write files, move the camera or walk the
// history. Each returns the files it wrote.
using Action = std::function<void(Document&, const StepArgs&, const RecipeOptions&, StepReport&)>;

void ensure_parent(const std::filesystem::path& p) {
    std::error_code ec;
    std::filesystem::create_directories(p.parent_path(), ec);
    if (ec) throw IoError(p.parent_path().string() + ": cannot create the folder (" + ec.message() + ")");
}

void do_view(Document& doc, const StepArgs& a, const RecipeOptions&, StepReport&) {
    a.allow_only({"preset", "yaw_deg", "pitch_deg", "zoom", "target"});
    Camera c = doc.camera();
    c.preset = parse_view_preset(a.string_or("preset", to_string(c.preset)));
    c.yaw_deg = a.number_or("yaw_deg", a.has("preset") ? 0.0 : c.yaw_deg);
    c.pitch_deg = a.number_or("pitch_deg", a.has("preset") ? 0.0 : c.pitch_deg);
    c.zoom = a.number_or("zoom", c.zoom);
    if (!(c.zoom > 0)) throw InvalidInput("field \"zoom\" must be positive");
    c.target = a.vec3_or("target", c.target);
    doc.set_camera(c);
}

void do_export(Document& doc, const StepArgs& a, const RecipeOptions& o, StepReport& report) {
    a.allow_only({"path", "object", "preview", "kit"});
    const std::string rel = a.string("path");
    const auto path = resolve_output_path(o.out_dir, rel);
    const std::string ext = mesh_format_of(path);
    if (a.boolean_or("preview", false)) {
        if (!doc.preview()) throw InvalidInput("there is no stuffed-toy preview to export: run a preview step first");
        ensure_parent(path);
        if (ext == "json") write_file_atomically(path, preview_report(*doc.preview()).dump(2) + "\n");
        else if (ext == "obj" || ext == "glb" || ext == "stl" || ext == "ply") write_preview_shape(*doc.preview(), path);
        else throw InvalidInput("a preview exports to .obj, .glb, .stl, .ply (the stuffed shape) or .json (the deviation report)");
        report.wrote.push_back(rel);
        return;
    }
    if (ext == "svg" || ext == "pdf" || ext == "dxf" || ext == "png" || ext == "json") {
        if (a.has("object")) throw InvalidInput("a pattern export covers every object with seams: drop \"object\"");
        const bool kit = a.boolean_or("kit", false);
        if (kit && ext != "pdf") throw InvalidInput("field \"kit\": the sewing kit is a .pdf, not ." + ext);
        const auto set = cached_patterns(doc);  // reuses the patterns step's pieces when nothing changed
        ensure_parent(path);
        if (kit) write_file_atomically(path, kit_pdf(*set, doc.pattern_settings()));
        else write_pattern_file(*set, doc.pattern_settings(), path);
        report.wrote.push_back(rel);
        return;
    }
    if (ext != "obj" && ext != "stl" && ext != "ply" && ext != "glb" && ext != "off")
        throw InvalidInput("cannot export to \"" + rel + "\": use .obj, .stl, .ply, .off or .glb");
    std::vector<const SceneObject*> list;
    if (a.has("object")) {
        list.push_back(&doc.object(a.string("object")));
    } else {
        for (const SceneObject& obj : doc.objects())
            if (obj.visible) list.push_back(&obj);
    }
    if (list.empty()) throw InvalidInput("there is nothing to export: the scene has no visible object");
    ensure_parent(path);
    export_scene_objects(list, path);
    report.wrote.push_back(rel);
    if (ext == "obj") {
        report.wrote.push_back(std::filesystem::path(rel).replace_extension(".mtl").string());
        if (std::filesystem::exists(std::filesystem::path(path).replace_extension(".png")))
            report.wrote.push_back(std::filesystem::path(rel).replace_extension(".png").string());
    }
}

void do_save(Document& doc, const StepArgs& a, const RecipeOptions& o, StepReport& report) {
    a.allow_only({"path"});
    const std::string rel = a.string("path");
    const auto path = resolve_output_path(o.out_dir, rel);
    if (path.extension() != ".etoy") throw InvalidInput("a project is saved as .etoy, not \"" + rel + "\"");
    ensure_parent(path);
    save_project(doc, path);
    report.wrote.push_back(rel);
}

void do_open(Document& doc, const StepArgs& a, const RecipeOptions& o, StepReport&) {
    a.allow_only({"path"});
    const std::string rel = a.string("path");
    std::filesystem::path p(rel);
    if (!p.is_absolute()) {
        // Relative to the recipe's folder; a project this recipe saved earlier is found in --out.
        const auto in_recipe = o.input_dir / p;
        p = std::filesystem::exists(in_recipe) ? in_recipe : resolve_output_path(o.out_dir, rel);
    }
    load_project(doc, p);
}

void do_history(Document& doc, const StepArgs& a, bool undo) {
    a.allow_only({"count"});
    const long long n = a.integer_or("count", 1, 1'000'000);
    for (long long i = 0; i < n; ++i) {
        const bool ok = undo ? doc.undo() : doc.redo();
        if (!ok)
            throw InvalidInput(std::string("nothing to ") + (undo ? "undo" : "redo") + " (after " + std::to_string(i) +
                               " of " + std::to_string(n) + ")");
    }
}

// The eyedropper: the colour of the reference image (default) or of the painted surface at a
// view-plane point; later paint steps use it with "color": "picked".
void do_pick_color(Document& doc, const StepArgs& a, const RecipeOptions&, StepReport&) {
    a.allow_only({"at", "from"});
    const Vec2 at = a.vec2("at");
    const std::string from = a.string_or("from", "background");
    if (from == "background") doc.set_picked_color(pick_background_color(doc, at));
    else if (from == "surface") doc.set_picked_color(pick_surface_color(doc, at));
    else throw InvalidInput("field \"from\" is \"background\" or \"surface\"");
}

// The stuffed-toy preview: the patterns sewn and stuffed; export with "preview": true writes it.
void do_preview(Document& doc, const StepArgs& a, const RecipeOptions&, StepReport& report) {
    a.allow_only({"fabric", "firmness", "rough"});
    const std::string fabric = a.string_or("fabric", "felt");
    const double firmness = a.number_or("firmness", 0.8);
    // "rough": the window's first result (kRoughPreviewTriangles an object), to time it.
    const double triangles = a.boolean_or("rough", false) ? kRoughPreviewTriangles : kPreviewTriangles;
    auto preview = std::make_shared<StuffedPreview>(build_preview(*cached_patterns(doc), fabric, firmness, {}, triangles));
    for (const ObjectPreview& pv : preview->objects) {
        char buf[200];
        std::snprintf(buf, sizeof buf, "%s: %s after %d iterations on %zu triangles, Hausdorff %.2f mm, volume ratio %.3f",
                      pv.object.c_str(), pv.result.converged ? "converged" : "NOT converged", pv.result.iterations,
                      pv.shell.triangles.size(), pv.result.deviation.hausdorff_mm, pv.result.deviation.volume_ratio);
        report.warnings.push_back(pv.mesh_note.empty() ? std::string(buf) : std::string(buf) + "; " + pv.mesh_note);
    }
    doc.set_preview(std::move(preview));
}

const std::map<std::string, Action>& actions() {
    static const std::map<std::string, Action> map = {
        {"view", do_view},
        {"export", do_export},
        {"save", do_save},
        {"open", do_open},
        {"pick_color", do_pick_color},
        {"preview", do_preview},
        {"undo", [](Document& d, const StepArgs& a, const RecipeOptions&, StepReport&) { do_history(d, a, true); }},
        {"redo", [](Document& d, const StepArgs& a, const RecipeOptions&, StepReport&) { do_history(d, a, false); }},
    };
    return map;
}

}  // namespace

void check_recipe_ops(const nlohmann::json& recipe) {
    if (!recipe.is_object() || !recipe.contains("steps") || !recipe["steps"].is_array())
        throw RecipeError(0, "", "a recipe needs a list \"steps\"");
    const auto& steps = recipe["steps"];
    const CommandRegistry& registry = CommandRegistry::builtin();
    const auto& planned = planned_ops();
    for (std::size_t i = 0; i < steps.size(); ++i) {
        const int n = static_cast<int>(i + 1);
        const auto& s = steps[i];
        if (!s.is_object() || !s.contains("op") || !s["op"].is_string())
            throw RecipeError(n, "?", "a step must be an object with a string field \"op\"");
        const std::string op = s["op"].get<std::string>();
        if (actions().count(op) || registry.find(op)) continue;
        if (std::find(planned.begin(), planned.end(), op) != planned.end())
            throw RecipeError(n, op, "not implemented yet: " + op);
        throw RecipeError(n, op, "unknown op \"" + op + "\"");
    }
}

void run_recipe(Document& doc, const nlohmann::json& recipe, const RecipeOptions& options) {
    // Check every op first: nothing runs if a step names an op this build cannot do.
    check_recipe_ops(recipe);
    const auto& steps = recipe.at("steps");
    const CommandRegistry& registry = CommandRegistry::builtin();
    for (std::size_t i = 0; i < steps.size(); ++i) {
        StepReport report;
        report.step = static_cast<int>(i + 1);
        report.op = steps[i]["op"].get<std::string>();
        const auto start = std::chrono::steady_clock::now();
        try {
            auto it = actions().find(report.op);
            if (it != actions().end()) {
                it->second(doc, StepArgs(steps[i]), options, report);
            } else {
                StepContext ctx{options.input_dir, &report.warnings};
                doc.execute(registry.make(steps[i], doc, ctx));
            }
        } catch (const RecipeError&) {
            throw;
        } catch (const Error& e) {
            throw RecipeError(report.step, report.op, e.what());
        } catch (const std::bad_alloc&) {
            throw RecipeError(report.step, report.op, "out of memory");
        } catch (const std::exception& e) {
            throw RecipeError(report.step, report.op, std::string("internal error: ") + e.what());
        }
        report.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        if (options.on_step) options.on_step(report);
    }
}

}  // namespace easytoy
