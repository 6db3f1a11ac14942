// Contacts (the book's Sections 6.3 and 8.1-8.2): one per pair of fixture children whose fat AABBs overlap,
// created and destroyed by the broad-phase, with the manifold the narrow phase computes each step.
#pragma once

#include <cstdint>

#include "tumble/collision.h"
#include "tumble/math.h"

namespace tumble {

class Body;
class Contact;
class ContactListener;
class Fixture;
class BlockAllocator;

/// Friction mixing: the geometric mean, so that a frictionless fixture makes any contact frictionless.
inline float MixFriction(float friction1, float friction2) {
    return std::sqrt(friction1 * friction2);
}
/// Restitution mixing: the larger one, so that a bouncy ball bounces on anything.
inline float MixRestitution(float restitution1, float restitution2) {
    return restitution1 > restitution2 ? restitution1 : restitution2;
}
/// Restitution threshold mixing (Box2D 2.4): the lower one, so that either fixture can ask for bounces at low speed.
inline float MixRestitutionThreshold(float threshold1, float threshold2) {
    return threshold1 < threshold2 ? threshold1 : threshold2;
}

/// A link in a body's contact list: one contact and the body on its other side.
struct ContactEdge {
    Body* other = nullptr;
    Contact* contact = nullptr;
    ContactEdge* prev = nullptr;
    ContactEdge* next = nullptr;
};

/// A potential or actual contact between two fixture children. The world owns contacts: a program only reads
/// them (and may disable them for one step in PreSolve).
class Contact {
  public:
    /// The manifold in local coordinates (Table 8.1).
    Manifold* GetManifold() { return &m_manifold; }
    const Manifold* GetManifold() const { return &m_manifold; }
    /// The manifold in world coordinates: normal from A to B, points and separations.
    void GetWorldManifold(WorldManifold* worldManifold) const;

    /// True when the shapes touch (the manifold has points, or a sensor overlaps).
    bool IsTouching() const { return (m_flags & e_touchingFlag) != 0; }
    /// Disables the contact for the current step only (call it in PreSolve); re-enabled at the next update.
    void SetEnabled(bool flag) {
        if (flag)
            m_flags |= e_enabledFlag;
        else
            m_flags &= ~e_enabledFlag;
    }
    bool IsEnabled() const { return (m_flags & e_enabledFlag) != 0; }

    /// The next contact in the world's list, or nullptr.
    Contact* GetNext() { return m_next; }
    const Contact* GetNext() const { return m_next; }

    Fixture* GetFixtureA() { return m_fixtureA; }
    const Fixture* GetFixtureA() const { return m_fixtureA; }
    int32_t GetChildIndexA() const { return m_indexA; }
    Fixture* GetFixtureB() { return m_fixtureB; }
    const Fixture* GetFixtureB() const { return m_fixtureB; }
    int32_t GetChildIndexB() const { return m_indexB; }

    /// Overrides the mixed friction (persists until ResetFriction or the contact is re-created). Must be in
    /// [0, maxMaterialCoefficient]; anything else is refused with an error (unchanged).
    void SetFriction(float friction);
    float GetFriction() const { return m_friction; }
    void ResetFriction();
    /// Overrides the mixed restitution; in [0, maxMaterialCoefficient] or refused.
    void SetRestitution(float restitution);
    float GetRestitution() const { return m_restitution; }
    void ResetRestitution();
    /// Overrides the mixed restitution threshold (m/s); finite and >= 0 or refused.
    void SetRestitutionThreshold(float threshold);
    float GetRestitutionThreshold() const { return m_restitutionThreshold; }
    void ResetRestitutionThreshold();
    /// A surface speed along the tangent (m/s), for conveyor belts; finite and within +-maxBodySpeed or refused.
    void SetTangentSpeed(float speed);
    float GetTangentSpeed() const { return m_tangentSpeed; }

    /// Computes the manifold for the current transforms of both bodies (the shape-pair function).
    void Evaluate(Manifold* manifold, const Transform& xfA, const Transform& xfB) const {
        m_evaluate(manifold, m_shapeA, m_indexA, m_shapeB, m_indexB, xfA, xfB, 0.0f);
    }

  private:
    friend class World;
    friend class ContactManager;
    friend class Body;
    friend class Fixture;
    friend struct WorldSolver;
    friend class ContactSolver;
    friend struct WorldSnapshot;

    /// The narrow-phase function of one shape pair (a table entry, so no virtual call per contact).
    using EvaluateFunction = void (*)(Manifold* manifold, const Shape* shapeA, int32_t indexA, const Shape* shapeB,
                                      int32_t indexB, const Transform& xfA, const Transform& xfB, float margin);

