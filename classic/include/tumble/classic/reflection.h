// Reflection and collision by hand (Section 2.2): bouncing a ball off the four walls with its point of impact
// (2.2.1), reflecting in a line and exchanging momentum between equal balls (2.2.2), and the ball-ball time of
// impact and three-step bounce (2.2.3). Positions in pixels; velocities in pixels per frame (any time unit
// works as long as it is the same for both balls).
#pragma once

#include "tumble/math.h"

namespace tumble::classic {

/// The outcome of a wall bounce (Section 2.2.1).
struct WallBounce {
    bool hit = false; ///< true when the ball had overshot the wall; otherwise the other fields echo the input
    Vec2 impact;      ///< the point on the wall the ball touched, (x, wallY) or (wallX, y), pixels
    Vec2 position;    ///< the corrected centre, mirrored back inside the wall, pixels
    Vec2 velocity;    ///< the new velocity: the component normal to the wall flipped, then all of it times
                      ///< the restitution
};

/// A ball of the given radius at centre p, moving with velocity v, that overshot the ceiling y = wallY
/// (p.y + radius > wallY). Impact (px - (r + py - wy) vx/vy, wy); centre (px, 2(wy - r) - py);
/// velocity restitution * (vx, -vy). No overshoot: hit is false and p, v come back unchanged.
/// Non-finite input is reported and treated as no hit.
WallBounce BounceOffCeiling(Vec2 p, Vec2 v, float radius, float wallY, float restitution);
/// The floor y = wallY (p.y - radius < wallY): impact (px - (py - r - wy) vx/vy, wy); centre (px, 2(wy + r) - py).
WallBounce BounceOffFloor(Vec2 p, Vec2 v, float radius, float wallY, float restitution);
/// The left wall x = wallX (p.x - radius < wallX): impact (wx, py - (px - r - wx) vy/vx); centre (2(wx + r) - px, py).
WallBounce BounceOffLeftWall(Vec2 p, Vec2 v, float radius, float wallX, float restitution);
/// The right wall x = wallX (p.x + radius > wallX): impact (wx, py - (px + r - wx) vy/vx); centre (2(wx - r) - px, py).
WallBounce BounceOffRightWall(Vec2 p, Vec2 v, float radius, float wallX, float restitution);

/// u reflected in a line with unit normal n: u - 2 (u.n) n (Section 2.2.2). n is normalised first, so any
/// non-zero normal works; a zero or non-finite n (or non-finite u) is reported and u is returned unchanged.
Vec2 Reflect(Vec2 u, Vec2 n);

/// Two equal balls with velocities u and v exchange the components of their velocities along the line of
/// centres n (Section 2.2.2): u' = u - ((u - v).n) n, v' = v + ((u - v).n) n. n is normalised first; a zero
/// or non-finite n is reported and nothing changes.
void Reflect(Vec2& u, Vec2& v, Vec2 n);

/// The same exchange with a coefficient of restitution e in [0, 1] (Exercise 3.4): the normal components
/// become ((1 - e) un + (1 + e) vn) / 2 and ((1 + e) un + (1 - e) vn) / 2; e = 1 is the plain exchange and
/// e = 0 leaves both balls with the same normal speed. e outside [0, 1] is clamped.
void Reflect(Vec2& u, Vec2& v, Vec2 n, float restitution);

/// Section 2.2.3's root: how far a ball at p moving along v must back up (against v) until its centre is
/// radiusSum from q: with c = q - p and v^ = v/|v|, d = -v^.c + sqrt((v^.c)^2 - c.c + radiusSum^2).
/// Positive when the balls overlap (and the path crosses q's disc); negative when the path misses q's
/// disc (the square root's argument is negative: -1 is returned) or they must move forward to touch.
/// A zero v has no path: -1. Non-finite input is reported and -1 returned.
float ImpactDistance(Vec2 p, Vec2 v, Vec2 q, float radiusSum);

/// The book's three-step ball-ball response (Section 2.2.3) for two balls of equal mass that overlap:
/// (1) back both up along their paths to the time of impact, found with ImpactDistance on the relative
/// velocity v1 - v2 (so a ball at rest is fine: the book's code divides by ball 1's speed, this does not);
/// (2) exchange the velocity components along the line of centres, with the given restitution (1 is
/// perfectly elastic); (3) move both forward for the same time they were backed up.
/// Returns false and changes nothing when there is nothing to do: the balls do not overlap, their relative
/// velocity is zero, they are already separating, or the path misses. Non-finite input is reported too.
bool BallBounce(Vec2& p1, Vec2& v1, float r1, Vec2& p2, Vec2& v2, float r2, float restitution = 1.0f);

/// A ball at p with velocity v (pixels per frame) that overlaps a fixed ball at q (Exercise 2.6): back up
/// by ImpactDistance along v, reflect v in the line of centres at impact, move forward the same distance
/// along the reflected direction. v becomes the reflected velocity. False (nothing changed) when they do
/// not overlap or the path misses.
bool BounceOffFixedBall(Vec2& p, Vec2& v, float radius, Vec2 q, float fixedRadius);

} // namespace tumble::classic
