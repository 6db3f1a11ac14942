// The sample base: its world, the mouse joint and the small builders the sample files share (sample.h).
#include "sample.h"

#include <algorithm>

namespace tumble::testbed {

Sample::Sample(const SampleContext& context) : m_context(context) {
    m_world = std::make_unique<World>(Vec2(0.0f, -10.0f));
    m_world->SetDestructionListener(this);
    BodyDef bd;
    m_groundBody = m_world->CreateBody(&bd);
    m_bounds.lowerBound.Set(-400.0f, -200.0f);
    m_bounds.upperBound.Set(400.0f, 600.0f);
}

Sample::~Sample() {
    // The world goes first, while this listener still exists; it calls no listener as it dies.
    m_world.reset();
}

void Sample::Step(const StepSettings& settings) {
    World& world = *m_world;
    world.SetAllowSleeping(settings.sleep);
    world.SetWarmStarting(settings.warmStarting);
    world.SetContinuousPhysics(settings.continuous);
    world.SetContactTuning(settings.contactHertz, settings.contactDamping, settings.pushSpeed);
    world.SetJointTuning(settings.jointHertz, settings.jointDamping);
    const float hertz = std::clamp(settings.hertz, 1.0f, 1000.0f);
    world.Step(1.0f / hertz, std::clamp(settings.subSteps, 1, World::maxSubStepCount));
    ++m_stepCount;
}

namespace {

// The first dynamic fixture that holds the point (Box2D testbed's QueryCallback).
class PointQuery : public QueryCallback {
  public:
    explicit PointQuery(const Vec2& p) : m_point(p) {}
    bool ReportFixture(Fixture* fixture) override {
        if (fixture->GetBody()->GetType() != dynamicBody || !fixture->TestPoint(m_point)) return true;
        m_fixture = fixture;
        return false;
    }
    Vec2 m_point;
    Fixture* m_fixture = nullptr;
};

} // namespace

void Sample::MouseDown(const Vec2& p) {
    if (m_mouseJoint) MouseUp();
    AABB box;
    const Vec2 d(0.001f, 0.001f);
    box.lowerBound = p - d;
    box.upperBound = p + d;
    PointQuery query(p);
    m_world->QueryAABB(&query, box);
    if (!query.m_fixture) return;
    Body* body = query.m_fixture->GetBody();
    MouseJointDef md;
    md.bodyA = m_groundBody;
    md.bodyB = body;
    md.target = p;
    md.maxForce = 1000.0f * body->GetMass(); // a hundred times its weight: the drag always wins
    md.frequencyHz = 5.0f;
    md.dampingRatio = 0.7f;
    m_mouseJoint = static_cast<MouseJoint*>(m_world->CreateJoint(&md));
    body->SetAwake(true);
}

void Sample::MouseMove(const Vec2& p) {
    if (m_mouseJoint) m_mouseJoint->SetTarget(p);
}

void Sample::MouseUp() {
    if (!m_mouseJoint) return;
    m_world->DestroyJoint(m_mouseJoint);
    m_mouseJoint = nullptr;
}

void Sample::SayGoodbye(Joint* joint) {
    if (joint == m_mouseJoint) m_mouseJoint = nullptr;
}

Body* Sample::CreateStaticEdge(const Vec2& a, const Vec2& b, float friction) {
    BodyDef bd;
    Body* body = m_world->CreateBody(&bd);
    EdgeShape edge;
    edge.Set(a, b);
    FixtureDef fd;
    fd.shape = &edge;
    fd.friction = friction;
    body->CreateFixture(&fd);
    return body;
}

Body* Sample::CreateBox(const Vec2& position, float hx, float hy, float density, float friction, float angle) {
    BodyDef bd;
    bd.type = dynamicBody;
    bd.position = position;
    bd.angle = angle;
    Body* body = m_world->CreateBody(&bd);
    PolygonShape box;
    box.SetAsBox(hx, hy);
    FixtureDef fd;
    fd.shape = &box;
    fd.density = density;
    fd.friction = friction;
    body->CreateFixture(&fd);
    return body;
}

Body* Sample::CreateCircle(const Vec2& position, float radius, float density, float friction, float restitution) {
    BodyDef bd;
    bd.type = dynamicBody;
    bd.position = position;
    Body* body = m_world->CreateBody(&bd);
    CircleShape circle;
    circle.m_radius = radius;
    FixtureDef fd;
    fd.shape = &circle;
    fd.density = density;
    fd.friction = friction;
    fd.restitution = restitution;
    body->CreateFixture(&fd);
    return body;
}

} // namespace tumble::testbed
