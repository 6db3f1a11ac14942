// The engine's debug-draw interface drawn into the Render World, metres to pixels.
#include <tumble/kit.h>
#include <tumble/kit/debug_draw.h>

#include <gtest/gtest.h>

#include <fstream>

using namespace tumble::kit;

namespace {

class Overlay : public Game {
  public:
    void Update() override {}
    void Draw(RenderWorld& render) override {
        DebugDraw draw(render);
        // A 2 m square whose lower-left corner is at (1 m, 1 m): pixels 10..30 from the bottom-left.
        const tumble::Vec2 square[4] = {{1.0f, 1.0f}, {3.0f, 1.0f}, {3.0f, 3.0f}, {1.0f, 3.0f}};
        draw.DrawSolidPolygon(square, 4, tumble::Color(0.0f, 1.0f, 0.0f, 1.0f));
        draw.DrawSolidCircle({8.0f, 5.0f}, 1.0f, {1.0f, 0.0f}, tumble::Color(1.0f, 0.0f, 0.0f, 1.0f));
    }
    std::string State() const override { return "drawn"; }
};

} // namespace

TEST(DebugDraw, PhysicsWorldShapesLandOnTheirPixels) {
    const std::string settings = ::testing::TempDir() + "kit_debug_draw.xml";
    std::ofstream(settings) << "<settings><game name='Overlay' width='120' height='80'/></settings>";
    GameInfo info;
    info.program = "overlay";
    info.settingsFile = settings;
    info.create = [](Context&) { return std::make_unique<Overlay>(); };
    const std::string shot = ::testing::TempDir() + "kit_debug_draw.png";
    const char* argv[] = {"overlay", "--headless", "--ticks", "1", "--screenshot", nullptr};
    const std::string spec = "0:" + shot;
    argv[5] = spec.c_str();
    ASSERT_EQ(RunGame(6, argv, info), 0);
    Canvas c;
    ASSERT_TRUE(ReadPng(shot, c));
    const Color inside = c.Get(20, 80 - 20); // 2 m up, 2 m across: inside the square
    EXPECT_GT(inside.g, 80);
    EXPECT_LT(inside.r, 60);
    const Color outside = c.Get(50, 80 - 20);
    EXPECT_LT(outside.g, 60);
    const Color circle = c.Get(80, 80 - 50); // the circle's centre (8 m, 5 m)
    EXPECT_GT(circle.r, 80);
    EXPECT_LT(circle.g, 60);
    EXPECT_FLOAT_EQ(DebugDraw::ToKit(tumble::Color(1.0f, 0.5f, 0.0f, 1.0f)).g, 128);
}
