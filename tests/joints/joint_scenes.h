// Scenes for the joint tests, written to be shared later by the benchmarks and the testbed (STYLE.md point 7):
// each function builds its bodies and joints in a world and returns what a caller needs to watch. The chain and
// the joint grid are the joint-heavy benchmark scenes (bench.md's joint_grid); the cannon is the Cannon Game's
// (games.md section 4) in Physics World units (pixels / 10).
#pragma once

#include <cstdint>
#include <vector>

#include "tumble/body.h"
#include "tumble/circle_shape.h"
#include "tumble/edge_shape.h"
#include "tumble/fixture.h"
#include "tumble/polygon_shape.h"
#include "tumble/revolute_joint.h"
#include "tumble/wheel_joint.h"
#include "tumble/world.h"

namespace tumble::joint_scenes {

/// The book's usual step: 1/60 s, 8 velocity and 3 position iterations (the soft step's 4 substeps).
inline constexpr float timeStep = 1.0f / 60.0f;
inline constexpr int32_t velocityIterations = 8;
inline constexpr int32_t positionIterations = 3;

inline void StepWorld(World* world, int32_t steps) {
    for (int32_t i = 0; i < steps; ++i)
        world->Step(timeStep, velocityIterations, positionIterations);
}

/// A static body with no fixtures at position (an anchor for joints).
inline Body* Anchor(World* world, const Vec2& position = Vec2(0.0f, 0.0f)) {
    BodyDef bd;
    bd.position = position;
    return world->CreateBody(&bd);
}

/// A static ground box whose top face is the line y = 0.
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

/// A dynamic box of half-extents (hx, hy).
inline Body* Box(World* world, const Vec2& position, float hx, float hy, float density = 1.0f, float angle = 0.0f,
                 int16_t group = 0) {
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
    fd.filter.groupIndex = group;
    body->CreateFixture(&fd);
    return body;
}

/// A dynamic ball.
inline Body* Ball(World* world, const Vec2& position, float radius, float density = 1.0f, int16_t group = 0,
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
    fd.friction = friction;
    fd.filter.groupIndex = group;
    body->CreateFixture(&fd);
    return body;
}

/// The largest distance between a joint's two anchors over the world's joints (m): 0 for a perfect solve.
inline float LargestJointSeparation(const World& world) {
    float largest = 0.0f;
    for (const Joint* j = world.GetJointList(); j != nullptr; j = j->GetNext())
        largest = Max(largest, Distance(j->GetAnchorA(), j->GetAnchorB()));
    return largest;
}

/// A chain of `links` boxes (length 2 * halfLength, thickness 0.25 m) hanging by revolute joints from a static
/// anchor at `top`, laid out horizontally so that it swings down: returns the links, the free end last.
inline std::vector<Body*> Chain(World* world, int32_t links, const Vec2& top = Vec2(0.0f, 30.0f),
                                float halfLength = 0.25f) {
    std::vector<Body*> bodies;
    Body* previous = Anchor(world, top);
    for (int32_t i = 0; i < links; ++i) {
        const Vec2 centre = top + Vec2((2.0f * static_cast<float>(i) + 1.0f) * halfLength, 0.0f);
        Body* link = Box(world, centre, halfLength, 0.125f, 20.0f, 0.0f, -1); // links never collide
        RevoluteJointDef jd;
        jd.Initialize(previous, link, centre - Vec2(halfLength, 0.0f));
        world->CreateJoint(&jd);
        bodies.push_back(link);
        previous = link;
    }
    return bodies;
}

/// Box2D v3's joint grid: n x n balls (radius 0.4, 1 m apart), each joined by revolute joints to its right and
/// lower neighbours; seven balls in the middle of the top row are static, so the net hangs from them and its
/// sides fall and swing in. Returns the bodies in row order, the top row first.
inline std::vector<Body*> JointGrid(World* world, int32_t n, const Vec2& topLeft = Vec2(0.0f, 40.0f)) {
    std::vector<Body*> bodies(static_cast<std::size_t>(n * n), nullptr);
    for (int32_t row = 0; row < n; ++row) {
        for (int32_t col = 0; col < n; ++col) {
            BodyDef bd;
            const bool pinned = row == 0 && col >= n / 2 - 3 && col <= n / 2 + 3;
            bd.type = pinned ? staticBody : dynamicBody;
            bd.position = topLeft + Vec2(static_cast<float>(col), -static_cast<float>(row));
            Body* body = world->CreateBody(&bd);
            CircleShape circle;
            circle.m_radius = 0.4f;
            FixtureDef fd;
            fd.shape = &circle;
            fd.density = 1.0f;
            fd.filter.groupIndex = -1;
            body->CreateFixture(&fd);
            bodies[static_cast<std::size_t>(row * n + col)] = body;
            if (col > 0) {
                RevoluteJointDef jd;
                Body* left = bodies[static_cast<std::size_t>(row * n + col - 1)];
                jd.Initialize(left, body, left->GetPosition());
                world->CreateJoint(&jd);
            }
            if (row > 0) {
                RevoluteJointDef jd;
                Body* up = bodies[static_cast<std::size_t>((row - 1) * n + col)];
                jd.Initialize(up, body, up->GetPosition());
                world->CreateJoint(&jd);
            }
        }
    }
    return bodies;
}

/// The Cannon Game's cannon (games.md section 4), its parts and joints.
struct Cannon {
    Body* mount = nullptr;
    Body* barrel = nullptr;
    Body* wheels[2] = {nullptr, nullptr};
    WheelJoint* wheelJoints[2] = {nullptr, nullptr};
    RevoluteJoint* barrelJoint = nullptr;

