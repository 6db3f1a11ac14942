// Box2D 2.4's rope (tumble/rope.h), as 2.4's testbed uses it: pinned points, PBD and XPBD stretching, and the six
// bending models. Checked against a hanging chain's length, the XPBD spring's static stretch m g / k, and each
// bending model holding a cantilever up where no bending lets it fall.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "error_capture.h"
#include "tumble/draw.h"
#include "tumble/rope.h"

namespace tumble {
namespace {

constexpr float dt = 1.0f / 60.0f;

struct RopeSetup {
    std::vector<Vec2> vertices;
    std::vector<float> masses;
};

// count points 0.5 m apart along +x from the origin, 1 kg each, the first `pinned` of them pinned.
RopeSetup Line(int count, int pinned) {
    RopeSetup s;
    for (int i = 0; i < count; ++i) {
        s.vertices.emplace_back(0.5f * float(i), 0.0f);
        s.masses.push_back(i < pinned ? 0.0f : 1.0f);
    }
    return s;
}

Rope MakeRope(const RopeSetup& s, const RopeTuning& tuning, Vec2 position = Vec2(0.0f, 10.0f)) {
    RopeDef def;
    def.position = position;
    def.vertices = s.vertices.data();
    def.count = static_cast<int32_t>(s.vertices.size());
    def.masses = s.masses.data();
    def.gravity.Set(0.0f, -10.0f);
    def.tuning = tuning;
    Rope rope;
    rope.Create(def);
    return rope;
}

TEST(Rope24, AHangingChainKeepsItsLengthAndHangsBelowItsPin) {
    RopeTuning tuning;
    tuning.damping = 0.5f;
    tuning.bendStiffness = 0.0f;
    Rope rope = MakeRope(Line(10, 1), tuning);
    ASSERT_EQ(rope.GetVertexCount(), 10);
    for (int i = 0; i < 1200; ++i)
        rope.Step(dt, 20, Vec2(0.0f, 10.0f)); // 20 s: the swing dies out
    const Vec2* p = rope.GetVertices();
    float worst = 0.0f;
    for (int i = 0; i + 1 < 10; ++i)
        worst = Max(worst, Abs(Distance(p[i], p[i + 1]) - 0.5f));
    EXPECT_LT(worst, 0.01f); // 2 % of a segment
    EXPECT_EQ(p[0].x, 0.0f);
    EXPECT_EQ(p[0].y, 10.0f);
    EXPECT_NEAR(p[9].x, 0.0f, 0.1f);
    EXPECT_NEAR(p[9].y, 10.0f - 4.5f, 0.1f);
}

TEST(Rope24, PinnedPointsFollowTheRopesOrigin) {
    Rope rope = MakeRope(Line(5, 1), RopeTuning{});
    rope.Step(dt, 8, Vec2(1.0f, 12.0f));
    EXPECT_FLOAT_EQ(rope.GetVertices()[0].x, 1.0f);
    EXPECT_FLOAT_EQ(rope.GetVertices()[0].y, 12.0f);
    EXPECT_NEAR(rope.GetVelocities()[0].x, 1.0f / dt, 1e-2f);
    rope.Reset(Vec2(0.0f, 0.0f));
    EXPECT_FLOAT_EQ(rope.GetVertices()[4].x, 2.0f);
    EXPECT_FLOAT_EQ(rope.GetVertices()[4].y, 0.0f);
    EXPECT_EQ(rope.GetVelocities()[4].x, 0.0f);
}

// Two pinned points and one 1 kg point hanging straight down on an XPBD segment of f = 2 Hz: k = m (2 pi f)^2 on
// the segment's effective mass (1 kg), so it rests stretched by m g / k = 0.0633 m.
TEST(Rope24, XpbdStretchRestsAtTheSpringsStaticStretch) {
    RopeSetup s;
    s.vertices = {Vec2(0.0f, 0.0f), Vec2(0.0f, -0.5f), Vec2(0.0f, -1.0f)};
    s.masses = {0.0f, 0.0f, 1.0f};
    RopeTuning tuning;
    tuning.stretchingModel = xpbdStretchingModel;
    tuning.stretchHertz = 2.0f;
    tuning.stretchDamping = 1.0f;
    tuning.bendStiffness = 0.0f;
    Rope rope = MakeRope(s, tuning, Vec2(0.0f, 0.0f));
    for (int i = 0; i < 600; ++i)
        rope.Step(dt, 4, Vec2(0.0f, 0.0f));
    const float k = std::pow(2.0f * pi * 2.0f, 2.0f);
    EXPECT_NEAR(Distance(rope.GetVertices()[1], rope.GetVertices()[2]) - 0.5f, 10.0f / k, 0.002f);
    // PBD at full stiffness barely stretches.
    tuning.stretchingModel = pbdStretchingModel;
    Rope stiff = MakeRope(s, tuning, Vec2(0.0f, 0.0f));
    for (int i = 0; i < 600; ++i)
        stiff.Step(dt, 4, Vec2(0.0f, 0.0f));
    EXPECT_LT(Distance(stiff.GetVertices()[1], stiff.GetVertices()[2]) - 0.5f, 0.005f);
}

// A cantilever: two points pinned, eight free, horizontal under gravity. The tip's height after 3 s.
float TipHeight(const RopeTuning& tuning) {
    Rope rope = MakeRope(Line(10, 2), tuning);
    for (int i = 0; i < 180; ++i)
        rope.Step(dt, 30, Vec2(0.0f, 10.0f));
    const float y = rope.GetVertices()[9].y;
    EXPECT_TRUE(std::isfinite(y));
    return y;
}

TEST(Rope24, EveryBendingModelHoldsACantileverUp) {
    RopeTuning floppy;
    floppy.bendingModel = pbdAngleBendingModel;
    floppy.bendStiffness = 0.0f;
    floppy.damping = 1.0f;
    const float limp = TipHeight(floppy);
    EXPECT_LT(limp, 10.0f - 3.0f); // with no bending the free part hangs

    struct Case {
        BendingModel model;
        const char* name;
    };
    const Case cases[] = {{springAngleBendingModel, "spring angle"}, {pbdAngleBendingModel, "pbd angle"},
                          {xpbdAngleBendingModel, "xpbd angle"},     {pbdDistanceBendingModel, "pbd distance"},
                          {pbdHeightBendingModel, "pbd height"},     {pbdTriangleBendingModel, "pbd triangle"}};
    for (const Case& c : cases) {
        RopeTuning t = floppy;
        t.bendingModel = c.model;
        t.bendStiffness = 1.0f;
        t.bendHertz = 30.0f;
        t.bendDamping = 1.0f;
        t.isometric = true;
        t.fixedEffectiveMass = true;
        // A straight rest shape resists the distance model only to second order in the bend angle (bending by
        // theta shortens p1-p3 by O(theta^2)), so it holds the cantilever up less than the others.
        const float lift = c.model == pbdDistanceBendingModel ? 0.5f : 1.0f;
        EXPECT_GT(TipHeight(t), limp + lift) << c.name;
    }
}

TEST(Rope24, WarmStartAndCurrentEffectiveMassStayFinite) {
    RopeTuning t;
    t.bendingModel = xpbdAngleBendingModel;
    t.stretchingModel = xpbdStretchingModel;
    t.warmStart = true;
    t.bendHertz = 5.0f;
    EXPECT_TRUE(std::isfinite(TipHeight(t)));
    t.bendingModel = springAngleBendingModel;
    EXPECT_TRUE(std::isfinite(TipHeight(t)));
}

TEST(Rope24, DampingTakesTheMotionOut) {
    RopeTuning t;
    t.damping = 2.0f;
    Rope rope = MakeRope(Line(6, 1), t);
    for (int i = 0; i < 900; ++i)
        rope.Step(dt, 10, Vec2(0.0f, 10.0f));
    for (int i = 0; i < 6; ++i)
        EXPECT_LT(rope.GetVelocities()[i].Length(), 0.05f);
}

struct CountingDraw : Draw {
    int segments = 0, points = 0;
    void DrawPolygon(const Vec2*, int32_t, const Color&) override {}
    void DrawSolidPolygon(const Vec2*, int32_t, const Color&) override {}
    void DrawCircle(const Vec2&, float, const Color&) override {}
    void DrawSolidCircle(const Vec2&, float, const Vec2&, const Color&) override {}
    void DrawSegment(const Vec2&, const Vec2&, const Color&) override { ++segments; }
    void DrawTransform(const Transform&) override {}
    void DrawPoint(const Vec2&, float, const Color&) override { ++points; }
};

TEST(Rope24, DrawsItsSegmentsAndPoints) {
    Rope rope = MakeRope(Line(5, 1), RopeTuning{});
    CountingDraw draw;
    rope.Draw(&draw);
    EXPECT_EQ(draw.segments, 4);
    EXPECT_EQ(draw.points, 5);
    rope.Draw(nullptr);
}

TEST(Rope24, BadInputIsReportedAndSurvived) {
    testing::ErrorCapture errors;
    RopeSetup two = Line(2, 1);
    Rope rope = MakeRope(two, RopeTuning{});
    EXPECT_EQ(rope.GetVertexCount(), 0);
    rope.Step(dt, 8, Vec2(0.0f, 0.0f)); // an empty rope does nothing
    RopeSetup nanMass = Line(4, 1);
    nanMass.masses[2] = NAN;
    EXPECT_EQ(MakeRope(nanMass, RopeTuning{}).GetVertexCount(), 0);
    RopeSetup doubled = Line(4, 1);
    doubled.vertices[2] = doubled.vertices[1];
    EXPECT_EQ(MakeRope(doubled, RopeTuning{}).GetVertexCount(), 0);
    RopeTuning negative;
    negative.bendHertz = -1.0f;
    EXPECT_EQ(MakeRope(Line(4, 1), negative).GetVertexCount(), 0);
    EXPECT_EQ(errors.Count(), 4u);

    Rope good = MakeRope(Line(4, 1), RopeTuning{});
    good.Step(NAN, 8, Vec2(0.0f, 10.0f));
    good.Step(dt, -1, Vec2(0.0f, 10.0f));
    good.Step(dt, 8, Vec2(INFINITY, 0.0f));
    good.SetTuning(negative);
    good.Reset(Vec2(NAN, 0.0f));
    EXPECT_EQ(errors.Count(), 9u);
    EXPECT_FLOAT_EQ(good.GetTuning().bendHertz, 1.0f);
    EXPECT_FLOAT_EQ(good.GetVertices()[3].x, 1.5f); // nothing moved
    good.Step(0.0f, 8, Vec2(0.0f, 10.0f));
    EXPECT_FLOAT_EQ(good.GetVertices()[3].y, 10.0f);
}

} // namespace
} // namespace tumble
