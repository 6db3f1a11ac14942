// Section 2.3: Euler integration in both orders, Verlet integration and the Verlet bounce.
#include "tumble/classic/integration.h"

#include <cmath>

#include "tumble/error.h"

namespace tumble::classic {

float EulerStep(float& s, float& v, float a, float dt, EulerOrder order) {
    float moved = 0.0f;
    if (order == EulerOrder::PositionFirst) {
        moved = v * dt; // the velocity at the start of the step: too slow all step long
        s += moved;
        v += a * dt;
    } else {
        v += a * dt; // the velocity at the end of the step: too fast all step long
        moved = v * dt;
        s += moved;
    }
    return moved;
}

Vec2 EulerStep(Vec2& s, Vec2& v, Vec2 a, float dt, EulerOrder order) {
    return {EulerStep(s.x, v.x, a.x, dt, order), EulerStep(s.y, v.y, a.y, dt, order)};
}

float Verlet(float s, float sOld, float a, float dt, float friction) {
    // s - sOld is the last step's displacement; (1 - f) of it is carried into this step.
    return (2.0f - friction) * s - (1.0f - friction) * sOld + 0.5f * a * dt * dt;
}

Vec2 Verlet(Vec2 s, Vec2 sOld, Vec2 a, float dt, float friction) {
    return {Verlet(s.x, sOld.x, a.x, dt, friction), Verlet(s.y, sOld.y, a.y, dt, friction)};
}

void VerletStep(Vec2& s, Vec2& sOld, Vec2 a, float dt, float friction) {
    const Vec2 next = Verlet(s, sOld, a, dt, friction);
    sOld = s;
    s = next;
}

void VerletFrame(Vec2& s, Vec2& sOld, Vec2 a, float frameTime, int iterations, float friction) {
    if (iterations < 1) {
        TUMBLE_ERROR("classic::VerletFrame", "iterations = %d < 1; using 1", iterations);
        iterations = 1;
    }
    const float dt = frameTime / static_cast<float>(iterations);
    for (int i = 0; i < iterations; ++i)
        VerletStep(s, sOld, a, dt, friction);
}

VerletHit VerletBounce(Vec2& position, Vec2& oldPosition, Wall wall, float wallCoordinate, float radius,
                       float restitution) {
    if (!position.IsValid() || !oldPosition.IsValid() || !IsValid(wallCoordinate) || !IsValid(radius) ||
        !IsValid(restitution)) {
        TUMBLE_ERROR("classic::VerletBounce", "non-finite input");
        return {};
    }
    // The wall's normal axis (0 = x, 1 = y) and the limit the centre may reach.
    const int axis = (wall == Wall::Left || wall == Wall::Right) ? 0 : 1;
    const bool low = (wall == Wall::Left || wall == Wall::Floor); // the wall bounds the coordinate from below
    const float limit = low ? wallCoordinate + radius : wallCoordinate - radius;
    const float c = position(axis);
    if (low ? !(c < limit) : !(c > limit)) return {};

    // The speed into the wall is the motion of the step that crossed it. Then clamp first and read the motion
    // from the clamped centre: a particle resting on the wall keeps zero velocity instead of jittering.
    const float speed = std::fabs(c - oldPosition(axis));
    position(axis) = limit;
    Vec2 delta = position - oldPosition;
    delta(1 - axis) = -delta(1 - axis);           // flip the component along the wall...
    oldPosition = position + restitution * delta; // ...so pos - old has its normal component reversed
    return {true, speed};
}

} // namespace tumble::classic
