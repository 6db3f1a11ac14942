// The one translation unit that sees Box2D v3's headers (box2d_v3_scene.h says why).
#include "box2d_v3_scene.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <box2d/box2d.h>

#include "task_system.h"

#ifndef TUMBLE_BOX2D_V3_SIMD
#define TUMBLE_BOX2D_V3_SIMD "SSE2"
#endif

namespace tumble::bench {
namespace {

b2Vec2 ToV3(const Point& p) {
    return b2Vec2{p.x, p.y};
}

std::vector<b2Vec2> ToV3(const std::vector<Point>& points) {
    std::vector<b2Vec2> out;
    out.reserve(points.size());
    for (const Point& p : points)
        out.push_back(ToV3(p));
    return out;
}

// b2WorldDef's task callbacks on a TaskSystem.
void* EnqueueTask(b2TaskCallback* task, void* taskContext, void* userContext) {
    return static_cast<TaskSystem*>(userContext)->Enqueue(task, taskContext);
}

void FinishTask(void* userTask, void* userContext) {
    static_cast<TaskSystem*>(userContext)->Finish(userTask);
}

b2ShapeDef ShapeDefOf(const ShapeDesc& s, bool dynamic) {
    b2ShapeDef def = b2DefaultShapeDef();
    def.density = dynamic ? s.density : 0.0f;
    def.material.friction = s.friction;
    def.material.restitution = s.restitution;
    def.filter.categoryBits = s.category;
    def.filter.maskBits = s.mask;
    def.filter.groupIndex = s.group;
    return def;
}

void AddShape(b2BodyId body, const ShapeDesc& s, bool dynamic) {
    const b2ShapeDef def = ShapeDefOf(s, dynamic);
    switch (s.kind) {
        case ShapeKind::box: {
            const b2Polygon box = b2MakeOffsetRoundedBox(s.hx, s.hy, ToV3(s.center), b2MakeRot(s.angle), s.rounding);
            b2CreatePolygonShape(body, &def, &box);
            break;
        }
        case ShapeKind::polygon: {
            const std::vector<b2Vec2> points = ToV3(s.points);
            const b2Hull hull = b2ComputeHull(points.data(), static_cast<int>(points.size()));
            const b2Polygon polygon = b2MakePolygon(&hull, s.rounding);
            b2CreatePolygonShape(body, &def, &polygon);
            break;
        }
        case ShapeKind::circle: {
            const b2Circle circle{ToV3(s.center), s.radius};
            b2CreateCircleShape(body, &def, &circle);
            break;
        }
        case ShapeKind::capsule: {
            const b2Capsule capsule{ToV3(s.points[0]), ToV3(s.points[1]), s.radius};
            b2CreateCapsuleShape(body, &def, &capsule);
            break;
        }
        case ShapeKind::segment: {
            const b2Segment segment{ToV3(s.points[0]), ToV3(s.points[1])};
            b2CreateSegmentShape(body, &def, &segment);
            break;
        }
        case ShapeKind::loop: {
            const std::vector<b2Vec2> points = ToV3(s.points);
            b2SurfaceMaterial material = def.material;
            b2ChainDef chain = b2DefaultChainDef();
            chain.points = points.data();
            chain.count = static_cast<int>(points.size());
            chain.isLoop = true;
            chain.materials = &material;
            chain.materialCount = 1;
            chain.filter = def.filter;
            b2CreateChain(body, &chain);
            break;
        }
    }
}

} // namespace

struct Box2DV3Runner::World {
    b2WorldId id = b2_nullWorldId;
    std::vector<b2BodyId> bodies;
    std::vector<b2JointId> joints;
    mutable std::vector<b2ContactData> contacts; // scratch for LargestPenetration
};

Box2DV3Runner::Box2DV3Runner(const Scene& scene, const StepSettings& settings)
    : SceneRunner(scene, settings), m_world(std::make_unique<World>()), m_workers(std::max(1, settings.workers)) {
    b2WorldDef def = b2DefaultWorldDef();
    def.gravity = ToV3(scene.gravity);
    def.enableSleep = settings.allowSleep;
    def.workerCount = m_workers;
    if (m_workers > 1) {
        // Our task system, not v3's built-in scheduler (which it would start for workerCount > 1 without these).
        m_tasks = std::make_unique<TaskSystem>(m_workers);
        def.enqueueTask = EnqueueTask;
        def.finishTask = FinishTask;
        def.userTaskContext = m_tasks.get();
    }
    m_world->id = b2CreateWorld(&def);
    m_world->bodies.assign(scene.bodies.size(), b2_nullBodyId);
}

Box2DV3Runner::~Box2DV3Runner() {
    b2DestroyWorld(m_world->id); // before the task system goes
}

std::string Box2DV3Runner::Version() {
    const b2Version v = b2GetVersion();
    return std::to_string(v.major) + "." + std::to_string(v.minor) + "." + std::to_string(v.revision);
}

std::string Box2DV3Runner::SimdWidth() {
    return TUMBLE_BOX2D_V3_SIMD;
}

std::string Box2DV3Runner::Engine() const {
    return "Box2D v" + Version() + " " + SimdWidth() + " " + std::to_string(m_workers) +
           (m_workers == 1 ? " worker" : " workers");
}

void Box2DV3Runner::CreateBody(int32_t index) {
    const BodyDesc& b = m_scene.bodies[static_cast<std::size_t>(index)];
    const bool dynamic = (b.kind == BodyKind::dynamic);
    b2BodyDef def = b2DefaultBodyDef();
    def.type = dynamic ? b2_dynamicBody : b2_staticBody;
    def.position = ToV3(b.position);
    def.rotation = b2MakeRot(b.angle);
    def.linearVelocity = ToV3(b.velocity);
    def.angularVelocity = b.angularVelocity;
    def.isAwake = b.awake;
    def.enableSleep = b.allowSleep;
    const b2BodyId body = b2CreateBody(m_world->id, &def);
    for (int32_t i = 0; i < b.shapeCount; ++i)
        AddShape(body, m_scene.shapes[static_cast<std::size_t>(b.firstShape + i)], dynamic);
    m_world->bodies[static_cast<std::size_t>(index)] = body;
}

void Box2DV3Runner::CreateJoint(int32_t index) {
    const JointDesc& j = m_scene.joints[static_cast<std::size_t>(index)];
    const b2BodyId a = m_world->bodies[static_cast<std::size_t>(j.bodyA)];
    const b2BodyId b = m_world->bodies[static_cast<std::size_t>(j.bodyB)];
    b2RevoluteJointDef def = b2DefaultRevoluteJointDef();
    def.base.bodyIdA = a;
    def.base.bodyIdB = b;
    // The world anchor in each body; the frames' rotations stay identity (the bodies start unrotated, as in
    // every scene), so the reference angle is zero, as Box2D 2.4's Initialize gives.
    def.base.localFrameA.p = b2Body_GetLocalPoint(a, ToV3(j.anchor));
    def.base.localFrameB.p = b2Body_GetLocalPoint(b, ToV3(j.anchor));
    def.enableMotor = j.enableMotor;
    def.motorSpeed = j.motorSpeed;
    def.maxMotorTorque = j.maxMotorTorque;
    m_world->joints.push_back(b2CreateRevoluteJoint(m_world->id, &def));
}

void Box2DV3Runner::StepWorld() {
    b2World_Step(m_world->id, m_settings.timeStep, subSteps);
}

Point Box2DV3Runner::Position(int32_t index) const {
    const b2Pos p = b2Body_GetPosition(m_world->bodies[static_cast<std::size_t>(index)]);
    return {static_cast<float>(p.x), static_cast<float>(p.y)};
}

float Box2DV3Runner::Angle(int32_t index) const {
    return b2Rot_GetAngle(b2Body_GetRotation(m_world->bodies[static_cast<std::size_t>(index)]));
}

bool Box2DV3Runner::IsAwake(int32_t index) const {
    return b2Body_IsAwake(m_world->bodies[static_cast<std::size_t>(index)]);
}

float Box2DV3Runner::LargestPenetration() const {
    // Every touching contact, reached from its dynamic bodies (static ones would add nothing new); the same
    // measure as the other engines: the deepest manifold point, from the manifold of the step's collide phase.
    float largest = 0.0f;
    for (std::size_t i = 0; i < m_world->bodies.size(); ++i) {
        const b2BodyId body = m_world->bodies[i];
        if (B2_IS_NULL(body) || m_scene.bodies[i].kind != BodyKind::dynamic) continue;
        const int capacity = b2Body_GetContactCapacity(body);
        if (capacity == 0) continue;
        m_world->contacts.resize(static_cast<std::size_t>(capacity));
        const int count = b2Body_GetContactData(body, m_world->contacts.data(), capacity);
        for (int c = 0; c < count; ++c) {
            const b2Manifold& m = m_world->contacts[static_cast<std::size_t>(c)].manifold;
            for (int p = 0; p < m.pointCount; ++p)
                largest = std::max(largest, -m.points[p].separation);
        }
    }
    return largest;
}

float Box2DV3Runner::LargestJointSeparation() const {
    float largest = 0.0f;
    for (const b2JointId joint : m_world->joints) {
        const b2Pos a = b2Body_GetWorldPoint(b2Joint_GetBodyA(joint), b2Joint_GetLocalFrameA(joint).p);
        const b2Pos b = b2Body_GetWorldPoint(b2Joint_GetBodyB(joint), b2Joint_GetLocalFrameB(joint).p);
        largest = std::max(largest, static_cast<float>(std::hypot(b.x - a.x, b.y - a.y)));
    }
    return largest;
}

} // namespace tumble::bench
