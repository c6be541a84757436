// src/core/doc/step_args.h — typed, checked access to the fields of one recipe step.
// Every getter throws InvalidInput naming the field and what was expected; the recipe runner
// prefixes the step number and op.
#pragma once
#include <nlohmann/json.hpp>

#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

#include "core/util/errors.h"
#include "core/util/geometry.h"

namespace easytoy {

class StepArgs {
public:
    explicit StepArgs(const nlohmann::json& step) : j_(step) {}

    const nlohmann::json& json() const { return j_; }
    bool has(const char* key) const { return j_.contains(key); }
    //! Refuses fields not in `allowed` ("op" is always allowed): a typo must not pass silently.
    void allow_only(std::initializer_list<const char*> allowed) const;
    //! Requires exactly one of `keys` to be present; returns which.
    std::string one_of(std::initializer_list<const char*> keys) const;

    std::string string(const char* key) const;
    std::string string_or(const char* key, const std::string& fallback) const;
    double number(const char* key) const;
    double number_or(const char* key, double fallback) const;
    //! A non-negative integer no larger than `max`.
    long long integer_or(const char* key, long long fallback, long long max = 1'000'000'000) const;
    bool boolean_or(const char* key, bool fallback) const;
    Vec2 vec2(const char* key) const;
    Vec3 vec3(const char* key) const;
    Vec3 vec3_or(const char* key, Vec3 fallback) const;
    //! A list of [u, v] points, at least `min_count` and at most `max_count` of them.
    std::vector<Vec2> points(const char* key, std::size_t min_count = 1, std::size_t max_count = 1'000'000) const;
    Color color(const char* key) const;

private:
    const nlohmann::json& at(const char* key) const;
    const nlohmann::json& j_;
};

//! Runs `make` and names `key` in what it refuses (InvalidInput gets the prefix 'field "key": '):
//! for steps whose later checks are about one field (a stroke's points that miss the surface).
template <class F>
auto naming_field(const char* key, F&& make) {
    try {
        return make();
    } catch (const InvalidInput& e) {
        throw InvalidInput(std::string("field \"") + key + "\": " + e.what());
    }
}

//! JSON forms used when commands write their steps back.
nlohmann::json to_json(Vec2 p);
nlohmann::json to_json(Vec3 p);

}  // namespace easytoy
