// Fixtures: cloning the shape, the broad-phase proxies of each child, and filtering changes (Section 6.5.2).
#include "tumble/fixture.h"

#include <new>

#include "../common/range_checks.h"
#include "body_category.h"
#include "tumble/block_allocator.h"
#include "tumble/body.h"
#include "tumble/broad_phase.h"
#include "tumble/chain_shape.h"
#include "tumble/circle_shape.h"
#include "tumble/contact.h"
#include "tumble/edge_shape.h"
#include "tumble/error.h"
#include "tumble/polygon_shape.h"
#include "tumble/world.h"

namespace tumble {

void Fixture::Create(BlockAllocator* allocator, Body* body, const FixtureDef* def) {
    m_userData = def->userData;
    m_friction = def->friction;
    m_restitution = def->restitution;
    m_restitutionThreshold = def->restitutionThreshold;
    m_body = body;
    m_next = nullptr;
    m_filter = def->filter;
    m_isSensor = def->isSensor;
    m_shape = def->shape->Clone(allocator);
    const int32_t childCount = m_shape->GetChildCount();
    m_proxies = static_cast<FixtureProxy*>(
        allocator->Allocate(static_cast<int32_t>(sizeof(FixtureProxy)) * Max(childCount, int32_t(1))));
    for (int32_t i = 0; i < childCount; ++i)
        new (&m_proxies[i]) FixtureProxy;
    m_proxyCount = 0;
    m_density = def->density;
}

void Fixture::Destroy(BlockAllocator* allocator) {
    TUMBLE_ASSERT(m_proxyCount == 0);
    const int32_t childCount = m_shape->GetChildCount();
    allocator->Free(m_proxies, static_cast<int32_t>(sizeof(FixtureProxy)) * Max(childCount, int32_t(1)));
    m_proxies = nullptr;

    // The shape was cloned into the allocator: destroy it and free the block of its concrete size.
    int32_t size = 0;
    switch (m_shape->GetType()) {
        case Shape::e_circle:
            size = static_cast<int32_t>(sizeof(CircleShape));
            break;
        case Shape::e_edge:
            size = static_cast<int32_t>(sizeof(EdgeShape));
            break;
        case Shape::e_polygon:
            size = static_cast<int32_t>(sizeof(PolygonShape));
            break;
        case Shape::e_chain:
            size = static_cast<int32_t>(sizeof(ChainShape));
            break;
        default:
            break;
    }
    m_shape->~Shape();
    allocator->Free(m_shape, size);
    m_shape = nullptr;
}

void Fixture::CreateProxies(BroadPhase* broadPhase, const Transform& xf) {
    TUMBLE_ASSERT(m_proxyCount == 0);
    m_proxyCount = m_shape->GetChildCount();
    for (int32_t i = 0; i < m_proxyCount; ++i) {
        FixtureProxy* proxy = m_proxies + i;
        m_shape->ComputeAABB(&proxy->aabb, xf, i);
        proxy->fixture = this;
        proxy->childIndex = i;
        const BodyType type = m_body->GetType();
        proxy->proxyId = broadPhase->CreateProxy(proxy->aabb, proxy, ProxyCategory(type), ProxyTreeOf(type));
    }
}

void Fixture::DestroyProxies(BroadPhase* broadPhase) {
    for (int32_t i = 0; i < m_proxyCount; ++i) {
        broadPhase->DestroyProxy(m_proxies[i].proxyId);
        m_proxies[i].proxyId = BroadPhase::e_nullProxy;
    }
    m_proxyCount = 0;
}

namespace {

// A proxy's box where the step left the shape, and how far the body's origin moved in the step: the tree
// stretches the fat box forward by it (the next step's motion, predicted). The box of where the shape was is
// not included: it predicts nothing, and fast bodies in a moving pile overlapped many neighbours they never
// reached with it (docs/dynamic-tree.md). The continuous pass queries each body's whole sweep itself.
Vec2 EndBox(const Shape* shape, FixtureProxy* proxy, const Transform& xf1, const Transform& xf2) {
    shape->ComputeAABB(&proxy->aabb, xf2, proxy->childIndex);
    return xf2.p - xf1.p;
}

} // namespace

void Fixture::Synchronize(BroadPhase* broadPhase, const Transform& xf1, const Transform& xf2) {
    for (int32_t i = 0; i < m_proxyCount; ++i) {
        FixtureProxy* proxy = m_proxies + i;
        const Vec2 displacement = EndBox(m_shape, proxy, xf1, xf2);
        broadPhase->MoveProxy(proxy->proxyId, proxy->aabb, displacement);
    }
}

bool Fixture::UpdateProxyBoxes(const BroadPhase& broadPhase, const Transform& xf, const Vec2& displacement) {
    bool leaves = false;
    for (int32_t i = 0; i < m_proxyCount; ++i) {
        FixtureProxy* proxy = m_proxies + i;
        m_shape->ComputeAABB(&proxy->aabb, xf, proxy->childIndex);
        leaves = leaves || broadPhase.WouldMove(proxy->proxyId, proxy->aabb, displacement);
    }
    return leaves;
}

void Fixture::MoveProxies(BroadPhase* broadPhase, const Vec2& displacement) {
    for (int32_t i = 0; i < m_proxyCount; ++i)
        broadPhase->MoveProxy(m_proxies[i].proxyId, m_proxies[i].aabb, displacement);
}

void Fixture::SetFilterData(const Filter& filter) {
    if (m_body->GetWorld()->RefuseWhenLocked("Fixture::SetFilterData")) return;
    m_filter = filter;
    Refilter();
}

void Fixture::Refilter() {
    // Existing contacts are re-filtered at the next step's Collide.
    for (ContactEdge* edge = m_body->GetContactList(); edge != nullptr; edge = edge->next) {
        Contact* contact = edge->contact;
        if (contact->GetFixtureA() == this || contact->GetFixtureB() == this) contact->m_flags |= Contact::e_filterFlag;
    }
    World* world = m_body->GetWorld();
    if (world == nullptr) return;
    // Touch the proxies so that the broad-phase reports their pairs again (a pair filtered out before may now
    // collide).
    BroadPhase* broadPhase = &world->m_contactManager.m_broadPhase;
    for (int32_t i = 0; i < m_proxyCount; ++i)
        broadPhase->TouchProxy(m_proxies[i].proxyId);
    world->m_newContacts = true;
}

void Fixture::SetSensor(bool sensor) {
    // In a callback of Step a contact the narrow phase found touching (with points) would reach the solver as a
    // sensor's (without): refused, as SetFilterData is.
    if (sensor != m_isSensor && !m_body->GetWorld()->RefuseWhenLocked("Fixture::SetSensor")) {
        m_body->SetAwake(true);
        m_isSensor = sensor;
        // The contacts keep the flag, so that the narrow phase and the solver need not visit the fixtures.
        for (ContactEdge* edge = m_body->GetContactList(); edge != nullptr; edge = edge->next) {
            Contact* c = edge->contact;
            if (c->GetFixtureA() != this && c->GetFixtureB() != this) continue;
            if (c->GetFixtureA()->IsSensor() || c->GetFixtureB()->IsSensor())
                c->m_flags |= Contact::e_sensorFlag;
            else
                c->m_flags &= ~Contact::e_sensorFlag;
        }
    }
}

bool Fixture::TestPoint(const Vec2& p) const {
    return m_shape->TestPoint(m_body->GetTransform(), p);
}

bool Fixture::RayCast(RayCastOutput* output, const RayCastInput& input, int32_t childIndex) const {
    return m_shape->RayCast(output, input, m_body->GetTransform(), childIndex);
}

void Fixture::GetMassData(MassData* massData) const {
    m_shape->ComputeMass(massData, m_density);
}

void Fixture::SetDensity(float density) {
    if (!checks::Between(density, 0.0f, maxDensity)) {
        TUMBLE_ERROR("Fixture::SetDensity", "density %g must be finite and in [0, %g]; unchanged", double(density),
                     double(maxDensity));
        return;
    }
    m_density = density;
}

void Fixture::SetFriction(float friction) {
    if (!checks::Between(friction, 0.0f, maxMaterialCoefficient)) {
        TUMBLE_ERROR("Fixture::SetFriction", "friction %g must be finite and in [0, %g]; unchanged", double(friction),
                     double(maxMaterialCoefficient));
        return;
    }
    m_friction = friction;
}

void Fixture::SetRestitution(float restitution) {
    if (!checks::Between(restitution, 0.0f, maxMaterialCoefficient)) {
        TUMBLE_ERROR("Fixture::SetRestitution", "restitution %g must be finite and in [0, %g]; unchanged",
                     double(restitution), double(maxMaterialCoefficient));
        return;
    }
    m_restitution = restitution;
}

void Fixture::SetRestitutionThreshold(float threshold) {
    if (!IsValid(threshold) || threshold < 0.0f) {
        TUMBLE_ERROR("Fixture::SetRestitutionThreshold", "threshold %g must be finite and >= 0; unchanged",
                     double(threshold));
        return;
    }
    m_restitutionThreshold = threshold;
}

} // namespace tumble
