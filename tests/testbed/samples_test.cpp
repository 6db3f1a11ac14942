// Every sample, headless: 120 ticks with no NaN and no body lost, a picture of its world that is not blank, and the
// same hash in a second run (which also draws its panels: drawing and the interface do not touch the physics).
#include "sample_registry.h"
#include "testbed_harness.h"

#include <set>

using namespace tumble::testbed;
using namespace tumble::testbed::testing;

namespace {

class EverySample : public ::testing::TestWithParam<std::string> {};

std::vector<std::string> Names() {
    std::vector<std::string> names;
    for (const SampleEntry& entry : Samples())
        names.push_back(entry.FullName());
    return names;
}

std::string TestName(const ::testing::TestParamInfo<std::string>& info) {
    std::string name;
    for (char c : info.param)
        name += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
    return name;
}

} // namespace

TEST_P(EverySample, Steps120TicksCleanlyDrawsItsWorldAndHashesTheSameTwice) {
    const std::string shot = Temp("world.png");
    const RunResult first = RunTestbedWith(
        {"--headless", "--sample", GetParam(), "--ticks", "120", "--set", "panels=0", "--screenshot", "119:" + shot});
    ASSERT_EQ(first.code, 0) << first.summary;
    EXPECT_EQ(first.Field("sample"), GetParam());
    EXPECT_EQ(first.Number("steps"), 120);
    EXPECT_EQ(first.Number("nonfinite"), 0) << "a body went NaN or infinite";
    EXPECT_EQ(first.Number("lost"), 0) << "a body left the sample's bounds";
    EXPECT_GT(first.Number("bodies"), 0);
    tumble::kit::Canvas picture;
    ASSERT_TRUE(tumble::kit::ReadPng(shot, picture));
    // Below the status lines: the world itself must show (at least 0.2 % of the scene's pixels).
    const int drawn = PixelsUnlike(picture, background, 0, 80, picture.Width(), picture.Height());
    EXPECT_GT(drawn, picture.Width() * (picture.Height() - 80) / 500) << "the world's picture is blank: " << shot;

    const RunResult second = RunTestbedWith({"--headless", "--sample", GetParam(), "--ticks", "120"});
    ASSERT_EQ(second.code, 0);
    EXPECT_EQ(second.Field("hash"), first.Field("hash")) << "the same run twice must be bit for bit the same";
    EXPECT_EQ(second.Field("bodies"), first.Field("bodies"));
}

INSTANTIATE_TEST_SUITE_P(Testbed, EverySample, ::testing::ValuesIn(Names()), TestName);

TEST(Samples, AtLeastFortyInTheCategoriesOfTheIssueWithUniqueNames) {
    const std::vector<SampleEntry>& samples = Samples();
    EXPECT_GE(samples.size(), 40u);
    std::set<std::string> names, categories;
    for (const SampleEntry& entry : samples) {
        EXPECT_TRUE(names.insert(entry.FullName()).second) << "twice: " << entry.FullName();
        categories.insert(entry.category);
    }
    for (const char* category :
         {"Shapes", "Joints", "Collision", "Continuous", "Dynamics", "Demos", "Benchmark", "Book", "Exercises"})
        EXPECT_TRUE(categories.count(category)) << category;
    int joints = 0;
    for (const SampleEntry& entry : samples)
        joints += entry.category == "Joints";
    EXPECT_GE(joints, 11) << "every joint type";
    EXPECT_EQ(FindSample("joints/REVOLUTE"), FindSample("Joints/Revolute")) << "names match without case";
    EXPECT_EQ(FindSample("Joints/Nope"), -1);
}
