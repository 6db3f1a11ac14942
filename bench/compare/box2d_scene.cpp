#include "box2d_scene.h"

#include <algorithm>
#include <cmath>

#include <box2d/box2d.h>

namespace tumble::bench {
namespace {

b2Vec2 ToB2(const Point& p) {
    return b2Vec2(p.x, p.y);
}

void AddFixture(b2Body* body, const ShapeDesc& s) {
    b2FixtureDef fd;
    fd.density = s.density;
    fd.friction = s.friction;
    fd.restitution = s.restitution;
    fd.filter.categoryBits = s.category;
    fd.filter.maskBits = s.mask;
    fd.filter.groupIndex = s.group;
    b2PolygonShape polygon;
    b2CircleShape circle;
    b2EdgeShape edge;
    b2ChainShape chain;
    std::vector<b2Vec2> points;
    for (const Point& p : s.points)
        points.push_back(ToB2(p));
    switch (s.kind) {
        case ShapeKind::box: // no rounded polygons: the box grows by the rounding (scene.h)
            polygon.SetAsBox(s.hx + s.rounding, s.hy + s.rounding, ToB2(s.center), s.angle);
            fd.shape = &polygon;
            break;
        case ShapeKind::capsule: { // no capsules: the capsule's bounding box (scene.h)
            const b2Vec2 a = points[0], b = points[1];
            polygon.SetAsBox(0.5f * b2Distance(a, b) + s.radius, s.radius, 0.5f * (a + b),
                             std::atan2(b.y - a.y, b.x - a.x));
            fd.shape = &polygon;
            break;
        }
        case ShapeKind::polygon:
            polygon.Set(points.data(), static_cast<int32>(points.size()));
            fd.shape = &polygon;
            break;
        case ShapeKind::circle:
            circle.m_radius = s.radius;
            circle.m_p = ToB2(s.center);
            fd.shape = &circle;
            break;
        case ShapeKind::segment:
            edge.SetTwoSided(points[0], points[1]);
            fd.shape = &edge;
            break;
        case ShapeKind::loop:
            chain.CreateLoop(points.data(), static_cast<int32>(points.size()));
            fd.shape = &chain;
            break;
    }
    body->CreateFixture(&fd);
}

} // namespace

Box2DRunner::Box2DRunner(const Scene& scene, const StepSettings& settings)
    : SceneRunner(scene, settings), m_world(std::make_unique<b2World>(ToB2(scene.gravity))),
      m_bodies(scene.bodies.size(), nullptr) {
    m_world->SetAllowSleeping(settings.allowSleep);
}

Box2DRunner::~Box2DRunner() = default;

void Box2DRunner::CreateBody(int32_t index) {
    const BodyDesc& b = m_scene.bodies[static_cast<std::size_t>(index)];
    b2BodyDef bd;
    bd.type = (b.kind == BodyKind::dynamic) ? b2_dynamicBody : b2_staticBody;
    bd.position = ToB2(b.position);
    bd.angle = b.angle;
    bd.linearVelocity = ToB2(b.velocity);
    bd.angularVelocity = b.angularVelocity;
    bd.awake = b.awake;
    bd.allowSleep = b.allowSleep;
    b2Body* body = m_world->CreateBody(&bd);
    for (int32_t i = 0; i < b.shapeCount; ++i)
        AddFixture(body, m_scene.shapes[static_cast<std::size_t>(b.firstShape + i)]);
    m_bodies[static_cast<std::size_t>(index)] = body;
}

void Box2DRunner::CreateJoint(int32_t index) {
    const JointDesc& j = m_scene.joints[static_cast<std::size_t>(index)];
    b2RevoluteJointDef jd;
    jd.Initialize(m_bodies[static_cast<std::size_t>(j.bodyA)], m_bodies[static_cast<std::size_t>(j.bodyB)],
                  ToB2(j.anchor));
    jd.enableMotor = j.enableMotor;
    jd.motorSpeed = j.motorSpeed;
    jd.maxMotorTorque = j.maxMotorTorque;
    m_world->CreateJoint(&jd);
}

void Box2DRunner::StepWorld() {
    m_world->Step(m_settings.timeStep, m_settings.velocityIterations, m_settings.positionIterations);
}

Point Box2DRunner::Position(int32_t index) const {
    const b2Vec2 p = m_bodies[static_cast<std::size_t>(index)]->GetPosition();
    return {p.x, p.y};
}

float Box2DRunner::Angle(int32_t index) const {
    return m_bodies[static_cast<std::size_t>(index)]->GetAngle();
}

bool Box2DRunner::IsAwake(int32_t index) const {
    return m_bodies[static_cast<std::size_t>(index)]->IsAwake();
}

float Box2DRunner::LargestPenetration() const {
    float largest = 0.0f;
    for (b2Contact* c = m_world->GetContactList(); c != nullptr; c = c->GetNext()) {
        if (!c->IsTouching()) continue;
        b2WorldManifold wm;
        c->GetWorldManifold(&wm);
        for (int32 i = 0; i < c->GetManifold()->pointCount; ++i)
            largest = std::max(largest, -wm.separations[i]);
    }
    return largest;
}

float Box2DRunner::LargestJointSeparation() const {
    float largest = 0.0f;
    for (b2Joint* j = m_world->GetJointList(); j != nullptr; j = j->GetNext())
        largest = std::max(largest, b2Distance(j->GetAnchorA(), j->GetAnchorB()));
    return largest;
}

} // namespace tumble::bench
