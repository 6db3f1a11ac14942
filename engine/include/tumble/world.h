// The world (the book's Section 6.5.1): owns bodies, fixtures, joints and contacts, steps the simulation and
// answers queries. A program may run several worlds at once; a world holds no global state.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "tumble/block_allocator.h"
#include "tumble/body.h"
#include "tumble/contact.h"
#include "tumble/contact_manager.h"
#include "tumble/fixture.h"
#include "tumble/joint.h"
#include "tumble/math.h"
#include "tumble/task_system.h"
#include "tumble/time_step.h"
#include "tumble/world_callbacks.h"

namespace tumble {

class Draw;
struct AABB;
struct BodyDef;
struct JointDef;
struct WorldScratch;
class WorkerPool;
struct SnapshotScratch;

class World {
  public:
    /// A world with the given gravity (m/s^2), e.g. (0, -10).
    explicit World(const Vec2& gravity);
    /// Destroys everything in the world without calling any listener.
    ~World();
    World(const World&) = delete;
    World& operator=(const World&) = delete;

    /// Listeners and hooks; the world does not own them (pass nullptr to remove).
    void SetDestructionListener(DestructionListener* listener) { m_destructionListener = listener; }
    /// Replaces the default filter (the book's category/mask/group rules); nullptr restores the default.
    void SetContactFilter(ContactFilter* filter);
    void SetContactListener(ContactListener* listener) { m_contactManager.m_contactListener = listener; }
    void SetDebugDraw(Draw* debugDraw) { m_debugDraw = debugDraw; }
    /// Draws the world through the debug draw set by SetDebugDraw, as its flags select.
    void DebugDraw();

    /// Creates a body. Returns nullptr (with an error) for a bad definition or while the world is locked.
    Body* CreateBody(const BodyDef* def);
    /// Destroys a body with its fixtures, joints and contacts (EndContact for touching contacts; the destruction
    /// listener hears of the joints and fixtures). The world is locked while those callbacks run: they may not
    /// create or destroy anything. Refused while the world is locked, and for a body already destroyed (reported
    /// as long as its memory has not been reused: docs/api-contract.md).
    void DestroyBody(Body* body);
    /// Creates a joint; returns nullptr (with an error) for a bad definition (a destroyed body; a gear whose
    /// joints are not in this world) or while the world is locked.
    Joint* CreateJoint(const JointDef* def);
    /// Destroys a joint, and first any gear joint built on it (the destruction listener hears of the gears).
    /// Refused while the world is locked, and for a joint that is not in this world (already destroyed).
    void DestroyJoint(Joint* joint);

    /// Advances the world by timeStep seconds (the book's 1/60 s, 8 and 3): collision, the soft step, continuous
    /// collision. timeStep is 0 (collision only) or in [minTimeStep, maxTimeStep] (settings.h); anything else is
    /// refused. The world is locked for the whole call, the contact filter's ShouldCollide included.
    /// The solver has no separate velocity and position phases any more (docs/dynamics.md): the velocity
    /// iterations choose the substeps, max(1, (velocityIterations + 1) / 2) (8 gives 4), capped at maxSubStepCount
    /// (any count above 2 * maxSubStepCount costs the same), and positionIterations is checked but drives nothing.
    void Step(float timeStep, int32_t velocityIterations, int32_t positionIterations);
    /// Box2D v3's spelling: timeStep seconds in subStepCount substeps (4 is the usual value; at most
    /// maxSubStepCount).
    void Step(float timeStep, int32_t subStepCount);
    /// The most substeps one Step takes.
    static constexpr int32_t maxSubStepCount = 64;
    /// Zeroes the forces on all bodies (Step does it itself unless SetAutoClearForces(false)).
    void ClearForces();

    /// Calls callback->ReportFixture for every fixture whose fat AABB overlaps aabb. The world is locked during
    /// the callbacks (no creating, destroying or moving bodies: record them and act after the query). A box
    /// with non-finite or inverted bounds is reported and queries nothing.
    void QueryAABB(QueryCallback* callback, const AABB& aabb) const;
    /// Casts the ray p1->p2 and calls callback->ReportFixture for each fixture hit, clipped by its return value.
    /// The world is locked during the callbacks, as for QueryAABB. Non-finite points are reported; nothing is cast.
    void RayCast(RayCastCallback* callback, const Vec2& point1, const Vec2& point2) const;

    Body* GetBodyList() { return m_bodyList; }
    const Body* GetBodyList() const { return m_bodyList; }
    Joint* GetJointList() { return m_jointList; }
    const Joint* GetJointList() const { return m_jointList; }
    /// All contacts (touching or not); check Contact::IsTouching.
    Contact* GetContactList() { return m_contactManager.m_contactList; }
    const Contact* GetContactList() const { return m_contactManager.m_contactList; }

