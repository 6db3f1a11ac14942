// Revolute joints without motor or limit ("pins") are solved from packed rows (engine/src/joints/revolute_pins.h);
// the others through RevoluteJoint's own hooks. Both must be the same physics.
#include <gtest/gtest.h>

#include <vector>

#include "joint_scenes.h"
#include "tumble/revolute_joint.h"

namespace {

using namespace tumble;
using namespace tumble::joint_scenes;

// A swinging chain of `links` boxes; with `wideLimit` each joint has a limit too wide to ever act, which sends
// it down the general path while giving the same constraint.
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

TEST(RevolutePins, PackedPinsMoveExactlyAsTheGeneralPath) {
    World pins(Vec2(0.0f, -10.0f));
    World general(Vec2(0.0f, -10.0f));
    const std::vector<Body*> a = SwingingChain(&pins, 12, false);
    const std::vector<Body*> b = SwingingChain(&general, 12, true);
    for (int32_t step = 0; step < 240; ++step) {
        StepWorld(&pins, 1);
        StepWorld(&general, 1);
    }
    for (std::size_t i = 0; i < a.size(); ++i) {
        EXPECT_EQ(a[i]->GetPosition().x, b[i]->GetPosition().x) << "link " << i;
        EXPECT_EQ(a[i]->GetPosition().y, b[i]->GetPosition().y) << "link " << i;
        EXPECT_EQ(a[i]->GetAngle(), b[i]->GetAngle()) << "link " << i;
    }
    // It swung (the tip started at (23, 20)): the test is not comparing two chains at rest.
    EXPECT_GT(Distance(a.back()->GetPosition(), Vec2(23.0f, 20.0f)), 5.0f);
}

TEST(RevolutePins, APinHoldsItsLoadAndReportsIt) {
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

TEST(RevolutePins, SwitchingTheMotorOnAndOffKeepsTheJointWhole) {
    World world(Vec2(0.0f, -10.0f));
    std::vector<Body*> chain = SwingingChain(&world, 6, false);
    std::vector<RevoluteJoint*> joints;
    for (Joint* j = world.GetJointList(); j != nullptr; j = j->GetNext())
        joints.push_back(static_cast<RevoluteJoint*>(j));
    for (int32_t step = 0; step < 300; ++step) {
        // Every 10 steps the joints change path: pins, then motors (general path), then pins again.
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

} // namespace