    enum Flags : uint32_t {
        e_islandFlag = 0x0001,   // already in an island this step
        e_touchingFlag = 0x0002, // the manifold has points
        e_enabledFlag = 0x0004,  // PreSolve did not disable it
        e_filterFlag = 0x0008,   // re-run the contact filter (SetFilterData)
        e_bulletHitFlag = 0x0010,
        e_toiFlag = 0x0020,          // m_toi is valid for this step
        e_sensorFlag = 0x0040,       // one fixture is a sensor (kept here so the solver does not chase the fixtures)
        e_solverPointsFlag = 0x0080, // the solver's manifold has points (here, in the first cache line, for the
                                     // island search, which skips the many contacts that have none)
        e_wasTouchingFlag = 0x0100,  // touching before the last UpdateManifold (for ReportUpdate)
    };

    /// Creates the contact for a pair, swapping the fixtures into the order the shape-pair table wants; nullptr
    /// for pairs that never collide (edge against edge or chain).
    static Contact* Create(Fixture* fixtureA, int32_t indexA, Fixture* fixtureB, int32_t indexB,
                           BlockAllocator* allocator);
    static void Destroy(Contact* contact, BlockAllocator* allocator);
    /// True when Create keeps fixtures of these shape types in this order (a snapshot's contacts must be in it).
    static bool IsCreatedOrder(int32_t typeA, int32_t typeB);
    /// True when both shapes are of one type (read from the pair function: no shape is touched).
    bool HasEqualShapeTypes() const;

    Contact() = default;
    ~Contact() = default;

    /// The narrow phase's first half, which touches only this contact and so may run on any thread: updates the
    /// manifolds and the touching flag, matching the impulses of persisting points (warm starting), and keeps
    /// the touching flag it had (e_wasTouchingFlag). speculativeTime (s) scales the speculative margin; stepIndex
    /// (ContactManager::m_stepIndex) says whether a resting polygon pair searches its separating axis this step or
    /// re-clips the features it had. Sensor overlap tests count into *statistics. When oldManifold is not null it
    /// receives the manifold before.
    void UpdateManifold(float speculativeTime, uint32_t stepIndex, CollisionStatistics* statistics,
                        Manifold* oldManifold);
    /// The second half, on the stepping thread: wakes the bodies when touching began or ended, and tells the
    /// listener (if any) of Begin/End/PreSolve; oldManifold is the one UpdateManifold gave (for PreSolve).
    void ReportUpdate(ContactListener* listener, const Manifold& oldManifold);

    // The fields in four 64-byte cache lines first (with 64-bit pointers; a contact's block is line-aligned:
    // BlockAllocator's chunks are, and its 384-byte size class is six lines), each read or written whole by the
    // passes over contacts:
    // line 0, what the narrow phase reads of every contact: the flags, the bodies (the fixtures' own, kept here for
    // fewer pointer hops), the proxies' pair key and the shapes with their radii.
    uint32_t m_flags = 0;
    int32_t m_managerIndex = -1; // place in ContactManager::m_contacts
    Body* m_bodyA = nullptr;
    Body* m_bodyB = nullptr;
    uint64_t m_pairKey = 0; // PairSet::Key of its two proxies, for the contact manager's pair set
    const Shape* m_shapeA = nullptr;
    const Shape* m_shapeB = nullptr;
    EvaluateFunction m_evaluate = nullptr;
    float m_radiusA = 0.0f;
    float m_radiusB = 0.0f;
    // Lines 1 and 2, what the narrow phase updates and the solver stores its impulses into.
    Manifold m_manifold{};       // the touching points: what the program sees
    Manifold m_solverManifold{}; // the touching and the speculative points: what the solver sees
    // Line 3: with line 2, all the solver's preparation reads of a contact whose bodies are both in the awake set.
    WorldManifold m_worldManifold; // m_solverManifold in world space at this step's transforms, for the solver
    float m_friction = 0.0f;
    float m_restitution = 0.0f;
    float m_restitutionThreshold = 0.0f;
    float m_tangentSpeed = 0.0f;
    int32_t m_indexA = 0;
    int32_t m_indexB = 0;
    int32_t m_toiCount = 0;
    float m_toi = 1.0f;
    // The links, read when a body's contacts are walked, and the fixtures.
    Contact* m_prev = nullptr;
    Contact* m_next = nullptr;
    ContactEdge m_nodeA;
    ContactEdge m_nodeB;
    Fixture* m_fixtureA = nullptr;
    Fixture* m_fixtureB = nullptr;
    int32_t m_toiCandidate = -1; // index in the step's time-of-impact candidates, -1 when it can have no event
};

} // namespace tumble
