// Continuous collision: time of impact and speculative contact points keep fast bodies out of thin walls
// (Section 8.1).
#include <gtest/gtest.h>

#include "tumble/chain_shape.h"
#include "tumble/edge_shape.h"
#include "tumble/scenes/bodies.h"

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
    Body* ball = scenes::Ball(world, Vec2(0.0f, y), 0.05f, {.density = 10.0f});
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
                scenes::StepWorld(&world, 1);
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
        scenes::StepWorld(&world, 1);
        ASSERT_LT(ball->GetPosition().x, plank->GetPosition().x) << "step " << i;
    }
    // The plank was hit and pushed.
    EXPECT_GT(plank->GetLinearVelocity().x, 0.0f);
}

TEST(ContinuousCollision, SpeculativePointsCatchAFastBodyOnItsWay) {
    // Section 8.1's tunnelling needs a body that crosses a wall between two steps before any contact exists. Once
    // the broad phase has paired them (the fat box is stretched along the motion), the solver's speculative points
    // meet the ball at the plank, bullet or not.
    World world(Vec2(0.0f, 0.0f));
    Body* plank = Wall(&world, dynamicBody);
    Body* ball = Shot(&world, 100.0f, false);
    for (int32_t i = 0; i < 30; ++i) {
        scenes::StepWorld(&world, 1);
        ASSERT_LT(ball->GetPosition().x, plank->GetPosition().x) << "step " << i;
    }
    EXPECT_GT(plank->GetLinearVelocity().x, 0.0f);
}

/// A ball that starts a metre before the wall at rest (so no contact exists yet) and is given 100 m/s: the next
/// step would carry it 1.7 m, through the wall.
Body* SuddenShot(World* world, bool bullet) {
    Body* ball = scenes::Ball(world, Vec2(wallX - 1.0f, 0.0f), 0.05f, {.density = 10.0f});
    ball->SetBullet(bullet);
    scenes::StepWorld(world, 1);
    ball->SetLinearVelocity(Vec2(100.0f, 0.0f));
    return ball;
}

TEST(ContinuousCollision, WithoutBulletFlagTheBookTunnellingHappens) {
    // Dynamic-dynamic pairs get time of impact only for bullets: a sudden shot passes a dynamic plank.
    World world(Vec2(0.0f, 0.0f));
    Body* plank = Wall(&world, dynamicBody);
    Body* ball = SuddenShot(&world, false);
    scenes::StepWorld(&world, 1);
    EXPECT_GT(ball->GetPosition().x, plank->GetPosition().x + 0.5f);
    EXPECT_FLOAT_EQ(plank->GetLinearVelocity().x, 0.0f);

    World bulletWorld(Vec2(0.0f, 0.0f));
    Body* plank2 = Wall(&bulletWorld, dynamicBody);
    Body* bullet = SuddenShot(&bulletWorld, true);
    for (int32_t i = 0; i < 10; ++i) {
        scenes::StepWorld(&bulletWorld, 1);
        ASSERT_LT(bullet->GetPosition().x, plank2->GetPosition().x) << "step " << i;
    }
}

TEST(ContinuousCollision, CanBeSwitchedOff) {
    World world(Vec2(0.0f, 0.0f));
    world.SetContinuousPhysics(false);
    EXPECT_FALSE(world.GetContinuousPhysics());
    Wall(&world, staticBody);
    Body* ball = SuddenShot(&world, false);
    scenes::StepWorld(&world, 1);
    EXPECT_GT(ball->GetPosition().x, wallX);

    World on(Vec2(0.0f, 0.0f));
    Wall(&on, staticBody);
    Body* caught = SuddenShot(&on, false);
    scenes::StepWorld(&on, 1);
    EXPECT_LT(caught->GetPosition().x, wallX - wallHalfThickness);
}

TEST(ContinuousCollision, FollowsAWallThatChangesType) {
    // The sweep of a non-bullet visits only the broad-phase's static tree: a plank made static afterwards must be
    // met (its proxy moved to that tree), and one made dynamic no longer.
    World world(Vec2(0.0f, 0.0f));
    Body* plank = Wall(&world, dynamicBody);
    plank->SetType(staticBody);
    Body* ball = SuddenShot(&world, false);
    scenes::StepWorld(&world, 1);
    EXPECT_LT(ball->GetPosition().x, wallX - wallHalfThickness) << "the plank made static stops the shot";

    World other(Vec2(0.0f, 0.0f));
    Body* wall = Wall(&other, staticBody);
    wall->SetType(dynamicBody);
    Body* through = SuddenShot(&other, false);
    scenes::StepWorld(&other, 1);
    EXPECT_GT(through->GetPosition().x, wall->GetPosition().x + 0.5f) << "a dynamic plank is left to bullets";
}

