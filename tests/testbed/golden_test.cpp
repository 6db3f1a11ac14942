// Golden screenshots (looked at when made): the box stacks standing asleep with the whole interface, the ragdolls on
// their stairs and the gear train with its centres of mass drawn. A fresh picture may differ from the committed one
// in at most 0.5 % of its pixels by more than 24 levels; the fresh picture is left in the temporary directory.
#include "testbed_harness.h"

using namespace tumble::testbed::testing;

namespace {

void ExpectLikeGolden(const std::string& golden, std::vector<std::string> args) {
    const std::string fresh = Temp(golden);
    args.insert(args.begin(), {"--headless", "--ticks", "120", "--screenshot", "119:" + fresh});
    ASSERT_EQ(RunTestbedWith(args).code, 0);
    tumble::kit::Canvas a, b;
    ASSERT_TRUE(tumble::kit::ReadPng(fresh, a)) << fresh;
    ASSERT_TRUE(tumble::kit::ReadPng(std::string(TUMBLE_TESTBED_GOLDEN_DIR) + "/" + golden, b)) << "missing " << golden;
    const double different = DifferentPixels(a, b, 24);
    EXPECT_LE(different, 0.005) << fresh << " differs from the golden " << golden << " in " << 100.0 * different
                                << "% of its pixels";
}

} // namespace

TEST(Golden, BoxStacksWithTheInterface) {
    ExpectLikeGolden("box_stacks.png", {"--sample", "Shapes/Box stacks"});
}

TEST(Golden, Ragdolls) {
    ExpectLikeGolden("ragdoll.png", {"--sample", "Demos/Ragdoll", "--set", "panels=0"});
}

TEST(Golden, GearTrainWithCentresOfMass) {
    ExpectLikeGolden("gear_centres.png", {"--sample", "Joints/Gear", "--set", "panels=0", "--keys", "0:4"});
}
