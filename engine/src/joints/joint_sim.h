// The solver's data of each joint type (spec/solver.md "Data"): what Prepare computes once per step from the
// bodies' start-of-step frames, and what the substep loops read. Internal: allocated in the same block-allocator
// block as its joint (JointSolver::Make) and reached through Joint::m_sim. Accumulated impulses stay in the joint
// classes, since reactions and setters use them.
#pragma once

#include <cstdint>

#include "../solver/softness.h"
#include "tumble/math.h"

namespace tumble {

/// What every two-body joint keeps for a step.
struct JointSim {
    int32_t indexA = -1; ///< solver index of body A, -1 without a state (static, or asleep)
    int32_t indexB = -1; ///< solver index of body B
    float mA = 0.0f;     ///< inverse masses (1/kg), 0 for bodies without a state
    float mB = 0.0f;
    float iA = 0.0f; ///< inverse rotational inertias (1/(kg m^2))
    float iB = 0.0f;
    Vec2 frameA;              ///< anchor A relative to A's centre of mass, world orientation at the step start (m)
    Vec2 frameB;              ///< anchor B likewise (m)
    Vec2 deltaCenter;         ///< cB - cA at the step start (m)
    int32_t subStepCount = 1; ///< the last step's substeps: impulses are per substep, reactions per step
};

struct DistanceSim : JointSim {
    float axialMass = 0.0f; ///< 1 / K along the rod at the step start (kg)
    Softness spring;        ///< the user's spring; rigid rows use StepContext::jointSoftness
    bool hasSpring = false; ///< frequencyHz > 0 or stiffness > 0
    bool hasStops = false;  ///< minLength < maxLength, set by the user
};

struct RevoluteSim : JointSim {
    float deltaAngle = 0.0f; ///< joint angle at the step start (rad)
    float axialMass = 0.0f;  ///< 1 / (iA + iB): motor and limit rows (kg m^2)
};

struct PrismaticSim : JointSim {
    Vec2 axisA;              ///< the slide axis in world orientation at the step start
    float deltaAngle = 0.0f; ///< angleB - angleA - referenceAngle at the step start (rad)
    float axialMass = 0.0f;  ///< 1 / K of the axial row: motor and limits (kg)
};

struct PulleySim : JointSim {
    Vec2 groundToA; ///< cA - groundAnchorA at the step start (m)
    Vec2 groundToB; ///< cB - groundAnchorB at the step start (m)
};

struct MouseSim : JointSim {
    Vec2 targetToB;              ///< cB - target at the step start (m)
    Softness spring;             ///< the user's frequencyHz / dampingRatio
    float angularDamping = 1.0f; ///< factor on wB per substep (Box2D 2.x's 0.98 per step)
};

/// The gear has four bodies: A and B (the geared bodies) and C, D (the coupled joints' bodies A).
struct GearSim : JointSim {
    int32_t indexC = -1;
    int32_t indexD = -1;
    float mC = 0.0f, mD = 0.0f, iC = 0.0f, iD = 0.0f;
    Vec2 JvAC, JvBD;                                      ///< linear Jacobian terms at the step start
    float JwA = 0.0f, JwB = 0.0f, JwC = 0.0f, JwD = 0.0f; ///< angular Jacobian terms
    float mass = 0.0f;                                    ///< 1 / K
    float C0 = 0.0f;                                      ///< gear error at the step start (rad or m)
};

struct WheelSim : JointSim {
    Vec2 axisA;             ///< the suspension axis in world orientation at the step start
    float axialMass = 0.0f; ///< 1 / K along the axis (kg)
    float motorMass = 0.0f; ///< 1 / (iA + iB) (kg m^2)
    Softness spring;        ///< the suspension's frequencyHz / dampingRatio (or stiffness / damping)
    bool hasSpring = false; ///< frequencyHz > 0 or stiffness > 0
    bool axleHeld = true;   ///< the axial row acts: a spring, or rigid when there are no limits either
};

struct WeldSim : JointSim {
    float deltaAngle = 0.0f; ///< angleB - angleA - referenceAngle at the step start (rad)
    float axialMass = 0.0f;  ///< 1 / (iA + iB) (kg m^2)
    Softness angularSpring;  ///< the user's spring on the angle (frequencyHz > 0)
};

struct FrictionSim : JointSim {
    float angularMass = 0.0f; ///< 1 / (iA + iB) (kg m^2)
};

struct RopeSim : JointSim {
    float axialMass = 0.0f; ///< 1 / K along the rope at the step start (kg)
};

struct MotorSim : JointSim {
    Vec2 linearOffset;        ///< the target offset in world orientation at the step start (m)
    float deltaAngle = 0.0f;  ///< angleB - angleA - angularOffset at the step start (rad)
    float angularMass = 0.0f; ///< 1 / (iA + iB) (kg m^2)
};

} // namespace tumble
