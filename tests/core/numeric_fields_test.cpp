// Every numeric field of every op, at the numbers that break programs (issue 22: "a test that
// covers every numeric field, generated from the command registry and the field names each op
// declares"). The base is tests/data/numeric/every_op.json, a small design that uses every op
// of the registry; a new op fails BaseRecipeUsesEveryRegisteredOp until the base uses it, and is
// then covered without editing this test.
//
// For each step of the base, before running it, every field that holds numbers is given each of
// 0, −0.0, 1e−300, −1, 1e300, 1e308, −1e308 and 2⁶³ (as an unsigned integer): a number field
// directly, a list in its first number and in all of its numbers. A list is also tried empty,
// with one element and with 10⁶ elements. Each variant must either be refused with a recipe
// error that names the field, or give a valid result (every mesh passes validate()), within 10 s
// and without the process growing past 2 GB. A signal fails the whole test (that is the point).
// After a variant that ran, undo puts the design back (view: the base view again).
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "core/doc/command_registry.h"
#include "core/doc/document.h"
#include "core/doc/recipe.h"
#include "core/mesh/validate.h"
#include "core/util/errors.h"

namespace easytoy {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

const fs::path kBase = fs::path(EASYTOY_SOURCE_DIR) / "tests/data/numeric/every_op.json";
constexpr double kMaxSeconds = 10;
constexpr long kMaxRssKiB = 2L * 1024 * 1024;  // 2 GB

json base_recipe() {
    std::ifstream in(kBase);
    return json::parse(in);
}

struct Variant {
    std::string field;  //!< the top-level key changed
    std::string what;   //!< how, for the failure message
    json step;
};

bool holds_numbers(const json& v) {
    if (v.is_number()) return true;
    if (v.is_array() || v.is_object())
        for (const auto& e : v)
            if (holds_numbers(e)) return true;
    return false;
}

// Replaces the first number (depth first) or every number of `v` by `x`; returns whether any was.
bool replace_numbers(json& v, const json& x, bool all) {
    if (v.is_number()) {
        v = x;
        return true;
    }
    bool any = false;
    if (v.is_array() || v.is_object())
        for (auto& e : v) {
            if (replace_numbers(e, x, all)) any = true;
            if (any && !all) return true;
        }
    return any;
}

std::vector<json> extreme_numbers() {
    return {json(0.0), json(-0.0), json(1e-300), json(-1), json(1e300), json(1e308), json(-1e308),
            json(std::uint64_t{1} << 63)};
}

std::vector<Variant> variants(const json& step) {
    std::vector<Variant> out;
    for (const auto& [key, value] : step.items()) {
        if (key == "op" || !holds_numbers(value)) continue;
        for (const json& x : extreme_numbers()) {
            const std::string text = x.dump();
            if (value.is_number()) {
                json s = step;
                s[key] = x;
                out.push_back({key, key + " = " + text, s});
                continue;
            }
            json first = step;
            replace_numbers(first[key], x, false);
            out.push_back({key, "first number of " + key + " = " + text, first});
            json all = step;
            replace_numbers(all[key], x, true);
            out.push_back({key, "every number of " + key + " = " + text, all});
        }
        if (value.is_array()) {
            json empty = step;
            empty[key] = json::array();
            out.push_back({key, key + " = []", empty});
            if (!value.empty()) {
                json one = step;
                one[key] = json::array({value[0]});
                out.push_back({key, key + " = [its first element]", one});
                json huge = step;
                huge[key] = json::array();
                for (int i = 0; i < 1'000'000; ++i) huge[key].push_back(value[0]);
                out.push_back({key, key + " = 10^6 copies of its first element", huge});
            }
        }
    }
    return out;
}

json one_step(const json& step) { return json{{"easytoy_recipe", 1}, {"steps", json::array({step})}}; }

long rss_kib() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return u.ru_maxrss;
}

