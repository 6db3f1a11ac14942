// Scenes for the Box2D 2.4-style programs (tests/compat): written the way a 2.4 program writes them, ported by the
// rule of docs/porting.md (the b2 prefix dropped, `using namespace tumble::unprefixed` for Box2D's bare names).
#pragma once

#include "tumble/tumble.h"

namespace tumble::compat {

/// The step of Box2D 2.4's testbed: 60 Hz, 8 velocity and 3 position iterations.
inline constexpr float timeStep = 1.0f / 60.0f;
inline constexpr int32 velocityIterations = 8;
inline constexpr int32 positionIterations = 3;

inline void StepFor(World* world, int32 steps) {
    for (int32 i = 0; i < steps; ++i)
        world->Step(timeStep, velocityIterations, positionIterations);
}

/// The testbed's ground: a static body with a long two-sided edge along y = 0.
inline Body* EdgeGround(World* world, float halfWidth = 40.0f) {
    BodyDef bd;
    Body* ground = world->CreateBody(&bd);
    EdgeShape shape;
    shape.SetTwoSided(Vec2(-halfWidth, 0.0f), Vec2(halfWidth, 0.0f));
    FixtureDef fd;
    fd.shape = &shape;
    fd.friction = 0.6f;
    ground->CreateFixture(&fd);
    return ground;
}

inline Body* DynamicBox(World* world, const Vec2& position, float hx, float hy, float density = 1.0f) {
    BodyDef bd;
    bd.type = dynamicBody;
    bd.position = position;
    Body* body = world->CreateBody(&bd);
    PolygonShape box;
    box.SetAsBox(hx, hy);
    body->CreateFixture(&box, density);
    return body;
}

inline Body* DynamicBall(World* world, const Vec2& position, float radius, float density = 1.0f) {
    BodyDef bd;
    bd.type = dynamicBody;
    bd.position = position;
    Body* body = world->CreateBody(&bd);
    CircleShape circle;
    circle.m_radius = radius;
    body->CreateFixture(&circle, density);
    return body;
}

/// A plank (2 m x 0.2 m) hinged at its left end to the ground at the origin, its motor driving it up into the
/// upper limit (pi / 4): Box2D 2.4.1 rests it 0.000173 rad past the limit (measured on Debian's libbox2d 2.4.1).
struct MotorPlank {
    Body* plank;
    RevoluteJoint* joint;
};
inline MotorPlank MakeMotorPlank(World* world) {
    BodyDef gd;
    Body* ground = world->CreateBody(&gd);
    Body* plank = DynamicBox(world, Vec2(1.0f, 0.0f), 1.0f, 0.1f);
    RevoluteJointDef jd;
    jd.Initialize(ground, plank, Vec2(0.0f, 0.0f));
    jd.enableLimit = true;
    jd.lowerAngle = -0.25f * pi;
    jd.upperAngle = 0.25f * pi;
    jd.enableMotor = true;
    jd.motorSpeed = 2.0f;
    jd.maxMotorTorque = 50.0f;
    return {plank, static_cast<RevoluteJoint*>(world->CreateJoint(&jd))};
}

/// A motor-driven wheel geared (ratio 2) to a vertical slider whose prismatic joint has limits [-0.5, 0.5] m: the
/// motor drives the slider into its lower limit, which must stop both (Box2D 2.4.1 rests it on the limit).
struct GearedSlider {
    Body* slider;
    PrismaticJoint* prismatic;
    RevoluteJoint* revolute;
};
inline GearedSlider MakeGearedSlider(World* world) {
    BodyDef gd;
    Body* ground = world->CreateBody(&gd);
    Body* wheel = DynamicBall(world, Vec2(0.0f, 2.0f), 0.5f);
    RevoluteJointDef rd;
    rd.Initialize(ground, wheel, Vec2(0.0f, 2.0f));
    rd.enableMotor = true;
    rd.motorSpeed = 2.0f;
    rd.maxMotorTorque = 100.0f;
    auto* revolute = static_cast<RevoluteJoint*>(world->CreateJoint(&rd));
    Body* slider = DynamicBox(world, Vec2(2.0f, 2.0f), 0.25f, 0.25f);
    PrismaticJointDef pd;
    pd.Initialize(ground, slider, Vec2(2.0f, 2.0f), Vec2(0.0f, 1.0f));
    pd.enableLimit = true;
    pd.lowerTranslation = -0.5f;
    pd.upperTranslation = 0.5f;
    auto* prismatic = static_cast<PrismaticJoint*>(world->CreateJoint(&pd));
    GearJointDef gj;
    gj.bodyA = wheel;
    gj.bodyB = slider;
    gj.joint1 = revolute;
    gj.joint2 = prismatic;
    gj.ratio = 2.0f;
    world->CreateJoint(&gj);
    return {slider, prismatic, revolute};
}

} // namespace tumble::compat
