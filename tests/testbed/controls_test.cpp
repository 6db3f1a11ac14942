// The testbed's controls, headless: a mouse drag pulls the body under the cursor towards the cursor; pause and
// single step advance exactly one step; a click on the panel's Pause button pauses; the draw toggles change the
// picture; the wheel zooms; screenshots are byte-identical between runs.
#include "testbed_harness.h"

#include <cmath>

using namespace tumble::testbed::testing;

TEST(Controls, AMouseDragPullsTheBodyUnderTheCursorTowardsTheCursor) {
    // Shapes/Box stacks: camera at (-3, 8) m, 28 px/m, in a 1280 x 720 window. The top box of the left column sits
    // at (-16, 9.5) m: window pixel (276, 318). The cursor presses there at tick 20 (after the stacks settle) and
    // glides to (444, 192), the world point (-10, 14), holding the button to the end.
    const RunResult run = RunTestbedWith({"--headless", "--sample", "Shapes/Box stacks", "--ticks", "150", "--mouse",
                                          "20:down:276:318,21-60:move:444:192"});
    ASSERT_EQ(run.code, 0) << run.summary;
    ASSERT_NE(run.Field("drag_x"), "") << "the press grabbed a body: " << run.summary;
    const double tx = run.Number("target_x"), ty = run.Number("target_y");
    EXPECT_NEAR(tx, -10.0, 0.05);
    EXPECT_NEAR(ty, 14.0, 0.05);
    const double dx = run.Number("drag_x") - tx, dy = run.Number("drag_y") - ty;
    const double start = std::hypot(-16.0 - tx, 9.5 - ty);
    EXPECT_LT(std::hypot(dx, dy), 0.1 * start) << "the grabbed point followed the cursor";
}

TEST(Controls, APressOnEmptySpaceGrabsNothing) {
    const RunResult run = RunTestbedWith({"--headless", "--sample", "Shapes/Box stacks", "--ticks", "40", "--mouse",
                                          "20:down:640:100,21-30:move:600:120"});
    ASSERT_EQ(run.code, 0);
    EXPECT_EQ(run.Field("drag_x"), "");
}

TEST(Controls, PausedASingleStepAdvancesExactlyOneStep) {
    const RunResult paused =
        RunTestbedWith({"--headless", "--sample", "Shapes/Circles", "--ticks", "30", "--set", "paused=1"});
    ASSERT_EQ(paused.code, 0);
    EXPECT_EQ(paused.Number("steps"), 0);
    EXPECT_EQ(paused.Field("state"), "paused");
    const RunResult stepped = RunTestbedWith(
        {"--headless", "--sample", "Shapes/Circles", "--ticks", "30", "--set", "paused=1", "--keys", "10:o"});
    EXPECT_EQ(stepped.Number("steps"), 1);
    const RunResult once = RunTestbedWith({"--headless", "--sample", "Shapes/Circles", "--ticks", "1"});
    EXPECT_EQ(stepped.Field("hash"), once.Field("hash")) << "one step paused is one step";
    EXPECT_NE(stepped.Field("hash"), paused.Field("hash"));
    const RunResult twice = RunTestbedWith(
        {"--headless", "--sample", "Shapes/Circles", "--ticks", "30", "--set", "paused=1", "--keys", "10:o,11:o"});
    EXPECT_EQ(twice.Number("steps"), 2);
    // P pauses at tick 5 and runs again at tick 10: ticks 0-4 and 10-29 step.
    const RunResult toggled =
        RunTestbedWith({"--headless", "--sample", "Shapes/Circles", "--ticks", "30", "--keys", "5:p,10:p"});
    EXPECT_EQ(toggled.Number("steps"), 25);
}

TEST(Controls, AClickOnThePanelsPauseButtonPauses) {
    // The Controls panel's first button, "Pause (P)", at about (1052..1152, 38..56).
    const RunResult run = RunTestbedWith(
        {"--headless", "--sample", "Shapes/Circles", "--ticks", "40", "--mouse", "10:down:1100:47,12:up:1100:47"});
    ASSERT_EQ(run.code, 0);
    EXPECT_EQ(run.Field("state"), "paused");
    EXPECT_GE(run.Number("steps"), 10);
    EXPECT_LE(run.Number("steps"), 13) << "the click landed on the button, not in the world";
    EXPECT_EQ(run.Field("drag_x"), "");
}