TEST(NumericFields, BaseRecipeUsesEveryRegisteredOp) {
    std::set<std::string> used;
    const json recipe = base_recipe();
    for (const auto& s : recipe["steps"]) used.insert(s["op"].get<std::string>());
    for (const std::string& op : CommandRegistry::builtin().ops())
        EXPECT_TRUE(used.count(op)) << "tests/data/numeric/every_op.json does not use \"" << op
                                    << "\": add a step with it so its numeric fields are tried";
}

TEST(NumericFields, EveryExtremeNumberIsRefusedNamingItsFieldOrGivesAValidDesign) {
    // A variant that asks for the moon fails here as "out of memory", not by taking the machine.
    const rlimit cap{6UL << 30, 6UL << 30};
    setrlimit(RLIMIT_AS, &cap);
    const json recipe = base_recipe();
    const fs::path out = fs::temp_directory_path() / ("easytoy-numeric-" + std::to_string(::getpid()));
    fs::create_directories(out);
    RecipeOptions options;
    options.input_dir = kBase.parent_path();
    options.out_dir = out;
    std::vector<std::string> warnings;  // of the last step run
    options.on_step = [&](const StepReport& r) { warnings = r.warnings; };
    Document doc;
    const CommandRegistry& registry = CommandRegistry::builtin();
    int tried = 0, refused = 0, ran = 0;
    for (const json& step : recipe["steps"]) {
        const std::string op = step["op"].get<std::string>();
        for (const Variant& v : variants(step)) {
            ++tried;
            const std::string where = op + ", " + v.what;
            const auto start = std::chrono::steady_clock::now();
            bool applied = false;
            const std::size_t history = doc.history().undo_count();
            warnings.clear();
            try {
                run_recipe(doc, one_step(v.step), options);
                applied = true;
                ++ran;
            } catch (const RecipeError& e) {
                ++refused;
                const std::string message = e.what();
                EXPECT_NE(message.find(v.field), std::string::npos)
                    << where << ": the refusal does not name the field: " << message;
            } catch (const std::exception& e) {
                ADD_FAILURE() << where << ": not a recipe error: " << e.what();
            }
            const double seconds =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            EXPECT_LE(seconds, kMaxSeconds) << where << " took " << seconds << " s";
            if (seconds > 1) std::fprintf(stderr, "slow: %s: %.1f s\n", where.c_str(), seconds);
            EXPECT_LE(rss_kib(), kMaxRssKiB) << where << ": the process grew to " << rss_kib() / 1024 << " MB";
            if (!applied) continue;
            // A deformation that makes the surface cross itself is documented to succeed with a
            // warning (docs/recipes.md, "Deformation": an extreme drag is the user's to undo).
            const bool warned_crossing = std::any_of(warnings.begin(), warnings.end(), [](const std::string& w) {
                return w.find("intersects itself") != std::string::npos;
            });
            for (const SceneObject& o : doc.objects()) {
                const MeshReport r = validate(*o.mesh);
                const bool only_crossing = r.closed && r.manifold && r.degenerate_faces == 0 && r.border_edges == 0 &&
                                           r.non_manifold_vertices == 0;
                EXPECT_TRUE(r.ok || (warned_crossing && only_crossing)) << where << ": object " << o.id << " is not valid: "
                                  << (r.problems.empty() ? "" : r.problems.front());
            }
            // Back to the design the base step expects.
            if (registry.find(op)) {
                ASSERT_EQ(doc.history().undo_count(), history + 1) << where << ": ran but is not one undo step";
                ASSERT_TRUE(doc.undo()) << where;
            } else if (op == "view") {
                run_recipe(doc, one_step(step), options);
            }
        }
        ASSERT_NO_THROW(run_recipe(doc, one_step(step), options)) << "base step " << step.dump();
    }
    fs::remove_all(out);
    std::printf("numeric fields: %d variants tried, %d refused, %d ran\n", tried, refused, ran);
    EXPECT_GT(tried, 500);
}

}  // namespace
}  // namespace easytoy
