// Bodies: fixtures, mass from densities, forces and impulses, type and state changes (Section 6.5.3).
#include "tumble/body.h"

#include <cmath>
#include <new>

#include "../collision/shape_checks.h"
#include "../common/range_checks.h"
#include "body_category.h"
#include "callback_lock.h"
#include "tumble/block_allocator.h"
#include "tumble/chain_shape.h"
#include "tumble/circle_shape.h"
#include "tumble/contact.h"
#include "tumble/edge_shape.h"
#include "tumble/error.h"
#include "tumble/fixture.h"
#include "tumble/joint.h"
#include "tumble/polygon_shape.h"
#include "tumble/settings.h"
#include "tumble/world.h"
#include "world_scratch.h"

namespace tumble {

using checks::Between;
using checks::Within;

bool Body::RefuseWhenDestroyed(const char* call) const {
    if (IsLive()) return false;
    TUMBLE_ERROR(call, "the body was destroyed (a pointer kept after World::DestroyBody); refused");
    return true;
}

bool Body::RefuseChange(const char* call) const {
    return RefuseWhenDestroyed(call) || m_world->RefuseWhenLocked(call);
}

Body::Body(const BodyDef* def, World* world) : m_type(def->type), m_world(world) {
    if (def->bullet) m_flags |= e_bulletFlag;
    if (def->fixedRotation) m_flags |= e_fixedRotationFlag;
    if (def->allowSleep) m_flags |= e_autoSleepFlag;
    if (def->awake && def->type != staticBody) m_flags |= e_awakeFlag;
    if (def->enabled) m_flags |= e_enabledFlag;

    m_xf.p = def->position;
    m_xf.q.Set(def->angle);
    m_xf0 = m_xf;
    m_sweep.localCenter.SetZero();
    m_sweep.c0 = m_xf.p;
    m_sweep.c = m_xf.p;
    m_sweep.a0 = def->angle;
    m_sweep.a = def->angle;
    m_sweep.alpha0 = 0.0f;

    if (m_type != staticBody) {
        m_linearVelocity = def->linearVelocity;
        m_angularVelocity = def->angularVelocity;
    }
    m_linearDamping = def->linearDamping;
    m_angularDamping = def->angularDamping;
    m_gravityScale = def->gravityScale;
    if (m_type == dynamicBody) {
        // Until fixtures with density arrive, a dynamic body has 1 kg so that it still moves sensibly.
        m_mass = 1.0f;
        m_invMass = 1.0f;
    }
    m_userData = def->userData;
}

Fixture* Body::CreateFixture(const FixtureDef* def) {
    if (RefuseChange("Body::CreateFixture")) return nullptr;
    if (def == nullptr || def->shape == nullptr) {
        TUMBLE_ERROR("Body::CreateFixture", "the definition or its shape is null; no fixture created");
        return nullptr;
    }
    if (!Between(def->density, 0.0f, maxDensity)) {
        TUMBLE_ERROR("Body::CreateFixture", "density %g must be finite and in [0, %g]; no fixture created",
                     double(def->density), double(maxDensity));
        return nullptr;
    }
    if (!Between(def->friction, 0.0f, maxMaterialCoefficient)) {
        TUMBLE_ERROR("Body::CreateFixture", "friction %g must be finite and in [0, %g]; no fixture created",
                     double(def->friction), double(maxMaterialCoefficient));
        return nullptr;
    }
    if (!Between(def->restitution, 0.0f, maxMaterialCoefficient)) {
        TUMBLE_ERROR("Body::CreateFixture", "restitution %g must be finite and in [0, %g]; no fixture created",
                     double(def->restitution), double(maxMaterialCoefficient));
        return nullptr;
    }
    if (!IsValid(def->restitutionThreshold) || def->restitutionThreshold < 0.0f) {
        TUMBLE_ERROR("Body::CreateFixture", "restitutionThreshold %g must be finite and >= 0; no fixture created",
                     double(def->restitutionThreshold));
        return nullptr;
    }
    // The shape's members are public: check what a fixture will compute with (a NaN circle centre, a polygon
    // whose Set failed, coordinates whose products overflow).
    if (!checks::ShapeIsUsable("Body::CreateFixture", def->shape)) return nullptr;

    BlockAllocator* allocator = &m_world->m_blockAllocator;
    void* memory = allocator->Allocate(static_cast<int32_t>(sizeof(Fixture)));
    Fixture* fixture = new (memory) Fixture;
    fixture->Create(allocator, this, def);
    if (IsEnabled()) fixture->CreateProxies(&m_world->m_contactManager.m_broadPhase, m_xf);

    fixture->m_next = m_fixtureList;
    m_fixtureList = fixture;
    ++m_fixtureCount;

    if (fixture->m_density > 0.0f)
        ComputeMassData();
    else
        UpdateExtents();

    // Look for contacts of the new fixture at the start of the next step.
    m_world->m_newContacts = true;
    return fixture;
}

Fixture* Body::CreateFixture(const Shape* shape, float density) {
    FixtureDef def;
    def.shape = shape;
    def.density = density;
    return CreateFixture(&def);
}

void Body::DestroyFixture(Fixture* fixture) {
    if (RefuseChange("Body::DestroyFixture")) return;
    if (fixture != nullptr && !fixture->IsLive()) {
        TUMBLE_ERROR("Body::DestroyFixture", "the fixture was already destroyed; nothing destroyed");
        return;
    }
    if (fixture == nullptr || fixture->m_body != this) {
        TUMBLE_ERROR("Body::DestroyFixture", "the fixture is null or belongs to another body; nothing destroyed");
        return;
    }

    // Unlink from the fixture list.
    Fixture** node = &m_fixtureList;
    while (*node != nullptr && *node != fixture)
        node = &(*node)->m_next;
    if (*node == nullptr) {
        TUMBLE_ERROR("Body::DestroyFixture", "the fixture is not in the body's list; nothing destroyed");
        return;
    }
    *node = fixture->m_next;

    // Its contacts go too (EndContact for touching ones, with the world locked: the listener must not destroy
    // the bodies or fixtures this walk is on).
    {
        CallbackLock lock(m_world, "ContactListener::EndContact (from Body::DestroyFixture)");
        ContactEdge* edge = m_contactList;
        while (edge != nullptr) {
            Contact* c = edge->contact;
            edge = edge->next;
            if (c->GetFixtureA() == fixture || c->GetFixtureB() == fixture) m_world->m_contactManager.Destroy(c);
        }
    }

    BlockAllocator* allocator = &m_world->m_blockAllocator;
    if (IsEnabled()) fixture->DestroyProxies(&m_world->m_contactManager.m_broadPhase);
    fixture->m_next = nullptr;
    fixture->Destroy(allocator);
    MarkDestroyed(&fixture->m_liveTag);
    fixture->~Fixture();
    allocator->Free(fixture, static_cast<int32_t>(sizeof(Fixture)));
    --m_fixtureCount;

    ComputeMassData();
}

namespace {

/// A fixture's rotational inertia about its own centre of mass, computed there (not as the inertia about the body
/// origin minus m |c|^2, which cancels to nothing or less for a small shape far from the origin).
float CentroidalInertia(const Shape* shape, float density, const MassData& massData) {
    switch (shape->GetType()) {
        case Shape::e_circle: {
            const float r = shape->m_radius;
            return massData.mass * (0.5f * r * r);
        }
        case Shape::e_polygon: {
            PolygonShape centred = *static_cast<const PolygonShape*>(shape);
            for (int32_t i = 0; i < centred.m_count; ++i)
                centred.m_vertices[i] -= massData.center;
            centred.m_centroid -= massData.center;
            MassData local;
            centred.ComputeMass(&local, density);
            // The centroid of the moved polygon is ~0: what remains of m |c|^2 is rounding.
            return Max(local.I - local.mass * Dot(local.center, local.center), 0.0f);
        }
        default:
            return 0.0f; // edges and chains have no mass
    }
}

} // namespace

void Body::ResetMassData() {
    if (RefuseChange("Body::ResetMassData")) return;
    ComputeMassData();
}

void Body::ComputeMassData() {
    m_mass = 0.0f;
    m_invMass = 0.0f;
    m_I = 0.0f;
    m_invI = 0.0f;
    m_sweep.localCenter.SetZero();

    // Static and kinematic bodies have infinite mass.
    if (m_type != dynamicBody) {
        m_sweep.c0 = m_xf.p;
        m_sweep.c = m_xf.p;
        m_sweep.a0 = m_sweep.a;
        UpdateExtents();
        return;
    }

    // Sum the fixtures' masses and first and second moments (about the body origin).
    Vec2 localCenter;
    float originInertia = 0.0f;
    for (const Fixture* f = m_fixtureList; f != nullptr; f = f->m_next) {
        if (f->m_density == 0.0f) continue;
        MassData massData;
        f->GetMassData(&massData);
        m_mass += massData.mass;
        localCenter += massData.mass * massData.center;
        originInertia += massData.I;
    }

    float inertiaScale = 1.0f; // a body raised to minBodyMass gets the inertia of that mass too
    if (m_mass >= minBodyMass) {
        m_invMass = 1.0f / m_mass;
        localCenter *= m_invMass;
    } else if (m_mass > 0.0f) {
        // Fixtures too light to simulate: the body gets the smallest mass, with the centre where they put it.
        TUMBLE_ERROR("Body::ResetMassData", "the fixtures' mass %g kg is below minBodyMass; using %g kg",
                     double(m_mass), double(minBodyMass));
        localCenter *= 1.0f / m_mass;
        if (!localCenter.IsValid()) localCenter.SetZero();
        inertiaScale = minBodyMass / m_mass;
        originInertia *= inertiaScale;
        m_mass = minBodyMass;
        m_invMass = 1.0f / minBodyMass;
    } else {
        // A dynamic body without mass would not move: give it 1 kg.
        m_mass = 1.0f;
        m_invMass = 1.0f;
    }

    if (originInertia > 0.0f && (m_flags & e_fixedRotationFlag) == 0) {
        // Parallel axis theorem: move the inertia from the origin to the centre of mass.
        m_I = originInertia - m_mass * Dot(localCenter, localCenter);
        // Far from the origin compared with their size, the fixtures' inertia is a rounding error of m |c|^2 and
        // the subtraction cancels to nothing or less (a tiny circle 100 m out). Then sum about the centre term by
        // term instead, each fixture's own inertia about its centre plus its parallel-axis term: every term is
        // >= 0. (Ordinary bodies keep the subtraction, and with it the bits of earlier runs.)
        if (!(m_I > 1.0e-3f * originInertia)) {
            m_I = 0.0f;
            for (const Fixture* f = m_fixtureList; f != nullptr; f = f->m_next) {
                if (f->m_density == 0.0f) continue;
                MassData massData;
                f->GetMassData(&massData);
                const Vec2 offset = massData.center - localCenter;
                m_I += CentroidalInertia(f->m_shape, f->m_density, massData) + massData.mass * Dot(offset, offset);
            }
            m_I *= inertiaScale;
        }
        m_invI = m_I > 0.0f && IsValid(1.0f / m_I) ? 1.0f / m_I : 0.0f;
        if (m_invI == 0.0f) m_I = 0.0f;
    }

    // Move the centre of mass, keeping the velocity of the material at it.
    const Vec2 oldCenter = m_sweep.c;
    m_sweep.localCenter = localCenter;
    m_sweep.c = Mul(m_xf, m_sweep.localCenter);
    m_sweep.c0 = m_sweep.c;
    m_linearVelocity += Cross(m_angularVelocity, m_sweep.c - oldCenter);
    UpdateExtents();
}

void Body::UpdateExtents() {
    // Continuous collision sweeps a body that moves more than half its smallest size in a step; edges and chains
    // have no inside, so a body with one is always swept when it moves.
    float minExtent = 3.4e38f;
    float maxExtent = 0.0f;
    const Vec2 center = m_sweep.localCenter;
    const auto reach = [&maxExtent, &center](const Vec2& p, float radius) {
        maxExtent = Max(maxExtent, (p - center).Length() + radius);
    };
    for (const Fixture* f = m_fixtureList; f != nullptr; f = f->m_next) {
        const Shape* shape = f->m_shape;
        switch (shape->GetType()) {
            case Shape::e_circle: {
                const CircleShape* circle = static_cast<const CircleShape*>(shape);
                minExtent = Min(minExtent, circle->m_radius);
                reach(circle->m_p, circle->m_radius);
                break;
            }
            case Shape::e_polygon: {
                const PolygonShape* polygon = static_cast<const PolygonShape*>(shape);
                for (int32_t i = 0; i < polygon->m_count; ++i) {
                    const float inner = Dot(polygon->m_normals[i], polygon->m_vertices[i] - polygon->m_centroid);
                    minExtent = Min(minExtent, inner + polygon->m_radius);
                    reach(polygon->m_vertices[i], polygon->m_radius);
                }
                break;
            }
            case Shape::e_edge: {
                const EdgeShape* edge = static_cast<const EdgeShape*>(shape);
                minExtent = 0.0f;
                reach(edge->m_vertex1, edge->m_radius);
                reach(edge->m_vertex2, edge->m_radius);
                break;
            }
            default: {
                const ChainShape* chain = static_cast<const ChainShape*>(shape);
                minExtent = 0.0f;
                for (int32_t i = 0; i < chain->m_count; ++i)
                    reach(chain->m_vertices[i], chain->m_radius);
                break;
            }
        }
    }
    m_minExtent = m_fixtureList != nullptr ? minExtent : 0.0f;
    m_maxExtent = maxExtent;
}

void Body::GetMassData(MassData* data) const {
    data->mass = m_mass;
    data->I = m_I + m_mass * Dot(m_sweep.localCenter, m_sweep.localCenter);
    data->center = m_sweep.localCenter;
}

void Body::SetMassData(const MassData* data) {
    if (RefuseChange("Body::SetMassData")) return;
    if (data == nullptr) {
        TUMBLE_ERROR("Body::SetMassData", "the mass data is null; unchanged");
        return;
    }
    if (!Between(data->mass, 0.0f, maxMass) || (data->mass > 0.0f && data->mass < minBodyMass) ||
        !Between(data->I, 0.0f, maxInertia) || !Within(data->center, maxWorldCoordinate)) {
        TUMBLE_ERROR("Body::SetMassData",
                     "mass %g must be 0 or in [%g, %g], inertia %g in [0, %g] and centre (%g, %g) within +-%g; "
                     "unchanged",
                     double(data->mass), double(minBodyMass), double(maxMass), double(data->I), double(maxInertia),
                     double(data->center.x), double(data->center.y), double(maxWorldCoordinate));
        return;
    }
    if (m_type != dynamicBody) return;
    m_invMass = 0.0f;
    m_I = 0.0f;
    m_invI = 0.0f;
    m_mass = data->mass;
    if (m_mass <= 0.0f || !IsValid(1.0f / m_mass)) m_mass = 1.0f;
    m_invMass = 1.0f / m_mass;
    if (data->I > 0.0f && (m_flags & e_fixedRotationFlag) == 0) {
        m_I = data->I - m_mass * Dot(data->center, data->center);
        if (m_I > 0.0f && IsValid(1.0f / m_I)) {
            m_invI = 1.0f / m_I;
        } else {
            TUMBLE_ERROR("Body::SetMassData", "inertia %g is below m |center|^2: the body will not rotate",
                         double(data->I));
            m_I = 0.0f;
        }
    }
    const Vec2 oldCenter = m_sweep.c;
    m_sweep.localCenter = data->center;
    m_sweep.c = Mul(m_xf, m_sweep.localCenter);
    m_sweep.c0 = m_sweep.c;
    m_linearVelocity += Cross(m_angularVelocity, m_sweep.c - oldCenter);
    UpdateExtents();
}

void Body::SetTransform(const Vec2& position, float angle) {
    if (RefuseChange("Body::SetTransform")) return;
    if (!Within(position, maxWorldCoordinate) || !Within(angle, maxAngle)) {
        TUMBLE_ERROR("Body::SetTransform", "position (%g, %g) must be within +-%g and angle %g within +-%g; unchanged",
                     double(position.x), double(position.y), double(maxWorldCoordinate), double(angle),
                     double(maxAngle));
        return;
    }
    m_xf.q.Set(angle);
    m_xf.p = position;
    m_xf0 = m_xf; // a teleport is not interpolated
    m_sweep.c = Mul(m_xf, m_sweep.localCenter);
    m_sweep.a = angle;
    m_sweep.c0 = m_sweep.c;
    m_sweep.a0 = angle;

    BroadPhase* broadPhase = &m_world->m_contactManager.m_broadPhase;
    for (Fixture* f = m_fixtureList; f != nullptr; f = f->m_next)
        f->Synchronize(broadPhase, m_xf, m_xf);
    // Contacts of the new place are found at the start of the next step.
    m_world->m_newContacts = true;
}

void Body::SynchronizeFixtures() {
    Transform xf1;
    xf1.q.Set(m_sweep.a0);
    xf1.p = m_sweep.c0 - Mul(xf1.q, m_sweep.localCenter);
    BroadPhase* broadPhase = &m_world->m_contactManager.m_broadPhase;
    for (Fixture* f = m_fixtureList; f != nullptr; f = f->m_next)
        f->Synchronize(broadPhase, xf1, m_xf);
}

bool Body::ShouldCollide(const Body* other) const {
    // At least one body must be dynamic.
    if (m_type != dynamicBody && other->m_type != dynamicBody) return false;
    // A joint may forbid its bodies to collide.
    for (const JointEdge* edge = m_jointList; edge != nullptr; edge = edge->next) {
        if (edge->other == other && !edge->joint->GetCollideConnected()) return false;
    }
    return true;
}

void Body::DestroyContacts() {
    ContactEdge* edge = m_contactList;
    while (edge != nullptr) {
        ContactEdge* next = edge->next;
        m_world->m_contactManager.Destroy(edge->contact);
        edge = next;
    }
    m_contactList = nullptr;
}

void Body::SetLinearVelocity(const Vec2& v) {
    if (RefuseWhenDestroyed("Body::SetLinearVelocity")) return;
    if (!Within(v, maxBodySpeed)) {
        TUMBLE_ERROR("Body::SetLinearVelocity", "velocity (%g, %g) must be finite and within +-%g; unchanged",
                     double(v.x), double(v.y), double(maxBodySpeed));
        return;
    }
    if (m_type == staticBody) return;
    if (Dot(v, v) > 0.0f) SetAwake(true);
    m_linearVelocity = v;
}

void Body::SetAngularVelocity(float omega) {
    if (RefuseWhenDestroyed("Body::SetAngularVelocity")) return;
    if (!Within(omega, maxBodySpeed)) {
        TUMBLE_ERROR("Body::SetAngularVelocity", "angular velocity %g must be finite and within +-%g; unchanged",
                     double(omega), double(maxBodySpeed));
        return;
    }
    if (m_type == staticBody) return;
    if (omega * omega > 0.0f) SetAwake(true);
    m_angularVelocity = omega;
}

namespace {

bool ForceIsUsable(const char* call, const Vec2& force) {
    if (force.IsValid()) return true;
    TUMBLE_ERROR(call, "force (%g, %g) must be finite; ignored", double(force.x), double(force.y));
    return false;
}

bool PointIsUsable(const char* call, const Vec2& point) {
    if (Within(point, maxWorldCoordinate)) return true;
    TUMBLE_ERROR(call, "point (%g, %g) must be finite and within +-%g; ignored", double(point.x), double(point.y),
                 double(maxWorldCoordinate));
    return false;
}

} // namespace

bool Body::AccumulateForce(const char* call, const Vec2& force, float torque) {
    const Vec2 total = m_force + force;
    const float totalTorque = m_torque + torque;
    // The accelerations the accumulated force and torque give, in double so that the check itself cannot overflow.
    const double linear = double(m_invMass) * Max(std::fabs(double(total.x)), std::fabs(double(total.y)));
    const double angular = double(m_invI) * std::fabs(double(totalTorque));
    if (!(linear <= double(maxAcceleration)) || !(angular <= double(maxAcceleration))) {
        TUMBLE_ERROR(call,
                     "force (%g, %g) and torque %g would add up to an acceleration beyond %g on a body of mass %g; "
                     "ignored",
                     double(force.x), double(force.y), double(torque), double(maxAcceleration), double(m_mass));
        return false;
    }
    m_force = total;
    m_torque = totalTorque;
    return true;
}

bool Body::ImpulseIsUsable(const char* call, const Vec2& linearChange, float angularChange) const {
    if (Within(linearChange, maxBodySpeed) && Within(angularChange, maxBodySpeed)) return true;
    TUMBLE_ERROR(call,
                 "the impulse would change the velocity by (%g, %g) m/s and %g rad/s (at most %g each); "
                 "ignored",
                 double(linearChange.x), double(linearChange.y), double(angularChange), double(maxBodySpeed));
    return false;
}

void Body::ApplyForce(const Vec2& force, const Vec2& point, bool wake) {
    constexpr const char* call = "Body::ApplyForce";
    if (RefuseWhenDestroyed(call) || !ForceIsUsable(call, force) || !PointIsUsable(call, point)) return;
    if (m_type != dynamicBody) return;
    if (wake && !IsAwake()) SetAwake(true);
    // A sleeping body that is not woken ignores the force (it would otherwise accumulate while asleep).
    if (!IsAwake()) return;
    AccumulateForce(call, force, Cross(point - m_sweep.c, force));
}

void Body::ApplyForceToCenter(const Vec2& force, bool wake) {
    constexpr const char* call = "Body::ApplyForceToCenter";
    if (RefuseWhenDestroyed(call) || !ForceIsUsable(call, force)) return;
    if (m_type != dynamicBody) return;
    if (wake && !IsAwake()) SetAwake(true);
    if (!IsAwake()) return;
    AccumulateForce(call, force, 0.0f);
}

void Body::ApplyTorque(float torque, bool wake) {
    constexpr const char* call = "Body::ApplyTorque";
    if (RefuseWhenDestroyed(call)) return;
    if (!IsValid(torque)) {
        TUMBLE_ERROR(call, "torque %g must be finite; ignored", double(torque));
        return;
    }
    if (m_type != dynamicBody) return;
    if (wake && !IsAwake()) SetAwake(true);
    if (!IsAwake()) return;
    AccumulateForce(call, Vec2(0.0f, 0.0f), torque);
}

void Body::ApplyLinearImpulse(const Vec2& impulse, const Vec2& point, bool wake) {
    constexpr const char* call = "Body::ApplyLinearImpulse";
    if (RefuseWhenDestroyed(call)) return;
    if (!impulse.IsValid()) {
        TUMBLE_ERROR(call, "impulse (%g, %g) must be finite; ignored", double(impulse.x), double(impulse.y));
        return;
    }
    if (!PointIsUsable(call, point)) return;
    if (m_type != dynamicBody) return;
    if (wake && !IsAwake()) SetAwake(true);
    if (!IsAwake()) return;
    const Vec2 linearChange = m_invMass * impulse;
    const float angularChange = m_invI * Cross(point - m_sweep.c, impulse);
    if (!ImpulseIsUsable(call, linearChange, angularChange)) return;
    m_linearVelocity += linearChange;
    m_angularVelocity += angularChange;
}

void Body::ApplyLinearImpulseToCenter(const Vec2& impulse, bool wake) {
    constexpr const char* call = "Body::ApplyLinearImpulseToCenter";
    if (RefuseWhenDestroyed(call)) return;
    if (!impulse.IsValid()) {
        TUMBLE_ERROR(call, "impulse (%g, %g) must be finite; ignored", double(impulse.x), double(impulse.y));
        return;
    }
    if (m_type != dynamicBody) return;
    if (wake && !IsAwake()) SetAwake(true);
    if (!IsAwake()) return;
    const Vec2 linearChange = m_invMass * impulse;
    if (!ImpulseIsUsable(call, linearChange, 0.0f)) return;
    m_linearVelocity += linearChange;
}

void Body::ApplyAngularImpulse(float impulse, bool wake) {
    constexpr const char* call = "Body::ApplyAngularImpulse";
    if (RefuseWhenDestroyed(call)) return;
    if (!IsValid(impulse)) {
        TUMBLE_ERROR(call, "angular impulse %g must be finite; ignored", double(impulse));
        return;
    }
    if (m_type != dynamicBody) return;
    if (wake && !IsAwake()) SetAwake(true);
    if (!IsAwake()) return;
    const float angularChange = m_invI * impulse;
    if (!ImpulseIsUsable(call, Vec2(0.0f, 0.0f), angularChange)) return;
    m_angularVelocity += angularChange;
}

void Body::SetLinearDamping(float damping) {
    if (RefuseWhenDestroyed("Body::SetLinearDamping")) return;
    if (!IsValid(damping) || damping < 0.0f) {
        TUMBLE_ERROR("Body::SetLinearDamping", "damping %g must be finite and >= 0; unchanged", double(damping));
        return;
    }
    m_linearDamping = damping;
}

void Body::SetAngularDamping(float damping) {
    if (RefuseWhenDestroyed("Body::SetAngularDamping")) return;
    if (!IsValid(damping) || damping < 0.0f) {
        TUMBLE_ERROR("Body::SetAngularDamping", "damping %g must be finite and >= 0; unchanged", double(damping));
        return;
    }
    m_angularDamping = damping;
}

void Body::SetGravityScale(float scale) {
    if (RefuseWhenDestroyed("Body::SetGravityScale")) return;
    if (!Within(scale, maxGravityScale)) {
        TUMBLE_ERROR("Body::SetGravityScale", "scale %g must be finite and within +-%g; unchanged", double(scale),
                     double(maxGravityScale));
        return;
    }
    m_gravityScale = scale;
}

void Body::SetType(BodyType type) {
    if (RefuseChange("Body::SetType")) return;
    if (type != staticBody && type != kinematicBody && type != dynamicBody) {
        TUMBLE_ERROR("Body::SetType", "type %d is not a BodyType; unchanged", int(type));
        return;
    }
    if (m_type == type) return;
    m_type = type;
    ComputeMassData();
    if (m_type == staticBody) {
        m_linearVelocity.SetZero();
        m_angularVelocity = 0.0f;
        m_sweep.a0 = m_sweep.a;
        m_sweep.c0 = m_sweep.c;
        m_flags &= ~e_awakeFlag;
        SynchronizeFixtures();
    }
    SetAwake(true);
    m_force.SetZero();
    m_torque = 0.0f;

    // The old contacts may no longer be valid (static-static); the broad-phase finds the new ones.
    {
        CallbackLock lock(m_world, "ContactListener::EndContact (from Body::SetType)");
        DestroyContacts();
    }
    // Becoming static or ceasing to be moves the proxies to the other tree: they are made again there (new ids,
    // buffered as moved); otherwise they keep their ids and change category.
    BroadPhase* broadPhase = &m_world->m_contactManager.m_broadPhase;
    for (Fixture* f = m_fixtureList; f != nullptr; f = f->m_next) {
        if (f->m_proxyCount > 0 && BroadPhase::TreeKind(f->m_proxies[0].proxyId) != ProxyTreeOf(type)) {
            f->DestroyProxies(broadPhase);
            f->CreateProxies(broadPhase, m_xf);
            continue;
        }
        for (int32_t i = 0; i < f->m_proxyCount; ++i) {
            broadPhase->SetCategoryBits(f->m_proxies[i].proxyId, ProxyCategory(type));
            broadPhase->TouchProxy(f->m_proxies[i].proxyId);
        }
    }
    m_world->m_newContacts = true;
}

void Body::SetBullet(bool flag) {
    if (RefuseWhenDestroyed("Body::SetBullet")) return;
    if (flag)
        m_flags |= e_bulletFlag;
    else
        m_flags &= ~e_bulletFlag;
}

void Body::SetSleepingAllowed(bool flag) {
    if (RefuseWhenDestroyed("Body::SetSleepingAllowed")) return;
    if (flag) {
        m_flags |= e_autoSleepFlag;
    } else {
        m_flags &= ~e_autoSleepFlag;
        SetAwake(true);
    }
}

void Body::SetAwake(bool flag) {
    if (RefuseWhenDestroyed("Body::SetAwake")) return;
    if (m_type == staticBody) return;
    if (flag) {
        // Only a sleeping body restarts its sleep timer: touching an awake body must not keep it awake.
        if ((m_flags & e_awakeFlag) == 0) {
            m_flags |= e_awakeFlag;
            m_sleepTime = 0.0f;
            // Woken by a listener inside Step: the narrow phase may have passed over its contacts with sleeping
            // and static bodies, so the awake set's search must look at them.
            if (m_world->m_locked && m_world->m_scratch->recordWoken) m_world->m_scratch->wokenInStep.push_back(this);
        }
    } else {
        m_flags &= ~e_awakeFlag;
        m_sleepTime = 0.0f;
        m_linearVelocity.SetZero();
        m_angularVelocity = 0.0f;
        m_force.SetZero();
        m_torque = 0.0f;
    }
}

void Body::SetEnabled(bool flag) {
    if (RefuseChange("Body::SetEnabled")) return;
    if (flag == IsEnabled()) return;
    BroadPhase* broadPhase = &m_world->m_contactManager.m_broadPhase;
    if (flag) {
        m_flags |= e_enabledFlag;
        for (Fixture* f = m_fixtureList; f != nullptr; f = f->m_next)
            f->CreateProxies(broadPhase, m_xf);
        m_world->m_newContacts = true;
    } else {
        m_flags &= ~e_enabledFlag;
        for (Fixture* f = m_fixtureList; f != nullptr; f = f->m_next)
            f->DestroyProxies(broadPhase);
        CallbackLock lock(m_world, "ContactListener::EndContact (from Body::SetEnabled)");
        DestroyContacts();
    }
}

void Body::SetFixedRotation(bool flag) {
    if (RefuseChange("Body::SetFixedRotation")) return;
    if (flag == IsFixedRotation()) return;
    if (flag)
        m_flags |= e_fixedRotationFlag;
    else
        m_flags &= ~e_fixedRotationFlag;
    m_angularVelocity = 0.0f;
    ComputeMassData();
}

} // namespace tumble
