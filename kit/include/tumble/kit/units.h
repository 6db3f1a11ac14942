// Render World and Physics World units (the book's Section 5.2): the Render World is pixels, the Physics
// World is metres, and one metre is ten pixels, so that game objects are 0.1-12.8 m, the range a
// Box2D-class engine is tuned for.
#pragma once

#include <tumble/math.h>

namespace tumble::kit {

/// Pixels per metre between the Render World and the Physics World.
inline constexpr float pixelsPerMetre = 10.0f;

/// Render World length (px) to Physics World length (m).
constexpr float RW2PW(float x) {
    return x / pixelsPerMetre;
}
/// Render World point (px) to Physics World point (m).
constexpr Vec2 RW2PW(const Vec2& v) {
    return {v.x / pixelsPerMetre, v.y / pixelsPerMetre};
}
/// Physics World length (m) to Render World length (px).
constexpr float PW2RW(float x) {
    return x * pixelsPerMetre;
}
/// Physics World point (m) to Render World point (px).
constexpr Vec2 PW2RW(const Vec2& v) {
    return {v.x * pixelsPerMetre, v.y * pixelsPerMetre};
}

/// Length of one fixed tick, seconds: the simulation always advances by this (games.md conventions).
inline constexpr float tickSeconds = 1.0f / 60.0f;
/// Ticks per second.
inline constexpr int ticksPerSecond = 60;

} // namespace tumble::kit