    /// Both wheel motors at speed (rad/s): +2 drives left, -2 right (the game's arrow keys).
    void Drive(float speed) {
        for (WheelJoint* j : wheelJoints) {
            j->EnableMotor(true);
            j->SetMotorSpeed(speed);
        }
    }
};

/// Physics World from Render World (pixels): RW2PW(x) = x / 10.
inline float RW2PW(float x) {
    return x / 10.0f;
}

/// The Cannon Game's ground, walls and ledge: edges at y = 0 and, from x = 0 to w/2, at the ledge height 62 px
/// (w = 1024 px). Returns the static body.
inline Body* CannonWorld(World* world) {
    BodyDef bd;
    Body* ground = world->CreateBody(&bd);
    const float w = RW2PW(1024.0f), h = RW2PW(768.0f);
    EdgeShape edge;
    edge.Set(Vec2(0.0f, 0.0f), Vec2(w, 0.0f));
    ground->CreateFixture(&edge, 0.0f);
    edge.Set(Vec2(0.0f, 0.0f), Vec2(0.0f, 2.0f * h));
    ground->CreateFixture(&edge, 0.0f);
    edge.Set(Vec2(w, 0.0f), Vec2(w, 2.0f * h));
    ground->CreateFixture(&edge, 0.0f);
    edge.Set(Vec2(0.0f, RW2PW(62.0f)), Vec2(w / 2.0f, RW2PW(62.0f)));
    ground->CreateFixture(&edge, 0.0f);
    return ground;
}

/// Assembles the cannon at x = 300 px on the ledge (y0 = 62 px) exactly as games.md section 4 lists it.
inline Cannon MakeCannon(World* world, float x = 300.0f, float y0 = 62.0f) {
    constexpr int16_t group = -42;
    Cannon c;
    {
        BodyDef bd;
        bd.type = dynamicBody;
        bd.position.Set(RW2PW(x), RW2PW(y0 + 84.0f));
        c.mount = world->CreateBody(&bd);
        PolygonShape triangle;
        const Vec2 v[3] = {Vec2(RW2PW(-64.0f), RW2PW(-64.0f)), Vec2(RW2PW(64.0f), RW2PW(-64.0f)), Vec2(0.0f, 0.0f)};
        triangle.Set(v, 3);
        FixtureDef fd;
        fd.shape = &triangle;
        fd.density = 1.0f;
        fd.restitution = 0.4f;
        fd.filter.groupIndex = group;
        c.mount->CreateFixture(&fd);
    }
    {
        BodyDef bd;
        bd.type = dynamicBody;
        bd.position.Set(RW2PW(x), RW2PW(y0 + 72.0f));
        c.barrel = world->CreateBody(&bd);
        PolygonShape box;
        box.SetAsBox(RW2PW(67.0f), RW2PW(22.0f));
        FixtureDef fd;
        fd.shape = &box;
        fd.density = 1.0f;
        fd.restitution = 0.2f;
        fd.filter.groupIndex = group;
        c.barrel->CreateFixture(&fd);
    }
    for (int i = 0; i < 2; ++i) {
        BodyDef bd;
        bd.type = dynamicBody;
        bd.position.Set(RW2PW(x + (i == 0 ? -30.0f : 30.0f)), RW2PW(y0 + 16.0f));
        c.wheels[i] = world->CreateBody(&bd);
        CircleShape circle;
        circle.m_radius = RW2PW(16.0f);
        FixtureDef fd;
        fd.shape = &circle;
        fd.density = 0.8f;
        fd.restitution = 0.6f;
        fd.filter.groupIndex = group;
        c.wheels[i]->CreateFixture(&fd);

        WheelJointDef wd;
        wd.Initialize(c.mount, c.wheels[i], c.wheels[i]->GetPosition(), Vec2(0.0f, 0.9f));
        wd.frequencyHz = 2.0f;
        wd.dampingRatio = 0.9f;
        wd.enableMotor = true;
        wd.motorSpeed = 0.0f;
        wd.maxMotorTorque = 1000.0f;
        c.wheelJoints[i] = static_cast<WheelJoint*>(world->CreateJoint(&wd));
    }
    RevoluteJointDef rd;
    rd.Initialize(c.barrel, c.mount, c.barrel->GetPosition());
    rd.enableMotor = true;
    rd.motorSpeed = 0.0f;
    rd.maxMotorTorque = 1000.0f;
    rd.enableLimit = true;
    rd.lowerAngle = -pi / 4.0f;
    rd.upperAngle = 0.0f;
    c.barrelJoint = static_cast<RevoluteJoint*>(world->CreateJoint(&rd));
    return c;
}

} // namespace tumble::joint_scenes
