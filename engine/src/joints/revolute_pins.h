// Revolute joints with neither motor nor limit — pins, the joints of chains, ragdolls and grids — packed for the
// solver. Such a joint's velocity phase is its 2x2 point block alone, so an island solves its pins from one
// contiguous array instead of through a virtual call on each joint object, wherever the heap put it: in a
// 10,000-body joint grid the joints' data is megabytes visited in island order, one cache miss after another.
#pragma once

#include <cstdint>

#include "tumble/math.h"
#include "tumble/time_step.h"

namespace tumble {

class Joint;

/// The velocity phase of one pin. 48 bytes; the inverse masses are read from the SolverBody states, on the same
/// cache line as the velocities.
struct RevolutePinRow {
    int32_t indexA = 0; // solver slots
    int32_t indexB = 0;
    Vec2 rA, rB;       // lever arms of the anchor this step (m)
    Mat22 massInverse; // inverse of the point block of K
    Vec2 impulse;      // accumulated (N s)
};
static_assert(sizeof(RevolutePinRow) == 48, "keep a pin's velocity row compact");

/// The position phase of one pin: the anchors relative to the centres of mass, in body frames.
struct RevolutePinPositionRow {
    int32_t indexA = 0;
    int32_t indexB = 0;
    Vec2 localArmA, localArmB; // (m)
};

struct RevolutePins {
    /// Whether a joint is a pin (a revolute joint with motor and limit off).
    static bool IsPin(const Joint* joint);
    /// Packs a pin after its InitVelocityConstraints and WarmStart ran.
    static void Pack(const Joint* joint, RevolutePinRow* row, RevolutePinPositionRow* position);
    /// One sequential-impulse pass over the pins, in order (RevoluteJoint's update, from the same joint parts).
    static void SolveVelocities(SolverBody* bodies, RevolutePinRow* rows, int32_t count);
    /// Hands the accumulated impulses back to the joints (reaction forces, next step's warm start).
    static void Store(const RevolutePinRow* rows, Joint* const* joints, int32_t count);
    /// One non-linear Gauss-Seidel pass; true when every pin's anchors are within linearSlop.
    static bool SolvePositions(SolverBody* bodies, const RevolutePinPositionRow* rows, int32_t count);
};

} // namespace tumble
