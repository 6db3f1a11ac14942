// Determinism (beyond the book): the same scene gives bit-identical hashes run after run, with no hidden global
// state shared between worlds.
#include <gtest/gtest.h>

#include "tumble/scenes/bodies.h"
#include "tumble/scenes/stacks.h"

namespace tumble {
namespace {

World* BuildScene(World* world) {
    scenes::Ground(world);
    scenes::Pyramid(world, 4);
    scenes::RandomScene(world, {.seed = 42, .count = 20, .extent = 5.0f});
    Body* bullet = scenes::Ball(world, Vec2(-20.0f, 3.0f), 0.1f, {.density = 5.0f});
    bullet->SetBullet(true);
    bullet->SetLinearVelocity(Vec2(80.0f, 0.0f));
    return world;
}

uint64_t RunScene(int32_t steps, bool portableLanes = false) {
    World world(Vec2(0.0f, -10.0f));
    world.SetPortableLanes(portableLanes);
    BuildScene(&world);
    scenes::StepWorld(&world, steps);
    return world.Hash();
}

TEST(Determinism, SameSceneSameHashAfter1000Steps) {
    const uint64_t a = RunScene(1000);
    const uint64_t b = RunScene(1000);
    EXPECT_EQ(a, b);
}

TEST(Determinism, AnotherWorldInBetweenChangesNothing) {
    const uint64_t a = RunScene(1000);
    {
        World other(Vec2(0.0f, -3.0f));
        scenes::Ground(&other);
        scenes::RandomScene(&other, {.seed = 9, .count = 60, .extent = 5.0f});
        scenes::StepWorld(&other, 200);
    }
    // Interleaved with a third world stepping at the same time.
    World world(Vec2(0.0f, -10.0f));
    BuildScene(&world);
    World noise(Vec2(1.0f, -10.0f));
    scenes::Ground(&noise);
    scenes::VerticalStack(&noise, 5);
    for (int32_t i = 0; i < 1000; ++i) {
        scenes::StepWorld(&world, 1);
        scenes::StepWorld(&noise, 1);
    }
    EXPECT_EQ(world.Hash(), a);
}

TEST(Determinism, SimdLanesGiveTheBitsOfThePortableLanes) {
    // The contact solver's SIMD lanes and the portable lanes do the same float operations in the same order, so
    // a scene with stacks, a random pile and a bullet ends bit-identical either way (a browser build or a
    // machine without SSE2 gets the same world).
    EXPECT_EQ(RunScene(600, true), RunScene(600, false));
}

TEST(Determinism, SwitchingLanesMidRunKeepsTheBits) {
    // The solver keeps a step's colours and lane plan for the next step when its contacts' solver indices are the
    // same; switching between the SIMD and the portable lanes every few steps must plan the other lanes afresh,
    // and ends on the bits of a run that never switched.
    World world(Vec2(0.0f, -10.0f));
    BuildScene(&world);
    for (int32_t i = 0; i < 600; ++i) {
        if (i % 7 == 3) world.SetPortableLanes(!world.GetPortableLanes());
        scenes::StepWorld(&world, 1);
    }
    EXPECT_EQ(world.Hash(), RunScene(600));
}

TEST(Determinism, HashSeesAnyChange) {
    World a(Vec2(0.0f, -10.0f));
    World b(Vec2(0.0f, -10.0f));
    BuildScene(&a);
    BuildScene(&b);
    scenes::StepWorld(&a, 10);
    scenes::StepWorld(&b, 10);
    ASSERT_EQ(a.Hash(), b.Hash());
    b.GetBodyList()->ApplyLinearImpulseToCenter(Vec2(1e-3f, 0.0f));
    EXPECT_NE(a.Hash(), b.Hash());
}

} // namespace
} // namespace tumble