    void SetAllowSleeping(bool flag);
    bool GetAllowSleeping() const { return m_allowSleep; }
    void SetWarmStarting(bool flag) { m_warmStarting = flag; }
    bool GetWarmStarting() const { return m_warmStarting; }
    void SetContinuousPhysics(bool flag) { m_continuousPhysics = flag; }
    bool GetContinuousPhysics() const { return m_continuousPhysics; }
    /// Box2D 2.x's debugging aid (one time-of-impact event per step). Kept for source compatibility: continuous
    /// collision no longer sub-steps, so it changes nothing.
    void SetSubStepping(bool flag) { m_subStepping = flag; }
    bool GetSubStepping() const { return m_subStepping; }

    int32_t GetProxyCount() const;
    int32_t GetBodyCount() const { return m_bodyCount; }
    int32_t GetJointCount() const { return m_jointCount; }
    int32_t GetContactCount() const { return m_contactManager.m_contactCount; }
    int32_t GetTreeHeight() const;
    int32_t GetTreeBalance() const;
    float GetTreeQuality() const;

    /// The contacts' softness: stiffness (Hz, capped at a quarter of the substep rate; default 30), damping ratio
    /// (default 10) and the fastest speed at which overlap is pushed out (m/s, default 3). The frequency must be in
    /// [minSpringHertz, maxSpringHertz], the ratio in (0, maxDampingRatio] and the speed in (0, maxBodySpeed]
    /// (settings.h); anything else is rejected.
    void SetContactTuning(float hertz, float dampingRatio, float pushSpeed);
    /// The softness of rigid joint rows: stiffness (Hz, default 60) and damping ratio (default 2), in the ranges of
    /// SetContactTuning. Joints with a spring (frequencyHz > 0) use their own.
    void SetJointTuning(float hertz, float dampingRatio);
    /// Approach speed below which collisions do not bounce (m/s, default 1): sets the threshold of every fixture in
    /// the world and of their contacts (Box2D 2.2's b2_velocityThreshold as a setting). Fixtures created later take
    /// FixtureDef::restitutionThreshold. Must be finite and >= 0.
    void SetRestitutionThreshold(float speed);
    float GetRestitutionThreshold() const { return m_restitutionThreshold; }
    /// Diagnostics: solve contacts with the portable lane code instead of the SSE2 / AVX2 intrinsics. The same
    /// arithmetic at the same width: it gives the same bits, only slower. For tests and comparisons.
    void SetPortableLanes(bool flag) { m_portableLanes = flag; }
    bool GetPortableLanes() const { return m_portableLanes; }

    /// Runs the step's parallel stages on workerCount workers: the calling thread and workerCount - 1 threads of a
    /// pool the world owns (started here, stopped by the next call or the world's destructor). 1, the default,
    /// runs everything on the calling thread. The result is the same bits for any count (docs/threads.md); the
    /// listeners are still called on the calling thread. workerCount must be in [1, maxWorkers]; refused while the
    /// world is locked. In a WebAssembly build without threads the stages are split the same way and run on the
    /// calling thread. Replaces a task system given to SetTaskSystem.
    void SetWorkerCount(int32_t workerCount);
    /// The workers the step's stages are split for (1 unless SetWorkerCount or SetTaskSystem said otherwise).
    int32_t GetWorkerCount() const { return m_taskSystem.workerCount; }
    /// Runs the step's parallel stages on the application's own job system (task_system.h) instead of a pool of
    /// the world's. Both callbacks must be set and workerCount in [1, maxWorkers]; refused while locked. Stops the
    /// world's pool, if it had one.
    void SetTaskSystem(const TaskSystem& system);

    /// Gravity (m/s^2). A non-finite value or a component beyond +-maxGravity is rejected.
    void SetGravity(const Vec2& gravity);
    Vec2 GetGravity() const { return m_gravity; }

    /// True while the world runs a callback: everything in World::Step (the contact filter and listener), the
    /// destruction listener, EndContact from DestroyBody / DestroyFixture / SetEnabled / SetType, and the
    /// QueryAABB and RayCast callbacks. Creating, destroying, moving (SetTransform) and changing bodies' types,
    /// mass or enabled state are refused then, with an error naming the callback (docs/api-contract.md).
    bool IsLocked() const { return m_locked; }
    void SetAutoClearForces(bool flag) { m_clearForces = flag; }
    bool GetAutoClearForces() const { return m_clearForces; }

    /// Moves the world origin to newOrigin, for large worlds: every position p becomes p - newOrigin. newOrigin
    /// must be finite and within +-maxWorldCoordinate; refused while the world is locked.
    void ShiftOrigin(const Vec2& newOrigin);

    const ContactManager& GetContactManager() const { return m_contactManager; }
    /// Timings of the last Step.
    const Profile& GetProfile() const { return m_profile; }
    /// This world's distance and time-of-impact counters since creation or the last reset (Box2D 2.4's
    /// b2_gjkCalls ... b2_toiRootMaxIters, which 2.4 keeps in globals).
    const CollisionStatistics& GetStatistics() const { return m_contactManager.m_statistics; }
    void ResetStatistics() { m_contactManager.m_statistics = CollisionStatistics{}; }

    /// Appends a human-readable description of the whole world state (bodies, fixtures, shapes, joints) to out,
    /// for bug reports. The engine does no I/O: print or save the string yourself.
    void Dump(std::string* out) const;
    /// The same text, line by line, to a callback.
    void Dump(void (*printLine)(const char* line, void* context), void* context) const;
    /// A 64-bit hash of the simulation state (every body's transform, sweep and velocities, bit for bit, and the
    /// contacts' impulses): equal hashes mean identical runs (determinism checks).
    uint64_t Hash() const;

