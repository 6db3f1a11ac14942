// Revolute joints in chains, under load and against their limits, in the soft step: a limit that never acts
// changes nothing, a pin reports its load, chains hold with heavy loads (mass ratio 1:100), and a motor driving
// into a limit rests at the limit.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "joint_scenes.h"
#include "tumble/revolute_joint.h"

namespace {

using namespace tumble;
using namespace tumble::joint_scenes;

// A swinging chain of `links` boxes; with `wideLimit` each joint has a limit too wide to ever act.
std::vector<Body*> SwingingChain(World* world, int32_t links, bool wideLimit) {
    Body* anchor = Anchor(world, Vec2(0.0f, 20.0f));
    std::vector<Body*> bodies;
    Body* previous = anchor;
    for (int32_t i = 0; i < links; ++i) {
        Body* link = Box(world, Vec2(1.0f + 2.0f * static_cast<float>(i), 20.0f), 1.0f, 0.125f);
        RevoluteJointDef jd;
        jd.Initialize(previous, link, Vec2(2.0f * static_cast<float>(i), 20.0f));
        jd.enableLimit = wideLimit;
        jd.lowerAngle = -1000.0f;
        jd.upperAngle = 1000.0f;
        world->CreateJoint(&jd);
        bodies.push_back(link);
        previous = link;
    }
    return bodies;
}

TEST(RevoluteChain, ALimitThatNeverActsChangesNothing) {
    World plain(Vec2(0.0f, -10.0f));
    World limited(Vec2(0.0f, -10.0f));
    const std::vector<Body*> a = SwingingChain(&plain, 12, false);
    const std::vector<Body*> b = SwingingChain(&limited, 12, true);
    for (int32_t step = 0; step < 240; ++step) {
        StepWorld(&plain, 1);
        StepWorld(&limited, 1);
    }
    for (std::size_t i = 0; i < a.size(); ++i) {
        EXPECT_NEAR(a[i]->GetPosition().x, b[i]->GetPosition().x, 1e-4f) << "link " << i;
        EXPECT_NEAR(a[i]->GetPosition().y, b[i]->GetPosition().y, 1e-4f) << "link " << i;
        EXPECT_NEAR(a[i]->GetAngle(), b[i]->GetAngle(), 1e-4f) << "link " << i;
    }
    // It swung (the tip started at (23, 20)): the test is not comparing two chains at rest.
    EXPECT_GT(Distance(a.back()->GetPosition(), Vec2(23.0f, 20.0f)), 5.0f);
}

TEST(RevoluteChain, APinHoldsItsLoadAndReportsIt) {
    World world(Vec2(0.0f, -10.0f));
    Body* anchor = Anchor(&world, Vec2(0.0f, 10.0f));
    Body* bob = Ball(&world, Vec2(0.0f, 8.0f), 0.5f, 2.0f);
    RevoluteJointDef jd;
    jd.Initialize(anchor, bob, Vec2(0.0f, 10.0f));
    Joint* joint = world.CreateJoint(&jd);
    StepWorld(&world, 120);
    // Hanging still: the pin carries the bob's weight, m g, upwards on the bob.
    const float weight = bob->GetMass() * 10.0f;
    const Vec2 force = joint->GetReactionForce(60.0f);
    EXPECT_NEAR(force.y, weight, 0.01f * weight);
    EXPECT_NEAR(force.x, 0.0f, 0.01f * weight);
    EXPECT_LT(Distance(joint->GetAnchorA(), joint->GetAnchorB()), linearSlop);
}

TEST(RevoluteChain, SwitchingTheMotorOnAndOffKeepsTheJointWhole) {
    World world(Vec2(0.0f, -10.0f));
    std::vector<Body*> chain = SwingingChain(&world, 6, false);
    std::vector<RevoluteJoint*> joints;
    for (Joint* j = world.GetJointList(); j != nullptr; j = j->GetNext())
        joints.push_back(static_cast<RevoluteJoint*>(j));
    for (int32_t step = 0; step < 300; ++step) {
        // Every 10 steps the motors go on or off.
        const bool motor = (step / 10) % 2 == 1;
        for (RevoluteJoint* j : joints) {
            j->EnableMotor(motor);
            j->SetMaxMotorTorque(1.0f);
        }
        StepWorld(&world, 1);
        ASSERT_LT(LargestJointSeparation(world), 0.05f) << "step " << step;
    }
    for (Body* b : chain)
        EXPECT_TRUE(b->GetPosition().IsValid());
}

TEST(RevoluteChain, AChainHoldsAHundredTimesHeavierWeight) {
    // Ten light links hanging from the ground with a ball 100 times heavier than one link at the end: the
    // mass ratio that defeats plain sequential impulses. The soft step must keep every joint together.
    World world(Vec2(0.0f, -10.0f));
    const std::vector<Body*> links = Chain(&world, 10, Vec2(0.0f, 30.0f), 0.25f);
    const float linkMass = links[0]->GetMass();
    const Vec2 end = links.back()->GetWorldPoint(Vec2(0.25f, 0.0f));
    const float radius = 0.5f;
    const float density = 100.0f * linkMass / (pi * radius * radius);
    Body* weight = Ball(&world, end + Vec2(radius, 0.0f), radius, density, -1);
    ASSERT_NEAR(weight->GetMass(), 100.0f * linkMass, 0.01f * weight->GetMass());
    RevoluteJointDef jd;
    jd.Initialize(links.back(), weight, end);
    world.CreateJoint(&jd);
    float worst = 0.0f;
    for (int32_t step = 0; step < 600; ++step) {
        StepWorld(&world, 1);
        worst = Max(worst, LargestJointSeparation(world));
    }
    const float atRest = LargestJointSeparation(world);
    ::testing::Test::RecordProperty("mass_ratio_chain_worst_gap_m", std::to_string(worst));
    ::testing::Test::RecordProperty("mass_ratio_chain_rest_gap_m", std::to_string(atRest));
    EXPECT_LT(worst, 0.01f);   // while it swings down and whips
    EXPECT_LT(atRest, 0.003f); // hanging: a few mm at most
    // Hanging straight down: the weight's centre below the anchor by the chain's length and its radius.
    EXPECT_NEAR(weight->GetPosition().x, 0.0f, 0.05f);
    EXPECT_NEAR(weight->GetPosition().y, 30.0f - 5.0f - radius, 0.05f);
}

TEST(RevoluteChain, AMotorDrivingIntoItsLimitRestsAtTheLimit) {
    // An arm on a hinge, no gravity, its motor driving it upwards at 2 rad/s with ample torque into an upper
    // limit of 0.5 rad: it must stop at the limit and stay there, not creep past it.
    World world(Vec2(0.0f, 0.0f));
    Body* ground = Anchor(&world, Vec2(0.0f, 0.0f));
    Body* arm = Box(&world, Vec2(1.0f, 0.0f), 1.0f, 0.1f);
    RevoluteJointDef jd;
    jd.Initialize(ground, arm, Vec2(0.0f, 0.0f));
    jd.enableLimit = true;
    jd.lowerAngle = -0.5f;
    jd.upperAngle = 0.5f;
    jd.enableMotor = true;
    jd.motorSpeed = 2.0f;
    jd.maxMotorTorque = 10.0f * arm->GetInertia(); // 10 rad/s^2 on the arm
    auto* joint = static_cast<RevoluteJoint*>(world.CreateJoint(&jd));
    float largest = -1.0f;
    for (int32_t step = 0; step < 240; ++step) {
        StepWorld(&world, 1);
        largest = Max(largest, joint->GetJointAngle());
    }
    ::testing::Test::RecordProperty("motor_into_limit_overshoot_rad", std::to_string(largest - 0.5f));
    EXPECT_LT(largest, 0.5f + 0.001f);
    EXPECT_NEAR(joint->GetJointAngle(), 0.5f, 0.001f);
    EXPECT_NEAR(arm->GetAngularVelocity(), 0.0f, 1e-3f);
    // At rest the limit holds the motor's full torque (and only that).
    EXPECT_NEAR(joint->GetMotorTorque(60.0f), jd.maxMotorTorque, 0.01f * jd.maxMotorTorque);
    EXPECT_NEAR(joint->GetReactionTorque(60.0f), 0.0f, 0.01f * jd.maxMotorTorque);

    // Reversed, it goes to the lower limit just as well.
    joint->SetMotorSpeed(-2.0f);
    float smallest = 1.0f;
    for (int32_t step = 0; step < 240; ++step) {
        StepWorld(&world, 1);
        smallest = Min(smallest, joint->GetJointAngle());
    }
    EXPECT_GT(smallest, -0.5f - 0.001f);
    EXPECT_NEAR(joint->GetJointAngle(), -0.5f, 0.001f);
}

} // namespace
