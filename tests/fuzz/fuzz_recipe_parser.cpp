// Fuzz target: the recipe parser and the checks made before a recipe runs (every step an object
// with a known op), plus the typed field readers on every field of every step.
#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>
#include <string>

#include "core/doc/recipe.h"
#include "core/doc/step_args.h"
#include "core/util/errors.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    try {
        const nlohmann::json recipe =
            easytoy::parse_recipe(std::string(reinterpret_cast<const char*>(data), size), "fuzz.json");
        easytoy::check_recipe_ops(recipe);
        for (const auto& step : recipe["steps"]) {
            easytoy::StepArgs a(step);
            for (const auto& [key, value] : step.items()) {
                (void)value;
                const char* k = key.c_str();
                try { a.string(k); } catch (const easytoy::Error&) {}
                try { a.number(k); } catch (const easytoy::Error&) {}
                try { a.vec2(k); } catch (const easytoy::Error&) {}
                try { a.vec3(k); } catch (const easytoy::Error&) {}
                try { a.points(k, 0, 1000); } catch (const easytoy::Error&) {}
                try { a.color(k); } catch (const easytoy::Error&) {}
                try { a.integer_or(k, 0); } catch (const easytoy::Error&) {}
                try { a.boolean_or(k, false); } catch (const easytoy::Error&) {}
            }
        }
    } catch (const easytoy::Error&) {
    }
    return 0;
}
