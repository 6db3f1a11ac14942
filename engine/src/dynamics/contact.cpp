// Contacts: creation per shape pair through a constant function table (no virtual call per contact), the
// manifold update with impulse matching for warm starting, and the listener's Begin/End/PreSolve.
#include "tumble/contact.h"

#include <new>

#include "../collision/polygon_collision.h"
#include "../common/range_checks.h"
#include "tumble/block_allocator.h"
#include "tumble/body.h"
#include "tumble/chain_shape.h"
#include "tumble/circle_shape.h"
#include "tumble/edge_shape.h"
#include "tumble/error.h"
#include "tumble/fixture.h"
#include "tumble/polygon_shape.h"
#include "tumble/settings.h"
#include "tumble/world_callbacks.h"

namespace tumble {

// The line layout contact.h describes, on 64-bit targets (32-bit pointers, as in WebAssembly, make it smaller): each
// pass over the contacts reads whole lines of a line-aligned block.
static_assert(sizeof(void*) != 8 || (sizeof(Contact) > 320 && sizeof(Contact) <= 384),
              "a contact is a 384-byte block, six cache lines");
static_assert(384 % BlockAllocator::chunkAlignment == 0, "so a contact's block starts a line");

namespace {

// ---- The narrow-phase function of each shape pair (Section 8.1) ----

// Each takes the shapes in the table's order and the child indices (for chains).
void EvaluateCircles(Manifold* m, const Shape* a, int32_t, const Shape* b, int32_t, const Transform& xfA,
                     const Transform& xfB, float margin) {
    CollideCircles(m, static_cast<const CircleShape*>(a), xfA, static_cast<const CircleShape*>(b), xfB, margin);
}
void EvaluatePolygonCircle(Manifold* m, const Shape* a, int32_t, const Shape* b, int32_t, const Transform& xfA,
                           const Transform& xfB, float margin) {
    CollidePolygonAndCircle(m, static_cast<const PolygonShape*>(a), xfA, static_cast<const CircleShape*>(b), xfB,
                            margin);
}
void EvaluatePolygons(Manifold* m, const Shape* a, int32_t, const Shape* b, int32_t, const Transform& xfA,
                      const Transform& xfB, float margin) {
    CollidePolygons(m, static_cast<const PolygonShape*>(a), xfA, static_cast<const PolygonShape*>(b), xfB, margin);
}
void EvaluateEdgeCircle(Manifold* m, const Shape* a, int32_t, const Shape* b, int32_t, const Transform& xfA,
                        const Transform& xfB, float margin) {
    CollideEdgeAndCircle(m, static_cast<const EdgeShape*>(a), xfA, static_cast<const CircleShape*>(b), xfB, margin);
}
void EvaluateEdgePolygon(Manifold* m, const Shape* a, int32_t, const Shape* b, int32_t, const Transform& xfA,
                         const Transform& xfB, float margin) {
    CollideEdgeAndPolygon(m, static_cast<const EdgeShape*>(a), xfA, static_cast<const PolygonShape*>(b), xfB, margin);
}
// A chain's child is an edge with its neighbours as ghost vertices (Section 6.4.4).
void EvaluateChainCircle(Manifold* m, const Shape* a, int32_t indexA, const Shape* b, int32_t, const Transform& xfA,
                         const Transform& xfB, float margin) {
    EdgeShape edge;
    static_cast<const ChainShape*>(a)->GetChildEdge(&edge, indexA);
    CollideEdgeAndCircle(m, &edge, xfA, static_cast<const CircleShape*>(b), xfB, margin);
}
void EvaluateChainPolygon(Manifold* m, const Shape* a, int32_t indexA, const Shape* b, int32_t, const Transform& xfA,
                          const Transform& xfB, float margin) {
    EdgeShape edge;
    static_cast<const ChainShape*>(a)->GetChildEdge(&edge, indexA);
    CollideEdgeAndPolygon(m, &edge, xfA, static_cast<const PolygonShape*>(b), xfB, margin);
}

using EvaluateFn = void (*)(Manifold*, const Shape*, int32_t, const Shape*, int32_t, const Transform&, const Transform&,
                            float);

struct PairEntry {
    EvaluateFn evaluate;
    bool primary; // false: the function wants the fixtures the other way round
};

// Indexed [typeA][typeB] with Shape::Type order circle, edge, polygon, chain. Edges and chains never collide with
// each other (they have no area).
constexpr PairEntry pairTable[Shape::e_typeCount][Shape::e_typeCount] = {
    /* circle  */ {{EvaluateCircles, true},
                   {EvaluateEdgeCircle, false},
                   {EvaluatePolygonCircle, false},
                   {EvaluateChainCircle, false}},
    /* edge    */ {{EvaluateEdgeCircle, true}, {nullptr, true}, {EvaluateEdgePolygon, true}, {nullptr, true}},
    /* polygon */
    {{EvaluatePolygonCircle, true},
     {EvaluateEdgePolygon, false},
     {EvaluatePolygons, true},
     {EvaluateChainPolygon, false}},
    /* chain   */ {{EvaluateChainCircle, true}, {nullptr, true}, {EvaluateChainPolygon, true}, {nullptr, true}},
};

} // namespace

void Contact::GetWorldManifold(WorldManifold* worldManifold) const {
    const Body* bodyA = m_fixtureA->GetBody();
    const Body* bodyB = m_fixtureB->GetBody();
    worldManifold->Initialize(&m_manifold, bodyA->GetTransform(), m_fixtureA->GetShape()->m_radius,
                              bodyB->GetTransform(), m_fixtureB->GetShape()->m_radius);
}

void Contact::ResetFriction() {
    m_friction = MixFriction(m_fixtureA->m_friction, m_fixtureB->m_friction);
}

void Contact::ResetRestitution() {
    m_restitution = MixRestitution(m_fixtureA->m_restitution, m_fixtureB->m_restitution);
}

void Contact::ResetRestitutionThreshold() {
    m_restitutionThreshold =
        MixRestitutionThreshold(m_fixtureA->m_restitutionThreshold, m_fixtureB->m_restitutionThreshold);
}

Contact* Contact::Create(Fixture* fixtureA, int32_t indexA, Fixture* fixtureB, int32_t indexB,
                         BlockAllocator* allocator) {
    const Shape::Type typeA = fixtureA->GetType();
    const Shape::Type typeB = fixtureB->GetType();
    const PairEntry& entry = pairTable[typeA][typeB];
    if (entry.evaluate == nullptr) return nullptr;
    if (!entry.primary) {
        Swap(fixtureA, fixtureB);
        Swap(indexA, indexB);
    }
    void* memory = allocator->Allocate(static_cast<int32_t>(sizeof(Contact)));
    Contact* c = new (memory) Contact;
    c->m_flags = e_enabledFlag;
    if (fixtureA->IsSensor() || fixtureB->IsSensor()) c->m_flags |= e_sensorFlag;
    c->m_fixtureA = fixtureA;
    c->m_fixtureB = fixtureB;
    c->m_bodyA = fixtureA->GetBody();
    c->m_bodyB = fixtureB->GetBody();
    c->m_shapeA = fixtureA->GetShape();
    c->m_shapeB = fixtureB->GetShape();
    c->m_radiusA = c->m_shapeA->m_radius;
    c->m_radiusB = c->m_shapeB->m_radius;
    c->m_indexA = indexA;
    c->m_indexB = indexB;
    c->m_evaluate = entry.evaluate;
    c->m_manifold.pointCount = 0;
    c->m_friction = MixFriction(fixtureA->m_friction, fixtureB->m_friction);
    c->m_restitution = MixRestitution(fixtureA->m_restitution, fixtureB->m_restitution);
    c->m_restitutionThreshold =
        MixRestitutionThreshold(fixtureA->m_restitutionThreshold, fixtureB->m_restitutionThreshold);
    return c;
}

bool Contact::IsCreatedOrder(int32_t typeA, int32_t typeB) {
    if (typeA < 0 || typeA >= Shape::e_typeCount || typeB < 0 || typeB >= Shape::e_typeCount) return false;
    const PairEntry& entry = pairTable[typeA][typeB];
    return entry.evaluate != nullptr && entry.primary;
}

bool Contact::HasEqualShapeTypes() const {
    return m_evaluate == EvaluateCircles || m_evaluate == EvaluatePolygons;
}

void Contact::Destroy(Contact* contact, BlockAllocator* allocator) {
    // A contact that was pushing disappears: its bodies must re-check their support.
    if (contact->m_manifold.pointCount > 0 && !contact->m_fixtureA->IsSensor() && !contact->m_fixtureB->IsSensor()) {
        contact->m_fixtureA->GetBody()->SetAwake(true);
        contact->m_fixtureB->GetBody()->SetAwake(true);
    }
    contact->~Contact();
    allocator->Free(contact, static_cast<int32_t>(sizeof(Contact)));
}

void Contact::UpdateManifold(float speculativeTime, uint32_t stepIndex, CollisionStatistics* statistics,
                             Manifold* oldManifold) {
    if (oldManifold != nullptr) *oldManifold = m_manifold;

    // Re-enable every step: PreSolve may disable it for this step only.
    m_flags |= e_enabledFlag;

    bool touching = false;
    const bool wasTouching = (m_flags & e_touchingFlag) != 0;
    if (wasTouching)
        m_flags |= e_wasTouchingFlag;
    else
        m_flags &= ~e_wasTouchingFlag;
    const bool sensor = (m_flags & e_sensorFlag) != 0; // kept by Create and Fixture::SetSensor
    Body* bodyA = m_bodyA;
    Body* bodyB = m_bodyB;
    const Transform& xfA = bodyA->GetTransform();
    const Transform& xfB = bodyB->GetTransform();

    if (sensor) {
        // Sensors only detect overlap: no manifold, no response.
        touching =
            TestOverlap(m_fixtureA->GetShape(), m_indexA, m_fixtureB->GetShape(), m_indexB, xfA, xfB, statistics);
        m_manifold.pointCount = 0;
        m_solverManifold.pointCount = 0;
    } else {
        // The solver's manifold keeps points up to a margin apart (speculative points, spec/solver.md): the
        // fixed speculative distance plus as far as the bodies can close in a step, so that a fast body is met
        // where it arrives instead of being found deep inside at the next step.
        const float speed = (bodyB->m_linearVelocity - bodyA->m_linearVelocity).Length() +
                            Abs(bodyA->m_angularVelocity) * bodyA->m_maxExtent +
                            Abs(bodyB->m_angularVelocity) * bodyB->m_maxExtent;
        const float margin = speculativeDistance + speculativeTime * speed;
        const Manifold oldSolver = m_solverManifold;
        // Polygon pairs give the world manifold with the clip (see polygon_collision.h); the others have it
        // computed from their manifold below.
        WorldManifold& wm = m_worldManifold; // kept for the solver: the transforms do not change before it
        const bool polygons = m_evaluate == EvaluatePolygons;
        if (polygons) {
            // A resting polygon pair keeps its reference face and incident edge (read back from the ids) and only
            // re-clips them, skipping the separating-axis search, while it moves less than a slop in the steps
            // between two searches: then no other face can have become the reference. Every pair still searches
            // once in featureSearchSteps steps, in a step its pair key and the step index choose, so that the work
            // is spread evenly and a snapshot (which saves the index) restores the same choice.
            constexpr uint32_t featureSearchSteps = 8;
            const uint32_t pairHash =
                static_cast<uint32_t>(m_pairKey) * 0x9e3779b1u ^ static_cast<uint32_t>(m_pairKey >> 32);
            const bool keepFeatures = wasTouching && oldSolver.pointCount > 0 &&
                                      ((stepIndex + pairHash) & (featureSearchSteps - 1)) != 0 &&
                                      speculativeTime * speed * static_cast<float>(featureSearchSteps) < linearSlop;
            const auto* polygonA = static_cast<const PolygonShape*>(m_shapeA);
            const auto* polygonB = static_cast<const PolygonShape*>(m_shapeB);
            if (!keepFeatures ||
                !CollidePolygonsWithFeatures(&m_solverManifold, &wm, oldSolver, polygonA, xfA, polygonB, xfB, margin))
                CollidePolygons(&m_solverManifold, &wm, polygonA, xfA, polygonB, xfB, margin);
        } else {
            m_evaluate(&m_solverManifold, m_shapeA, m_indexA, m_shapeB, m_indexB, xfA, xfB, margin);
        }
        // Carry over the impulses of points that persist (same contact ID), for warm starting.
        for (int32_t i = 0; i < m_solverManifold.pointCount; ++i) {
            ManifoldPoint& mp2 = m_solverManifold.points[i];
            mp2.normalImpulse = 0.0f;
            mp2.tangentImpulse = 0.0f;
            for (int32_t j = 0; j < oldSolver.pointCount; ++j) {
                const ManifoldPoint& mp1 = oldSolver.points[j];
                if (mp1.id.key == mp2.id.key) {
                    mp2.normalImpulse = mp1.normalImpulse;
                    mp2.tangentImpulse = mp1.tangentImpulse;
                    break;
                }
            }
        }
        // What the program sees (GetManifold, PreSolve, IsTouching) are the points of shapes that touch: that
        // overlap within their skins now, or that close the gap during this step at their present velocities. The
        // second kind matters because the solver stops a speculative point exactly where the shapes meet, within
        // this step: the program must hear of the touch while the approach speed is still in the bodies (2.x
        // found such a body overlapping at the next step, with its velocity intact), or a game that sounds an
        // impact in PreSolve never hears one.
        m_manifold = m_solverManifold;
        m_manifold.pointCount = 0;
        if (m_solverManifold.pointCount > 0) {
            if (!polygons) wm.Initialize(&m_solverManifold, xfA, m_radiusA, xfB, m_radiusB);
            for (int32_t i = 0; i < m_solverManifold.pointCount; ++i) {
                const float separation = wm.separations[i];
                if (separation > 0.0f) {
                    const Vec2 rA = wm.points[i] - bodyA->m_sweep.c;
                    const Vec2 rB = wm.points[i] - bodyB->m_sweep.c;
                    const Vec2 dv = bodyB->m_linearVelocity + Cross(bodyB->m_angularVelocity, rB) -
                                    bodyA->m_linearVelocity - Cross(bodyA->m_angularVelocity, rA);
                    const float closing = -Dot(dv, wm.normal) * speculativeTime;
                    if (!(separation <= closing)) continue;
                }
                m_manifold.points[m_manifold.pointCount++] = m_solverManifold.points[i];
            }
        }
        touching = m_manifold.pointCount > 0;
    }

    if (touching)
        m_flags |= e_touchingFlag;
    else
        m_flags &= ~e_touchingFlag;
    if (m_solverManifold.pointCount > 0)
        m_flags |= e_solverPointsFlag;
    else
        m_flags &= ~e_solverPointsFlag;
}

void Contact::ReportUpdate(ContactListener* listener, const Manifold& oldManifold) {
    const bool wasTouching = (m_flags & e_wasTouchingFlag) != 0;
    const bool touching = (m_flags & e_touchingFlag) != 0;
    const bool sensor = (m_flags & e_sensorFlag) != 0;
    // A contact that starts or stops touching wakes its bodies (a sensor's do not move for it).
    if (!sensor && touching != wasTouching) {
        m_bodyA->SetAwake(true);
        m_bodyB->SetAwake(true);
    }
    if (listener != nullptr) {
        if (!wasTouching && touching) listener->BeginContact(this);
        if (wasTouching && !touching) listener->EndContact(this);
        // Only for touching contacts, as in 2.x. A contact that closes its gap in this step counts as touching, so
        // a one-way platform hears of the body before the solver would stop it.
        if (!sensor && touching) listener->PreSolve(this, &oldManifold);
    }
}

void Contact::SetFriction(float friction) {
    if (!checks::Between(friction, 0.0f, maxMaterialCoefficient)) {
        TUMBLE_ERROR("Contact::SetFriction", "friction %g must be finite and in [0, %g]; unchanged", double(friction),
                     double(maxMaterialCoefficient));
        return;
    }
    m_friction = friction;
}

void Contact::SetRestitution(float restitution) {
    if (!checks::Between(restitution, 0.0f, maxMaterialCoefficient)) {
        TUMBLE_ERROR("Contact::SetRestitution", "restitution %g must be finite and in [0, %g]; unchanged",
                     double(restitution), double(maxMaterialCoefficient));
        return;
    }
    m_restitution = restitution;
}

void Contact::SetRestitutionThreshold(float threshold) {
    if (!IsValid(threshold) || threshold < 0.0f) {
        TUMBLE_ERROR("Contact::SetRestitutionThreshold", "threshold %g must be finite and >= 0; unchanged",
                     double(threshold));
        return;
    }
    m_restitutionThreshold = threshold;
}

void Contact::SetTangentSpeed(float speed) {
    if (!checks::Within(speed, maxBodySpeed)) {
        TUMBLE_ERROR("Contact::SetTangentSpeed", "tangent speed %g must be finite and within +-%g; unchanged",
                     double(speed), double(maxBodySpeed));
        return;
    }
    m_tangentSpeed = speed;
}

} // namespace tumble
