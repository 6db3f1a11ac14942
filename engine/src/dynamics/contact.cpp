// Contacts: creation per shape pair through a constant function table (no virtual call per contact), the
// manifold update with impulse matching for warm starting, and the listener's Begin/End/PreSolve.
#include "tumble/contact.h"

#include <new>

#include "tumble/block_allocator.h"
#include "tumble/body.h"
#include "tumble/chain_shape.h"
#include "tumble/circle_shape.h"
#include "tumble/edge_shape.h"
#include "tumble/fixture.h"
#include "tumble/polygon_shape.h"
#include "tumble/world_callbacks.h"

namespace tumble {

namespace {

// ---- The narrow-phase function of each shape pair (Section 8.1) ----

void EvaluateCircles(Manifold* m, const Contact* c, const Transform& xfA, const Transform& xfB) {
    CollideCircles(m, static_cast<const CircleShape*>(c->GetFixtureA()->GetShape()), xfA,
                   static_cast<const CircleShape*>(c->GetFixtureB()->GetShape()), xfB);
}
void EvaluatePolygonCircle(Manifold* m, const Contact* c, const Transform& xfA, const Transform& xfB) {
    CollidePolygonAndCircle(m, static_cast<const PolygonShape*>(c->GetFixtureA()->GetShape()), xfA,
                            static_cast<const CircleShape*>(c->GetFixtureB()->GetShape()), xfB);
}
void EvaluatePolygons(Manifold* m, const Contact* c, const Transform& xfA, const Transform& xfB) {
    CollidePolygons(m, static_cast<const PolygonShape*>(c->GetFixtureA()->GetShape()), xfA,
                    static_cast<const PolygonShape*>(c->GetFixtureB()->GetShape()), xfB);
}
void EvaluateEdgeCircle(Manifold* m, const Contact* c, const Transform& xfA, const Transform& xfB) {
    CollideEdgeAndCircle(m, static_cast<const EdgeShape*>(c->GetFixtureA()->GetShape()), xfA,
                         static_cast<const CircleShape*>(c->GetFixtureB()->GetShape()), xfB);
}
void EvaluateEdgePolygon(Manifold* m, const Contact* c, const Transform& xfA, const Transform& xfB) {
    CollideEdgeAndPolygon(m, static_cast<const EdgeShape*>(c->GetFixtureA()->GetShape()), xfA,
                          static_cast<const PolygonShape*>(c->GetFixtureB()->GetShape()), xfB);
}
// A chain's child is an edge with its neighbours as ghost vertices (Section 6.4.4).
void EvaluateChainCircle(Manifold* m, const Contact* c, const Transform& xfA, const Transform& xfB) {
    EdgeShape edge;
    static_cast<const ChainShape*>(c->GetFixtureA()->GetShape())->GetChildEdge(&edge, c->GetChildIndexA());
    CollideEdgeAndCircle(m, &edge, xfA, static_cast<const CircleShape*>(c->GetFixtureB()->GetShape()), xfB);
}
void EvaluateChainPolygon(Manifold* m, const Contact* c, const Transform& xfA, const Transform& xfB) {
    EdgeShape edge;
    static_cast<const ChainShape*>(c->GetFixtureA()->GetShape())->GetChildEdge(&edge, c->GetChildIndexA());
    CollideEdgeAndPolygon(m, &edge, xfA, static_cast<const PolygonShape*>(c->GetFixtureB()->GetShape()), xfB);
}

using EvaluateFn = void (*)(Manifold*, const Contact*, const Transform&, const Transform&);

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
    c->m_indexA = indexA;
    c->m_indexB = indexB;
    c->m_evaluate = entry.evaluate;
    c->m_manifold.pointCount = 0;
    c->m_friction = MixFriction(fixtureA->m_friction, fixtureB->m_friction);
    c->m_restitution = MixRestitution(fixtureA->m_restitution, fixtureB->m_restitution);
    return c;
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

void Contact::Update(ContactListener* listener) {
    const Manifold oldManifold = m_manifold;

    // Re-enable every step: PreSolve may disable it for this step only.
    m_flags |= e_enabledFlag;

    bool touching = false;
    const bool wasTouching = (m_flags & e_touchingFlag) != 0;
    const bool sensor = m_fixtureA->IsSensor() || m_fixtureB->IsSensor();
    Body* bodyA = m_fixtureA->GetBody();
    Body* bodyB = m_fixtureB->GetBody();
    const Transform& xfA = bodyA->GetTransform();
    const Transform& xfB = bodyB->GetTransform();

    if (sensor) {
        // Sensors only detect overlap: no manifold, no response.
        touching = TestOverlap(m_fixtureA->GetShape(), m_indexA, m_fixtureB->GetShape(), m_indexB, xfA, xfB);
        m_manifold.pointCount = 0;
    } else {
        Evaluate(&m_manifold, xfA, xfB);
        touching = m_manifold.pointCount > 0;
        // Carry over the impulses of points that persist (same contact ID), for warm starting.
        for (int32_t i = 0; i < m_manifold.pointCount; ++i) {
            ManifoldPoint& mp2 = m_manifold.points[i];
            mp2.normalImpulse = 0.0f;
            mp2.tangentImpulse = 0.0f;
            for (int32_t j = 0; j < oldManifold.pointCount; ++j) {
                const ManifoldPoint& mp1 = oldManifold.points[j];
                if (mp1.id.key == mp2.id.key) {
                    mp2.normalImpulse = mp1.normalImpulse;
                    mp2.tangentImpulse = mp1.tangentImpulse;
                    break;
                }
            }
        }
        if (touching != wasTouching) {
            bodyA->SetAwake(true);
            bodyB->SetAwake(true);
        }
    }

    if (touching)
        m_flags |= e_touchingFlag;
    else
        m_flags &= ~e_touchingFlag;
    if (sensor)
        m_flags |= e_sensorFlag;
    else
        m_flags &= ~e_sensorFlag;

    if (listener != nullptr) {
        if (!wasTouching && touching) listener->BeginContact(this);
        if (wasTouching && !touching) listener->EndContact(this);
        if (!sensor && touching) listener->PreSolve(this, &oldManifold);
    }
}

} // namespace tumble
