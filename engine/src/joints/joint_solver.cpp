// The joints' entry points of the soft step: a switch over the joint type, no virtual calls (spec/solver.md
// "Data"). Each case calls the joint type's own functions, defined in its file.
#include "joint_solver.h"

#include "joint_access.h"
#include "tumble/distance_joint.h"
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

// Calls f(joint as its own type); the world only makes the eleven types.
template <typename F>
void Dispatch(Joint* joint, F&& f) {
    switch (joint->GetType()) {
        case e_distanceJoint:
            f(static_cast<DistanceJoint*>(joint));
            break;
        case e_revoluteJoint:
            f(static_cast<RevoluteJoint*>(joint));
            break;
        case e_prismaticJoint:
            f(static_cast<PrismaticJoint*>(joint));
            break;
        case e_pulleyJoint:
            f(static_cast<PulleyJoint*>(joint));
            break;
        case e_mouseJoint:
            f(static_cast<MouseJoint*>(joint));
            break;
        case e_gearJoint:
            f(static_cast<GearJoint*>(joint));
            break;
        case e_wheelJoint:
            f(static_cast<WheelJoint*>(joint));
            break;
        case e_weldJoint:
            f(static_cast<WeldJoint*>(joint));
            break;
        case e_frictionJoint:
            f(static_cast<FrictionJoint*>(joint));
            break;
        case e_ropeJoint:
            f(static_cast<RopeJoint*>(joint));
            break;
        case e_motorJoint:
            f(static_cast<MotorJoint*>(joint));
            break;
        case e_unknownJoint:
            break;
    }
}

} // namespace

void PrepareJoint(Joint* joint, StepContext* context) {
    Dispatch(joint, [context](auto* j) { JointSolver::Prepare(j, context); });
}

void WarmStartJoint(Joint* joint, StepContext* context) {
    Dispatch(joint, [context](auto* j) { JointSolver::WarmStart(j, context); });
}

void SolveJoint(Joint* joint, StepContext* context, bool useBias) {
    Dispatch(joint, [context, useBias](auto* j) { JointSolver::Solve(j, context, useBias); });
}

} // namespace tumble
