// tests/core/crease_seams_test.cpp — pattern/crease_seams.h: seams along a closed mesh's sharp
// creases, and none round a region too small to be a piece (under 100 mm², pattern_check.h's
// absolute sliver limit).
//
// A capped cylinder of radius r and height h has two crease loops, its rims (90° between the cap
// and the side), each 2πr long, fencing off two flat caps of πr² and a side of 2πrh.
//  - r = 30, h = 100: caps of 2,827 mm² (15 % of the area): both rims are seams.
//  - r = 6.5, h = 60: caps of 133 mm² (4.9 %): over both limits, both rims are seams.
//  - r = 5, h = 60: caps of 78.5 mm² (3.8 % of 2,042 mm², but under 100 mm²): no piece can be
//    cut that small, so the rims are no seams, and nothing is left (the side alone has no crease).
//  - r = 2, h = 60: caps of 12.6 mm², under both limits: no seams.
#include <gtest/gtest.h>

#include <numbers>

#include "core/model/primitive.h"
#include "core/pattern/crease_seams.h"

namespace easytoy {
namespace {

constexpr double kPi = std::numbers::pi;

double path_length(const Seam& s) {
    double l = 0;
    for (std::size_t i = 1; i < s.path.size(); ++i) l += norm(s.path[i].point - s.path[i - 1].point);
    if (s.closed && s.path.size() > 2) l += norm(s.path.front().point - s.path.back().point);
    return l;
}

Mesh cylinder(double radius, double height, double edge) {
    return make_primitive(PrimitiveShape::Cylinder, {0, 0, 0}, {2 * radius, height, 2 * radius}, {.edge_mm = edge});
}

TEST(CreaseSeams, RimsOfLargeCapsAreTwoClosedSeams) {
    for (const auto& [radius, height, edge] : {std::tuple{30.0, 100.0, 3.0}, std::tuple{6.5, 60.0, 1.5}}) {
        const std::vector<Seam> seams = crease_seams(cylinder(radius, height, edge));
        ASSERT_EQ(seams.size(), 2u) << "r = " << radius;
        for (const Seam& s : seams) {
            EXPECT_TRUE(s.closed);
            // A polygon inscribed in the rim: a little shorter than 2πr (edges of r/10 or less: < 0.5 %).
            EXPECT_NEAR(path_length(s) / (2 * kPi * radius), 1.0, 0.01) << "r = " << radius;
        }
    }
}

TEST(CreaseSeams, NoSeamRoundARegionTooSmallToCutAndSew) {
    // Caps of 78.5 mm² (under 100 mm², though over 1 % of the area) and of 12.6 mm².
    EXPECT_TRUE(crease_seams(cylinder(5, 60, 1.5)).empty());
    EXPECT_TRUE(crease_seams(cylinder(2, 60, 0.5)).empty());
    // With the limits lowered, the small caps are pieces again.
    EXPECT_EQ(crease_seams(cylinder(5, 60, 1.5), 40, 8, {.min_region_mm2 = 50, .min_region_fraction = 0.01}).size(), 2u);
}

}  // namespace
}  // namespace easytoy
