#include "core/doc/step_args.h"

#include <cmath>

#include "core/util/errors.h"
#include "core/util/limits.h"

namespace easytoy {

namespace {
std::string field_name(const char* key) { return std::string("field \"") + key + "\""; }

double finite(const nlohmann::json& v, const std::string& what) {
    if (!v.is_number()) throw InvalidInput(what + " must be a number");
    const double d = v.get<double>();
    if (!std::isfinite(d)) throw InvalidInput(what + " must be a finite number");
    return d;
}

// A point of the view plane (mm) no farther from the origin than any part may be.
Vec2 within_reach(Vec2 p, const std::string& what) {
    if (std::abs(p.x) > kMaxCoordinateMm || std::abs(p.y) > kMaxCoordinateMm)
        throw InvalidInput(what + " must lie within " + format_mm(kMaxCoordinateMm) + " of the origin");
    return p;
}
}  // namespace

void StepArgs::allow_only(std::initializer_list<const char*> allowed) const {
    for (const auto& [key, value] : j_.items()) {
        (void)value;
        if (key == "op") continue;
        bool ok = false;
        for (const char* a : allowed) ok = ok || key == a;
        if (!ok) {
            std::string list;
            for (const char* a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
            throw InvalidInput("unknown field \"" + key + "\" (this op takes: " + list + ")");
        }
    }
}

std::string StepArgs::one_of(std::initializer_list<const char*> keys) const {
    std::string found, list;
    for (const char* k : keys) {
        list += (list.empty() ? "" : ", ") + std::string(k);
        if (j_.contains(k)) {
            if (!found.empty()) throw InvalidInput("give only one of: " + list);
            found = k;
        }
    }
    if (found.empty()) throw InvalidInput("needs one of: " + list);
    return found;
}

const nlohmann::json& StepArgs::at(const char* key) const {
    auto it = j_.find(key);
    if (it == j_.end()) throw InvalidInput("missing " + field_name(key));
    return *it;
}

std::string StepArgs::string(const char* key) const {
    const auto& v = at(key);
    if (!v.is_string()) throw InvalidInput(field_name(key) + " must be a string");
    return v.get<std::string>();
}

std::string StepArgs::string_or(const char* key, const std::string& fallback) const {
    return has(key) ? string(key) : fallback;
}

double StepArgs::number(const char* key) const { return finite(at(key), field_name(key)); }

double StepArgs::number_or(const char* key, double fallback) const { return has(key) ? number(key) : fallback; }

long long StepArgs::integer_or(const char* key, long long fallback, long long max) const {
    if (!has(key)) return fallback;
    const auto& v = at(key);
    if (!v.is_number_integer() || v.get<long long>() < 0 || v.get<long long>() > max)
        throw InvalidInput(field_name(key) + " must be a whole number from 0 to " + std::to_string(max));
    return v.get<long long>();
}

bool StepArgs::boolean_or(const char* key, bool fallback) const {
    if (!has(key)) return fallback;
    const auto& v = at(key);
    if (!v.is_boolean()) throw InvalidInput(field_name(key) + " must be true or false");
    return v.get<bool>();
}

Vec2 StepArgs::vec2(const char* key) const {
    const auto& v = at(key);
    if (!v.is_array() || v.size() != 2) throw InvalidInput(field_name(key) + " must be [u, v] (two numbers, mm)");
    return within_reach({finite(v[0], field_name(key) + "[0]"), finite(v[1], field_name(key) + "[1]")}, field_name(key));
}

Vec3 StepArgs::vec3(const char* key) const {
    const auto& v = at(key);
    if (!v.is_array() || v.size() != 3) throw InvalidInput(field_name(key) + " must be [x, y, z] (three numbers)");
    return {finite(v[0], field_name(key) + "[0]"), finite(v[1], field_name(key) + "[1]"), finite(v[2], field_name(key) + "[2]")};
}

Vec3 StepArgs::vec3_or(const char* key, Vec3 fallback) const { return has(key) ? vec3(key) : fallback; }

std::vector<Vec2> StepArgs::points(const char* key, std::size_t min_count, std::size_t max_count) const {
    const auto& v = at(key);
    if (!v.is_array()) throw InvalidInput(field_name(key) + " must be a list of [u, v] points");
    if (v.size() < min_count || v.size() > max_count)
        throw InvalidInput(field_name(key) + " must have from " + std::to_string(min_count) + " to " +
                           std::to_string(max_count) + " points (it has " + std::to_string(v.size()) + ")");
    std::vector<Vec2> out;
    out.reserve(v.size());
    for (std::size_t i = 0; i < v.size(); ++i) {
        const std::string what = field_name(key) + " point " + std::to_string(i);
        if (!v[i].is_array() || v[i].size() != 2) throw InvalidInput(what + " must be [u, v]");
        out.push_back(within_reach({finite(v[i][0], what), finite(v[i][1], what)}, what));
    }
    return out;
}

Color StepArgs::color(const char* key) const { return parse_color(string(key)); }

nlohmann::json to_json(Vec2 p) { return nlohmann::json::array({p.x, p.y}); }
nlohmann::json to_json(Vec3 p) { return nlohmann::json::array({p.x, p.y, p.z}); }

}  // namespace easytoy
