// Fixtures (the book's Section 6.5.2): a shape attached to a body with its material (density, friction,
// restitution), sensor flag and collision filter.
#pragma once

#include <cstdint>

#include "tumble/aabb.h"
#include "tumble/math.h"
#include "tumble/settings.h"
#include "tumble/shape.h"
#include "tumble/user_data.h"

namespace tumble {

class BlockAllocator;
class BroadPhase;
class Body;
class Fixture;

/// Collision filtering (Section 6.5.2). Two fixtures with the same non-zero groupIndex always collide when it
/// is positive and never when it is negative, whatever their categories; otherwise they collide when each one's
/// categoryBits is in the other's maskBits.
struct Filter {
    uint16_t categoryBits = 0x0001; ///< the categories this fixture belongs to (usually one bit)
    uint16_t maskBits = 0xFFFF;     ///< the categories this fixture collides with
    int16_t groupIndex = 0;         ///< 0: no group; the group takes precedence over the categories
};

/// Everything needed to create a fixture. The shape is cloned, so the definition may live on the stack.
struct FixtureDef {
    /// The shape, cloned into the fixture; must be set, with finite coordinates and radius within maxWorldCoordinate.
    const Shape* shape = nullptr;
    /// Application data: a pointer (the book) or `userData.pointer` (Box2D 2.4).
    FixtureUserData userData;
    /// Coulomb friction coefficient, usually in [0, 1]; must be in [0, maxMaterialCoefficient].
    float friction = 0.2f;
    /// Elasticity, usually in [0, 1]; must be in [0, maxMaterialCoefficient].
    float restitution = 0.0f;
    /// Approach speed (m/s) below which a collision does not bounce (Box2D 2.4); a contact uses the lower of its
    /// two fixtures' thresholds. Must be finite and >= 0.
    float restitutionThreshold = velocityThreshold;
    /// Density (kg/m^2), for the body's mass; must be in [0, maxDensity].
    float density = 0.0f;
    /// A sensor detects overlaps (BeginContact / EndContact) but never produces a collision response.
    bool isSensor = false;
    /// Collision filter.
    Filter filter;
};

/// A fixture's broad-phase entry: one per child of its shape (chains have one per edge).
struct FixtureProxy {
    AABB aabb;
    Fixture* fixture = nullptr;
    int32_t childIndex = 0;
    int32_t proxyId = -1;
};

/// A shape on a body. Created by Body::CreateFixture, destroyed by Body::DestroyFixture or with its body.
class Fixture {
  public:
    Shape::Type GetType() const { return m_shape->GetType(); }
    /// The fixture's own copy of the shape. Changing it does not update the body's mass or the broad-phase.
    Shape* GetShape() { return m_shape; }
    const Shape* GetShape() const { return m_shape; }

    /// Turns the sensor flag on or off; wakes the body. Refused while the world is locked (a contact solved as
    /// touching must not turn into a sensor in the middle of a step).
    void SetSensor(bool sensor);
    bool IsSensor() const { return m_isSensor; }

    /// Sets the collision filter. Existing contacts are re-filtered at the start of the next step, and new
    /// pairs are looked for then too. Refused (error) while the world is locked (World::IsLocked).
    void SetFilterData(const Filter& filter);
    const Filter& GetFilterData() const { return m_filter; }
    /// Re-runs the filter on this fixture's contacts at the next step (as after SetFilterData).
    void Refilter();

    Body* GetBody() { return m_body; }
    const Body* GetBody() const { return m_body; }
    /// The next fixture of the same body, or nullptr.
    Fixture* GetNext() { return m_next; }
    const Fixture* GetNext() const { return m_next; }

    /// Application data: the book's `void*` (converts to and from any pointer) or Box2D 2.4's `.pointer`.
    FixtureUserData& GetUserData() { return m_userData; }
    const FixtureUserData& GetUserData() const { return m_userData; }
    void SetUserData(void* data) { m_userData = data; }

    /// True when the world point p lies inside the shape.
    bool TestPoint(const Vec2& p) const;
    /// Casts a ray at one child of the shape, in world coordinates.
    bool RayCast(RayCastOutput* output, const RayCastInput& input, int32_t childIndex) const;
    /// The shape's mass data for this fixture's density, in body coordinates.
    void GetMassData(MassData* massData) const;

    /// Sets the density (kg/m^2); call Body::ResetMassData afterwards to update the mass. A value outside
    /// [0, maxDensity] is rejected with an error.
    void SetDensity(float density);
    float GetDensity() const { return m_density; }
    float GetFriction() const { return m_friction; }
    /// Sets friction (in [0, maxMaterialCoefficient]); existing contacts keep their mixed value until they are
    /// re-created or reset.
    void SetFriction(float friction);
    float GetRestitution() const { return m_restitution; }
    /// Sets restitution (in [0, maxMaterialCoefficient]); existing contacts keep their mixed value until they are
    /// re-created or reset.
    void SetRestitution(float restitution);
    float GetRestitutionThreshold() const { return m_restitutionThreshold; }
    /// Sets the restitution threshold (m/s); existing contacts keep their mixed value until they are re-created or
    /// reset. A negative or non-finite value is rejected with an error.
    void SetRestitutionThreshold(float threshold);

    /// The fat AABB of one child in the broad-phase (m), as of the last step.
    const AABB& GetAABB(int32_t childIndex) const { return m_proxies[childIndex].aabb; }
    int32_t GetProxyCount() const { return m_proxyCount; }

  private:
    friend class Body;
    friend class World;
    friend class Contact;
    friend class ContactManager;
    friend struct WorldSolver;
    friend struct WorldSnapshot;

    Fixture() = default;
    ~Fixture() = default;

    /// m_liveTag while the fixture exists (as Body's): a destroyed fixture given back to the API is reported.
    static constexpr uint32_t e_liveTag = 0xf1c57e5u;
    bool IsLive() const { return m_liveTag == e_liveTag; }

    void Create(BlockAllocator* allocator, Body* body, const FixtureDef* def);
    void Destroy(BlockAllocator* allocator);
    void CreateProxies(BroadPhase* broadPhase, const Transform& xf);
    void DestroyProxies(BroadPhase* broadPhase);
    /// Moves the proxies to cover the sweep from xf1 to xf2.
    void Synchronize(BroadPhase* broadPhase, const Transform& xf1, const Transform& xf2);
    /// Synchronize's first half, which writes only this fixture's proxies: each proxy's box at xf; true when a
    /// proxy has left its fat AABB (stretched by displacement, m), so that MoveProxies must move it in the tree.
    bool UpdateProxyBoxes(const BroadPhase& broadPhase, const Transform& xf, const Vec2& displacement);
    /// Synchronize's second half, after UpdateProxyBoxes with the same displacement: moves the proxies to the
    /// boxes it computed.
    void MoveProxies(BroadPhase* broadPhase, const Vec2& displacement);

    float m_density = 0.0f;
    Fixture* m_next = nullptr;
    Body* m_body = nullptr;
    Shape* m_shape = nullptr;
    float m_friction = 0.2f;
    float m_restitution = 0.0f;
    float m_restitutionThreshold = velocityThreshold;
    FixtureProxy* m_proxies = nullptr;
    int32_t m_proxyCount = 0;
    Filter m_filter;
    bool m_isSensor = false;
    FixtureUserData m_userData;
    uint32_t m_liveTag = e_liveTag;
};

} // namespace tumble
