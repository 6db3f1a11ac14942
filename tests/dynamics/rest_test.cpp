// Resting contact: a dropped box comes to rest at the exact height and sleeps; stacks and pyramids stand.
#include <gtest/gtest.h>

#include "scenes.h"
#include "tumble/contact.h"

namespace tumble {
namespace {

using scenes::restGap;

TEST(Rest, DroppedBoxRestsAtExactHeightAndSleeps) {
    World world(Vec2(0.0f, -10.0f));
    scenes::Ground(&world);
    Body* box = scenes::Box(&world, Vec2(0.0f, 4.0f), 0.5f, 0.5f);
    int32_t stepsToSleep = -1;
    for (int32_t i = 0; i < 600; ++i) {
        scenes::Run(&world, 1);
        if (!box->IsAwake()) {
            stepsToSleep = i;
            break;
        }
    }
    ASSERT_GE(stepsToSleep, 0) << "the box never fell asleep";
    EXPECT_NEAR(box->GetPosition().y, 0.5f + restGap, linearSlop);
    // The two points of the landing face are solved one after the other (no block solver), which leaves a
    // sub-millimetre slide.
    EXPECT_NEAR(box->GetPosition().x, 0.0f, 5e-4f);
    EXPECT_NEAR(box->GetAngle(), 0.0f, 1e-3f);
    EXPECT_EQ(box->GetLinearVelocity(), Vec2(0.0f, 0.0f));
}

TEST(Rest, SleepingBoxWakesWhenHit) {
    World world(Vec2(0.0f, -10.0f));
    scenes::Ground(&world);
    Body* box = scenes::Box(&world, Vec2(0.0f, 0.5f + restGap), 0.5f, 0.5f);
    scenes::Run(&world, 120);
    ASSERT_FALSE(box->IsAwake());
    const float restY = box->GetPosition().y;
    // A ball falls onto it: the contact starts touching, which wakes the box.
    Body* ball = scenes::Ball(&world, Vec2(0.0f, 3.0f), 0.25f);
    bool wokeUp = false;
    for (int32_t i = 0; i < 120 && !wokeUp; ++i) {
        scenes::Run(&world, 1);
        wokeUp = box->IsAwake();
    }
    EXPECT_TRUE(wokeUp);
    EXPECT_TRUE(ball->IsAwake());
    EXPECT_NEAR(box->GetPosition().y, restY, 2.0f * linearSlop);
}

TEST(Rest, SleepCanBeTurnedOff) {
    World world(Vec2(0.0f, -10.0f));
    world.SetAllowSleeping(false);
    scenes::Ground(&world);
    Body* box = scenes::Box(&world, Vec2(0.0f, 1.0f), 0.5f, 0.5f);
    scenes::Run(&world, 300);
    EXPECT_TRUE(box->IsAwake());
    EXPECT_NEAR(box->GetPosition().y, 0.5f + restGap, linearSlop);
}

TEST(Rest, VerticalStackOfTenStandsAndSleeps) {
    World world(Vec2(0.0f, -10.0f));
    scenes::Ground(&world);
    std::vector<Body*> boxes = scenes::VerticalStack(&world, 10);
    const Vec2 built = boxes.back()->GetPosition();
    // The first steps compress the stack: soft contacts are stiff springs (30 Hz), and each one is pressed by
    // the weight above it, about 0.3 mm per box of load (g / omega^2, docs/dynamics.md), 3 cm for ten boxes in
    // all; then it must stand still.
    scenes::Run(&world, 60);
    const Vec2 top0 = boxes.back()->GetPosition();
    EXPECT_LT(Distance(built, top0), 0.04f);
    scenes::Run(&world, 600);
    const Vec2 top1 = boxes.back()->GetPosition();
    EXPECT_LT(Distance(top0, top1), 0.01f);
    EXPECT_NEAR(top1.x, 0.0f, 0.01f);
    for (Body* b : boxes)
        EXPECT_FALSE(b->IsAwake());
}

TEST(Rest, PyramidOfTwentyStandsAndSleeps) {
    World world(Vec2(0.0f, -10.0f));
    scenes::Ground(&world);
    std::vector<Body*> boxes = scenes::Pyramid(&world, 20);
    ASSERT_EQ(boxes.size(), 210u);
    const Vec2 built = boxes.back()->GetPosition();
    scenes::Run(&world, 60);
    EXPECT_LT(Distance(built, boxes.back()->GetPosition()), 0.05f);
    const Vec2 top0 = boxes.back()->GetPosition();
    scenes::Run(&world, 600);
    const Vec2 top1 = boxes.back()->GetPosition();
    EXPECT_LT(Distance(top0, top1), 0.01f);
    int32_t awake = 0;
    for (Body* b : boxes)
        awake += b->IsAwake() ? 1 : 0;
    EXPECT_EQ(awake, 0);
}

} // namespace
} // namespace tumble
