// The pieces every joint is built from, written once (STYLE.md point 3, in the spirit of Jolt's ConstraintPart).
//
// A joint constraint C(x) = 0 between bodies A and B has a velocity form Cdot = J v = 0 with
// v = (vA, wA, vB, wB). Sequential impulses (the book's Section 6.5.4) solve it one constraint at a time:
//   impulse = -K^-1 (Cdot + bias),   K = J M^-1 J^T (the effective mass's inverse),
// and apply M^-1 J^T impulse to the velocities. The position phase does the same with C in place of Cdot
// (non-linear Gauss-Seidel). The parts here are
//   * BodyPair: the two bodies' solver states and inverse masses, read once per hook;
//   * point part: C = pB - pA (2 rows), K the 2x2 matrix of PointMass;
//   * angle part: C = aB - aA - reference (1 row), K = iA + iB;
//   * axis part: C = dot(d, n) for a direction n fixed in A and d = pB - pA (1 row),
//     J = [-n, -cross(d + rA, n), n, cross(rB, n)];
//   * soft part: the frequency / damping ratio form of a spring (Box2D 2.2's soft constraints), which turns a
//     rigid row into a damped spring by adding gamma to K and a bias proportional to C;
//   * limit state and clamped accumulation, shared by motors, limits and friction.
// Everything is inline and allocation-free: these run in the solver's inner loops on the contiguous SolverBody
// array (engine.md "Performance").
#pragma once

#include "tumble/body.h"
#include "tumble/math.h"
#include "tumble/settings.h"
#include "tumble/time_step.h"

namespace tumble::joints {

/// The two bodies of a joint as the solver sees them in one hook.
struct BodyPair {
    SolverBody* A;
    SolverBody* B;
    float mA, mB, iA, iB;

    BodyPair(SolverBody* bodies, int32_t indexA, int32_t indexB)
        : A(&bodies[indexA]), B(&bodies[indexB]), mA(A->invMass), mB(B->invMass), iA(A->invI), iB(B->invI) {}
    BodyPair(const SolverData& data, int32_t indexA, int32_t indexB) : BodyPair(data.bodies, indexA, indexB) {}

    /// Velocity of B's point rB relative to A's point rA (m/s).
    Vec2 RelativeVelocity(const Vec2& rA, const Vec2& rB) const {
        return B->v + Cross(B->w, rB) - A->v - Cross(A->w, rA);
    }
    /// Applies impulse P (N s) at B's point rB and -P at A's point rA, plus an angular impulse L (N m s) on B
    /// and -L on A.
    void ApplyImpulse(const Vec2& rA, const Vec2& rB, const Vec2& P, float L = 0.0f) const {
        A->v -= mA * P;
        A->w -= iA * (Cross(rA, P) + L);
        B->v += mB * P;
        B->w += iB * (Cross(rB, P) + L);
    }
    /// The position-phase counterpart of ApplyImpulse: moves the centres and angles.
    void ApplyCorrection(const Vec2& rA, const Vec2& rB, const Vec2& P, float L = 0.0f) const {
        A->c -= mA * P;
        A->a -= iA * (Cross(rA, P) + L);
        B->c += mB * P;
        B->a += iB * (Cross(rB, P) + L);
    }
    /// Applies the angular impulse L on B and -L on A.
    void ApplyAngular(float L) const {
        A->w -= iA * L;
        B->w += iB * L;
    }
};

/// The lever arm of a body-local anchor at the body's current angle: anchor relative to the centre of mass.
inline Vec2 LeverArm(float angle, const Vec2& localAnchor, const Vec2& localCenter) {
    return Mul(Rot(angle), localAnchor - localCenter);
}

/// Point part: K = J M^-1 J^T of C = pB - pA, the 2x2 matrix
///   [mA + mB + iA rA.y^2 + iB rB.y^2,   -iA rA.x rA.y - iB rB.x rB.y]
///   [-iA rA.x rA.y - iB rB.x rB.y,       mA + mB + iA rA.x^2 + iB rB.x^2].
inline Mat22 PointMass(const BodyPair& p, const Vec2& rA, const Vec2& rB) {
    const float m = p.mA + p.mB;
    const float k12 = -p.iA * rA.x * rA.y - p.iB * rB.x * rB.y;
    return Mat22(m + p.iA * rA.y * rA.y + p.iB * rB.y * rB.y, k12, k12, m + p.iA * rA.x * rA.x + p.iB * rB.x * rB.x);
}

/// Point and angle parts together (revolute with limit, weld): the 3x3 K of (pB - pA, aB - aA).
inline Mat33 PointAngleMass(const BodyPair& p, const Vec2& rA, const Vec2& rB) {
    const Mat22 k = PointMass(p, rA, rB);
    const float k13 = -rA.y * p.iA - rB.y * p.iB;
    const float k23 = rA.x * p.iA + rB.x * p.iB;
    return Mat33(Vec3(k.ex.x, k.ex.y, k13), Vec3(k.ey.x, k.ey.y, k23), Vec3(k13, k23, p.iA + p.iB));
}

/// 1 / k, or 0 when k is 0 (a row with no mobility, e.g. between two static bodies).
inline float SafeInverse(float k) {
    return k > 0.0f ? 1.0f / k : 0.0f;
}

/// Axis part: one row along a world direction n with lever arms. For a direction fixed in A, crossA is
/// cross(d + rA, n) (the lever arm of A includes the separation d); for a direction between two points it is
/// cross(rA, n).
struct AxisRow {
    Vec2 n;
    float crossA = 0.0f;
    float crossB = 0.0f;

