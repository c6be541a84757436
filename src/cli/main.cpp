// easytoy-cli — EasyToy without a window: replay recipes, check meshes, convert files.
// Exit status: 0 success, 1 "check" found an invalid mesh, 2 bad input or failure.
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "core/doc/document.h"
#include "core/doc/project_file.h"
#include "core/doc/recipe.h"
#include "core/mesh/io.h"
#include "core/mesh/validate.h"
#include "core/util/errors.h"

using namespace easytoy;

namespace {

const char* kUsage =
    "usage: easytoy-cli <command> [options]\n"
    "\n"
    "EasyToy's command line: design plush toys from recipes, without a window.\n"
    "\n"
    "commands:\n"
    "  run RECIPE.json --out DIR [--timings]   replay a recipe; outputs go into DIR\n"
    "  check FILE                              validate a mesh file or a project; prints a JSON report\n"
    "  convert IN OUT                          read a mesh (repairing it) and write another format\n"
    "\n"
    "  easytoy-cli <command> --help            help for one command\n"
    "  easytoy-cli --version\n"
    "\n"
    "exit status: 0 success, 1 invalid mesh (check), 2 bad input or failure\n";

const char* kRunUsage =
    "usage: easytoy-cli run RECIPE.json --out DIR [--timings]\n"
    "\n"
    "Replays the recipe's steps (see docs/recipes.md). Input paths (open, background, import) are\n"
    "relative to the recipe's folder; export and save paths are relative to DIR and may not leave it.\n"
    "--timings prints one JSON line per step: {\"step\":3,\"op\":\"merge\",\"ms\":41.2}.\n"
    "A bad step stops the run with a message naming the step, the op and the reason (exit 2).\n";

const char* kCheckUsage =
    "usage: easytoy-cli check FILE\n"
    "\n"
    "Reads a mesh (.obj .ply .stl .off .glb) as it is, without repairing it, and prints the validity\n"
    "report as one JSON object: closed, manifold, outward, degenerate faces, self-intersections,\n"
    "components, genus, area (mm²), volume (mm³). Exit 0 valid, 1 invalid, 2 unreadable.\n"
    "A project (.etoy) is read whole and each object's mesh (as placed in the scene) is reported:\n"
    "{\"file\":…, \"ok\":…, \"objects\":[{\"id\":…, …report…}], \"curves\":N}.\n";

const char* kConvertUsage =
    "usage: easytoy-cli convert IN OUT\n"
    "\n"
    "Reads IN (repairing it where safe, with a warning for each repair) and writes OUT; the formats\n"
    "follow the extensions (.obj .ply .stl .off .glb).\n";

bool wants_help(const std::vector<std::string>& args) {
    for (const auto& a : args)
        if (a == "--help" || a == "-h") return true;
    return false;
}

std::string read_text(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw IoError(path + ": cannot open (" + std::strerror(errno) + ")");
    in.seekg(0, std::ios::end);
    const auto size = in.tellg();
    if (size > (std::streamoff{64} << 20)) throw IoError(path + ": a recipe larger than 64 MB is refused");
    in.seekg(0);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

int cmd_run(const std::vector<std::string>& args) {
    if (wants_help(args)) {
        std::cout << kRunUsage;
        return 0;
    }
    std::string recipe_path, out_dir;
    bool timings = false;
    for (std::size_t i = 0; i < args.size(); ++i) {
        if (args[i] == "--out" && i + 1 < args.size()) out_dir = args[++i];
        else if (args[i] == "--timings") timings = true;
        else if (recipe_path.empty() && args[i].rfind("--", 0) != 0) recipe_path = args[i];
        else {
            std::cerr << "easytoy-cli run: unexpected argument \"" << args[i] << "\"\n" << kRunUsage;
            return 2;
        }
    }
    if (recipe_path.empty() || out_dir.empty()) {
        std::cerr << kRunUsage;
        return 2;
    }
    const nlohmann::json recipe = parse_recipe(read_text(recipe_path), recipe_path);
    std::filesystem::create_directories(out_dir);
    Document doc;
    RecipeOptions options;
    options.input_dir = std::filesystem::path(recipe_path).parent_path();
    if (options.input_dir.empty()) options.input_dir = ".";
    options.out_dir = out_dir;
    std::vector<std::string> wrote;
    options.on_step = [&](const StepReport& r) {
        for (const auto& w : r.warnings) std::cerr << "warning: step " << r.step << " (" << r.op << "): " << w << "\n";
        for (const auto& f : r.wrote) wrote.push_back(f);
        if (timings) {
            nlohmann::json line = {{"step", r.step}, {"op", r.op}, {"ms", std::round(r.ms * 10) / 10}};
            std::cout << line.dump() << "\n" << std::flush;
        }
    };
    try {
        run_recipe(doc, recipe, options);
    } catch (const RecipeError& e) {
        throw RecipeError(e.step(), e.op(), e.reason().empty() ? e.what() : e.reason());
    }
    for (const auto& f : wrote) std::cout << "wrote " << (std::filesystem::path(out_dir) / f).string() << "\n";
    return 0;
}

int cmd_check(const std::vector<std::string>& args) {
    if (wants_help(args)) {
        std::cout << kCheckUsage;
        return 0;
    }
    if (args.size() != 1) {
        std::cerr << kCheckUsage;
        return 2;
    }
    if (std::filesystem::path(args[0]).extension() == ".etoy") {
        Document doc;
        load_project(doc, args[0]);
        nlohmann::json j = {{"file", args[0]}, {"objects", nlohmann::json::array()}, {"curves", doc.curves().size()}};
        bool ok = true;
        for (const SceneObject& o : doc.objects()) {
            const MeshReport report = validate(o.world_mesh());
            nlohmann::json r = report.to_json();
            r["id"] = o.id;
            j["objects"].push_back(r);
            ok = ok && report.ok;
        }
        j["ok"] = ok;
        std::cout << j.dump() << "\n";
        return ok ? 0 : 1;
    }
    MeshReadOptions ro;
    ro.repair = false;
    MeshReadResult r = read_mesh(args[0], ro);
    MeshReport report = validate(r.mesh);
    nlohmann::json j = report.to_json();
    j["file"] = args[0];
    std::cout << j.dump() << "\n";
    return report.ok ? 0 : 1;
}

int cmd_convert(const std::vector<std::string>& args) {
    if (wants_help(args)) {
        std::cout << kConvertUsage;
        return 0;
    }
    if (args.size() != 2) {
        std::cerr << kConvertUsage;
        return 2;
    }
    MeshReadResult r = read_mesh(args[0]);
    for (const auto& w : r.warnings) std::cerr << "warning: " << args[0] << ": " << w << "\n";
    write_mesh(r.mesh, args[1]);
    std::cout << "wrote " << args[1] << "\n";
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    std::vector<std::string> args(argv + 1, argv + argc);
    if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
        std::cout << kUsage;
        return args.empty() ? 2 : 0;
    }
    if (args[0] == "--version") {
        std::cout << "easytoy-cli " << EASYTOY_VERSION << "\n";
        return 0;
    }
    const std::string command = args[0];
    args.erase(args.begin());
    try {
        if (command == "run") return cmd_run(args);
        if (command == "check") return cmd_check(args);
        if (command == "convert") return cmd_convert(args);
        std::cerr << "easytoy-cli: unknown command \"" << command << "\"\n\n" << kUsage;
        return 2;
    } catch (const Error& e) {
        std::cerr << "error: " << e.what() << "\n";
        return 2;
    } catch (const std::filesystem::filesystem_error& e) {
        std::cerr << "error: " << e.what() << "\n";
        return 2;
    } catch (const std::bad_alloc&) {
        std::cerr << "error: out of memory\n";
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "error: internal error: " << e.what() << "\n";
        return 2;
    }
}
