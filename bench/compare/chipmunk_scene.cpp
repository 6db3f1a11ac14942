#include "chipmunk_scene.h"

#include <algorithm>
#include <cmath>

#include <chipmunk/chipmunk.h>

namespace tumble::bench {
namespace {

cpVect ToCp(const Point& p) {
    return cpv(p.x, p.y);
}

} // namespace

ChipmunkRunner::ChipmunkRunner(const Scene& scene, const StepSettings& settings)
    : SceneRunner(scene, settings), m_space(cpSpaceNew()), m_bodies(scene.bodies.size(), nullptr) {
    cpSpaceSetGravity(m_space, ToCp(scene.gravity));
    cpSpaceSetIterations(m_space, iterations);
    cpSpaceSetCollisionSlop(m_space, 0.005);
    cpSpaceSetSleepTimeThreshold(m_space, settings.allowSleep ? 0.5 : INFINITY);
}

ChipmunkRunner::~ChipmunkRunner() {
    // The space does not own its children: free it, then them.
    cpSpaceFree(m_space);
    for (cpConstraint* c : m_constraints)
        cpConstraintFree(c);
    for (cpShape* s : m_shapes)
        cpShapeFree(s);
    for (cpBody* b : m_bodies)
        if (b != nullptr) cpBodyFree(b);
}

std::string ChipmunkRunner::Engine() const {
    return std::string("Chipmunk ") + cpVersionString;
}

void ChipmunkRunner::CreateBody(int32_t index) {
    const BodyDesc& b = m_scene.bodies[static_cast<std::size_t>(index)];
    const bool isStatic = (b.kind == BodyKind::fixed);
    cpBody* body = isStatic ? cpBodyNewStatic() : cpBodyNew(0.0, 0.0); // mass and inertia from the shapes
    cpBodySetPosition(body, ToCp(b.position));
    cpBodySetAngle(body, b.angle);
    if (!isStatic) {
        cpBodySetVelocity(body, ToCp(b.velocity));
        cpBodySetAngularVelocity(body, b.angularVelocity);
    }
    cpSpaceAddBody(m_space, body);
    for (int32_t i = 0; i < b.shapeCount; ++i) {
        const ShapeDesc& s = m_scene.shapes[static_cast<std::size_t>(b.firstShape + i)];
        std::vector<cpShape*> made;
        switch (s.kind) {
            case ShapeKind::box: {
                const double c = std::cos(s.angle), sn = std::sin(s.angle);
                const double corners[4][2] = {{-s.hx, -s.hy}, {s.hx, -s.hy}, {s.hx, s.hy}, {-s.hx, s.hy}};
                cpVect verts[4];
                for (int k = 0; k < 4; ++k)
                    verts[k] = cpv(s.center.x + c * corners[k][0] - sn * corners[k][1],
                                   s.center.y + sn * corners[k][0] + c * corners[k][1]);
                made.push_back(cpPolyShapeNew(body, 4, verts, cpTransformIdentity, s.rounding));
                break;
            }
            case ShapeKind::capsule: // a segment shape with a radius is Chipmunk's capsule
                made.push_back(cpSegmentShapeNew(body, ToCp(s.points[0]), ToCp(s.points[1]), s.radius));
                break;
            case ShapeKind::polygon: {
                std::vector<cpVect> verts;
                for (const Point& p : s.points)
                    verts.push_back(ToCp(p));
                made.push_back(cpPolyShapeNew(body, static_cast<int>(verts.size()), verts.data(), cpTransformIdentity,
                                              s.rounding));
                break;
            }
            case ShapeKind::circle:
                made.push_back(cpCircleShapeNew(body, s.radius, ToCp(s.center)));
                break;
            case ShapeKind::segment:
                made.push_back(cpSegmentShapeNew(body, ToCp(s.points[0]), ToCp(s.points[1]), 0.0));
                break;
            case ShapeKind::loop: {
                // A closed chain as one segment per edge, each told its neighbours so that shapes slide over
                // the joins smoothly (Chipmunk's counterpart of ghost vertices).
                const std::size_t n = s.points.size();
                for (std::size_t k = 0; k < n; ++k) {
                    const cpVect a = ToCp(s.points[k]);
                    const cpVect bb = ToCp(s.points[(k + 1) % n]);
                    cpShape* seg = cpSegmentShapeNew(body, a, bb, 0.0);
                    cpSegmentShapeSetNeighbors(seg, ToCp(s.points[(k + n - 1) % n]), ToCp(s.points[(k + 2) % n]));
                    made.push_back(seg);
                }
                break;
            }
        }
        for (cpShape* shape : made) {
            cpShapeSetFriction(shape, std::sqrt(s.friction));
            cpShapeSetElasticity(shape, isStatic ? 1.0 : s.restitution);
            if (!isStatic) cpShapeSetDensity(shape, s.density);
            const cpGroup group = (s.group < 0) ? static_cast<cpGroup>(-s.group) : CP_NO_GROUP;
            cpShapeSetFilter(shape, cpShapeFilterNew(group, s.category, s.mask));
            cpSpaceAddShape(m_space, shape);
            m_shapes.push_back(shape);
        }
    }
    if (!isStatic && !b.awake && m_settings.allowSleep) cpBodySleep(body);
    m_bodies[static_cast<std::size_t>(index)] = body;
}

void ChipmunkRunner::CreateJoint(int32_t index) {
    const JointDesc& j = m_scene.joints[static_cast<std::size_t>(index)];
    cpBody* a = m_bodies[static_cast<std::size_t>(j.bodyA)];
    cpBody* b = m_bodies[static_cast<std::size_t>(j.bodyB)];
    if (cpBodyGetType(a) == CP_BODY_TYPE_STATIC && cpBodyGetType(b) == CP_BODY_TYPE_STATIC)
        return; // a joint between two static bodies does nothing (Box2D skips it); Chipmunk cannot solve it
    cpConstraint* pivot = cpPivotJointNew(a, b, ToCp(j.anchor));
    cpConstraintSetCollideBodies(pivot, cpFalse);
    cpSpaceAddConstraint(m_space, pivot);
    m_constraints.push_back(pivot);
    if (j.enableMotor) {
        // cpSimpleMotor drives b.w - a.w towards -rate.
        cpConstraint* motor = cpSimpleMotorNew(a, b, -j.motorSpeed);
        cpConstraintSetMaxForce(motor, j.maxMotorTorque);
        cpConstraintSetCollideBodies(motor, cpFalse);
        cpSpaceAddConstraint(m_space, motor);
        m_constraints.push_back(motor);
    }
}

void ChipmunkRunner::StepWorld() {
    cpSpaceStep(m_space, m_settings.timeStep);
}

Point ChipmunkRunner::Position(int32_t index) const {
    const cpVect p = cpBodyGetPosition(m_bodies[static_cast<std::size_t>(index)]);
    return {static_cast<float>(p.x), static_cast<float>(p.y)};
}

float ChipmunkRunner::Angle(int32_t index) const {
    return static_cast<float>(cpBodyGetAngle(m_bodies[static_cast<std::size_t>(index)]));
}

bool ChipmunkRunner::IsAwake(int32_t index) const {
    return !cpBodyIsSleeping(m_bodies[static_cast<std::size_t>(index)]);
}

float ChipmunkRunner::LargestPenetration() const {
    double largest = 0.0;
    for (cpBody* body : m_bodies) {
        if (body == nullptr) continue;
        cpBodyEachArbiter(
            body,
            [](cpBody*, cpArbiter* arb, void* data) {
                const cpContactPointSet set = cpArbiterGetContactPointSet(arb);
                double* out = static_cast<double*>(data);
                for (int i = 0; i < set.count; ++i)
                    *out = std::max(*out, -set.points[i].distance);
            },
            &largest);
    }
    return static_cast<float>(largest);
}

float ChipmunkRunner::LargestJointSeparation() const {
    double largest = 0.0;
    for (cpConstraint* c : m_constraints) {
        if (!cpConstraintIsPivotJoint(c)) continue;
        const cpVect a = cpBodyLocalToWorld(cpConstraintGetBodyA(c), cpPivotJointGetAnchorA(c));
        const cpVect b = cpBodyLocalToWorld(cpConstraintGetBodyB(c), cpPivotJointGetAnchorB(c));
        largest = std::max(largest, cpvdist(a, b));
    }
    return static_cast<float>(largest);
}

} // namespace tumble::bench