TEST(Controls, RestartAndNextSampleRebuild) {
    const RunResult restarted =
        RunTestbedWith({"--headless", "--sample", "Shapes/Circles", "--ticks", "50", "--keys", "40:r"});
    EXPECT_EQ(restarted.Number("steps"), 10) << "R rebuilds the sample before tick 40's step";
    const RunResult next =
        RunTestbedWith({"--headless", "--sample", "Shapes/Circles", "--ticks", "5", "--keys", "1:n"});
    EXPECT_EQ(next.Field("sample"), "Shapes/Compound");
    const RunResult previous =
        RunTestbedWith({"--headless", "--sample", "Benchmark/book_drop", "--ticks", "5", "--keys", "1:b"});
    EXPECT_EQ(previous.Field("sample"), "Shapes/Polygons") << "B from the first sample wraps round to the last";
}

namespace {

tumble::kit::Canvas Shot(const std::string& name, std::vector<std::string> args) {
    const std::string file = Temp(name);
    args.insert(args.begin(), {"--headless", "--ticks", "60", "--screenshot", "59:" + file});
    const RunResult run = RunTestbedWith(args);
    EXPECT_EQ(run.code, 0);
    tumble::kit::Canvas picture;
    EXPECT_TRUE(tumble::kit::ReadPng(file, picture)) << file;
    return picture;
}

} // namespace

TEST(Controls, TogglingTheDebugDrawChangesThePicture) {
    const std::vector<std::string> base = {"--sample", "Benchmark/large_pyramid", "--set", "panels=0"};
    const tumble::kit::Canvas plain = Shot("plain.png", base);
    auto with = [&](const std::string& name, const std::string& keys) {
        std::vector<std::string> args = base;
        args.insert(args.end(), {"--keys", keys});
        return Shot(name, args);
    };
    const tumble::kit::Canvas aabbs = with("aabbs.png", "0:3");
    const tumble::kit::Canvas tree = with("tree.png", "0:8");
    const tumble::kit::Canvas noShapes = with("noshapes.png", "0:1");
    const tumble::kit::Canvas again = with("twice.png", "0:3,1:3");
    EXPECT_GT(DifferentPixels(plain, aabbs, 0), 0.001) << "AABBs drawn";
    EXPECT_GT(DifferentPixels(plain, tree, 0), 0.001) << "the broad-phase tree drawn";
    EXPECT_GT(DifferentPixels(plain, noShapes, 0), 0.001) << "shapes hidden";
    EXPECT_EQ(DifferentPixels(plain, again, 0), 0.0) << "toggled twice is as before";
    const int scene = PixelsUnlike(noShapes, background, 0, 80, noShapes.Width(), noShapes.Height());
    EXPECT_LT(scene, PixelsUnlike(plain, background, 0, 80, plain.Width(), plain.Height()) / 4) << "nearly empty";
}

TEST(Controls, TheWheelZoomsAboutTheCursor) {
    const std::vector<std::string> base = {"--sample", "Shapes/Box stacks", "--set", "panels=0"};
    std::vector<std::string> zoomed = base;
    zoomed.insert(zoomed.end(), {"--mouse", "10:move:640:360,11:wheel:5"});
    const tumble::kit::Canvas near = Shot("zoomed.png", zoomed);
    const tumble::kit::Canvas plain = Shot("plain.png", base);
    const int drawnNear = PixelsUnlike(near, background, 0, 80, near.Width(), near.Height());
    const int drawnPlain = PixelsUnlike(plain, background, 0, 80, plain.Width(), plain.Height());
    EXPECT_GT(drawnNear, drawnPlain + drawnPlain / 2) << "closer, the boxes cover more of the window";
}

TEST(Controls, ScreenshotsWithTheInterfaceAreByteIdenticalBetweenRuns) {
    const std::string a = Temp("a.png"), b = Temp("b.png");
    const std::vector<std::string> args = {
        "--headless", "--sample", "Joints/Revolute", "--ticks", "40", "--mouse", "5:move:700:300,20-30:move:1100:130"};
    std::vector<std::string> first = args, second = args;
    first.insert(first.end(), {"--screenshot", "39:" + a});
    second.insert(second.end(), {"--screenshot", "39:" + b});
    ASSERT_EQ(RunTestbedWith(first).code, 0);
    ASSERT_EQ(RunTestbedWith(second).code, 0);
    const std::string pa = ReadFile(a);
    ASSERT_FALSE(pa.empty());
    EXPECT_EQ(pa, ReadFile(b));
}