    /// A snapshot of the simulation state (docs/snapshots.md): a compact, versioned binary blob with a checked
    /// header. It holds every body's pose, velocities, sleep timer, flags, forces and mass, the fixtures' materials
    /// and filters, the joints' parameters and impulses, the contacts in the contact manager's order with their
    /// points' ids and warm-start impulses, and the broad-phase tree and move buffer. withDefinitions adds the
    /// bodies' shapes and the joints' types and links, so that CreateFromState can make a new world from the blob
    /// (RestoreState skips them). Refused (empty blob, with an error) while the world is locked.
    std::vector<uint8_t> SaveState(bool withDefinitions = false) const;
    /// SaveState into *blob, reusing its memory: a loop that saves every frame into the same vectors (rollback)
    /// allocates nothing once they have grown. False (blob emptied, with an error) when refused or blob is null.
    bool SaveState(std::vector<uint8_t>* blob, bool withDefinitions = false) const;
    /// Restores a blob of SaveState into this world, which must have the same shape as the world that saved it:
    /// the same bodies, fixtures (shape types and child counts) and joints (types and bodies), created in the same
    /// order. Stepping on then gives the same bits as the saved world stepping on. Everything is checked before
    /// anything is written: a truncated, corrupt, foreign or other-version blob, or one of another shape, is
    /// reported and leaves the world unchanged (returns false). No listener is called. Refused while the world is
    /// locked.
    bool RestoreState(const uint8_t* data, std::size_t size);
    bool RestoreState(const std::vector<uint8_t>& blob) { return RestoreState(blob.data(), blob.size()); }
    /// A new world made from a blob saved with definitions (SaveState(true)): its bodies, fixtures and joints are
    /// created as the blob describes, then its state is restored, so it steps on as the saved world does. nullptr
    /// (with an error) for a bad blob or one without definitions. User data, listeners, the contact filter and the
    /// debug draw are not in a blob: set them again.
    static std::unique_ptr<World> CreateFromState(const uint8_t* data, std::size_t size);
    static std::unique_ptr<World> CreateFromState(const std::vector<uint8_t>& blob) {
        return CreateFromState(blob.data(), blob.size());
    }

  private:
    friend class Body;
    friend class Fixture;
    friend class ContactManager;
    friend class FixedStepDriver;
    friend struct WorldSolver;
    friend class CallbackLock;
    friend struct WorldSnapshot;

    /// The step after the narrow phase: the soft step, sleep, continuous collision, the broad-phase update.
    void Solve(float timeStep, int32_t subStepCount);
    /// Reports the misuse of `call` during Step; true when the call must be refused.
    bool RefuseWhenLocked(const char* call) const;
    /// True when joint is in this world's joint list (a destroyed joint's memory may be back with the heap, so
    /// the list, not the joint, is asked).
    bool HasJoint(const Joint* joint) const;
    /// Destroys a joint known to be in this world, and first the gears that depend on it (the listener is told).
    void DestroyJointAndGears(Joint* joint);

    BlockAllocator m_blockAllocator;
    ContactManager m_contactManager;
    ContactFilter m_defaultFilter;
    WorldScratch* m_scratch;                              // per-step buffers, reused from step to step
    mutable SnapshotScratch* m_snapshotScratch = nullptr; // SaveState's and RestoreState's buffers, made on first use

    Body* m_bodyList = nullptr;
    /// The same bodies in an array (Body::m_worldIndex is each one's place), for the step's walks: an array lets
    /// the reads of consecutive bodies overlap, a list makes each wait for the last.
    std::vector<Body*> m_bodies;
    Joint* m_jointList = nullptr;
    int32_t m_bodyCount = 0;
    int32_t m_jointCount = 0;

    Vec2 m_gravity;
    bool m_allowSleep = true;

    DestructionListener* m_destructionListener = nullptr;
    Draw* m_debugDraw = nullptr;

    float m_inv_dt0 = 0.0f; // the previous step's 1/dt, for warm-start rescaling
    bool m_newContacts = false;
    // Set by CallbackLock around every callback (queries are const, hence mutable); m_lockedBy names it.
    mutable bool m_locked = false;
    mutable const char* m_lockedBy = nullptr;
    bool m_clearForces = true;
    bool m_warmStarting = true;
    bool m_continuousPhysics = true;
    bool m_subStepping = false;
    bool m_portableLanes = false;
    TaskSystem m_taskSystem;            // workerCount 1: no parallel stages
    WorkerPool* m_workerPool = nullptr; // SetWorkerCount's pool, owned

    float m_contactHertz = 30.0f;
    float m_contactDampingRatio = 10.0f;
    float m_contactPushSpeed = 3.0f;
    float m_jointHertz = 60.0f;
    float m_jointDampingRatio = 2.0f;
    float m_restitutionThreshold = velocityThreshold;

    Profile m_profile;
};

} // namespace tumble
