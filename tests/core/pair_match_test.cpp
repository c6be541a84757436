// The two sides of every seam come out the same length even on a piece far from flat, whose
// sides the springs cannot shrink (flatten_patches.cpp, pass 4): design 7 of the random-design
// soak (tests/soak/found/design-7.json), a blob body with a cube limb and a cone merged, cut front
// and back by two stroke seams, 28 % and 21 % mean strain. Before pass 4 its front piece's sides
// stayed 1.7 % longer than the back's (seams A and B, 119.6 vs 117.7 mm).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <fstream>
#include <string>

#include "core/doc/document.h"
#include "core/doc/pattern_build.h"
#include "core/doc/recipe.h"
#include "core/pattern/sewing_pairs.h"

using namespace easytoy;
using nlohmann::json;

TEST(PairMatch, SidesOfAPieceFarFromFlatMatchTheirNeighbours) {
    std::ifstream in(std::string(EASYTOY_SOURCE_DIR) + "/tests/soak/found/design-7.json");
    ASSERT_TRUE(in.good());
    json recipe = json::parse(in);
    json steps = json::array();
    for (const json& s : recipe["steps"]) {
        if (s["op"] == "patterns") break;
        if (s["op"] != "export" && s["op"] != "save" && s["op"] != "open") steps.push_back(s);
    }
    json mine = {{"easytoy_recipe", recipe["easytoy_recipe"]}, {"steps", steps}};
    Document doc;
    run_recipe(doc, mine, {});
    const PatternSet set = build_patterns(doc);
    ASSERT_EQ(set.objects.size(), 1u);
    const ObjectPattern& op = set.objects[0];
    ASSERT_EQ(op.flats.size(), 2u);
    const std::vector<SewingPair> pairs = sewing_pairs(op.cut.patches, op.flats);
    ASSERT_FALSE(pairs.empty());
    for (const SewingPair& p : pairs) {
        // What sews: the two sides within 0.5 % (the pattern corpus' and the soak's rule).
        EXPECT_LE(p.difference_pct(), 0.5) << "seam " << p.seam << ": " << p.flat_a_mm << " and " << p.flat_b_mm << " mm";
        std::printf("seam %d between pieces %d and %d: %.2f and %.2f mm, %.2f %% apart\n", p.seam, p.patch_a, p.patch_b,
                    p.flat_a_mm, p.flat_b_mm, p.difference_pct());
    }
}
