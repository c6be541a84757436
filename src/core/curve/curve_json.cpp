#include "core/curve/curve_json.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "core/util/errors.h"

namespace easytoy {

void to_json(nlohmann::json& j, const BSplineCurve& curve) {
    nlohmann::json pts = nlohmann::json::array();
    for (const Vec2& p : curve.control_points()) pts.push_back({p.x, p.y});
    std::vector<double> knots =
        curve.is_closed() ? curve.breakpoints() : std::vector<double>(curve.knots().begin(), curve.knots().end());
    j = nlohmann::json{{"degree", BSplineCurve::kDegree},
                       {"closed", curve.is_closed()},
                       {"knots", std::move(knots)},
                       {"control_points", std::move(pts)}};
}

void from_json(const nlohmann::json& j, BSplineCurve& curve) {
    const auto fail = [](const std::string& what) { throw InvalidInput("curve JSON: " + what); };
    if (!j.is_object()) fail("expected an object");
    if (j.contains("degree") && (!j["degree"].is_number_integer() || j["degree"].get<int>() != BSplineCurve::kDegree))
        fail("\"degree\" must be 3");
    if (!j.contains("closed") || !j["closed"].is_boolean()) fail("\"closed\" must be true or false");
    if (!j.contains("knots") || !j["knots"].is_array()) fail("\"knots\" must be an array of numbers");
    if (!j.contains("control_points") || !j["control_points"].is_array())
        fail("\"control_points\" must be an array of [x, y]");
    std::vector<double> knots;
    for (const auto& k : j["knots"]) {
        if (!k.is_number()) fail("\"knots\" must hold numbers only");
        knots.push_back(k.get<double>());
    }
    std::vector<Vec2> pts;
    for (const auto& p : j["control_points"]) {
        if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number())
            fail("control point " + std::to_string(pts.size()) + " must be [x, y]");
        pts.push_back({p[0].get<double>(), p[1].get<double>()});
    }
    curve = j["closed"].get<bool>() ? BSplineCurve::closed(std::move(pts), std::move(knots))
                                    : BSplineCurve::open(std::move(pts), std::move(knots));
}

}  // namespace easytoy
