// The joint factory World::CreateJoint calls (Section 6.6): checks the definition of the type it names, then
// placement-constructs the joint in the world's block allocator and records its size, so that the world can free
// it without knowing its type. A bad definition is reported and creates nothing.
#include <new>

#include "tumble/block_allocator.h"
#include "tumble/distance_joint.h"
#include "tumble/error.h"
#include "tumble/friction_joint.h"
#include "tumble/gear_joint.h"
#include "tumble/joint.h"
#include "tumble/motor_joint.h"
#include "tumble/mouse_joint.h"
#include "tumble/prismatic_joint.h"
#include "tumble/pulley_joint.h"
#include "tumble/revolute_joint.h"
#include "tumble/rope_joint.h"
#include "tumble/weld_joint.h"
#include "tumble/wheel_joint.h"

namespace tumble {

/// Friend of every joint type: the one place that may call their constructors.
struct JointMaker {
    template <typename J, typename D>
    static Joint* Make(const JointDef* def, BlockAllocator* allocator) {
        static_assert(sizeof(J) <= BlockAllocator::maxBlockSize, "joints come from the block allocator");
        const D* d = static_cast<const D*>(def);
        if (!J::IsValidDef(d)) return nullptr;
        void* memory = allocator->Allocate(static_cast<int32_t>(sizeof(J)));
        J* joint = new (memory) J(d);
        joint->m_allocationSize = static_cast<int32_t>(sizeof(J));
        return joint;
    }
};

Joint* CreateJointOfType(const JointDef* def, BlockAllocator* allocator) {
    switch (def->type) {
        case e_distanceJoint:
            return JointMaker::Make<DistanceJoint, DistanceJointDef>(def, allocator);
        case e_revoluteJoint:
            return JointMaker::Make<RevoluteJoint, RevoluteJointDef>(def, allocator);
        case e_prismaticJoint:
            return JointMaker::Make<PrismaticJoint, PrismaticJointDef>(def, allocator);
        case e_gearJoint:
            return JointMaker::Make<GearJoint, GearJointDef>(def, allocator);
        case e_pulleyJoint:
            return JointMaker::Make<PulleyJoint, PulleyJointDef>(def, allocator);
        case e_mouseJoint:
            return JointMaker::Make<MouseJoint, MouseJointDef>(def, allocator);
        case e_wheelJoint:
            return JointMaker::Make<WheelJoint, WheelJointDef>(def, allocator);
        case e_weldJoint:
            return JointMaker::Make<WeldJoint, WeldJointDef>(def, allocator);
        case e_frictionJoint:
            return JointMaker::Make<FrictionJoint, FrictionJointDef>(def, allocator);
        case e_ropeJoint:
            return JointMaker::Make<RopeJoint, RopeJointDef>(def, allocator);
        case e_motorJoint:
            return JointMaker::Make<MotorJoint, MotorJointDef>(def, allocator);
        case e_unknownJoint:
            break;
    }
    TUMBLE_ERROR("World::CreateJoint", "joint type %d is not a joint type; no joint created", int(def->type));
    return nullptr;
}

} // namespace tumble
