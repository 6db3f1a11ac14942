// Continuous collision: time-of-impact sub-stepping keeps fast bodies out of thin walls (Section 8.1).
#include <gtest/gtest.h>

#include "scenes.h"

namespace tumble {
namespace {

constexpr float wallX = 10.0f;
constexpr float wallHalfThickness = 0.05f;

Body* Wall(World* world, BodyType type) {
    BodyDef bd;
    bd.type = type;
    bd.position.Set(wallX, 0.0f);
    Body* wall = world->CreateBody(&bd);
    PolygonShape box;
    box.SetAsBox(wallHalfThickness, 3.0f);
    wall->CreateFixture(&box, 1.0f);
    return wall;
}

Body* Shot(World* world, float speed, bool bullet, float y = 0.0f) {
    Body* ball = scenes::Ball(world, Vec2(0.0f, y), 0.05f, 10.0f);
    ball->SetBullet(bullet);
    ball->SetLinearVelocity(Vec2(speed, 0.0f));
    return ball;
}

TEST(ContinuousCollision, FastBodyNeverPassesThinStaticWall) {
    for (float speed : {50.0f, 119.0f, 500.0f}) {
        for (float y : {0.0f, 0.37f, -1.3f}) {
            World world(Vec2(0.0f, 0.0f));
            Wall(&world, staticBody);
            Body* ball = Shot(&world, speed, false, y);
            for (int32_t i = 0; i < 120; ++i) {
                scenes::Run(&world, 1);
                ASSERT_LT(ball->GetPosition().x, wallX - wallHalfThickness) << "speed " << speed << " step " << i;
            }
        }
    }
}

TEST(ContinuousCollision, BulletDoesNotPassThinDynamicPlank) {
    World world(Vec2(0.0f, 0.0f));
    Body* plank = Wall(&world, dynamicBody);
    Body* ball = Shot(&world, 100.0f, true);
    for (int32_t i = 0; i < 60; ++i) {
        scenes::Run(&world, 1);
        ASSERT_LT(ball->GetPosition().x, plank->GetPosition().x) << "step " << i;
    }
    // The plank was hit and pushed.
    EXPECT_GT(plank->GetLinearVelocity().x, 0.0f);
}

TEST(ContinuousCollision, WithoutBulletFlagTheBookTunnellingHappens) {
    // Section 8.1: discrete collision only sees the end of each step; at 100 m/s the ball moves 1.7 m per step and
    // a 0.1 m plank fits between two steps. Dynamic-dynamic pairs get time of impact only for bullets.
    World world(Vec2(0.0f, 0.0f));
    Body* plank = Wall(&world, dynamicBody);
    Body* ball = Shot(&world, 100.0f, false);
    scenes::Run(&world, 30);
    EXPECT_GT(ball->GetPosition().x, plank->GetPosition().x + 1.0f);
    EXPECT_FLOAT_EQ(plank->GetLinearVelocity().x, 0.0f);
}

TEST(ContinuousCollision, CanBeSwitchedOff) {
    World world(Vec2(0.0f, 0.0f));
    world.SetContinuousPhysics(false);
    EXPECT_FALSE(world.GetContinuousPhysics());
    Wall(&world, staticBody);
    Body* ball = Shot(&world, 100.0f, false);
    scenes::Run(&world, 30);
    EXPECT_GT(ball->GetPosition().x, wallX);
}

} // namespace
} // namespace tumble
