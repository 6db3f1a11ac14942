// Numerical integration by hand (Section 2.3): Euler in both update orders, Verlet in its plain, "friction",
// Delta t = 1 and several-iterations-per-frame forms, and the Verlet bounce off a wall with restitution.
// Units are the caller's (the book uses pixels and frames).
#pragma once

#include "tumble/math.h"

namespace tumble::classic {

/// Which quantity Euler integration updates first (Section 2.3.1; the book's Tables 2.1 and 2.2).
enum class EulerOrder {
    PositionFirst, ///< s += v dt, then v += a dt: under-estimates a uniformly accelerated distance (Table 2.1)
    VelocityFirst, ///< v += a dt, then s += v dt: over-estimates it (Table 2.2)
};

/// One Euler step of position s and velocity v under constant acceleration a for time dt, in the given order.
/// With a = 10, dt = 1 from rest, 14 steps cover 910 (position first) or 1050 (velocity first); the exact
/// distance is a t^2 / 2 = 980. Returns the distance moved in this step.
float EulerStep(float& s, float& v, float a, float dt, EulerOrder order);
/// The same on vectors.
Vec2 EulerStep(Vec2& s, Vec2& v, Vec2 a, float dt, EulerOrder order);

/// One Verlet step (Section 2.3.2) as the book writes it: s(i+1) = (2 - f) s(i) - (1 - f) s(i-1) + a dt^2 / 2,
/// where f is the "friction": 0 for plain Verlet, 0.01 for the book's 1.99 / 0.99 form. With dt = 1 this is
/// the book's Delta t = 1 form. Returns s(i+1).
float Verlet(float s, float sOld, float a, float dt, float friction = 0.0f);
/// The same on vectors.
Vec2 Verlet(Vec2 s, Vec2 sOld, Vec2 a, float dt, float friction = 0.0f);

/// The book's "friction" value that turns 2 s - s_old into 1.99 s - 0.99 s_old.
inline constexpr float verletFriction = 0.01f;

/// Advances a Verlet state in place: s becomes Verlet(s, sOld, ...) and sOld the former s.
void VerletStep(Vec2& s, Vec2& sOld, Vec2 a, float dt, float friction = 0.0f);

/// One frame of length frameTime taken as `iterations` Verlet steps of frameTime / iterations each
/// (Section 2.3.2's several iterations per frame: more accurate, same cost per step). The state must have
/// been built with the same sub-step (sOld is one sub-step back). iterations < 1 is reported and treated as 1.
void VerletFrame(Vec2& s, Vec2& sOld, Vec2 a, float frameTime, int iterations, float friction = 0.0f);

/// The four walls of a box, named by where they are.
enum class Wall { Floor, Ceiling, Left, Right };

/// What a Verlet bounce did.
struct VerletHit {
    bool hit = false;   ///< the particle was past the wall and has been put back on it
    float speed = 0.0f; ///< its speed into the wall in the step that crossed it (distance per step), >= 0
};

/// The Verlet bounce (Section 2.3.3): a particle of the given radius whose centre has gone past the wall
/// (at coordinate `wall`, x for Left/Right, y for Floor/Ceiling) is clamped onto it, and its old position is
/// rebuilt so that the implied velocity bounces: with delta = pos - old and delta's component along the wall
/// flipped, old = pos + restitution * delta. Restitution 1 is the plain "reflect the old position"; less
/// than 1 also slows the tangential motion (the book's choice). A particle not past the wall is untouched.
VerletHit VerletBounce(Vec2& position, Vec2& oldPosition, Wall wall, float wallCoordinate, float radius,
                       float restitution);

} // namespace tumble::classic
