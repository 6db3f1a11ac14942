// Islands and sleep (Section 6.5.4): islands sleep as a whole, separate islands independently, and the waking
// rules.
#include <gtest/gtest.h>

#include "scenes.h"

namespace tumble {
namespace {

TEST(Sleep, SeparateIslandsSleepIndependently) {
    World world(Vec2(0.0f, -10.0f));
    scenes::Ground(&world);
    Body* resting = scenes::Box(&world, Vec2(-5.0f, 0.5f + scenes::restGap), 0.5f, 0.5f);
    Body* rolling = scenes::Ball(&world, Vec2(5.0f, 0.5f + polygonRadius - linearSlop), 0.5f);
    rolling->SetAngularDamping(0.0f);
    rolling->SetLinearVelocity(Vec2(1.0f, 0.0f));
    scenes::Run(&world, 120);
    // The static ground does not join them into one island.
    EXPECT_FALSE(resting->IsAwake());
    EXPECT_TRUE(rolling->IsAwake());
}

TEST(Sleep, StackSleepsAsOneIslandAndWakesTogether) {
    World world(Vec2(0.0f, -10.0f));
    scenes::Ground(&world);
    std::vector<Body*> stack = scenes::VerticalStack(&world, 4);
    scenes::Run(&world, 120);
    for (Body* b : stack)
        ASSERT_FALSE(b->IsAwake());
    // Waking the top box wakes the whole island at the next step.
    stack.back()->SetAwake(true);
    scenes::Run(&world, 1);
    for (Body* b : stack)
        EXPECT_TRUE(b->IsAwake());
}

TEST(Sleep, RemovingTheSupportWakesTheStack) {
    World world(Vec2(0.0f, -10.0f));
    scenes::Ground(&world);
    std::vector<Body*> stack = scenes::VerticalStack(&world, 3);
    scenes::Run(&world, 120);
    ASSERT_FALSE(stack[1]->IsAwake());
    const float y = stack[1]->GetPosition().y;
    world.DestroyBody(stack[0]);
    EXPECT_TRUE(stack[1]->IsAwake());
    scenes::Run(&world, 60);
    EXPECT_LT(stack[1]->GetPosition().y, y - 0.9f); // fell onto the ground
}

TEST(Sleep, VelocityForcesAndSleepSwitchesWake) {
    World world(Vec2(0.0f, -10.0f));
    scenes::Ground(&world);
    Body* box = scenes::Box(&world, Vec2(0.0f, 0.5f + scenes::restGap), 0.5f, 0.5f);
    scenes::Run(&world, 120);
    ASSERT_FALSE(box->IsAwake());
    box->SetLinearVelocity(Vec2(0.1f, 0.0f));
    EXPECT_TRUE(box->IsAwake());
    scenes::Run(&world, 120);
    ASSERT_FALSE(box->IsAwake());
    box->ApplyForceToCenter(Vec2(1.0f, 0.0f));
    EXPECT_TRUE(box->IsAwake());
    scenes::Run(&world, 120);
    ASSERT_FALSE(box->IsAwake());
    box->SetSleepingAllowed(false);
    EXPECT_TRUE(box->IsAwake());
    scenes::Run(&world, 120);
    EXPECT_TRUE(box->IsAwake());
}

TEST(Sleep, SleepingBodiesCostNoContactUpdates) {
    World world(Vec2(0.0f, -10.0f));
    scenes::Ground(&world);
    scenes::Pyramid(&world, 5);
    scenes::Run(&world, 120);
    struct Count : ContactListener {
        int preSolves = 0;
        void PreSolve(Contact*, const Manifold*) override { ++preSolves; }
    } count;
    world.SetContactListener(&count);
    scenes::Run(&world, 10);
    EXPECT_EQ(count.preSolves, 0);
}

} // namespace
} // namespace tumble
