// The joint factory World::CreateJoint calls (Section 6.6): checks the bodies and the definition of the type it
// names, then constructs the joint and its solver data in one block of the world's block allocator and records
// its size, so that the world can free it without knowing its type. A bad definition is reported and creates
// nothing.
#include "joint_factory.h"

#include "joint_access.h"
#include "tumble/body.h"
#include "tumble/distance_joint.h"
#include "tumble/error.h"
#include "tumble/friction_joint.h"
#include "tumble/gear_joint.h"
#include "tumble/motor_joint.h"
#include "tumble/mouse_joint.h"
#include "tumble/prismatic_joint.h"
#include "tumble/pulley_joint.h"
#include "tumble/revolute_joint.h"
#include "tumble/rope_joint.h"
#include "tumble/weld_joint.h"
#include "tumble/wheel_joint.h"

namespace tumble {

namespace {

// The checks every joint's bodies pass.
bool BodiesAreValid(const JointDef* def, const World* world) {
    if (def->bodyA == nullptr || def->bodyB == nullptr) {
        TUMBLE_ERROR("World::CreateJoint", "the definition or one of its bodies is null; no joint created");
        return false;
    }
    if (def->bodyA == def->bodyB) {
        TUMBLE_ERROR("World::CreateJoint", "a joint between a body and itself; no joint created");
        return false;
    }
    if (def->bodyA->GetWorld() != world || def->bodyB->GetWorld() != world) {
        TUMBLE_ERROR("World::CreateJoint", "the bodies belong to another world; no joint created");
        return false;
    }
    return true;
}

template <typename J, typename D, typename S>
Joint* Make(const JointDef* def, BlockAllocator* allocator) {
    return JointSolver::Make<J, D, S>(static_cast<const D*>(def), allocator);
}

} // namespace

Joint* CreateJointOfType(const JointDef* def, const World* world, BlockAllocator* allocator) {
    if (def == nullptr) {
        TUMBLE_ERROR("World::CreateJoint", "the definition or one of its bodies is null; no joint created");
        return nullptr;
    }
    // A gear's bodies follow from its joints (each joint's body B), so its definition may leave them null.
    GearJointDef gearDef;
    if (def->type == e_gearJoint) {
        gearDef = *static_cast<const GearJointDef*>(def);
        if (gearDef.joint1 != nullptr && gearDef.bodyA == nullptr) gearDef.bodyA = gearDef.joint1->GetBodyB();
        if (gearDef.joint2 != nullptr && gearDef.bodyB == nullptr) gearDef.bodyB = gearDef.joint2->GetBodyB();
        def = &gearDef;
    }
    if (!BodiesAreValid(def, world)) return nullptr;
    switch (def->type) {
        case e_distanceJoint:
            return Make<DistanceJoint, DistanceJointDef, DistanceSim>(def, allocator);
        case e_revoluteJoint:
            return Make<RevoluteJoint, RevoluteJointDef, RevoluteSim>(def, allocator);
        case e_prismaticJoint:
            return Make<PrismaticJoint, PrismaticJointDef, PrismaticSim>(def, allocator);
        case e_gearJoint:
            return Make<GearJoint, GearJointDef, GearSim>(def, allocator);
        case e_pulleyJoint:
            return Make<PulleyJoint, PulleyJointDef, PulleySim>(def, allocator);
        case e_mouseJoint:
            return Make<MouseJoint, MouseJointDef, MouseSim>(def, allocator);
        case e_wheelJoint:
            return Make<WheelJoint, WheelJointDef, WheelSim>(def, allocator);
        case e_weldJoint:
            return Make<WeldJoint, WeldJointDef, WeldSim>(def, allocator);
        case e_frictionJoint:
            return Make<FrictionJoint, FrictionJointDef, FrictionSim>(def, allocator);
        case e_ropeJoint:
            return Make<RopeJoint, RopeJointDef, RopeSim>(def, allocator);
        case e_motorJoint:
            return Make<MotorJoint, MotorJointDef, MotorSim>(def, allocator);
        case e_unknownJoint:
            break;
    }
    TUMBLE_ERROR("World::CreateJoint", "joint type %d is not a joint type; no joint created", int(def->type));
    return nullptr;
}

Joint* FirstDependentJoint(Joint* joint) {
    return GearJoint::FirstGearOf(joint);
}

} // namespace tumble
