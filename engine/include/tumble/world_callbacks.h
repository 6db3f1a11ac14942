// The hooks a program gives the world (the book's Section 8.2 contact listener and Section 6.5.2 filtering):
// the contact listener, the contact filter, the destruction listener and the query and ray-cast callbacks.
#pragma once

#include <cstdint>

#include "tumble/math.h"
#include "tumble/settings.h"

namespace tumble {

class Contact;
class Fixture;
class Joint;
struct Manifold;

/// Told when a joint or fixture is destroyed implicitly because its body was destroyed, so that a program can
/// drop its pointers to them.
class DestructionListener {
  public:
    virtual ~DestructionListener() = default;
    /// The joint is about to be destroyed because one of its bodies is.
    virtual void SayGoodbye(Joint* joint) = 0;
    /// The fixture is about to be destroyed because its body is.
    virtual void SayGoodbye(Fixture* fixture) = 0;
};

/// Decides whether two fixtures may collide. The default implements the book's rules (Section 6.5.2): fixtures
/// with the same non-zero group index always (positive) or never (negative) collide; otherwise each fixture's
/// category must be in the other's mask.
class ContactFilter {
  public:
    virtual ~ContactFilter() = default;
    /// True when contacts between the fixtures should be created. Called from inside World::Step.
    virtual bool ShouldCollide(Fixture* fixtureA, Fixture* fixtureB);
};

/// The impulses the solver applied at each manifold point in the last step (N*s), for PostSolve.
struct ContactImpulse {
    float normalImpulses[maxManifoldPoints] = {};
    float tangentImpulses[maxManifoldPoints] = {};
    int32_t count = 0;
};

/// Told of contacts (the book's Section 8.2). All calls happen inside World::Step (or when a body or fixture
/// is destroyed): do not create or destroy bodies, fixtures or joints in them; record what to do instead.
class ContactListener {
  public:
    virtual ~ContactListener() = default;
    /// Two fixtures started touching (the manifold gained points, or a sensor started overlapping).
    virtual void BeginContact(Contact* contact) { (void)contact; }
    /// Two fixtures stopped touching, or one of them was destroyed while touching.
    virtual void EndContact(Contact* contact) { (void)contact; }
    /// A touching contact is about to be solved; oldManifold is the manifold of the previous step, so that
    /// GetPointStates tells which points were added (Table 8.2). Contact::SetEnabled(false) here skips the
    /// contact for this step. Not called for sensors.
    virtual void PreSolve(Contact* contact, const Manifold* oldManifold) {
        (void)contact;
        (void)oldManifold;
    }
    /// The contact was solved: impulse holds the impulses applied at each point. Not called for sensors.
    virtual void PostSolve(Contact* contact, const ContactImpulse* impulse) {
        (void)contact;
        (void)impulse;
    }
};

/// World::QueryAABB calls this for every fixture whose fat AABB overlaps the query box.
class QueryCallback {
  public:
    virtual ~QueryCallback() = default;
    /// Return false to stop the query.
    virtual bool ReportFixture(Fixture* fixture) = 0;
};

/// World::RayCast calls this for every fixture the ray hits, in no particular order.
class RayCastCallback {
  public:
    virtual ~RayCastCallback() = default;
    /// point and normal are the hit in world coordinates, fraction the distance along p1->p2. Return -1 to
    /// ignore this fixture and go on, 0 to stop, fraction to clip the ray at this hit (closest hit), or 1 to
    /// go on unclipped (all hits).
    virtual float ReportFixture(Fixture* fixture, const Vec2& point, const Vec2& normal, float fraction) = 0;
};

} // namespace tumble
