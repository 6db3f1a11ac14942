// Contacts for every shape pair, the world manifold, and contact lifetime with the broad-phase.
#include <gtest/gtest.h>

#include "tumble/chain_shape.h"
#include "tumble/scenes/bodies.h"

namespace tumble {
namespace {

Body* EdgeGround(World* world) {
    BodyDef bd;
    Body* ground = world->CreateBody(&bd);
    EdgeShape edge;
    edge.Set(Vec2(-20.0f, 0.0f), Vec2(20.0f, 0.0f));
    ground->CreateFixture(&edge, 0.0f);
    return ground;
}

Body* ChainGround(World* world) {
    BodyDef bd;
    Body* ground = world->CreateBody(&bd);
    const Vec2 vs[5] = {Vec2(-20.0f, 0.0f), Vec2(-5.0f, 0.0f), Vec2(0.0f, 0.0f), Vec2(5.0f, 0.0f), Vec2(20.0f, 0.0f)};
    ChainShape chain;
    chain.CreateChain(vs, 5);
    ground->CreateFixture(&chain, 0.0f);
    return ground;
}

// A circle rests at its radius plus the edge's skin, less the slop; a box at both skins less the slop.
constexpr float ballRest = 0.5f + polygonRadius - linearSlop;
constexpr float boxRest = 0.5f + 2.0f * polygonRadius - linearSlop;

TEST(Contact, CirclesAndPolygonsRestOnEdges) {
    World world(Vec2(0.0f, -10.0f));
    EdgeGround(&world);
    Body* ball = scenes::Ball(&world, Vec2(-3.0f, 2.0f), 0.5f);
    Body* box = scenes::Box(&world, Vec2(3.0f, 2.0f), 0.5f, 0.5f);
    scenes::StepWorld(&world, 240);
    EXPECT_NEAR(ball->GetPosition().y, ballRest, linearSlop);
    EXPECT_NEAR(box->GetPosition().y, boxRest, linearSlop);
    EXPECT_FALSE(ball->IsAwake());
    EXPECT_FALSE(box->IsAwake());
}

TEST(Contact, BoxSlidesAcrossChainJointsWithoutCatching) {
    // The chain's ghost vertices (Section 6.4.4) let a box slide over the vertex at x = 0 smoothly.
    World world(Vec2(0.0f, -10.0f));
    ChainGround(&world);
    Body* box = scenes::Box(&world, Vec2(-4.0f, boxRest), 0.5f, 0.5f, {.friction = 0.0f});
    Body* ball = scenes::Ball(&world, Vec2(-8.0f, ballRest), 0.5f, {.friction = 0.0f});
    box->SetLinearVelocity(Vec2(5.0f, 0.0f));
    ball->SetLinearVelocity(Vec2(5.0f, 0.0f));
    scenes::StepWorld(&world, 120);
    EXPECT_GT(box->GetPosition().x, 4.0f);
    EXPECT_NEAR(box->GetLinearVelocity().x, 5.0f, 0.05f);
    EXPECT_NEAR(box->GetPosition().y, boxRest, linearSlop);
    EXPECT_NEAR(box->GetAngle(), 0.0f, 1e-3f);
    EXPECT_NEAR(ball->GetPosition().y, ballRest, linearSlop);
    int32_t contacts = 0;
    for (Contact* c = world.GetContactList(); c != nullptr; c = c->GetNext())
        ++contacts;
    EXPECT_EQ(contacts, world.GetContactCount());
}

TEST(Contact, EdgesAndChainsNeverCollideWithEachOther) {
    World world(Vec2(0.0f, 0.0f));
    EdgeGround(&world);
    BodyDef bd;
    bd.type = dynamicBody;
    Body* body = world.CreateBody(&bd);
    EdgeShape edge;
    edge.Set(Vec2(-1.0f, 0.0f), Vec2(1.0f, 0.0f));
    body->CreateFixture(&edge, 0.0f);
    ChainGround(&world);
    scenes::StepWorld(&world, 2);
    EXPECT_EQ(world.GetContactCount(), 0);
}

TEST(Contact, WorldManifoldOfARestingBox) {
    World world(Vec2(0.0f, -10.0f));
    Body* ground = scenes::Ground(&world);
    Body* box = scenes::Box(&world, Vec2(0.0f, 0.5f + scenes::restGap), 0.5f, 0.5f);
    scenes::StepWorld(&world, 30);
    Contact* c = world.GetContactList();
    ASSERT_NE(c, nullptr);
    ASSERT_TRUE(c->IsTouching());
    ASSERT_EQ(c->GetManifold()->pointCount, 2);
    WorldManifold wm;
    c->GetWorldManifold(&wm);
    // The normal points from A to B.
    const float sign = c->GetFixtureA()->GetBody() == ground ? 1.0f : -1.0f;
    EXPECT_NEAR(wm.normal.x, 0.0f, 1e-5f);
    EXPECT_NEAR(wm.normal.y, sign, 1e-5f);
    // The points lie under the box's corners: at them when the ground's face is the reference, or clipped to the
    // box's sides pushed out by both skins (2 polygonRadius) when the box's face is.
    float xs[2] = {wm.points[0].x, wm.points[1].x};
    if (xs[0] > xs[1]) Swap(xs[0], xs[1]);
    const float reach = 0.5f + 2.0f * polygonRadius + 1e-4f;
    EXPECT_LT(xs[0], -0.49f);
    EXPECT_GT(xs[0], -reach);
    EXPECT_GT(xs[1], 0.49f);
    EXPECT_LT(xs[1], reach);
    for (int32_t i = 0; i < 2; ++i) {
        EXPECT_NEAR(wm.points[i].y, 0.0f, 0.02f);
        EXPECT_NEAR(wm.separations[i], -linearSlop, linearSlop);
    }
    EXPECT_EQ(box->GetContactList()->contact, c);
    EXPECT_EQ(box->GetContactList()->other, ground);
}

TEST(Contact, ContactGoesWhenFatAABBsPart) {
    World world(Vec2(0.0f, 0.0f));
    Body* a = scenes::Ball(&world, Vec2(0.0f, 0.0f), 0.5f);
    Body* b = scenes::Ball(&world, Vec2(0.9f, 0.0f), 0.5f);
    scenes::StepWorld(&world, 1);
    ASSERT_EQ(world.GetContactCount(), 1);
    EXPECT_TRUE(world.GetContactList()->IsTouching());
    a->SetLinearVelocity(Vec2(-3.0f, 0.0f));
    b->SetLinearVelocity(Vec2(3.0f, 0.0f));
    scenes::StepWorld(&world, 5);
    ASSERT_EQ(world.GetContactCount(), 1); // still overlapping fat AABBs, but no longer touching
    EXPECT_FALSE(world.GetContactList()->IsTouching());
    scenes::StepWorld(&world, 60);
    EXPECT_EQ(world.GetContactCount(), 0);
    EXPECT_EQ(a->GetContactList(), nullptr);
}

TEST(Contact, ConveyorBeltWithTangentSpeed) {
    World world(Vec2(0.0f, -10.0f));
    scenes::Ground(&world);
    Body* box = scenes::Box(&world, Vec2(0.0f, 0.5f + scenes::restGap), 0.5f, 0.5f);
    struct Belt : ContactListener {
        void PreSolve(Contact* c, const Manifold*) override { c->SetTangentSpeed(2.0f); }
    } belt;
    world.SetContactListener(&belt);
    scenes::StepWorld(&world, 120);
    // Moves at the belt speed along the tangent (sign depends on which fixture is A).
    EXPECT_NEAR(Abs(box->GetLinearVelocity().x), 2.0f, 0.05f);
}

} // namespace
} // namespace tumble
