// Islands and sleep (Section 6.5.4): islands sleep as a whole, separate islands independently, and the waking
// rules.
#include <gtest/gtest.h>

#include "tumble/scenes/bodies.h"
#include "tumble/scenes/stacks.h"

namespace tumble {
namespace {

TEST(Sleep, SeparateIslandsSleepIndependently) {
    World world(Vec2(0.0f, -10.0f));
    scenes::Ground(&world);
    Body* resting = scenes::Box(&world, Vec2(-5.0f, 0.5f + scenes::restGap), 0.5f, 0.5f);
    Body* rolling = scenes::Ball(&world, Vec2(5.0f, 0.5f + polygonRadius - linearSlop), 0.5f);
    rolling->SetAngularDamping(0.0f);
    rolling->SetLinearVelocity(Vec2(1.0f, 0.0f));
    scenes::StepWorld(&world, 120);
    // The static ground does not join them into one island.
    EXPECT_FALSE(resting->IsAwake());
    EXPECT_TRUE(rolling->IsAwake());
}

TEST(Sleep, StackSleepsAsOneIslandAndWakesTogether) {
    World world(Vec2(0.0f, -10.0f));
    scenes::Ground(&world);
    std::vector<Body*> stack = scenes::VerticalStack(&world, 4);
    scenes::StepWorld(&world, 120);
    for (Body* b : stack)
        ASSERT_FALSE(b->IsAwake());
    // Waking the top box wakes the whole island at the next step.
    stack.back()->SetAwake(true);
    scenes::StepWorld(&world, 1);
    for (Body* b : stack)
        EXPECT_TRUE(b->IsAwake());
}

TEST(Sleep, RemovingTheSupportWakesTheStack) {
    World world(Vec2(0.0f, -10.0f));
    scenes::Ground(&world);
    std::vector<Body*> stack = scenes::VerticalStack(&world, 3);
    scenes::StepWorld(&world, 120);
    ASSERT_FALSE(stack[1]->IsAwake());
    const float y = stack[1]->GetPosition().y;
    world.DestroyBody(stack[0]);
    EXPECT_TRUE(stack[1]->IsAwake());
    scenes::StepWorld(&world, 60);
    EXPECT_LT(stack[1]->GetPosition().y, y - 0.9f); // fell onto the ground
}

TEST(Sleep, VelocityForcesAndSleepSwitchesWake) {
    World world(Vec2(0.0f, -10.0f));
    scenes::Ground(&world);
    Body* box = scenes::Box(&world, Vec2(0.0f, 0.5f + scenes::restGap), 0.5f, 0.5f);
    scenes::StepWorld(&world, 120);
    ASSERT_FALSE(box->IsAwake());
    box->SetLinearVelocity(Vec2(0.1f, 0.0f));
    EXPECT_TRUE(box->IsAwake());
    scenes::StepWorld(&world, 120);
    ASSERT_FALSE(box->IsAwake());
    box->ApplyForceToCenter(Vec2(1.0f, 0.0f));
    EXPECT_TRUE(box->IsAwake());
    scenes::StepWorld(&world, 120);
    ASSERT_FALSE(box->IsAwake());
    box->SetSleepingAllowed(false);
    EXPECT_TRUE(box->IsAwake());
    scenes::StepWorld(&world, 120);
    EXPECT_TRUE(box->IsAwake());
}

// Box2D 2.4's rule: no sleep timers run while the world does not allow sleeping, so a box that rested all that
// time still needs timeToSleep (0.5 s) of rest once sleeping is allowed again.
TEST(Sleep, TimersStartAgainWhenSleepingIsAllowedAgain) {
    World world(Vec2(0.0f, -10.0f));
    world.SetAllowSleeping(false);
    scenes::Ground(&world);
    Body* box = scenes::Box(&world, Vec2(0.0f, 0.5f + scenes::restGap), 0.5f, 0.5f);
    scenes::StepWorld(&world, 120);
    ASSERT_TRUE(box->IsAwake());
    world.SetAllowSleeping(true);
    scenes::StepWorld(&world, 20); // a third of a second
    EXPECT_TRUE(box->IsAwake());
    scenes::StepWorld(&world, 20);
    EXPECT_FALSE(box->IsAwake());
}

TEST(Sleep, SleepingBodiesCostNoContactUpdates) {
    World world(Vec2(0.0f, -10.0f));
    scenes::Ground(&world);
    scenes::Pyramid(&world, 5);
    scenes::StepWorld(&world, 120);
    struct Count : ContactListener {
        int preSolves = 0;
        void PreSolve(Contact*, const Manifold*) override { ++preSolves; }
    } count;
    world.SetContactListener(&count);
    scenes::StepWorld(&world, 10);
    EXPECT_EQ(count.preSolves, 0);
}

TEST(Sleep, ABodyWokenByAListenerInsideTheStepKeepsItsSupport) {
    World world(Vec2(0.0f, -10.0f));
    scenes::Ground(&world);
    Body* sleeper = scenes::Box(&world, Vec2(-5.0f, 0.5f + scenes::restGap), 0.5f, 0.5f);
    scenes::StepWorld(&world, 120);
    ASSERT_FALSE(sleeper->IsAwake());
    const float y = sleeper->GetPosition().y;
    // A box that lands later: its ground contact is newer than the sleeper's, so the narrow phase has passed the
    // sleeper's (both bodies at rest then) when the landing wakes the sleeper.
    scenes::Box(&world, Vec2(5.0f, 0.5f + scenes::restGap + 0.05f), 0.5f, 0.5f);
    struct Waker : ContactListener {
        Body* sleeper = nullptr;
        bool woke = false;
        void BeginContact(Contact*) override {
            if (woke) return;
            sleeper->SetAwake(true);
            woke = true;
        }
    } waker;
    waker.sleeper = sleeper;
    world.SetContactListener(&waker);
    for (int i = 0; i < 60 && !waker.woke; ++i)
        scenes::StepWorld(&world, 1);
    ASSERT_TRUE(waker.woke);
    EXPECT_TRUE(sleeper->IsAwake());
    // Its ground contact was solved in the step that woke it: it did not start to fall (unsupported for a step,
    // it would be moving down at g dt = 0.17 m/s).
    EXPECT_GT(sleeper->GetLinearVelocity().y, -0.02f);
    world.SetContactListener(nullptr);
    scenes::StepWorld(&world, 60);
    EXPECT_NEAR(sleeper->GetPosition().y, y, 0.005f);
}

TEST(Sleep, ABoxLandingOnASleepingStackWakesItAllAndTheStackHolds) {
    World world(Vec2(0.0f, -10.0f));
    scenes::Ground(&world);
    std::vector<Body*> stack = scenes::VerticalStack(&world, 3);
    scenes::StepWorld(&world, 120);
    std::vector<float> rest;
    for (Body* b : stack) {
        ASSERT_FALSE(b->IsAwake());
        rest.push_back(b->GetPosition().y);
    }
    const float top = rest.back() + 0.5f;
    Body* lander = scenes::Box(&world, Vec2(0.0f, top + 0.5f + 0.3f), 0.5f, 0.5f);
    bool allAwake = false;
    for (int i = 0; i < 60 && !allAwake; ++i) {
        scenes::StepWorld(&world, 1);
        allAwake = true;
        for (Body* b : stack)
            allAwake = allAwake && b->IsAwake();
    }
    // One touching contact to the top box wakes the whole sleeping island in the same step.
    EXPECT_TRUE(allAwake);
    scenes::StepWorld(&world, 120);
    for (std::size_t i = 0; i < stack.size(); ++i)
        EXPECT_NEAR(stack[i]->GetPosition().y, rest[i], 0.01f) << "box " << i;
    EXPECT_NEAR(lander->GetPosition().y, top + scenes::restGap + 0.5f, 0.02f);
}

} // namespace
} // namespace tumble