/// A static segment from (wallX, -3) to (wallX, 3): one-sided, it collides on its right (+x) side only.
Body* SegmentWall(World* world, bool oneSided) {
    BodyDef bd;
    Body* wall = world->CreateBody(&bd);
    EdgeShape edge;
    if (oneSided)
        edge.SetOneSided(Vec2(wallX, -4.0f), Vec2(wallX, -3.0f), Vec2(wallX, 3.0f), Vec2(wallX, 4.0f));
    else
        edge.Set(Vec2(wallX, -3.0f), Vec2(wallX, 3.0f));
    wall->CreateFixture(&edge, 0.0f);
    return wall;
}

TEST(ContinuousCollision, AFastBodyNeverPassesATwoSidedSegmentFromEitherSide) {
    // The sweep passes over a segment the body's centre does not come near (v3's rule for chain segments), on
    // whichever side the body starts: a body heading through it from the left or from the right is still stopped.
    for (const float side : {-1.0f, 1.0f}) {
        for (const float speed : {50.0f, 119.0f, 500.0f}) {
            World world(Vec2(0.0f, 0.0f));
            SegmentWall(&world, false);
            Body* ball = scenes::Ball(&world, Vec2(wallX + 10.0f * side, 0.3f), 0.05f, {.density = 10.0f});
            ball->SetLinearVelocity(Vec2(-speed * side, 0.0f));
            for (int32_t i = 0; i < 120; ++i) {
                scenes::StepWorld(&world, 1);
                ASSERT_GT(side * (ball->GetPosition().x - wallX), 0.0f) << "side " << side << " speed " << speed;
            }
        }
    }
}

TEST(ContinuousCollision, AOneSidedSegmentStopsAFastBodyInFrontAndLetsOneOutFromBehind) {
    World world(Vec2(0.0f, 0.0f));
    SegmentWall(&world, true);
    Body* front = scenes::Ball(&world, Vec2(wallX + 10.0f, 1.0f), 0.05f, {.density = 10.0f});
    front->SetLinearVelocity(Vec2(-200.0f, 0.0f));
    Body* behind = scenes::Ball(&world, Vec2(wallX - 10.3f, -1.0f), 0.05f, {.density = 10.0f});
    behind->SetLinearVelocity(Vec2(200.0f, 0.0f));
    scenes::StepWorld(&world, 20);
    EXPECT_GT(front->GetPosition().x, wallX) << "met on the segment's front";
    EXPECT_GT(behind->GetPosition().x, wallX + 20.0f) << "let through from behind"; // at 120 m/s, the speed limit
}

TEST(ContinuousCollision, AFastBodySlidingAlongAChainNeedsNoTimeOfImpact) {
    // A ball sliding fast along a chain of short segments, its centre a radius above them, crosses a new segment
    // every step; its sweep meets them all, yet it never comes nearer their line, so none is a time of impact and
    // the ball keeps its pace.
    World world(Vec2(0.0f, 0.0f));
    BodyDef bd;
    Body* ground = world.CreateBody(&bd);
    std::vector<Vec2> points;
    for (int32_t i = 0; i <= 200; ++i)
        points.push_back(Vec2(static_cast<float>(i) * 0.5f, 0.0f));
    ChainShape chain;
    ASSERT_TRUE(chain.CreateChain(points.data(), static_cast<int32_t>(points.size())));
    FixtureDef fd;
    fd.shape = &chain;
    fd.friction = 0.0f;
    ground->CreateFixture(&fd);
    Body* ball = scenes::Ball(&world, Vec2(1.0f, 0.25f), 0.25f, {.friction = 0.0f});
    ball->SetLinearVelocity(Vec2(30.0f, 0.0f));
    world.ResetStatistics();
    scenes::StepWorld(&world, 60);
    EXPECT_EQ(world.GetStatistics().toiCalls, 0);
    EXPECT_NEAR(ball->GetPosition().x, 31.0f, 0.1f);
    EXPECT_NEAR(ball->GetPosition().y, 0.25f, 0.02f);
}

} // namespace
} // namespace tumble