    /// K = mA + mB + iA crossA^2 + iB crossB^2.
    float InverseMass(const BodyPair& p) const { return p.mA + p.mB + p.iA * crossA * crossA + p.iB * crossB * crossB; }
    /// Cdot = J v.
    float Velocity(const BodyPair& p) const { return Dot(n, p.B->v - p.A->v) + crossB * p.B->w - crossA * p.A->w; }
    /// v += M^-1 J^T impulse.
    void Apply(const BodyPair& p, float impulse) const {
        const Vec2 P = impulse * n;
        p.A->v -= p.mA * P;
        p.A->w -= p.iA * impulse * crossA;
        p.B->v += p.mB * P;
        p.B->w += p.iB * impulse * crossB;
    }
    /// The position-phase counterpart of Apply.
    void Correct(const BodyPair& p, float impulse) const {
        const Vec2 P = impulse * n;
        p.A->c -= p.mA * P;
        p.A->a -= p.iA * impulse * crossA;
        p.B->c += p.mB * P;
        p.B->a += p.iB * impulse * crossB;
    }
};

/// A row along direction n fixed in body A (prismatic, wheel): d = pB - pA, crossA = cross(d + rA, n).
inline AxisRow AxisFixedInA(const Vec2& n, const Vec2& d, const Vec2& rA, const Vec2& rB) {
    AxisRow row;
    row.n = n;
    row.crossA = Cross(d + rA, n);
    row.crossB = Cross(rB, n);
    return row;
}

/// Soft part (Box2D 2.2's soft constraints, Erin Catto's "Soft Constraints"): a spring of natural frequency
/// f (Hz) and damping ratio zeta on a row of effective mass m gives, over a step h,
///   k = m w^2, c = 2 m zeta w (w = 2 pi f),   gamma = 1 / (h (c + h k)),   bias = C h k gamma,
/// and the row's impulse becomes -(K + gamma)^-1 (Cdot + bias + gamma * accumulated). gamma = 0, bias = 0 is
/// the rigid row (frequency 0 means rigid).
struct SoftRow {
    float gamma = 0.0f;
    float bias = 0.0f;
};

inline SoftRow SoftSpring(float mass, float frequencyHz, float dampingRatio, float C, float h) {
    SoftRow soft;
    if (frequencyHz <= 0.0f || mass <= 0.0f) return soft;
    const float omega = 2.0f * pi * frequencyHz;
    const float damping = 2.0f * mass * dampingRatio * omega;
    const float stiffness = mass * omega * omega;
    const float g = h * (damping + h * stiffness);
    soft.gamma = g > 0.0f ? 1.0f / g : 0.0f;
    soft.bias = C * h * stiffness * soft.gamma;
    return soft;
}

/// Which side of a limit a joint is on (Box2D 2.x's LimitState).
enum LimitState { e_inactiveLimit, e_atLowerLimit, e_atUpperLimit, e_equalLimits };

/// Evaluates a limit on value in [lower, upper]; resets the accumulated limit impulse when the state changes
/// (an impulse pushing off one stop must not warm start the other).
inline LimitState EvaluateLimit(float value, float lower, float upper, float equalTolerance, LimitState previous,
                                float* impulse) {
    if (Abs(upper - lower) < equalTolerance) return e_equalLimits;
    if (value <= lower) {
        if (previous != e_atLowerLimit) *impulse = 0.0f;
        return e_atLowerLimit;
    }
    if (value >= upper) {
        if (previous != e_atUpperLimit) *impulse = 0.0f;
        return e_atUpperLimit;
    }
    *impulse = 0.0f;
    return e_inactiveLimit;
}

/// Adds impulse to *accumulated keeping it in [low, high]; returns the impulse actually applied (motors,
/// friction, one-sided limits: the clamp is on the total, as the book's Section 6.5.4 does for friction).
inline float ClampAccumulated(float* accumulated, float impulse, float low, float high) {
    const float old = *accumulated;
    *accumulated = Clamp(old + impulse, low, high);
    return *accumulated - old;
}

/// The same for a 2D impulse whose length is capped at maxLength (friction and mouse joints).
inline Vec2 ClampAccumulated(Vec2* accumulated, const Vec2& impulse, float maxLength) {
    const Vec2 old = *accumulated;
    *accumulated += impulse;
    if (accumulated->LengthSquared() > maxLength * maxLength) {
        accumulated->Normalize();
        *accumulated *= maxLength;
    }
    return *accumulated - old;
}

} // namespace tumble::joints
