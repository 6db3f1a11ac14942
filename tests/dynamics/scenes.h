// Scenes shared by the dynamics tests (and, later, the benchmarks and the testbed: STYLE.md point 7). Each
// function builds its bodies in a world and returns the ones a caller needs to watch.
#pragma once

#include <cstdint>
#include <vector>

#include "tumble/body.h"
#include "tumble/circle_shape.h"
#include "tumble/edge_shape.h"
#include "tumble/fixture.h"
#include "tumble/polygon_shape.h"
#include "tumble/world.h"

namespace tumble::scenes {

/// The book's usual step: 1/60 s, 8 velocity and 3 position iterations.
inline constexpr float timeStep = 1.0f / 60.0f;
inline constexpr int32_t velocityIterations = 8;
inline constexpr int32_t positionIterations = 3;

/// The gap at which two polygons rest: their skins meet and the position solver leaves linearSlop of overlap
/// (Section 6.5.5). Stacks built with it start at rest.
inline constexpr float restGap = 2.0f * polygonRadius - linearSlop;

/// A static ground box whose top face is the line y = 0, from x = -halfWidth to halfWidth.
inline Body* Ground(World* world, float halfWidth = 40.0f, float friction = 0.6f) {
    BodyDef bd;
    bd.position.Set(0.0f, -1.0f);
    Body* ground = world->CreateBody(&bd);
    PolygonShape box;
    box.SetAsBox(halfWidth, 1.0f);
    FixtureDef fd;
    fd.shape = &box;
    fd.friction = friction;
    ground->CreateFixture(&fd);
    return ground;
}

/// A dynamic box of half-extents (hx, hy) at position with the given angle.
inline Body* Box(World* world, const Vec2& position, float hx, float hy, float angle = 0.0f, float density = 1.0f,
                 float friction = 0.6f, float restitution = 0.0f) {
    BodyDef bd;
    bd.type = dynamicBody;
    bd.position = position;
    bd.angle = angle;
    Body* body = world->CreateBody(&bd);
    PolygonShape box;
    box.SetAsBox(hx, hy);
    FixtureDef fd;
    fd.shape = &box;
    fd.density = density;
    fd.friction = friction;
    fd.restitution = restitution;
    body->CreateFixture(&fd);
    return body;
}

/// A dynamic ball.
inline Body* Ball(World* world, const Vec2& position, float radius, float density = 1.0f, float restitution = 0.0f,
                  float friction = 0.6f) {
    BodyDef bd;
    bd.type = dynamicBody;
    bd.position = position;
    Body* body = world->CreateBody(&bd);
    CircleShape circle;
    circle.m_radius = radius;
    FixtureDef fd;
    fd.shape = &circle;
    fd.density = density;
    fd.restitution = restitution;
    fd.friction = friction;
    body->CreateFixture(&fd);
    return body;
}

/// A pyramid of `rows` rows of 1 m boxes on the ground (Box2D's benchmark pyramid); returns the boxes, the top one
/// last.
inline std::vector<Body*> Pyramid(World* world, int32_t rows, float halfSize = 0.5f) {
    std::vector<Body*> boxes;
    const float spacing = 2.0f * halfSize + 0.05f;
    for (int32_t row = 0; row < rows; ++row) {
        const int32_t count = rows - row;
        const float x0 = -0.5f * static_cast<float>(count - 1) * spacing;
        const float y = halfSize + restGap + static_cast<float>(row) * (2.0f * halfSize + restGap);
        for (int32_t i = 0; i < count; ++i)
            boxes.push_back(Box(world, Vec2(x0 + static_cast<float>(i) * spacing, y), halfSize, halfSize));
    }
    return boxes;
}

/// A vertical stack of `count` boxes resting on each other; the top one last.
inline std::vector<Body*> VerticalStack(World* world, int32_t count, float halfSize = 0.5f) {
    std::vector<Body*> boxes;
    for (int32_t i = 0; i < count; ++i) {
        const float y = halfSize + restGap + static_cast<float>(i) * (2.0f * halfSize + restGap);
        boxes.push_back(Box(world, Vec2(0.0f, y), halfSize, halfSize));
    }
    return boxes;
}

/// The book's Appendix C experiment: a book (a 0.2 x 0.05 m-ish box) tilted and dropped on its corner.
inline Body* TiltedBook(World* world, float height = 1.0f, float angle = 0.3f, float restitution = 0.0f) {
    return Box(world, Vec2(0.0f, height), 0.3f, 0.05f, angle, 1.0f, 0.6f, restitution);
}

/// A tiny deterministic random number generator (no global state), uniform in [lo, hi).
struct Lcg {
    uint64_t state;
    explicit Lcg(uint64_t seed) : state(seed * 6364136223846793005ull + 1442695040888963407ull) {}
    float Uniform(float lo, float hi) {
        state = state * 6364136223846793005ull + 1442695040888963407ull;
        const float u = static_cast<float>(state >> 40) / static_cast<float>(1ull << 24);
        return lo + (hi - lo) * u;
    }
};

/// count bodies of random shapes (boxes, polygons, circles) scattered over [-extent, extent]^2 above the ground,
/// some static, some dynamic.
inline std::vector<Body*> RandomScene(World* world, uint64_t seed, int32_t count, float extent = 20.0f) {
    Lcg rng(seed);
    std::vector<Body*> bodies;
    for (int32_t i = 0; i < count; ++i) {
        BodyDef bd;
        bd.type = rng.Uniform(0.0f, 1.0f) < 0.3f ? staticBody : dynamicBody;
        bd.position.Set(rng.Uniform(-extent, extent), rng.Uniform(1.0f, 2.0f * extent));
        bd.angle = rng.Uniform(-pi, pi);
        Body* body = world->CreateBody(&bd);
        FixtureDef fd;
        fd.density = 1.0f;
        const float kind = rng.Uniform(0.0f, 3.0f);
        if (kind < 1.0f) {
            CircleShape circle;
            circle.m_radius = rng.Uniform(0.1f, 1.0f);
            fd.shape = &circle;
            body->CreateFixture(&fd);
        } else if (kind < 2.0f) {
            PolygonShape box;
            box.SetAsBox(rng.Uniform(0.1f, 1.0f), rng.Uniform(0.1f, 1.0f));
            fd.shape = &box;
            body->CreateFixture(&fd);
        } else {
            Vec2 points[6];
            for (Vec2& p : points)
                p.Set(rng.Uniform(-1.0f, 1.0f), rng.Uniform(-1.0f, 1.0f));
            PolygonShape polygon;
            if (!polygon.Set(points, 6)) polygon.SetAsBox(0.5f, 0.5f);
            fd.shape = &polygon;
            body->CreateFixture(&fd);
        }
        bodies.push_back(body);
    }
    return bodies;
}

/// Steps the world n times at the book's settings.
inline void Run(World* world, int32_t steps) {
    for (int32_t i = 0; i < steps; ++i)
        world->Step(timeStep, velocityIterations, positionIterations);
}

} // namespace tumble::scenes
