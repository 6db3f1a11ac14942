// Section 2.2: wall bounces with a point of impact, reflection in a line, the exchange of momentum between
// equal balls, and the ball-ball time of impact with the three-step response.
#include "tumble/classic/reflection.h"

#include <cmath>

#include "tumble/error.h"

namespace tumble::classic {

namespace {

bool Finite(Vec2 p, Vec2 v, float a, float b, float c) {
    return p.IsValid() && v.IsValid() && IsValid(a) && IsValid(b) && IsValid(c);
}

WallBounce NoBounce(Vec2 p, Vec2 v) {
    return {false, p, p, v};
}

// How far along the travel direction the centre went past the touching position, expressed as a change in
// the other coordinate: the overshoot `over` along one axis over the speed `along` on it, times the speed
// `across` on the other axis. A ball moving parallel to the wall (along == 0) touched where it is.
float BackAlong(float over, float along, float across) {
    return along != 0.0f ? over * across / along : 0.0f;
}

} // namespace

WallBounce BounceOffCeiling(Vec2 p, Vec2 v, float radius, float wallY, float restitution) {
    if (!Finite(p, v, radius, wallY, restitution)) {
        TUMBLE_ERROR("classic::BounceOffCeiling", "non-finite input");
        return NoBounce(p, v);
    }
    if (!(p.y + radius > wallY)) return NoBounce(p, v);
    const float over = radius + p.y - wallY; // how far the ball's top is past the ceiling
    return {true,
            {p.x - BackAlong(over, v.y, v.x), wallY},
            {p.x, 2.0f * (wallY - radius) - p.y},
            restitution * Vec2(v.x, -v.y)};
}

WallBounce BounceOffFloor(Vec2 p, Vec2 v, float radius, float wallY, float restitution) {
    if (!Finite(p, v, radius, wallY, restitution)) {
        TUMBLE_ERROR("classic::BounceOffFloor", "non-finite input");
        return NoBounce(p, v);
    }
    if (!(p.y - radius < wallY)) return NoBounce(p, v);
    const float over = p.y - radius - wallY; // negative: the ball's bottom is below the floor
    return {true,
            {p.x - BackAlong(over, v.y, v.x), wallY},
            {p.x, 2.0f * (wallY + radius) - p.y},
            restitution * Vec2(v.x, -v.y)};
}

WallBounce BounceOffLeftWall(Vec2 p, Vec2 v, float radius, float wallX, float restitution) {
    if (!Finite(p, v, radius, wallX, restitution)) {
        TUMBLE_ERROR("classic::BounceOffLeftWall", "non-finite input");
        return NoBounce(p, v);
    }
    if (!(p.x - radius < wallX)) return NoBounce(p, v);
    const float over = p.x - radius - wallX;
    return {true,
            {wallX, p.y - BackAlong(over, v.x, v.y)},
            {2.0f * (wallX + radius) - p.x, p.y},
            restitution * Vec2(-v.x, v.y)};
}

WallBounce BounceOffRightWall(Vec2 p, Vec2 v, float radius, float wallX, float restitution) {
    if (!Finite(p, v, radius, wallX, restitution)) {
        TUMBLE_ERROR("classic::BounceOffRightWall", "non-finite input");
        return NoBounce(p, v);
    }
    if (!(p.x + radius > wallX)) return NoBounce(p, v);
    const float over = p.x + radius - wallX;
    return {true,
            {wallX, p.y - BackAlong(over, v.x, v.y)},
            {2.0f * (wallX - radius) - p.x, p.y},
            restitution * Vec2(-v.x, v.y)};
}

Vec2 Reflect(Vec2 u, Vec2 n) {
    if (!u.IsValid() || !n.IsValid() || n.Normalize() == 0.0f) {
        TUMBLE_ERROR("classic::Reflect", "bad normal (%g, %g) or vector (%g, %g)", static_cast<double>(n.x),
                     static_cast<double>(n.y), static_cast<double>(u.x), static_cast<double>(u.y));
        return u;
    }
    return u - 2.0f * Dot(u, n) * n;
}

void Reflect(Vec2& u, Vec2& v, Vec2 n) {
    Reflect(u, v, n, 1.0f);
}

void Reflect(Vec2& u, Vec2& v, Vec2 n, float restitution) {
    if (!u.IsValid() || !v.IsValid() || !n.IsValid() || !IsValid(restitution) || n.Normalize() == 0.0f) {
        TUMBLE_ERROR("classic::Reflect", "bad normal (%g, %g) or non-finite velocities", static_cast<double>(n.x),
                     static_cast<double>(n.y));
        return;
    }
    const float e = Clamp(restitution, 0.0f, 1.0f);
    const float un = Dot(u, n);
    const float vn = Dot(v, n);
    // Equal masses: momentum un + vn is kept, the relative normal speed is scaled by -e.
    const float un2 = 0.5f * ((1.0f - e) * un + (1.0f + e) * vn);
    const float vn2 = 0.5f * ((1.0f + e) * un + (1.0f - e) * vn);
    u += (un2 - un) * n;
    v += (vn2 - vn) * n;
}

float ImpactDistance(Vec2 p, Vec2 v, Vec2 q, float radiusSum) {
    if (!p.IsValid() || !v.IsValid() || !q.IsValid() || !IsValid(radiusSum)) {
        TUMBLE_ERROR("classic::ImpactDistance", "non-finite input");
        return -1.0f;
    }
    Vec2 direction = v;
    if (direction.Normalize() == 0.0f) return -1.0f; // not moving: no path to back up along
    const Vec2 c = q - p;
    const float vc = Dot(direction, c);
    const float discriminant = vc * vc - Dot(c, c) + radiusSum * radiusSum;
    if (discriminant < 0.0f) return -1.0f; // the path never comes within radiusSum of q
    return -vc + std::sqrt(discriminant);
}

bool BallBounce(Vec2& p1, Vec2& v1, float r1, Vec2& p2, Vec2& v2, float r2, float restitution) {
    if (!p1.IsValid() || !v1.IsValid() || !p2.IsValid() || !v2.IsValid() || !IsValid(r1) || !IsValid(r2) ||
        !IsValid(restitution)) {
        TUMBLE_ERROR("classic::BallBounce", "non-finite input");
        return false;
    }
    const float radiusSum = r1 + r2;
    if (!(DistanceSquared(p1, p2) < radiusSum * radiusSum)) return false;
    // Work in ball 2's frame: ball 1 moves with the relative velocity, ball 2 stands still. The book backs
    // ball 1 up by d / |v1|, which fails when ball 1 is the one at rest.
    const Vec2 relative = v1 - v2;
    const float speed = relative.Length();
    if (!(speed > 0.0f)) return false;
    if (Dot(relative, p2 - p1) <= 0.0f) return false; // already separating: leave them to part
    const float d = ImpactDistance(p1, relative, p2, radiusSum);
    if (!(d >= 0.0f)) return false;
    const float t = d / speed; // the time since impact, in the velocities' time unit

    // 1. Back both up to the moment of impact.
    p1 -= t * v1;
    p2 -= t * v2;
    // 2. Exchange the components along the line of centres.
    Reflect(v1, v2, p2 - p1, restitution);
    // 3. Forward for the same time with the new velocities.
    p1 += t * v1;
    p2 += t * v2;
    return true;
}

bool BounceOffFixedBall(Vec2& p, Vec2& v, float radius, Vec2 q, float fixedRadius) {
    if (!p.IsValid() || !v.IsValid() || !q.IsValid() || !IsValid(radius) || !IsValid(fixedRadius)) {
        TUMBLE_ERROR("classic::BounceOffFixedBall", "non-finite input");
        return false;
    }
    const float radiusSum = radius + fixedRadius;
    if (!(DistanceSquared(p, q) < radiusSum * radiusSum)) return false;
    const float d = ImpactDistance(p, v, q, radiusSum);
    if (!(d >= 0.0f)) return false;
    Vec2 direction = v;
    direction.Normalize(); // non-zero: ImpactDistance returned -1 otherwise
    const Vec2 impact = p - d * direction;
    v = Reflect(v, q - impact);
    Vec2 out = v;
    out.Normalize();
    p = impact + d * out;
    return true;
}

} // namespace tumble::classic
