// World::SaveState / RestoreState (docs/snapshots.md): the state a step reads, written compactly, and read back
// into a world of the same shape. Restoring reads the blob twice with the same code: a first pass checks every
// section against the target world and writes nothing, a second applies it, so a bad blob leaves the world as it
// was.
#include <cstdlib>
#include <cstring>
#include <memory>
#include <new>
#include <utility>
#include <vector>

#include "../common/prefetch.h"
#include "../common/range_checks.h"
#include "../joints/joint_state.h"
#include "body_category.h"
#include "snapshot_format.h"
#include "tumble/block_allocator.h"
#include "tumble/body.h"
#include "tumble/chain_shape.h"
#include "tumble/circle_shape.h"
#include "tumble/contact.h"
#include "tumble/edge_shape.h"
#include "tumble/error.h"
#include "tumble/fixture.h"
#include "tumble/joint.h"
#include "tumble/polygon_shape.h"
#include "tumble/world.h"
#include "world_scratch.h"

namespace tumble {

using snapshot::maxPackedBytes;
using snapshot::maxVarBytes;
using snapshot::Reader;
using snapshot::RecordWriter;
using snapshot::Writer;

namespace {

constexpr const char* restoreCall = "World::RestoreState";

// World switches.
enum : uint32_t {
    e_worldAllowSleep = 1u << 0,
    e_worldWarmStarting = 1u << 1,
    e_worldContinuous = 1u << 2,
    e_worldSubStepping = 1u << 3,
    e_worldClearForces = 1u << 4,
    e_worldNewContacts = 1u << 5,
    e_worldPortableLanes = 1u << 6,
};

// A body record's presence bits (after the two bits of its type).
enum : uint32_t {
    e_bodyMass = 1u << 2,       // the mass record differs from the previous body's
    e_bodyParameters = 1u << 3, // damping and gravity scale differ from the previous body's
    e_bodyPosition = 1u << 4,   // the origin is not c - q * localCenter
    e_bodyVelocity = 1u << 5,   // velocities are not all +0
    e_bodySleepTime = 1u << 6,  // sleep time is not +0
    e_bodyForce = 1u << 7,      // force and torque are not all +0
    e_bodyKnownBits = (1u << 8) - 1,
};
constexpr uint32_t bodyFlagBits = 0x7fu; // Body::Flags

// A fixture record's header.
enum : uint32_t {
    e_fixtureParameters = 1u << 2, // material, density, sensor and filter differ from the previous fixture's
    e_fixtureSensor = 1u << 3,
    e_fixtureKnownBits = (1u << 4) - 1,
};

// A contact record's header byte. Its low five bits name the point pattern and the pair's proxy distance among
// the last few the contacts used (a pile's contacts cycle through a few kinds): the large pyramid names all but
// 0.2 % of its patterns and 1.6 % of its distances so, where writing them took three bytes a contact.
enum : uint32_t {
    e_contactPatternBits = 7u,    // the point pattern's place in the recent patterns; 7: a new one follows
    e_contactDistanceShift = 3,   // the proxy distance's place in the recent distances; 3: a new one follows
    e_contactSameFlags = 1u << 5, // the contact's flags are the previous contact's (no flags byte)
    e_contactNextIndex = 1u << 6, // its place in the manager's array is the previous contact's + 1
    e_contactExtras = 1u << 7,    // an extras byte follows
    e_contactKnownBits = 0xffu,
};
// A contact's extras byte: what a pile's contacts seldom have.
enum : uint32_t {
    e_contactMaterial = 1u << 0, // friction, restitution, threshold or tangent speed differ from the previous
    e_contactGeometry = 1u << 1, // no awake body: the manifolds' geometry and the world manifold follow
    e_contactKnownExtras = 3u,
};
// A point pattern's kind byte.
enum : uint32_t {
    e_patternSubset = 1u << 0,  // the program's manifold is a subset of the solver's (the counts' mask says which)
    e_patternWideIds = 1u << 1, // point ids do not fit a byte
    e_patternAIsHigh = 1u << 2, // fixture A's proxy is the pair's higher id
    e_patternKnownBits = 7u,
};
constexpr int recentPatterns = 7;
constexpr int recentDistances = 3;
constexpr uint32_t contactFlagBits = 0xffu; // Contact::Flags
/// The longest contact record: header, extras and flags bytes, a new pattern (kind, counts, ids), the pair, the
/// array place, the material, each solver point's impulses, the program's manifold when it is not a subset, and the
/// geometry of a resting contact.
constexpr std::size_t contactRecordBytes =
    3 + static_cast<std::size_t>(2 + maxManifoldPoints * 4) + 3 * snapshot::maxVarBytes + 4 * 4 +
    maxManifoldPoints * 2 * snapshot::maxPackedBytes + (1 + 4 * 4 + maxManifoldPoints * 5 * 4) +
    (4 * 4 + maxManifoldPoints * 2 * 4) + (2 * 4 + maxManifoldPoints * 3 * 4);

/// Values the last records used, the most recent first: a record names one by its place instead of writing it
/// again. The writer and the reader keep the same list (Use after every record).
template <typename T, int n>
struct RecentValues {
    T values[static_cast<std::size_t>(n)] = {};
    /// The value's place, or n when it is not in the list.
    int Find(const T& v) const {
        for (int i = 0; i < n; ++i)
            if (values[i] == v) return i;
        return n;
    }
    /// Moves the value at place k to the front; k == n puts a new value there, dropping the oldest.
    void Use(int k, const T& v) {
        for (int i = k < n ? k : n - 1; i > 0; --i)
            values[i] = values[i - 1];
        values[0] = v;
    }
};

/// What a contact's points are, apart from their impulses: the counts byte (solver and program point counts, the
/// manifold type, the subset mask), the kind bits and the solver points' ids (0 past the count).
struct PointPattern {
    uint32_t counts = 0;
    uint32_t kind = 0;
    uint32_t ids[maxManifoldPoints] = {0, 0};
    // Sixteen bytes without padding: compared in one go (Save looks a pattern up among the recent ones per contact).
    bool operator==(const PointPattern& o) const { return std::memcmp(this, &o, sizeof(PointPattern)) == 0; }
};
static_assert(sizeof(PointPattern) == 16, "a point pattern is four 32-bit words, no padding");

// The streams of packed floats (Writer::Packed): each field is predicted by the same field of the previous body,
// leaf or contact point.
enum Stream : int {
    s_qs,
    s_qc,
    s_cx,
    s_cy,
    s_angle,
    s_px,
    s_py,
    s_vx,
    s_vy,
    s_w,
    s_sleep,
    s_fx,
    s_fy,
    s_torque, // bodies
    s_lowerX,
    s_lowerY,
    s_upperX,
    s_upperY, // fat AABBs
    s_normal0,
    s_normal1,
    s_tangent0,
    s_tangent1, // impulses by point
    s_streamCount
};

uint32_t ZigZag(int32_t v) {
    return (static_cast<uint32_t>(v) << 1) ^ static_cast<uint32_t>(v >> 31);
}
int32_t UnZigZag(uint32_t v) {
    return static_cast<int32_t>((v >> 1) ^ (0u - (v & 1u)));
}

bool SameBits(float a, float b) {
    uint32_t x, y;
    std::memcpy(&x, &a, sizeof x);
    std::memcpy(&y, &b, sizeof y);
    return x == y;
}
bool SameBits(const Vec2& a, const Vec2& b) {
    return SameBits(a.x, b.x) && SameBits(a.y, b.y);
}
bool IsPlusZero(float a) {
    return SameBits(a, 0.0f);
}

/// The mass record of a body: compared bit for bit with the previous body's, so a pile of equal boxes stores it once.
struct MassRecord {
    float mass = 0.0f, invMass = 0.0f, I = 0.0f, invI = 0.0f;
    Vec2 localCenter;
    float minExtent = 0.0f, maxExtent = 0.0f;
    bool operator==(const MassRecord& o) const {
        return SameBits(mass, o.mass) && SameBits(invMass, o.invMass) && SameBits(I, o.I) && SameBits(invI, o.invI) &&
               SameBits(localCenter, o.localCenter) && SameBits(minExtent, o.minExtent) &&
               SameBits(maxExtent, o.maxExtent);
    }
};

struct BodyParameters {
    float linearDamping = 0.0f, angularDamping = 0.0f, gravityScale = 1.0f;
    bool operator==(const BodyParameters& o) const {
        return SameBits(linearDamping, o.linearDamping) && SameBits(angularDamping, o.angularDamping) &&
               SameBits(gravityScale, o.gravityScale);
    }
};

struct FixtureParameters {
    float friction = 0.2f, restitution = 0.0f, threshold = velocityThreshold, density = 0.0f;
    bool sensor = false;
    Filter filter;
    bool operator==(const FixtureParameters& o) const {
        return SameBits(friction, o.friction) && SameBits(restitution, o.restitution) &&
               SameBits(threshold, o.threshold) && SameBits(density, o.density) && sensor == o.sensor &&
               filter.categoryBits == o.filter.categoryBits && filter.maskBits == o.filter.maskBits &&
               filter.groupIndex == o.filter.groupIndex;
    }
};

/// A point id in one byte when its features fit (indices below 8, types 0 or 1: every polygon and circle).
bool IdFitsByte(const ContactID& id) {
    return id.cf.indexA < 8 && id.cf.indexB < 8 && id.cf.typeA <= 1 && id.cf.typeB <= 1;
}
uint32_t IdByte(const ContactID& id) {
    return uint32_t(id.cf.indexA) | (uint32_t(id.cf.indexB) << 3) | (uint32_t(id.cf.typeA) << 6) |
           (uint32_t(id.cf.typeB) << 7);
}
/// The predictor slot of a first point's features: its id byte, or one slot for ids that do not fit a byte.
constexpr std::size_t featureKeys = 257;
std::size_t FeatureKey(const ContactID& id) {
    return IdFitsByte(id) ? IdByte(id) : 256u;
}

ContactID IdFromByte(uint32_t b) {
    ContactID id;
    id.cf.indexA = static_cast<uint8_t>(b & 7u);
    id.cf.indexB = static_cast<uint8_t>((b >> 3) & 7u);
    id.cf.typeA = static_cast<uint8_t>((b >> 6) & 1u);
    id.cf.typeB = static_cast<uint8_t>((b >> 7) & 1u);
    return id;
}

/// True when the program's manifold holds a subset of the solver manifold's points, in order, with the same ids
/// and impulses and the same header: then a mask of the solver's points says which.
bool SubsetMask(const Manifold& solver, const Manifold& touching, uint32_t* mask) {
    *mask = 0;
    if (touching.type != solver.type || !SameBits(touching.localNormal, solver.localNormal) ||
        !SameBits(touching.localPoint, solver.localPoint))
        return false;
    int32_t j = 0;
    for (int32_t k = 0; k < touching.pointCount; ++k) {
        const ManifoldPoint& t = touching.points[k];
        while (j < solver.pointCount && solver.points[j].id.key != t.id.key)
            ++j;
        if (j == solver.pointCount) return false;
        const ManifoldPoint& s = solver.points[j];
        if (!SameBits(s.normalImpulse, t.normalImpulse) || !SameBits(s.tangentImpulse, t.tangentImpulse) ||
            !SameBits(s.localPoint, t.localPoint))
            return false;
        *mask |= 1u << j;
        ++j;
    }
    return true;
}

} // namespace

/// What the checking pass learns of each tree node.
struct NodeInfo {
    Fixture* fixture = nullptr; // the target's fixture of a leaf (its proxies may not exist yet)
    int32_t child = 0;          // and the fixture's child
    int32_t body = -1;          // the fixture's body, by list position
    uint8_t state = 0;          // 0 unseen, 1 internal, 2 leaf, 3 free
    uint8_t claimed = 0;        // a fixture child claimed this leaf (2: in the move buffer, while it is read)
    uint8_t category = 0;       // a leaf's body type bit as the blob has it (the tree's categories)
    uint8_t shape = 0;          // a leaf's shape type
};

/// A body as the checking pass decoded it, for the applying pass.
struct BodyRecord {
    Rot q;
    Vec2 p, c;
    float a = 0.0f;
    Vec2 v;
    float omega = 0.0f, sleepTime = 0.0f;
    Vec2 force;
    float torque = 0.0f;
    uint32_t mass = 0, parameters = 0; // in SnapshotScratch::masses and bodyParameters
    uint32_t flags = 0, type = 0;
};

/// A fixture's record: its parameters and its proxies.
struct FixtureRecord {
    uint32_t parameters = 0; // in SnapshotScratch::fixtureParameters
    uint32_t proxyCount = 0;
    uint32_t firstProxy = 0; // in SnapshotScratch::fixtureProxies
};

/// A contact as the checking pass decoded it, for the applying pass.
struct ContactRecord {
    uint64_t key = 0;   // the proxy pair
    int32_t index = 0;  // the place in the manager's array
    uint32_t flags = 0; // Contact::Flags
    PointPattern pattern;
    uint32_t material = 0; // in SnapshotScratch::materials
    uint32_t extra = 0;    // in SnapshotScratch::contactExtras, or noExtra
    float normal[maxManifoldPoints] = {0.0f, 0.0f};
    float tangent[maxManifoldPoints] = {0.0f, 0.0f};
};
constexpr uint32_t noExtra = 0xffffffffu;

/// What few contacts have: the program's manifold when it is not the subset of the solver's, and the geometry of
/// one with no awake body.
struct ContactExtra {
    Manifold touching;
    bool hasGeometry = false;
    Vec2 localNormal, localPoint;
    Vec2 pointLocal[maxManifoldPoints];
    WorldManifold world;
};

struct ContactMaterial {
    float friction = 0.0f, restitution = 0.0f, threshold = 0.0f, tangentSpeed = 0.0f;
};

/// What the checking pass learns and the applying pass reuses, and Save's lists: kept by the world from call to
/// call (World::m_snapshotScratch), so a rollback loop does not allocate them every time.
/// One broad-phase tree as the checking pass built it in a pool of its own, which the applying pass swaps in (then
/// it holds the world's old pool).
struct StagedTree {
    std::vector<int32_t> preorder; // the tree's nodes in the blob's order
    TreeNode* nodes = nullptr;
    void** userData = nullptr;
    uint32_t capacity = 0;
    uint32_t nodeCount = 0;
    int32_t root = nullNode;
    int32_t freeList = nullNode;
    int32_t leafCount = 0;
    StagedTree() = default;
    StagedTree(const StagedTree&) = delete;
    StagedTree& operator=(const StagedTree&) = delete;
    ~StagedTree() {
        std::free(nodes);
        std::free(userData);
    }
};

struct SnapshotScratch {
    std::vector<NodeInfo> node; // per tree node, by proxy id (both trees: 2 * node + tree)
    StagedTree trees[proxyTreeCount];
    std::vector<int32_t> stack;
    std::vector<int32_t> childrenSeen;
    std::vector<uint8_t> managerPlaceUsed;
    std::vector<Body*> bodies; // the target's bodies in list order
    std::vector<Joint*> joints;
    std::vector<const Contact*> byAge;          // Save: the contacts oldest first
    std::vector<int32_t> positionOfIndex;       // Save: list position by array index
    std::vector<const Body*> saveBodies;        // Save: the bodies in list order
    std::vector<std::size_t> definitionOffsets; // CreateFromState: where each body definition starts
    std::vector<uint32_t> definitionJoints;     // CreateFromState: each joint's type, bodies and gear joints
    uint32_t streams[s_streamCount] = {};       // the packed floats' predictions of the pass under way
    uint32_t featureNormal[featureKeys] = {};   // the first points' impulses by their features, likewise
    uint32_t featureTangent[featureKeys] = {};
    PairSet pairs;                       // the checking pass's set of the contacts' pairs, then the contact manager's
    bool samePairs = false;              // the blob's contacts have the world's pairs, place by place: no set was made
    std::vector<ContactRecord> contacts; // the checking pass's decoded contacts (the first contactCount)
    std::size_t contactCount = 0;
    std::vector<ContactExtra> contactExtras; // their rare parts
    std::vector<ContactMaterial> materials;  // their materials, each written once in a run of equal ones
    std::vector<Contact*> oldContacts;       // the world's contacts by array place while they are replaced
    Reader afterContacts{nullptr, 0};        // where the checking pass left the contacts: the joints, which both read
    int32_t leafCount = 0;                   // both trees'
    int32_t movedCount = 0;                  // leaves marked moved, both trees'
    std::vector<int32_t> stagedMoves;        // the move buffer's proxy ids
    // The checking pass's bodies and fixtures.
    std::vector<int32_t> bodyPlaces; // the bodies' array places when the blob gives them (else the list's reverse)
    std::vector<BodyRecord> bodyRecords;
    std::vector<MassRecord> masses;             // each written once in a run of equal ones
    std::vector<BodyParameters> bodyParameters; // likewise
    std::vector<FixtureRecord> fixtureRecords;  // in body list order, then fixture list order
    std::vector<FixtureParameters> fixtureParameters;
    std::vector<uint32_t> fixtureProxies; // the fixtures' proxy ids, child by child
};

struct WorldSnapshot {
    static bool Save(const World& world, bool withDefinitions, std::vector<uint8_t>* out);
    static SnapshotScratch& ScratchOf(const World& world);
    static bool Restore(World* world, const uint8_t* data, std::size_t size);

    struct Header {
        uint32_t flags = 0, bodyCount = 0, jointCount = 0;
        const uint8_t* payload = nullptr;
        std::size_t payloadSize = 0;
        const uint8_t* definitions = nullptr; // the definitions section, when the blob has one
        std::size_t definitionsSize = 0;
        const uint8_t* state = nullptr; // the state sections
        std::size_t stateSize = 0;
    };
    /// Checks the header and the checksum, reporting under call what is wrong (then "; outcome").
    static bool ReadHeader(const char* call, const char* outcome, const uint8_t* data, std::size_t size, Header* h);

    static void SaveDefinitions(const World& world, Writer& w);
    /// Checks the definitions (apply false) or builds the world from them; an error message or nullptr.
    template <bool apply>
    static const char* LoadDefinitions(World* world, Reader& r, SnapshotScratch& s);
    static std::unique_ptr<World> Create(const uint8_t* data, std::size_t size);

    /// Reads the payload; with apply false it only checks it against the world. Returns an error message, or
    /// nullptr when the payload is good (and, when applying, restored).
    template <bool apply>
    static const char* Load(World* world, Reader& r, SnapshotScratch& s);

    /// The trees and the move buffer, checked and built in the scratch's pools (the checking pass; FinishTrees gives
    /// them the categories the body records name); ApplyTrees swaps those pools in (the applying pass, which does
    /// not read the section).
    static const char* CheckTrees(Reader& r, SnapshotScratch& s);
    static const char* CheckTree(Reader& r, SnapshotScratch& s, int32_t tree);
    static void FinishTrees(SnapshotScratch& s);
    static void ApplyTrees(World* world, SnapshotScratch& s);
    /// The bodies and their fixtures, checked and decoded into the scratch's records (the checking pass);
    /// ApplyBodies writes them (the applying pass, which does not read the section).
    static const char* CheckBodies(World* world, Reader& r, SnapshotScratch& s);
    static void ApplyBodies(World* world, SnapshotScratch& s);
    /// The contacts, checked and decoded into the scratch's records (the checking pass); ApplyContacts makes them
    /// in the world from those records (the applying pass, which does not read the section).
    static const char* CheckContacts(const World* world, Reader& r, SnapshotScratch& s);
    static void ApplyContacts(World* world, SnapshotScratch& s);
    template <bool apply>
    static const char* LoadJoints(World* world, Reader& r, SnapshotScratch& s);

    static void SaveTree(const DynamicTree& tree, Writer& w, uint32_t* streams);
};

SnapshotScratch& WorldSnapshot::ScratchOf(const World& world) {
    if (world.m_snapshotScratch == nullptr) world.m_snapshotScratch = new SnapshotScratch;
    return *world.m_snapshotScratch;
}

void DestroySnapshotScratch(SnapshotScratch* scratch) {
    delete scratch;
}

// ---- Saving ----

namespace {

struct JointWriter {
    Writer& w;
    void Value(float& x) { w.Float(x); }
    void Value(Vec2& v) { w.Float(v.x), w.Float(v.y); }
    void Value(Vec3& v) { w.Float(v.x), w.Float(v.y), w.Float(v.z); }
    void Value(bool& b) { w.U8(b ? 1u : 0u); }
    void Value(int32_t& i) { w.SignedVar(i); }
};

} // namespace

void WorldSnapshot::SaveTree(const DynamicTree& tree, Writer& w, uint32_t* st) {
    // (The sizes come first, both trees', in Save.) Preorder: each node's id with a leaf bit (and a leaf's moved mark),
    // a leaf's fat AABB after it. Internal boxes and heights follow from the leaves.
    if (tree.m_root != nullNode) {
        Vec2 lastSize(0.0f, 0.0f);
        int32_t previousId = 0; // ids as differences from the previous node's: neighbours were often made together
        GrowableStack<int32_t, 256> stack;
        stack.Push(tree.m_root);
        while (!stack.IsEmpty()) {
            const int32_t id = stack.Pop();
            const TreeNode& node = tree.m_nodes[id];
            RecordWriter c = w.Begin(maxVarBytes + 4 * maxPackedBytes);
            if (node.IsLeaf()) {
                c.Var((ZigZag(id - previousId) << 2) | (node.moved != 0 ? 2u : 0u) | 1u);
                previousId = id;
                // Boxes of one size are common: the upper corner is predicted by the lower one plus the last box's
                // size.
                const AABB& box = node.aabb;
                c.Packed(box.lowerBound.x, &st[s_lowerX]), c.Packed(box.lowerBound.y, &st[s_lowerY]);
                c.Predicted(box.upperBound.x, box.lowerBound.x + lastSize.x);
                c.Predicted(box.upperBound.y, box.lowerBound.y + lastSize.y);
                lastSize = box.upperBound - box.lowerBound;
            } else {
                c.Var(ZigZag(id - previousId) << 2);
                previousId = id;
                stack.Push(node.child2);
                stack.Push(node.child1);
            }
            w.End(c);
        }
    }
    // The free list in its order, as runs of consecutive ids (a grown pool's tail is one run).
    std::size_t runCountAt = w.Size();
    w.U32(0);
    uint32_t runs = 0;
    for (int32_t id = tree.m_freeList; id != nullNode;) {
        int32_t length = 1;
        int32_t next = tree.m_nodes[id].parent;
        while (next != nullNode && next == id + length) {
            ++length;
            next = tree.m_nodes[next].parent;
        }
        w.Var(static_cast<uint32_t>(id)), w.Var(static_cast<uint32_t>(length));
        ++runs;
        id = next;
    }
    uint8_t* p = w.At(runCountAt);
    p[0] = static_cast<uint8_t>(runs), p[1] = static_cast<uint8_t>(runs >> 8);
    p[2] = static_cast<uint8_t>(runs >> 16), p[3] = static_cast<uint8_t>(runs >> 24);
}

bool WorldSnapshot::Save(const World& world, bool withDefinitions, std::vector<uint8_t>* out) {
    const ContactManager& cm = world.m_contactManager;
    const DynamicTree* trees = cm.m_broadPhase.m_trees;
    const std::size_t expected = snapshot::headerSize + 64 + 48 * static_cast<std::size_t>(world.m_bodyCount) +
                                 30 * static_cast<std::size_t>(cm.m_contactCount) +
                                 22 * static_cast<std::size_t>(trees[0].m_nodeCount + trees[1].m_nodeCount) +
                                 128 * static_cast<std::size_t>(world.m_jointCount);
    Writer w(out, expected);
    for (const uint8_t byte : snapshot::magic)
        w.U8(byte);
    w.U16(snapshot::formatVersion);
    w.U16(snapshot::headerSize);
    w.U32(withDefinitions ? snapshot::flagDefinitions : 0u);
    w.U32(0); // payload size, filled in below
    w.U32(static_cast<uint32_t>(world.m_bodyCount));
    w.U32(static_cast<uint32_t>(world.m_jointCount));
    w.U32(static_cast<uint32_t>(cm.m_contactCount));
    w.U32(static_cast<uint32_t>(cm.m_broadPhase.m_proxyCount));
    w.U64(0); // checksum, filled in below

    if (withDefinitions) {
        const std::size_t at = w.Size();
        w.U32(0);
        SaveDefinitions(world, w);
        snapshot::StoreLittle32(w.At(at), static_cast<uint32_t>(w.Size() - at - 4));
    }

    // The world.
    w.Float(world.m_gravity.x), w.Float(world.m_gravity.y), w.Float(world.m_inv_dt0);
    w.Float(world.m_contactHertz), w.Float(world.m_contactDampingRatio), w.Float(world.m_contactPushSpeed);
    w.Float(world.m_jointHertz), w.Float(world.m_jointDampingRatio), w.Float(world.m_restitutionThreshold);
    w.U8((world.m_allowSleep ? e_worldAllowSleep : 0u) | (world.m_warmStarting ? e_worldWarmStarting : 0u) |
         (world.m_continuousPhysics ? e_worldContinuous : 0u) | (world.m_subStepping ? e_worldSubStepping : 0u) |
         (world.m_clearForces ? e_worldClearForces : 0u) | (world.m_newContacts ? e_worldNewContacts : 0u) |
         (world.m_portableLanes ? e_worldPortableLanes : 0u));
    w.Var(cm.m_stepIndex);

    // The broad-phase first: the fixtures' proxy ids are checked against its leaves.
    uint32_t st[s_streamCount] = {};
    for (const DynamicTree& tree : cm.m_broadPhase.m_trees)
        w.Var(static_cast<uint32_t>(tree.m_nodeCapacity)), w.Var(static_cast<uint32_t>(tree.m_nodeCount));
    for (const DynamicTree& tree : cm.m_broadPhase.m_trees)
        SaveTree(tree, w, st);
    // The move buffer, in its order (it is the order of the next pair search's queries).
    w.Var(static_cast<uint32_t>(cm.m_broadPhase.m_moveBuffer.size()));
    for (const int32_t id : cm.m_broadPhase.m_moveBuffer)
        w.Var(static_cast<uint32_t>(id + 1));

    // The bodies in list order. The list's node k is usually the array's entry n - 1 - k (both follow creation;
    // only destroys differ), so those are asked from memory ahead of the walk.
    const int32_t bodyCount = world.m_bodyCount;
    std::vector<const Body*>& bodies = ScratchOf(world).saveBodies;
    bodies.clear();
    {
        const std::vector<Body*>& array = world.m_bodies;
        const std::size_t n = array.size();
        constexpr std::size_t ahead = 8;
        for (const Body* b = world.m_bodyList; b != nullptr; b = b->m_next) {
            const std::size_t k = bodies.size();
            if (k + ahead < n) PrefetchBytes(array[n - 1 - k - ahead], sizeof(Body));
            bodies.push_back(b);
        }
    }
    // Their array order (the step walks the array): the reverse of the list unless bodies were destroyed.
    bool reversed = true;
    for (std::size_t k = 0; k < bodies.size(); ++k)
        reversed = reversed && bodies[k]->m_worldIndex == bodyCount - 1 - static_cast<int32_t>(k);
    w.U8(reversed ? 0u : 1u);
    if (!reversed) {
        for (const Body* b : bodies)
            w.Var(static_cast<uint32_t>(b->m_worldIndex));
    }

    // The bodies, in list order, each with its fixtures.
    MassRecord previousMass;
    BodyParameters previousParameters;
    FixtureParameters previousFixture;
    float lastX = 0.0f, lastX2 = 0.0f;
    int32_t previousFixtureCount = 1;
    int32_t previousProxy = 0;
    for (std::size_t k = 0; k < bodies.size(); ++k) {
        if (k + 4 < bodies.size()) PrefetchBytes(bodies[k + 4]->m_fixtureList, sizeof(Fixture));
        const Body* b = bodies[k];
        MassRecord mass{b->m_mass,      b->m_invMass,  b->m_I, b->m_invI, b->m_sweep.localCenter,
                        b->m_minExtent, b->m_maxExtent};
        BodyParameters parameters{b->m_linearDamping, b->m_angularDamping, b->m_gravityScale};
        const Vec2 derived = b->m_sweep.c - Mul(b->m_xf.q, b->m_sweep.localCenter);
        uint32_t bits = static_cast<uint32_t>(b->m_type) & 3u;
        if (!(mass == previousMass)) bits |= e_bodyMass;
        if (!(parameters == previousParameters)) bits |= e_bodyParameters;
        if (!SameBits(derived, b->m_xf.p)) bits |= e_bodyPosition;
        if (!IsPlusZero(b->m_linearVelocity.x) || !IsPlusZero(b->m_linearVelocity.y) ||
            !IsPlusZero(b->m_angularVelocity))
            bits |= e_bodyVelocity;
        if (!IsPlusZero(b->m_sleepTime)) bits |= e_bodySleepTime;
        if (!IsPlusZero(b->m_force.x) || !IsPlusZero(b->m_force.y) || !IsPlusZero(b->m_torque)) bits |= e_bodyForce;
        const bool sameFixtureCount = b->m_fixtureCount == previousFixtureCount;
        RecordWriter c = w.Begin(2 + maxVarBytes + 11 * 4 + 14 * maxPackedBytes);
        c.U8((b->m_flags & bodyFlagBits) | (sameFixtureCount ? 0x80u : 0u));
        c.U8(bits);
        if (!sameFixtureCount) c.Var(static_cast<uint32_t>(b->m_fixtureCount));
        previousFixtureCount = b->m_fixtureCount;
        if ((bits & e_bodyMass) != 0) {
            c.Float(mass.mass), c.Float(mass.invMass), c.Float(mass.I), c.Float(mass.invI);
            c.Float(mass.localCenter.x), c.Float(mass.localCenter.y), c.Float(mass.minExtent);
            c.Float(mass.maxExtent);
            previousMass = mass;
        }
        if ((bits & e_bodyParameters) != 0) {
            c.Float(parameters.linearDamping), c.Float(parameters.angularDamping), c.Float(parameters.gravityScale);
            previousParameters = parameters;
        }
        // Predictions: x on from the last two bodies' step (a row of boxes), the angle from the rotation's sine
        // (equal to many bits for small angles), the rest from the previous body.
        c.Packed(b->m_xf.q.s, &st[s_qs]), c.Packed(b->m_xf.q.c, &st[s_qc]);
        c.Predicted(b->m_sweep.c.x, lastX + (lastX - lastX2));
        lastX2 = lastX, lastX = b->m_sweep.c.x;
        c.Packed(b->m_sweep.c.y, &st[s_cy]);
        c.Predicted(b->m_sweep.a, b->m_xf.q.s);
        if ((bits & e_bodyPosition) != 0) c.Packed(b->m_xf.p.x, &st[s_px]), c.Packed(b->m_xf.p.y, &st[s_py]);
        if ((bits & e_bodyVelocity) != 0)
            c.Packed(b->m_linearVelocity.x, &st[s_vx]), c.Packed(b->m_linearVelocity.y, &st[s_vy]),
                c.Packed(b->m_angularVelocity, &st[s_w]);
        if ((bits & e_bodySleepTime) != 0) c.Packed(b->m_sleepTime, &st[s_sleep]);
        if ((bits & e_bodyForce) != 0)
            c.Packed(b->m_force.x, &st[s_fx]), c.Packed(b->m_force.y, &st[s_fy]), c.Packed(b->m_torque, &st[s_torque]);
        w.End(c);

        for (const Fixture* f = b->m_fixtureList; f != nullptr; f = f->m_next) {
            FixtureParameters fp{f->m_friction, f->m_restitution, f->m_restitutionThreshold,
                                 f->m_density,  f->m_isSensor,    f->m_filter};
            RecordWriter fw =
                w.Begin(1 + maxVarBytes + 4 * 4 + 3 * 2 + maxVarBytes * static_cast<std::size_t>(f->m_proxyCount));
            uint32_t header = static_cast<uint32_t>(f->m_shape->GetType()) & 3u;
            if (!(fp == previousFixture)) header |= e_fixtureParameters;
            if (f->m_isSensor) header |= e_fixtureSensor;
            // The proxy count in the header's top four bits (15: a varint follows).
            const uint32_t proxyCount = static_cast<uint32_t>(f->m_proxyCount);
            fw.U8(header | ((proxyCount < 15u ? proxyCount : 15u) << 4));
            if (proxyCount >= 15u) fw.Var(proxyCount);
            if ((header & e_fixtureParameters) != 0) {
                fw.Float(fp.friction), fw.Float(fp.restitution), fw.Float(fp.threshold), fw.Float(fp.density);
                fw.U16(fp.filter.categoryBits), fw.U16(fp.filter.maskBits);
                fw.U16(static_cast<uint16_t>(fp.filter.groupIndex));
                previousFixture = fp;
            }
            for (int32_t i = 0; i < f->m_proxyCount; ++i) {
                // Differences from the previous proxy's id: fixtures made one after the other have close ids.
                fw.Var(ZigZag(f->m_proxies[i].proxyId - previousProxy));
                previousProxy = f->m_proxies[i].proxyId;
            }
            w.End(fw);
        }
    }

    // The contacts, oldest first (the world's list is newest first, as are the bodies' lists: creating them in this
    // order rebuilds all three), each with its place in the manager's array.
    const int32_t contactCount = cm.m_contactCount;
    w.Var(static_cast<uint32_t>(contactCount));
    {
        // The list is walked only for its order. Its node k is usually the array's entry n - 1 - k (the array appends
        // what the list pushes in front; only destroys swap entries), so those are asked from memory ahead of the
        // walk: a list walk is otherwise one cache miss after another.
        std::vector<const Contact*>& byAge = ScratchOf(world).byAge;
        byAge.resize(static_cast<std::size_t>(contactCount));
        const std::vector<Contact*>& array = cm.m_contacts;
        std::size_t k = byAge.size();
        constexpr std::size_t ahead = 16;
        for (const Contact* c = cm.m_contactList; c != nullptr && k > 0; c = c->m_next) {
            if (k > ahead) PrefetchBytes(&array[k - 1 - ahead]->m_next, sizeof(Contact*));
            byAge[--k] = c;
        }
        int32_t previousIndex = -1;
        int32_t previousLow = 0;
        uint32_t previousFlags = 0;
        RecentValues<PointPattern, recentPatterns> patterns;
        RecentValues<int32_t, recentDistances> distances;
        float previousMaterial[4] = {0.0f, 0.0f, 0.0f, 0.0f};
        uint32_t featureNormal[featureKeys] = {}, featureTangent[featureKeys] = {};
        const std::size_t count = byAge.size();
        for (std::size_t i = 0; i < count; ++i) {
            if (i + 8 < count) PrefetchBytes(byAge[i + 8], sizeof(Contact));
            if (i + 4 < count) {
                PrefetchBytes(byAge[i + 4]->m_bodyA, cacheLineBytes);
                PrefetchBytes(byAge[i + 4]->m_bodyB, cacheLineBytes);
            }
            const Contact* c = byAge[i];
            const Manifold& sm = c->m_solverManifold;
            const Manifold& tm = c->m_manifold;
            uint32_t header = 0, extras = 0;
            if (c->m_managerIndex == previousIndex + 1) header |= e_contactNextIndex;
            // Materials are written when they differ from the previous contact's (a pile of one material writes
            // them once), so the fixtures are never read here.
            const float material[4] = {c->m_friction, c->m_restitution, c->m_restitutionThreshold, c->m_tangentSpeed};
            bool sameMaterial = i > 0;
            for (int m = 0; m < 4; ++m)
                sameMaterial = sameMaterial && SameBits(material[m], previousMaterial[m]);
            if (!sameMaterial) extras |= e_contactMaterial;
            // The next narrow phase recomputes the geometry of a contact with an awake body; one between sleeping
            // or static bodies keeps its geometry, and a woken island's solve reads it.
            const bool activeA = c->m_bodyA->IsAwake() && c->m_bodyA->m_type != staticBody;
            const bool activeB = c->m_bodyB->IsAwake() && c->m_bodyB->m_type != staticBody;
            if (!activeA && !activeB) extras |= e_contactGeometry;
            if (extras != 0) header |= e_contactExtras;

            // The point pattern: point counts, the manifold type and the subset mask in one byte, the kind bits and
            // the ids. Which proxy is fixture A's is known without the fixtures when the shapes are of one type (the
            // broad-phase gives the lower id first and Create keeps the order).
            const int32_t low = static_cast<int32_t>(c->m_pairKey >> 32);
            const int32_t high = static_cast<int32_t>(c->m_pairKey & 0xffffffffu);
            PointPattern pattern;
            uint32_t mask = 0;
            if (SubsetMask(sm, tm, &mask)) pattern.kind |= e_patternSubset;
            bool narrowIds = true;
            for (int32_t p = 0; p < sm.pointCount; ++p) {
                narrowIds = narrowIds && IdFitsByte(sm.points[p].id);
                pattern.ids[p] = sm.points[p].id.key;
            }
            if (!narrowIds) pattern.kind |= e_patternWideIds;
            if (!c->HasEqualShapeTypes() && c->m_fixtureA->m_proxies[c->m_indexA].proxyId == high)
                pattern.kind |= e_patternAIsHigh;
            pattern.counts = static_cast<uint32_t>(sm.pointCount) | (static_cast<uint32_t>(tm.pointCount) << 2) |
                             (static_cast<uint32_t>(sm.type) << 4) | (mask << 6);
            const int patternAt = patterns.Find(pattern);
            patterns.Use(patternAt, pattern);
            header |= static_cast<uint32_t>(patternAt);
            const int distanceAt = distances.Find(high - low);
            distances.Use(distanceAt, high - low);
            header |= static_cast<uint32_t>(distanceAt) << e_contactDistanceShift;

            const uint32_t flags = c->m_flags & contactFlagBits;
            if (i > 0 && flags == previousFlags) header |= e_contactSameFlags;
            RecordWriter r = w.Begin(contactRecordBytes);
            r.U8(header);
            if (extras != 0) r.U8(extras);
            if ((header & e_contactSameFlags) == 0) r.U8(flags);
            previousFlags = flags;
            if (patternAt == recentPatterns) {
                r.U8(pattern.kind), r.U8(pattern.counts);
                for (int32_t p = 0; p < sm.pointCount; ++p) {
                    if (narrowIds)
                        r.U8(IdByte(sm.points[p].id));
                    else
                        r.U32(sm.points[p].id.key);
                }
            }
            r.SignedVar(low - previousLow);
            previousLow = low;
            if (distanceAt == recentDistances) r.Var(static_cast<uint32_t>(high - low - 1));
            if ((header & e_contactNextIndex) == 0) r.Var(static_cast<uint32_t>(c->m_managerIndex));
            previousIndex = c->m_managerIndex;
            if ((extras & e_contactMaterial) != 0) {
                for (int m = 0; m < 4; ++m) {
                    r.Float(material[m]);
                    previousMaterial[m] = material[m];
                }
            }
            for (int32_t p = 0; p < sm.pointCount; ++p) {
                const ManifoldPoint& mp = sm.points[p];
                // The first point is predicted by the last first point that met the same features (contacts of one
                // kind carry like loads), the second by the first (they share the load).
                if (p == 0) {
                    const std::size_t key = FeatureKey(mp.id);
                    r.Packed(mp.normalImpulse, &featureNormal[key]), r.Packed(mp.tangentImpulse, &featureTangent[key]);
                    st[s_normal1] = featureNormal[key], st[s_tangent1] = featureTangent[key];
                } else {
                    r.Packed(mp.normalImpulse, &st[s_normal1]), r.Packed(mp.tangentImpulse, &st[s_tangent1]);
                }
            }
            if ((pattern.kind & e_patternSubset) == 0) {
                r.U8(static_cast<uint32_t>(tm.type));
                r.Float(tm.localNormal.x), r.Float(tm.localNormal.y);
                r.Float(tm.localPoint.x), r.Float(tm.localPoint.y);
                for (int32_t p = 0; p < tm.pointCount; ++p) {
                    const ManifoldPoint& mp = tm.points[p];
                    r.U32(mp.id.key);
                    r.Float(mp.normalImpulse), r.Float(mp.tangentImpulse);
                    r.Float(mp.localPoint.x), r.Float(mp.localPoint.y);
                }
            }
            if ((extras & e_contactGeometry) != 0) {
                r.Float(sm.localNormal.x), r.Float(sm.localNormal.y), r.Float(sm.localPoint.x);
                r.Float(sm.localPoint.y);
                for (int32_t p = 0; p < sm.pointCount; ++p)
                    r.Float(sm.points[p].localPoint.x), r.Float(sm.points[p].localPoint.y);
                const WorldManifold& wm = c->m_worldManifold;
                r.Float(wm.normal.x), r.Float(wm.normal.y);
                for (int32_t p = 0; p < sm.pointCount; ++p)
                    r.Float(wm.points[p].x), r.Float(wm.points[p].y), r.Float(wm.separations[p]);
            }
            w.End(r);
        }
    }

    // The joints, in list order: type, bodies (list positions) and every value.
    {
        std::vector<int32_t>& positionOfIndex = ScratchOf(world).positionOfIndex;
        positionOfIndex.resize(static_cast<std::size_t>(bodyCount));
        for (std::size_t k = 0; k < bodies.size(); ++k)
            positionOfIndex[static_cast<std::size_t>(bodies[k]->m_worldIndex)] = static_cast<int32_t>(k);
        JointWriter jw{w};
        for (Joint* j = world.m_jointList; j != nullptr; j = j->m_next) {
            w.U8(static_cast<uint32_t>(j->m_type));
            w.Var(static_cast<uint32_t>(positionOfIndex[static_cast<std::size_t>(j->m_bodyA->m_worldIndex)]));
            w.Var(static_cast<uint32_t>(positionOfIndex[static_cast<std::size_t>(j->m_bodyB->m_worldIndex)]));
            JointSolver::VisitState(j, jw);
        }
    }

    // Seal the header.
    const std::size_t payloadSize = w.Size() - snapshot::headerSize;
    uint8_t* header = w.At(0);
    for (int b = 0; b < 4; ++b)
        header[16 + b] = static_cast<uint8_t>(payloadSize >> (8 * b));
    const uint64_t checksum = snapshot::Checksum(w.At(snapshot::headerSize), payloadSize);
    for (int b = 0; b < 8; ++b)
        header[36 + b] = static_cast<uint8_t>(checksum >> (8 * b));
    w.Finish();
    return true;
}

// ---- Restoring ----

namespace {

/// Reads floats that must be finite: a non-finite one fails the read.
float FiniteFloat(Reader& r) {
    const float x = r.Float();
    if (!IsValid(x)) r.Fail();
    return x;
}
__attribute__((always_inline)) inline float FinitePredicted(Reader& r, float prediction) {
    const float x = r.Predicted(prediction);
    if (!IsValid(x)) r.Fail();
    return x;
}
__attribute__((always_inline)) inline float FinitePacked(Reader& r, uint32_t* previous) {
    const float x = r.Packed(previous);
    if (!IsValid(x)) r.Fail();
    return x;
}
Vec2 FiniteVec(Reader& r) {
    const float x = FiniteFloat(r);
    return Vec2(x, FiniteFloat(r));
}

template <bool apply>
struct JointReader {
    Reader& r;
    void Value(float& x) {
        const float v = FiniteFloat(r);
        if (apply) x = v;
    }
    void Value(Vec2& x) {
        const Vec2 v = FiniteVec(r);
        if (apply) x = v;
    }
    void Value(Vec3& x) {
        Vec3 v;
        v.x = FiniteFloat(r), v.y = FiniteFloat(r), v.z = FiniteFloat(r);
        if (apply) x = v;
    }
    void Value(bool& x) {
        const uint32_t v = r.U8();
        if (v > 1u) r.Fail();
        if (apply) x = v != 0;
    }
    void Value(int32_t& x) {
        const int32_t v = r.SignedVar();
        // Only the substep count is an integer: in [1, World::maxSubStepCount].
        if (v < 1 || v > World::maxSubStepCount) r.Fail();
        if (apply) x = v;
    }
};

} // namespace

const char* WorldSnapshot::CheckTrees(Reader& in, SnapshotScratch& s) {
    Reader r = in;
    uint32_t largest = 0;
    for (StagedTree& tree : s.trees) {
        tree.nodeCount = 0; // until its sizes are read
        const uint32_t capacity = r.Var();
        const uint32_t nodeCount = r.Var();
        if (r.Failed() || capacity > snapshot::maxCount || nodeCount > capacity)
            return "a broad-phase tree's sizes are bad";
        // The tree is built in the scratch's pool, which the applying pass swaps with the world's.
        if (tree.capacity != capacity) {
            std::free(tree.nodes);
            std::free(tree.userData);
            tree.capacity = 0;
            tree.nodes =
                static_cast<TreeNode*>(std::malloc(sizeof(TreeNode) * Max(std::size_t(capacity), std::size_t(1))));
            tree.userData =
                static_cast<void**>(std::malloc(sizeof(void*) * Max(std::size_t(capacity), std::size_t(1))));
            if (tree.nodes == nullptr || tree.userData == nullptr) {
                std::free(tree.nodes);
                std::free(tree.userData);
                tree.nodes = nullptr;
                tree.userData = nullptr;
                return "out of memory for a broad-phase tree's pool";
            }
            tree.capacity = capacity;
        }
        tree.nodeCount = nodeCount;
        largest = Max(largest, capacity);
    }
    // Node records by proxy id: 2 * node + tree.
    s.node.assign(2 * std::size_t(largest), NodeInfo{});
    s.leafCount = 0;
    s.movedCount = 0;
    for (int32_t t = 0; t < proxyTreeCount; ++t)
        if (const char* e = CheckTree(r, s, t)) return e;

    // The move buffer: exactly the leaves marked moved, each once.
    const std::size_t ids = s.node.size();
    const uint32_t moveCount = r.Var();
    if (r.Failed() || moveCount > ids) return "the move buffer is bad";
    if (static_cast<int32_t>(moveCount) != s.movedCount) return "the move buffer does not match the moved marks";
    s.stagedMoves.clear();
    s.stagedMoves.reserve(moveCount);
    for (uint32_t k = 0; k < moveCount; ++k) {
        const uint32_t code = r.Var();
        if (r.Failed() || code == 0 || code - 1 >= ids) return "a moved proxy is out of range";
        const uint32_t id = code - 1;
        if (s.node[id].state != 2 || s.node[id].claimed == 2) return "a moved proxy is not a moved leaf";
        s.node[id].claimed = 2; // temporarily: buffered once
        s.stagedMoves.push_back(static_cast<int32_t>(id));
    }
    for (const int32_t id : s.stagedMoves)
        s.node[static_cast<std::size_t>(id)].claimed = 0;
    in = r;
    return nullptr;
}

const char* WorldSnapshot::CheckTree(Reader& in, SnapshotScratch& s, int32_t t) {
    Reader r = in; // a local copy: its position stays in registers
    StagedTree& tree = s.trees[t];
    const uint32_t capacity = tree.capacity;
    const uint32_t nodeCount = tree.nodeCount;
    tree.preorder.clear();
    tree.preorder.reserve(nodeCount);
    tree.leafCount = 0;
    // Every node is written once below, in preorder or in the free list (a pool they do not cover is refused).
    TreeNode* nodes = tree.nodes;
    void** userData = tree.userData;
    // This tree's nodes' records: node id n at 2 n + t.
    NodeInfo* info = s.node.data() + t;
    // Preorder: a stack of internal nodes waiting for children, with how many each has been given.
    Vec2 lastSize(0.0f, 0.0f);
    int32_t previousId = 0;
    s.stack.clear();
    s.childrenSeen.clear();
    int32_t root = nullNode;
    for (uint32_t k = 0; k < nodeCount; ++k) {
        const uint32_t code = r.Var();
        const int64_t id64 = int64_t(previousId) + UnZigZag(code >> 2);
        if (r.Failed() || id64 < 0 || id64 >= int64_t(capacity)) return "a broad-phase tree node is out of range";
        const uint32_t id = static_cast<uint32_t>(id64);
        previousId = static_cast<int32_t>(id);
        const bool leaf = (code & 1u) != 0;
        const bool moved = (code & 2u) != 0;
        if (!leaf && moved) return "an internal tree node is marked moved";
        NodeInfo& record = info[2 * std::size_t(id)];
        if (record.state != 0) return "a broad-phase tree node appears twice";
        record.state = leaf ? 2 : 1;
        TreeNode& node = nodes[id];
        node = TreeNode();
        userData[id] = nullptr;
        if (leaf) {
            uint32_t* st = s.streams;
            AABB box;
            box.lowerBound.x = FinitePacked(r, &st[s_lowerX]), box.lowerBound.y = FinitePacked(r, &st[s_lowerY]);
            box.upperBound.x = FinitePredicted(r, box.lowerBound.x + lastSize.x);
            box.upperBound.y = FinitePredicted(r, box.lowerBound.y + lastSize.y);
            lastSize = box.upperBound - box.lowerBound;
            if (r.Failed() || !(box.lowerBound.x <= box.upperBound.x) || !(box.lowerBound.y <= box.upperBound.y))
                return "a proxy's fat AABB is not a box";
            node.aabb = box;
            ++tree.leafCount;
        }
        if (moved) ++s.movedCount;
        node.height = 0; // internal heights are computed below
        node.moved = moved ? 1 : 0;
        tree.preorder.push_back(static_cast<int32_t>(id));
        if (k == 0) {
            root = static_cast<int32_t>(id);
        } else {
            if (s.stack.empty()) return "a broad-phase tree has nodes outside it";
            const int32_t parent = s.stack.back();
            node.parent = parent;
            if (s.childrenSeen.back() == 0)
                nodes[parent].child1 = static_cast<int32_t>(id);
            else
                nodes[parent].child2 = static_cast<int32_t>(id);
            if (++s.childrenSeen.back() == 2) {
                s.stack.pop_back();
                s.childrenSeen.pop_back();
            }
        }
        if (!leaf) {
            s.stack.push_back(static_cast<int32_t>(id));
            s.childrenSeen.push_back(0);
            // Heights are 16 bits (and a tree this deep would be useless anyway).
            if (s.stack.size() > 30000u) return "a broad-phase tree is too deep";
        }
    }
    if (!s.stack.empty()) return "a broad-phase tree is incomplete";
    if (nodeCount > 0 && tree.leafCount * 2 - 1 != static_cast<int32_t>(nodeCount))
        return "a broad-phase tree's node count does not match its leaves";
    s.leafCount += tree.leafCount;
    // Children follow their parent in preorder: walking it backwards meets every child before its parent. The
    // categories wait for the body records (FinishTrees).
    for (std::size_t k = tree.preorder.size(); k-- > 0;) {
        TreeNode& node = nodes[tree.preorder[k]];
        if (node.child1 == nullNode) continue;
        const TreeNode& c1 = nodes[node.child1];
        const TreeNode& c2 = nodes[node.child2];
        node.aabb.Combine(c1.aabb, c2.aabb);
        node.height = static_cast<int16_t>(1 + Max(c1.height, c2.height));
    }
    tree.root = root;

    // The free list.
    const uint32_t runCount = r.U32();
    if (r.Failed() || runCount > capacity) return "a broad-phase free list is bad";
    uint32_t freeCount = 0;
    int32_t previousFree = nullNode;
    int32_t freeHead = nullNode;
    for (uint32_t k = 0; k < runCount; ++k) {
        const uint32_t start = r.Var();
        const uint32_t length = r.Var();
        if (r.Failed() || length == 0 || start >= capacity || length > capacity - start)
            return "a broad-phase free run is out of range";
        for (uint32_t i = 0; i < length; ++i) {
            const int32_t id = static_cast<int32_t>(start + i);
            NodeInfo& record = info[2 * std::size_t(id)];
            if (record.state != 0) return "a free tree node is also in use";
            record.state = 3;
            nodes[id] = TreeNode();
            userData[id] = nullptr;
            nodes[id].height = -1;
            if (previousFree == nullNode)
                freeHead = id;
            else
                nodes[previousFree].parent = id;
            previousFree = id;
        }
        freeCount += length;
    }
    if (freeCount + nodeCount != capacity) return "a broad-phase free list does not cover its pool";
    tree.freeList = freeHead;
    in = r;
    return nullptr;
}

void WorldSnapshot::FinishTrees(SnapshotScratch& s) {
    for (int32_t t = 0; t < proxyTreeCount; ++t) {
        StagedTree& tree = s.trees[t];
        TreeNode* nodes = tree.nodes;
        for (std::size_t k = tree.preorder.size(); k-- > 0;) {
            const int32_t id = tree.preorder[k];
            TreeNode& node = nodes[id];
            if (node.child1 == nullNode)
                node.categoryBits = s.node[2 * std::size_t(id) + std::size_t(t)].category; // the blob's body type
            else
                node.categoryBits =
                    static_cast<uint8_t>(nodes[node.child1].categoryBits | nodes[node.child2].categoryBits);
        }
    }
}

void WorldSnapshot::ApplyTrees(World* world, SnapshotScratch& s) {
    BroadPhase& bp = world->m_contactManager.m_broadPhase;
    for (int32_t t = 0; t < proxyTreeCount; ++t) {
        DynamicTree& tree = bp.m_trees[t];
        StagedTree& staged = s.trees[t];
        std::swap(tree.m_nodes, staged.nodes);
        std::swap(tree.m_userData, staged.userData);
        const int32_t capacity = static_cast<int32_t>(staged.capacity);
        staged.capacity = static_cast<uint32_t>(tree.m_nodeCapacity);
        tree.m_nodeCapacity = capacity;
        tree.m_root = staged.root;
        tree.m_nodeCount = static_cast<int32_t>(staged.nodeCount);
        tree.m_proxyCount = staged.leafCount;
        tree.m_freeList = staged.freeList;
    }
    bp.m_moveBuffer.assign(s.stagedMoves.begin(), s.stagedMoves.end());
    bp.m_proxyCount = s.leafCount;
}

const char* WorldSnapshot::CheckBodies(World* world, Reader& in, SnapshotScratch& s) {
    Reader r = in; // a local copy: its position stays in registers while the stores go to the records
    const int32_t bodyCount = world->m_bodyCount;
    const uint32_t order = r.U8();
    if (r.Failed() || order > 1u) return "the bodies' order is bad";
    s.bodyPlaces.clear();
    if (order == 1u) {
        s.managerPlaceUsed.assign(static_cast<std::size_t>(bodyCount), 0);
        for (int32_t k = 0; k < bodyCount; ++k) {
            const uint32_t index = r.Var();
            if (r.Failed() || index >= static_cast<uint32_t>(bodyCount)) return "a body's array place is out of range";
            if (s.managerPlaceUsed[index] != 0) return "two bodies have the same array place";
            s.managerPlaceUsed[index] = 1;
            s.bodyPlaces.push_back(static_cast<int32_t>(index));
        }
    }

    s.bodyRecords.resize(static_cast<std::size_t>(bodyCount));
    s.masses.clear();
    s.bodyParameters.clear();
    s.fixtureRecords.clear();
    s.fixtureParameters.clear();
    s.fixtureProxies.clear();
    MassRecord mass;
    BodyParameters parameters;
    FixtureParameters fp;
    float lastX = 0.0f, lastX2 = 0.0f;
    uint32_t previousFixtureCount = 1;
    int32_t previousProxy = 0;
    const std::size_t capacity = s.node.size();
    for (int32_t k = 0; k < bodyCount; ++k) {
        Body* b = s.bodies[static_cast<std::size_t>(k)];
        BodyRecord& record = s.bodyRecords[static_cast<std::size_t>(k)];
        const uint32_t flagsByte = r.U8();
        const uint32_t flags = flagsByte & 0x7fu;
        const uint32_t bits = r.U8();
        const uint32_t fixtureCount = (flagsByte & 0x80u) != 0 ? previousFixtureCount : r.Var();
        previousFixtureCount = fixtureCount;
        if (r.Failed()) return "the body records are truncated";
        if ((flags & ~bodyFlagBits) != 0 || (bits & ~e_bodyKnownBits) != 0 || (bits & 3u) > 2u)
            return "a body record has unknown bits";
        if (fixtureCount != static_cast<uint32_t>(b->m_fixtureCount))
            return "a body's fixture count differs from this world's (not the same shape)";
        if ((bits & e_bodyMass) != 0 || k == 0) {
            if ((bits & e_bodyMass) != 0) {
                mass.mass = FiniteFloat(r), mass.invMass = FiniteFloat(r), mass.I = FiniteFloat(r);
                mass.invI = FiniteFloat(r), mass.localCenter = FiniteVec(r), mass.minExtent = FiniteFloat(r);
                mass.maxExtent = FiniteFloat(r);
                // The ranges the engine keeps: a blob outside them is not one it saved.
                if (!(mass.mass >= 0.0f && mass.invMass >= 0.0f && mass.I >= 0.0f && mass.invI >= 0.0f &&
                      mass.minExtent >= 0.0f && mass.maxExtent >= 0.0f))
                    return "a body's mass record is out of range";
            }
            s.masses.push_back(mass);
        }
        if ((bits & e_bodyParameters) != 0 || k == 0) {
            if ((bits & e_bodyParameters) != 0) {
                parameters.linearDamping = FiniteFloat(r), parameters.angularDamping = FiniteFloat(r);
                parameters.gravityScale = FiniteFloat(r);
                if (!(parameters.linearDamping >= 0.0f && parameters.angularDamping >= 0.0f &&
                      checks::Within(parameters.gravityScale, maxGravityScale)))
                    return "a body's damping or gravity scale is out of range";
            }
            s.bodyParameters.push_back(parameters);
        }
        Rot q;
        uint32_t* st = s.streams;
        q.s = FinitePacked(r, &st[s_qs]), q.c = FinitePacked(r, &st[s_qc]);
        Vec2 c;
        c.x = FinitePredicted(r, lastX + (lastX - lastX2));
        lastX2 = lastX, lastX = c.x;
        c.y = FinitePacked(r, &st[s_cy]);
        const float a = FinitePredicted(r, q.s);
        Vec2 p = c - Mul(q, mass.localCenter);
        if ((bits & e_bodyPosition) != 0) p.x = FinitePacked(r, &st[s_px]), p.y = FinitePacked(r, &st[s_py]);
        Vec2 v;
        float omega = 0.0f;
        if ((bits & e_bodyVelocity) != 0)
            v.x = FinitePacked(r, &st[s_vx]), v.y = FinitePacked(r, &st[s_vy]), omega = FinitePacked(r, &st[s_w]);
        const float sleepTime = (bits & e_bodySleepTime) != 0 ? FinitePacked(r, &st[s_sleep]) : 0.0f;
        Vec2 force;
        float torque = 0.0f;
        if ((bits & e_bodyForce) != 0)
            force.x = FinitePacked(r, &st[s_fx]), force.y = FinitePacked(r, &st[s_fy]),
            torque = FinitePacked(r, &st[s_torque]);
        if (r.Failed()) return "a body record is truncated or holds a non-finite value";
        record.flags = flags;
        record.type = bits & 3u;
        record.mass = static_cast<uint32_t>(s.masses.size() - 1);
        record.parameters = static_cast<uint32_t>(s.bodyParameters.size() - 1);
        record.q = q, record.p = p, record.c = c, record.a = a;
        record.v = v, record.omega = omega, record.sleepTime = sleepTime;
        record.force = force, record.torque = torque;

        for (Fixture* f = b->m_fixtureList; f != nullptr; f = f->m_next) {
            const uint32_t headerByte = r.U8();
            const uint32_t header = headerByte & 0x0fu;
            const uint32_t proxyCount = (headerByte >> 4) < 15u ? (headerByte >> 4) : r.Var();
            if (r.Failed()) return "the fixture records are truncated";
            if ((header & ~e_fixtureKnownBits) != 0) return "a fixture record has unknown bits";
            const int32_t childCount = f->m_shape->GetChildCount();
            if ((header & 3u) != static_cast<uint32_t>(f->m_shape->GetType()))
                return "a fixture's shape type differs from this world's (not the same shape)";
            if (proxyCount != 0 && proxyCount != static_cast<uint32_t>(childCount))
                return "a fixture's proxy count differs from its shape's children (not the same shape)";
            if ((header & e_fixtureParameters) != 0 || s.fixtureParameters.empty()) {
                if ((header & e_fixtureParameters) != 0) {
                    fp.friction = FiniteFloat(r), fp.restitution = FiniteFloat(r), fp.threshold = FiniteFloat(r);
                    fp.density = FiniteFloat(r);
                    fp.filter.categoryBits = static_cast<uint16_t>(r.U16());
                    fp.filter.maskBits = static_cast<uint16_t>(r.U16());
                    fp.filter.groupIndex = static_cast<int16_t>(static_cast<uint16_t>(r.U16()));
                    fp.sensor = (header & e_fixtureSensor) != 0;
                    if (!checks::Between(fp.friction, 0.0f, maxMaterialCoefficient) ||
                        !checks::Between(fp.restitution, 0.0f, maxMaterialCoefficient) || !(fp.threshold >= 0.0f) ||
                        !checks::Between(fp.density, 0.0f, maxDensity))
                        return "a fixture's material or density is out of range";
                }
                s.fixtureParameters.push_back(fp);
            }
            if (((header & e_fixtureSensor) != 0) != fp.sensor) return "a fixture's sensor flag is inconsistent";
            if (r.Failed()) return "a fixture record is truncated or holds a non-finite value";
            s.fixtureRecords.push_back(FixtureRecord{static_cast<uint32_t>(s.fixtureParameters.size() - 1), proxyCount,
                                                     static_cast<uint32_t>(s.fixtureProxies.size())});
            for (uint32_t i = 0; i < proxyCount; ++i) {
                const int64_t id64 = int64_t(previousProxy) + UnZigZag(r.Var());
                if (r.Failed() || id64 < 0 || id64 >= int64_t(capacity)) return "a fixture's proxy id is out of range";
                const uint32_t id = static_cast<uint32_t>(id64);
                previousProxy = static_cast<int32_t>(id);
                if (s.node[id].state != 2) return "a fixture's proxy id is not a leaf of the tree";
                if (BroadPhase::TreeKind(static_cast<int32_t>(id)) != ProxyTreeOf(static_cast<BodyType>(bits & 3u)))
                    return "a fixture's proxy is not in its body type's tree";
                if (s.node[id].claimed != 0) return "two fixture children claim the same proxy";
                s.node[id].claimed = 1;
                s.node[id].fixture = f;
                s.node[id].child = static_cast<int32_t>(i);
                s.node[id].category = ProxyCategory(static_cast<BodyType>(bits & 3u)); // the blob's type
                s.node[id].body = k;
                s.node[id].shape = static_cast<uint8_t>(f->m_shape->GetType());
                s.fixtureProxies.push_back(id);
            }
        }
    }
    int32_t claimed = 0;
    for (std::size_t id = 0; id < capacity; ++id)
        claimed += s.node[id].claimed != 0 ? 1 : 0;
    if (claimed != s.leafCount) return "the tree has leaves no fixture owns";
    in = r;
    return nullptr;
}

void WorldSnapshot::ApplyBodies(World* world, SnapshotScratch& s) {
    const int32_t bodyCount = world->m_bodyCount;
    for (int32_t k = 0; k < bodyCount; ++k) {
        Body* b = s.bodies[static_cast<std::size_t>(k)];
        b->m_worldIndex = s.bodyPlaces.empty() ? bodyCount - 1 - k : s.bodyPlaces[static_cast<std::size_t>(k)];
        world->m_bodies[static_cast<std::size_t>(b->m_worldIndex)] = b;
    }
    BroadPhase& broadPhase = world->m_contactManager.m_broadPhase;
    std::size_t fixtureAt = 0;
    for (int32_t k = 0; k < bodyCount; ++k) {
        if (k + 4 < bodyCount) PrefetchBytes(s.bodies[static_cast<std::size_t>(k + 4)], sizeof(Body));
        Body* b = s.bodies[static_cast<std::size_t>(k)];
        const BodyRecord& record = s.bodyRecords[static_cast<std::size_t>(k)];
        const MassRecord& mass = s.masses[record.mass];
        const BodyParameters& parameters = s.bodyParameters[record.parameters];
        b->m_flags = record.flags;
        b->m_type = static_cast<BodyType>(record.type);
        b->m_mass = mass.mass, b->m_invMass = mass.invMass, b->m_I = mass.I, b->m_invI = mass.invI;
        b->m_minExtent = mass.minExtent, b->m_maxExtent = mass.maxExtent;
        b->m_linearDamping = parameters.linearDamping, b->m_angularDamping = parameters.angularDamping;
        b->m_gravityScale = parameters.gravityScale;
        b->m_xf.q = record.q;
        b->m_xf.p = record.p;
        b->m_xf0 = b->m_xf; // a restore is a teleport: not interpolated
        // The sweep's start is the last step's start: read only inside a step, which sets it first.
        b->m_sweep.localCenter = mass.localCenter;
        b->m_sweep.c0 = b->m_sweep.c = record.c;
        b->m_sweep.a0 = b->m_sweep.a = record.a;
        b->m_sweep.alpha0 = 0.0f;
        b->m_linearVelocity = record.v;
        b->m_angularVelocity = record.omega;
        b->m_sleepTime = record.sleepTime;
        b->m_force = record.force;
        b->m_torque = record.torque;
        b->m_islandIndex = -1;
        b->m_contactList = nullptr; // the contacts are rebuilt

        for (Fixture* f = b->m_fixtureList; f != nullptr; f = f->m_next) {
            const FixtureRecord& fr = s.fixtureRecords[fixtureAt++];
            const FixtureParameters& fp = s.fixtureParameters[fr.parameters];
            f->m_friction = fp.friction, f->m_restitution = fp.restitution;
            f->m_restitutionThreshold = fp.threshold, f->m_density = fp.density;
            f->m_isSensor = fp.sensor;
            f->m_filter = fp.filter;
            f->m_proxyCount = static_cast<int32_t>(fr.proxyCount);
            for (uint32_t i = 0; i < fr.proxyCount; ++i) {
                const uint32_t id = s.fixtureProxies[fr.firstProxy + i];
                FixtureProxy* proxy = f->m_proxies + i;
                proxy->fixture = f;
                proxy->childIndex = static_cast<int32_t>(i);
                proxy->proxyId = static_cast<int32_t>(id);
                DynamicTree& tree = broadPhase.TreeOf(proxy->proxyId);
                const int32_t node = BroadPhase::NodeOf(proxy->proxyId);
                proxy->aabb = tree.m_nodes[node].aabb; // the broad-phase box (Fixture::GetAABB)
                tree.m_userData[node] = proxy;
            }
            const int32_t childCount = f->m_shape->GetChildCount();
            for (int32_t i = static_cast<int32_t>(fr.proxyCount); i < childCount; ++i)
                f->m_proxies[i].proxyId = BroadPhase::e_nullProxy;
        }
    }
}

const char* WorldSnapshot::CheckContacts(const World* world, Reader& in, SnapshotScratch& s) {
    Reader r = in; // a local copy: its position stays in registers while the stores go to the records
    const uint32_t count = r.Var();
    if (r.Failed() || count > snapshot::maxCount) return "the contact count is bad";
    // Whether every contact has the pair of the world's contact at its array place (a rollback's usually do): then
    // the blob's pairs are the world's, each once, and the contact manager's pair set stays as it is.
    const std::vector<Contact*>& current = world->m_contactManager.m_contacts;
    bool samePairs = current.size() == count;
    if (s.contacts.size() < count) s.contacts.resize(count);
    s.contactCount = count;
    s.contactExtras.clear();
    s.materials.clear();
    s.managerPlaceUsed.assign(count, 0);
    const std::size_t capacity = s.node.size();
    int32_t previousIndex = -1;
    int32_t previousLow = 0;
    uint32_t previousFlags = 0;
    RecentValues<PointPattern, recentPatterns> patterns;
    RecentValues<int32_t, recentDistances> distances;
    bool createdOrder[Shape::e_typeCount][Shape::e_typeCount];
    for (int32_t a = 0; a < Shape::e_typeCount; ++a)
        for (int32_t b = 0; b < Shape::e_typeCount; ++b)
            createdOrder[a][b] = Contact::IsCreatedOrder(a, b);
    for (uint32_t k = 0; k < count; ++k) {
        ContactRecord& record = s.contacts[k];
        const uint32_t header = r.U8();
        const uint32_t extras = (header & e_contactExtras) != 0 ? r.U8() : 0u;
        if ((header & e_contactSameFlags) != 0 && k == 0) return "the first contact has no flags";
        const uint32_t flags = (header & e_contactSameFlags) != 0 ? previousFlags : r.U8();
        previousFlags = flags;
        if ((flags & ~contactFlagBits) != 0 || (header & ~e_contactKnownBits) != 0 ||
            (extras & ~e_contactKnownExtras) != 0)
            return "a contact record has unknown bits";
        const int patternAt = static_cast<int>(header & e_contactPatternBits);
        PointPattern pattern;
        if (patternAt == recentPatterns) {
            pattern.kind = r.U8();
            pattern.counts = r.U8();
            if ((pattern.kind & ~e_patternKnownBits) != 0) return "a contact's point pattern has unknown bits";
            const int32_t n = Min(static_cast<int32_t>(pattern.counts & 3u), maxManifoldPoints);
            for (int32_t i = 0; i < n; ++i)
                pattern.ids[i] = (pattern.kind & e_patternWideIds) != 0 ? r.U32() : IdFromByte(r.U8()).key;
        } else {
            pattern = patterns.values[patternAt];
        }
        patterns.Use(patternAt, pattern);
        const int64_t low64 = int64_t(previousLow) + r.SignedVar();
        const int distanceAt = static_cast<int>((header >> e_contactDistanceShift) & 3u);
        const int64_t distance = distanceAt == recentDistances ? 1 + int64_t(r.Var()) : distances.values[distanceAt];
        if (r.Failed()) return "the contact records are truncated";
        if (distance < 1 || distance > int64_t(capacity)) return "a contact's proxy pair is bad";
        distances.Use(distanceAt, static_cast<int32_t>(distance));
        const int64_t high64 = low64 + distance;
        const uint32_t counts = pattern.counts;
        const int32_t solverCount = static_cast<int32_t>(counts & 3u);
        const int32_t touchingCount = static_cast<int32_t>((counts >> 2) & 3u);
        const uint32_t type = (counts >> 4) & 3u;
        const uint32_t mask = counts >> 6;
        if (solverCount > maxManifoldPoints || touchingCount > maxManifoldPoints || type > 2u)
            return "a contact's manifold is bad";
        const bool subset = (pattern.kind & e_patternSubset) != 0;
        if (subset) {
            if ((mask >> solverCount) != 0 || static_cast<int32_t>((mask & 1u) + (mask >> 1)) != touchingCount)
                return "a contact's point mask is bad";
        } else if (mask != 0) {
            return "a contact's point mask is bad";
        }
        if (low64 < 0 || high64 >= int64_t(capacity)) return "a contact's proxy is out of range";
        previousLow = static_cast<int32_t>(low64);
        const bool aIsHigh = (pattern.kind & e_patternAIsHigh) != 0;
        const uint32_t proxyA = static_cast<uint32_t>(aIsHigh ? high64 : low64);
        const uint32_t proxyB = static_cast<uint32_t>(aIsHigh ? low64 : high64);
        int32_t index = previousIndex + 1;
        if ((header & e_contactNextIndex) == 0) index = static_cast<int32_t>(r.Var());
        if (r.Failed() || index < 0 || static_cast<uint32_t>(index) >= count)
            return "a contact's array place is out of range";
        previousIndex = index;
        if ((extras & e_contactMaterial) != 0) {
            ContactMaterial m;
            m.friction = FiniteFloat(r), m.restitution = FiniteFloat(r);
            m.threshold = FiniteFloat(r), m.tangentSpeed = FiniteFloat(r);
            if (!checks::Between(m.friction, 0.0f, maxMaterialCoefficient) ||
                !checks::Between(m.restitution, 0.0f, maxMaterialCoefficient) || !(m.threshold >= 0.0f) ||
                !checks::Within(m.tangentSpeed, maxBodySpeed))
                return "a contact's material is out of range";
            s.materials.push_back(m);
        } else if (k == 0) {
            return "the first contact has no material";
        }

        const NodeInfo& nodeA = s.node[proxyA];
        const NodeInfo& nodeB = s.node[proxyB];
        if (nodeA.state != 2 || nodeB.state != 2) return "a contact's proxy is not a leaf";
        if (s.managerPlaceUsed[static_cast<std::size_t>(index)] != 0) return "two contacts have the same array place";
        s.managerPlaceUsed[static_cast<std::size_t>(index)] = 1;
        // From the node records the body records filled: no fixture or shape is read here.
        if (nodeA.fixture == nullptr || nodeB.fixture == nullptr) return "a contact's proxy has no fixture";
        if (nodeA.body == nodeB.body) return "a contact joins a body with itself";
        const int32_t typeA = nodeA.shape, typeB = nodeB.shape;
        if (!createdOrder[typeA][typeB]) return "a contact's shape pair is not one the engine makes";
        if (typeA == typeB && aIsHigh) return "a contact's proxy order is not the engine's";

        record.key = PairSet::Key(static_cast<int32_t>(proxyA), static_cast<int32_t>(proxyB));
        record.index = index;
        if (samePairs) {
            const std::size_t ahead = static_cast<std::size_t>(index) + 8;
            if (ahead < current.size() && current[ahead] != nullptr)
                PrefetchBytes(&current[ahead]->m_pairKey, sizeof(uint64_t));
            const Contact* there = current[static_cast<std::size_t>(index)];
            samePairs = there != nullptr && there->m_pairKey == record.key;
        }
        record.flags = flags;
        record.pattern = pattern;
        record.material = static_cast<uint32_t>(s.materials.size() - 1);
        record.extra = noExtra;
        for (int32_t i = 0; i < solverCount; ++i) {
            // The first point is predicted by the last first point that met the same features, the second by the
            // first (Save).
            if (i == 0) {
                ContactID id;
                id.key = pattern.ids[0];
                const std::size_t key = FeatureKey(id);
                record.normal[0] = FinitePacked(r, &s.featureNormal[key]);
                record.tangent[0] = FinitePacked(r, &s.featureTangent[key]);
                s.streams[s_normal1] = s.featureNormal[key], s.streams[s_tangent1] = s.featureTangent[key];
            } else {
                record.normal[i] = FinitePacked(r, &s.streams[s_normal1]);
                record.tangent[i] = FinitePacked(r, &s.streams[s_tangent1]);
            }
        }
        if (!subset || (extras & e_contactGeometry) != 0) {
            record.extra = static_cast<uint32_t>(s.contactExtras.size());
            ContactExtra& extra = s.contactExtras.emplace_back();
            extra.hasGeometry = (extras & e_contactGeometry) != 0;
            if (!subset) {
                Manifold& tm = extra.touching;
                const uint32_t tmType = r.U8();
                if (tmType > 2u) return "a contact's manifold type is bad";
                tm.type = static_cast<Manifold::Type>(tmType);
                tm.localNormal = FiniteVec(r);
                tm.localPoint = FiniteVec(r);
                tm.pointCount = touchingCount;
                for (int32_t i = 0; i < touchingCount; ++i) {
                    ManifoldPoint& mp = tm.points[i];
                    mp.id.key = r.U32();
                    mp.normalImpulse = FiniteFloat(r);
                    mp.tangentImpulse = FiniteFloat(r);
                    mp.localPoint = FiniteVec(r);
                }
            }
            if (extra.hasGeometry) {
                extra.localNormal = FiniteVec(r);
                extra.localPoint = FiniteVec(r);
                for (int32_t i = 0; i < solverCount; ++i)
                    extra.pointLocal[i] = FiniteVec(r);
                WorldManifold& wm = extra.world;
                wm.normal = FiniteVec(r);
                for (int32_t i = 0; i < solverCount; ++i) {
                    wm.points[i] = FiniteVec(r);
                    wm.separations[i] = FiniteFloat(r);
                }
            }
        }
        if (r.Failed()) return "a contact record is truncated or holds a non-finite value";
    }
    s.samePairs = samePairs;
    if (samePairs) {
        in = r;
        return nullptr;
    }
    // The pair keys into a set in one go, each slot asked from memory ahead: a pair may not come twice. The set is
    // then the contact manager's (ApplyContacts swaps it in).
    PairSet& pairs = s.pairs;
    pairs.Clear();
    pairs.Reserve(count);
    constexpr std::size_t ahead = 16;
    for (std::size_t k = 0; k < count; ++k) {
        if (k + ahead < count) pairs.Prefetch(s.contacts[k + ahead].key);
        if (!pairs.Insert(s.contacts[k].key)) return "two contacts have the same proxy pair";
    }
    in = r;
    return nullptr;
}

void WorldSnapshot::ApplyContacts(World* world, SnapshotScratch& s) {
    ContactManager& cm = world->m_contactManager;
    const std::size_t count = s.contactCount;
    // A contact of the world that has the blob's pair at the blob's array place, between the same fixture children,
    // is kept (a rollback's contacts mostly are): its fixtures, shapes and pair table entry are right already, so
    // only its state is written. The others are freed at the end, silently (a restore is not a physical event).
    std::vector<Contact*>& old = s.oldContacts;
    old.swap(cm.m_contacts);
    cm.m_contacts.assign(count, nullptr);
    cm.m_contactList = nullptr;
    cm.m_solverContacts.clear();
    constexpr std::size_t ahead = 8;
    for (std::size_t k = 0; k < count; ++k) {
        if (k + ahead < count) {
            const std::size_t next = static_cast<std::size_t>(s.contacts[k + ahead].index);
            if (next < old.size() && old[next] != nullptr) PrefetchBytes(old[next], sizeof(Contact));
        }
        const ContactRecord& record = s.contacts[k];
        const std::size_t index = static_cast<std::size_t>(record.index);
        const uint32_t low = static_cast<uint32_t>(record.key >> 32), high = static_cast<uint32_t>(record.key);
        const bool aIsHigh = (record.pattern.kind & e_patternAIsHigh) != 0;
        const std::size_t proxyA = aIsHigh ? high : low, proxyB = aIsHigh ? low : high;
        Fixture* fixtureA = s.node[proxyA].fixture;
        Fixture* fixtureB = s.node[proxyB].fixture;
        const int32_t childA = s.node[proxyA].child, childB = s.node[proxyB].child;
        Contact* c = index < old.size() ? old[index] : nullptr;
        if (c != nullptr && c->m_pairKey == record.key && c->m_fixtureA == fixtureA && c->m_indexA == childA &&
            c->m_fixtureB == fixtureB && c->m_indexB == childB) {
            old[index] = nullptr;
            c->m_toiCount = 0;
            c->m_toi = 1.0f;
            c->m_toiCandidate = -1;
        } else {
            c = Contact::Create(fixtureA, childA, fixtureB, childB, cm.m_allocator);
        }
        cm.m_contacts[index] = c;
        c->m_flags = record.flags;
        const ContactMaterial& m = s.materials[record.material];
        c->m_friction = m.friction, c->m_restitution = m.restitution, c->m_restitutionThreshold = m.threshold;
        c->m_tangentSpeed = m.tangentSpeed;
        const ContactExtra* extra = record.extra != noExtra ? &s.contactExtras[record.extra] : nullptr;
        const bool geometry = extra != nullptr && extra->hasGeometry;
        // The solver manifold: ids and impulses; the geometry only for a resting contact (an awake one's is
        // recomputed by the next narrow phase and reads as zero until then). The points are made here and stored
        // to both manifolds (reading them back from the contact would wait on the stores).
        const uint32_t counts = record.pattern.counts;
        const int32_t pointCount = static_cast<int32_t>(counts & 3u);
        const Manifold::Type type = static_cast<Manifold::Type>((counts >> 4) & 3u);
        const Vec2 localNormal = geometry ? extra->localNormal : Vec2();
        const Vec2 localPoint = geometry ? extra->localPoint : Vec2();
        ManifoldPoint points[maxManifoldPoints];
        for (int32_t i = 0; i < pointCount; ++i) {
            if (geometry) points[i].localPoint = extra->pointLocal[i];
            points[i].normalImpulse = record.normal[i];
            points[i].tangentImpulse = record.tangent[i];
            points[i].id.key = record.pattern.ids[i];
        }
        Manifold& sm = c->m_solverManifold;
        sm.pointCount = pointCount;
        sm.type = type;
        sm.localNormal = localNormal;
        sm.localPoint = localPoint;
        for (int32_t i = 0; i < maxManifoldPoints; ++i)
            sm.points[i] = points[i];
        if ((record.pattern.kind & e_patternSubset) != 0) {
            // The solver's points with the touching ones moved to the front (the places past the count keep the
            // solver's, as the saved program manifold had them).
            Manifold& tm = c->m_manifold;
            const uint32_t mask = counts >> 6;
            ManifoldPoint touching[maxManifoldPoints] = {points[0], points[1]};
            int32_t n = 0;
            for (int32_t i = 0; i < pointCount; ++i)
                if ((mask >> i) & 1u) touching[n++] = points[i];
            tm.type = type;
            tm.localNormal = localNormal;
            tm.localPoint = localPoint;
            for (int32_t i = 0; i < maxManifoldPoints; ++i)
                tm.points[i] = touching[i];
            tm.pointCount = n;
        } else {
            c->m_manifold = extra->touching;
        }
        c->m_worldManifold = geometry ? extra->world : WorldManifold{};
        cm.LinkContact(c);
        c->m_pairKey = record.key;
        c->m_managerIndex = record.index;
    }
    for (Contact* c : old) {
        if (c == nullptr) continue;
        c->~Contact();
        cm.m_allocator->Free(c, static_cast<int32_t>(sizeof(Contact)));
    }
    old.clear();
    cm.m_contactCount = static_cast<int32_t>(count);
    if (!s.samePairs) std::swap(cm.m_pairs, s.pairs);
}

template <bool apply>
const char* WorldSnapshot::LoadJoints(World* world, Reader& r, SnapshotScratch& s) {
    (void)world;
    // Body list positions: the target's bodies by their place in the list.
    for (Joint* j : s.joints) {
        const uint32_t type = r.U8();
        const uint32_t bodyA = r.Var();
        const uint32_t bodyB = r.Var();
        if (r.Failed()) return "the joint records are truncated";
        if (type != static_cast<uint32_t>(j->m_type))
            return "a joint's type differs from this world's (not the same shape)";
        if (bodyA >= s.bodies.size() || bodyB >= s.bodies.size() || s.bodies[bodyA] != j->m_bodyA ||
            s.bodies[bodyB] != j->m_bodyB)
            return "a joint's bodies differ from this world's (not the same shape)";
        JointReader<apply> reader{r};
        JointSolver::VisitState(j, reader);
        if (r.Failed()) return "a joint record is truncated or holds a non-finite or out-of-range value";
        if (apply) j->m_islandFlag = false;
    }
    return nullptr;
}

template <bool apply>
const char* WorldSnapshot::Load(World* world, Reader& r, SnapshotScratch& s) {
    for (uint32_t& prediction : s.streams)
        prediction = 0;
    for (std::size_t k = 0; k < featureKeys; ++k)
        s.featureNormal[k] = s.featureTangent[k] = 0;
    Vec2 gravity = FiniteVec(r);
    const float inv_dt0 = FiniteFloat(r);
    float tuning[6];
    for (float& t : tuning)
        t = FiniteFloat(r);
    const uint32_t switches = r.U8();
    const uint32_t stepIndex = r.Var();
    if (r.Failed()) return "the world record is truncated or holds a non-finite value";
    if ((switches & ~0x7fu) != 0) return "the world record has unknown bits";
    if (tuning[0] <= 0.0f || tuning[1] <= 0.0f || tuning[2] <= 0.0f || tuning[3] <= 0.0f || tuning[4] <= 0.0f ||
        tuning[5] < 0.0f || inv_dt0 < 0.0f || !checks::Within(gravity, maxGravity))
        return "the world's gravity or tuning is out of range";
    if (apply) {
        world->m_gravity = gravity;
        world->m_inv_dt0 = inv_dt0;
        world->m_contactHertz = tuning[0], world->m_contactDampingRatio = tuning[1];
        world->m_contactPushSpeed = tuning[2], world->m_jointHertz = tuning[3];
        world->m_jointDampingRatio = tuning[4], world->m_restitutionThreshold = tuning[5];
        world->m_allowSleep = (switches & e_worldAllowSleep) != 0;
        world->m_warmStarting = (switches & e_worldWarmStarting) != 0;
        world->m_continuousPhysics = (switches & e_worldContinuous) != 0;
        world->m_subStepping = (switches & e_worldSubStepping) != 0;
        world->m_clearForces = (switches & e_worldClearForces) != 0;
        world->m_newContacts = (switches & e_worldNewContacts) != 0;
        world->m_portableLanes = (switches & e_worldPortableLanes) != 0;
        world->m_contactManager.m_stepIndex = stepIndex;
    }
    // The tree, the bodies and the contacts are decoded by the checking pass only; the applying pass writes them
    // from its records and goes on at the joints.
    if (apply) {
        ApplyTrees(world, s);
        ApplyBodies(world, s);
        ApplyContacts(world, s);
        r = s.afterContacts;
    } else {
        if (const char* e = CheckTrees(r, s)) return e;
        if (const char* e = CheckBodies(world, r, s)) return e;
        FinishTrees(s);
        if (const char* e = CheckContacts(world, r, s)) return e;
        s.afterContacts = r;
    }
    if (const char* e = LoadJoints<apply>(world, r, s)) return e;
    if (!r.AtEnd()) return "the payload has bytes after its last section";
    return nullptr;
}

bool WorldSnapshot::ReadHeader(const char* call, const char* outcome, const uint8_t* data, std::size_t size,
                               Header* h) {
    if (size < snapshot::headerSize) {
        TUMBLE_ERROR(call, "the blob has %zu bytes, fewer than a snapshot header's %u; %s", size,
                     unsigned(snapshot::headerSize), outcome);
        return false;
    }
    if (data == nullptr) {
        TUMBLE_ERROR(call, "the blob is null; %s", outcome);
        return false;
    }
    if (std::memcmp(data, snapshot::magic, sizeof snapshot::magic) != 0) {
        TUMBLE_ERROR(call, "the blob is not a Tumble snapshot (no TMBLSNAP magic); %s", outcome);
        return false;
    }
    Reader header(data + 8, snapshot::headerSize - 8);
    const uint32_t version = header.U16();
    const uint32_t headerSize = header.U16();
    h->flags = header.U32();
    const uint32_t payloadSize = header.U32();
    h->bodyCount = header.U32();
    h->jointCount = header.U32();
    header.U32(); // contacts and proxies: for tools that read headers
    header.U32();
    const uint64_t checksum = header.U64();
    if (version != snapshot::formatVersion) {
        TUMBLE_ERROR(call, "the blob is snapshot format version %u; this engine reads version %u only; %s",
                     unsigned(version), unsigned(snapshot::formatVersion), outcome);
        return false;
    }
    if (headerSize != snapshot::headerSize || (h->flags & ~snapshot::knownFlags) != 0) {
        TUMBLE_ERROR(call, "the blob's header is corrupt (size %u, flags 0x%x); %s", unsigned(headerSize),
                     unsigned(h->flags), outcome);
        return false;
    }
    if (size - snapshot::headerSize != payloadSize) {
        TUMBLE_ERROR(call, "the blob has %zu payload bytes, its header says %u (truncated or padded); %s",
                     size - snapshot::headerSize, unsigned(payloadSize), outcome);
        return false;
    }
    h->payload = data + snapshot::headerSize;
    h->payloadSize = payloadSize;
    if (snapshot::Checksum(h->payload, payloadSize) != checksum) {
        TUMBLE_ERROR(call, "the blob's checksum does not match its contents (corrupt); %s", outcome);
        return false;
    }
    h->state = h->payload;
    h->stateSize = payloadSize;
    if ((h->flags & snapshot::flagDefinitions) != 0) {
        // The definitions come first, with their size.
        Reader r(h->payload, payloadSize);
        const uint32_t definitionsSize = r.U32();
        if (r.Failed() || definitionsSize > payloadSize - 4) {
            TUMBLE_ERROR(call, "the blob's definitions section is truncated; %s", outcome);
            return false;
        }
        h->definitions = h->payload + 4;
        h->definitionsSize = definitionsSize;
        h->state = h->definitions + definitionsSize;
        h->stateSize = payloadSize - 4 - definitionsSize;
    }
    return true;
}

bool WorldSnapshot::Restore(World* world, const uint8_t* data, std::size_t size) {
    Header h;
    if (!ReadHeader(restoreCall, "the world is unchanged", data, size, &h)) return false;
    const uint32_t bodyCount = h.bodyCount, jointCount = h.jointCount;
    if (bodyCount != static_cast<uint32_t>(world->m_bodyCount) ||
        jointCount != static_cast<uint32_t>(world->m_jointCount)) {
        TUMBLE_ERROR(restoreCall,
                     "the blob has %u bodies and %u joints, this world %d and %d (not the same shape); the "
                     "world is unchanged",
                     unsigned(bodyCount), unsigned(jointCount), int(world->m_bodyCount), int(world->m_jointCount));
        return false;
    }
    const uint8_t* payload = h.state;
    const std::size_t payloadSize = h.stateSize;
    SnapshotScratch& s = ScratchOf(*world);
    s.bodies.clear();
    s.bodies.reserve(bodyCount);
    for (Body* b = world->m_bodyList; b != nullptr; b = b->m_next)
        s.bodies.push_back(b);
    s.joints.clear();
    s.joints.reserve(jointCount);
    for (Joint* j = world->m_jointList; j != nullptr; j = j->m_next)
        s.joints.push_back(j);

    Reader check(payload, payloadSize);
    if (const char* error = Load<false>(world, check, s)) {
        TUMBLE_ERROR(restoreCall, "%s; the world is unchanged", error);
        return false;
    }
    Reader apply(payload, payloadSize);
    const char* error = Load<true>(world, apply, s);
    TUMBLE_ASSERT(error == nullptr); // the checking pass read the same bytes
    (void)error;
    return true;
}

// ---- Definitions: a new world from a blob ----

namespace {

constexpr const char* createCall = "World::CreateFromState";

void WriteVec(Writer& w, const Vec2& v) {
    w.Float(v.x), w.Float(v.y);
}

/// A polygon the engine could have made: 3 to 8 vertices, unit normals, every vertex inside every edge's line.
bool IsConvexPolygon(const PolygonShape& p) {
    if (p.m_count < 3 || p.m_count > maxPolygonVertices) return false;
    for (int32_t i = 0; i < p.m_count; ++i) {
        const Vec2 n = p.m_normals[i];
        if (Abs(Dot(n, n) - 1.0f) > 1.0e-3f) return false;
        for (int32_t j = 0; j < p.m_count; ++j)
            if (Dot(n, p.m_vertices[j] - p.m_vertices[i]) >
                1.0e-3f * (1.0f + Abs(p.m_vertices[i].x) + Abs(p.m_vertices[i].y)))
                return false;
    }
    return true;
}

} // namespace

void WorldSnapshot::SaveDefinitions(const World& world, Writer& w) {
    // Bodies in list order (their type and enabled state), each with its shapes in fixture-list order: what
    // CreateBody and CreateFixture need; everything else comes from the state sections.
    w.Var(static_cast<uint32_t>(world.m_bodyCount));
    for (const Body* b = world.m_bodyList; b != nullptr; b = b->m_next) {
        w.U8(static_cast<uint32_t>(b->m_type) | (b->IsEnabled() ? 4u : 0u));
        w.Var(static_cast<uint32_t>(b->m_fixtureCount));
        for (const Fixture* f = b->m_fixtureList; f != nullptr; f = f->m_next) {
            const Shape* shape = f->m_shape;
            w.U8(static_cast<uint32_t>(shape->GetType()));
            w.Float(shape->m_radius);
            switch (shape->GetType()) {
                case Shape::e_circle:
                    WriteVec(w, static_cast<const CircleShape*>(shape)->m_p);
                    break;
                case Shape::e_edge: {
                    const auto* e = static_cast<const EdgeShape*>(shape);
                    WriteVec(w, e->m_vertex0), WriteVec(w, e->m_vertex1), WriteVec(w, e->m_vertex2);
                    WriteVec(w, e->m_vertex3);
                    w.U8((e->m_hasVertex0 ? 1u : 0u) | (e->m_hasVertex3 ? 2u : 0u) | (e->m_oneSided ? 4u : 0u));
                    break;
                }
                case Shape::e_polygon: {
                    const auto* p = static_cast<const PolygonShape*>(shape);
                    w.Var(static_cast<uint32_t>(p->m_count));
                    WriteVec(w, p->m_centroid);
                    for (int32_t i = 0; i < p->m_count; ++i)
                        WriteVec(w, p->m_vertices[i]), WriteVec(w, p->m_normals[i]);
                    break;
                }
                case Shape::e_chain: {
                    const auto* c = static_cast<const ChainShape*>(shape);
                    w.Var(static_cast<uint32_t>(c->m_count));
                    for (int32_t i = 0; i < c->m_count; ++i)
                        WriteVec(w, c->m_vertices[i]);
                    WriteVec(w, c->m_prevVertex), WriteVec(w, c->m_nextVertex);
                    w.U8((c->m_hasPrevVertex ? 1u : 0u) | (c->m_hasNextVertex ? 2u : 0u) | (c->m_oneSided ? 4u : 0u));
                    break;
                }
                default:
                    break;
            }
        }
    }
    // Joints in list order: type, bodies (list positions), collideConnected, and a gear's two joints (list
    // positions). Their values come from the state's joint records.
    std::vector<const Body*> bodies;
    for (const Body* b = world.m_bodyList; b != nullptr; b = b->m_next)
        bodies.push_back(b);
    std::vector<int32_t> positionOfIndex(bodies.size());
    for (std::size_t k = 0; k < bodies.size(); ++k)
        positionOfIndex[static_cast<std::size_t>(bodies[k]->m_worldIndex)] = static_cast<int32_t>(k);
    std::vector<Joint*> joints;
    for (Joint* j = world.m_jointList; j != nullptr; j = j->m_next)
        joints.push_back(j);
    const auto jointPosition = [&joints](const Joint* joint) {
        for (std::size_t k = 0; k < joints.size(); ++k)
            if (joints[k] == joint) return static_cast<uint32_t>(k);
        return static_cast<uint32_t>(joints.size());
    };
    w.Var(static_cast<uint32_t>(joints.size()));
    for (Joint* j : joints) {
        w.U8(static_cast<uint32_t>(j->m_type) | (j->m_collideConnected ? 0x80u : 0u));
        w.Var(static_cast<uint32_t>(positionOfIndex[static_cast<std::size_t>(j->m_bodyA->m_worldIndex)]));
        w.Var(static_cast<uint32_t>(positionOfIndex[static_cast<std::size_t>(j->m_bodyB->m_worldIndex)]));
        if (j->m_type == e_gearJoint) {
            auto* gear = static_cast<GearJoint*>(j);
            w.Var(jointPosition(gear->GetJoint1()));
            w.Var(jointPosition(gear->GetJoint2()));
        }
    }
}

template <bool apply>
const char* WorldSnapshot::LoadDefinitions(World* world, Reader& r, SnapshotScratch& s) {
    // Bodies are created last first and fixtures likewise, so that the lists come out in the blob's order: the
    // checking pass records where each record starts.
    const uint32_t bodyCount = r.Var();
    if (r.Failed() || bodyCount > snapshot::maxCount) return "the definitions' body count is bad";
    std::vector<std::size_t>& bodyAt = s.definitionOffsets;
    if (!apply) bodyAt.clear();
    for (uint32_t k = 0; k < bodyCount; ++k) {
        if (!apply) bodyAt.push_back(r.Offset());
        const uint32_t type = r.U8();
        const uint32_t fixtureCount = r.Var();
        if (r.Failed() || (type & 3u) > 2u || (type & ~7u) != 0 || fixtureCount > snapshot::maxCount)
            return "a body definition is bad";
        for (uint32_t f = 0; f < fixtureCount; ++f) {
            const uint32_t shapeType = r.U8();
            const float radius = FiniteFloat(r);
            if (r.Failed() || radius < 0.0f) return "a shape definition is bad";
            switch (shapeType) {
                case Shape::e_circle:
                    FiniteVec(r);
                    break;
                case Shape::e_edge:
                    FiniteVec(r), FiniteVec(r), FiniteVec(r), FiniteVec(r);
                    if (r.U8() > 7u) return "an edge definition is bad";
                    break;
                case Shape::e_polygon: {
                    PolygonShape p;
                    const uint32_t count = r.Var();
                    if (count < 3 || count > uint32_t(maxPolygonVertices)) return "a polygon definition is bad";
                    p.m_count = static_cast<int32_t>(count);
                    p.m_centroid = FiniteVec(r);
                    for (uint32_t i = 0; i < count; ++i) {
                        p.m_vertices[i] = FiniteVec(r);
                        p.m_normals[i] = FiniteVec(r);
                    }
                    if (r.Failed() || !IsConvexPolygon(p)) return "a polygon definition is not a convex polygon";
                    break;
                }
                case Shape::e_chain: {
                    const uint32_t count = r.Var();
                    if (r.Failed() || count < 2 || count > snapshot::maxCount) return "a chain definition is bad";
                    for (uint32_t i = 0; i < count; ++i)
                        FiniteVec(r);
                    FiniteVec(r), FiniteVec(r);
                    if (r.U8() > 7u) return "a chain definition is bad";
                    break;
                }
                default:
                    return "a shape definition has an unknown type";
            }
            if (r.Failed()) return "a shape definition is truncated or holds a non-finite value";
        }
    }
    const uint32_t jointCount = r.Var();
    if (r.Failed() || jointCount > snapshot::maxCount) return "the definitions' joint count is bad";
    std::vector<uint32_t>& joints = s.definitionJoints; // type, bodyA, bodyB, joint1, joint2 per joint
    if (!apply) joints.clear();
    for (uint32_t k = 0; k < jointCount; ++k) {
        const uint32_t type = r.U8();
        const uint32_t bodyA = r.Var(), bodyB = r.Var();
        uint32_t joint1 = 0, joint2 = 0;
        if ((type & 0x7fu) == e_gearJoint) joint1 = r.Var(), joint2 = r.Var();
        if (r.Failed()) return "the joint definitions are truncated";
        if ((type & 0x7fu) < e_revoluteJoint || (type & 0x7fu) > e_motorJoint)
            return "a joint definition has an unknown type";
        if (bodyA >= bodyCount || bodyB >= bodyCount || bodyA == bodyB) return "a joint definition's bodies are bad";
        if ((type & 0x7fu) == e_gearJoint) {
            // A gear couples two older joints (later in the list) of revolute or prismatic type.
            if (joint1 <= k || joint2 <= k || joint1 >= jointCount || joint2 >= jointCount)
                return "a gear definition's joints are bad";
        }
        if (!apply) joints.insert(joints.end(), {type, bodyA, bodyB, joint1, joint2});
    }
    if (!apply) {
        for (uint32_t k = 0; k < jointCount; ++k) {
            if ((joints[5 * k] & 0x7fu) != e_gearJoint) continue;
            for (uint32_t side = 0; side < 2; ++side) {
                const uint32_t t = joints[5 * joints[5 * k + 3 + side]] & 0x7fu;
                if (t != e_revoluteJoint && t != e_prismaticJoint) return "a gear definition's joints are bad";
            }
        }
        return nullptr;
    }

    // Build: bodies last first, their fixtures last first; then joints oldest (last) first.
    std::vector<Body*> bodies(bodyCount, nullptr);
    for (uint32_t k = bodyCount; k-- > 0;) {
        Reader b = r.At(bodyAt[k]);
        const uint32_t type = b.U8();
        const uint32_t fixtureCount = b.Var();
        BodyDef bd;
        bd.type = static_cast<BodyType>(type & 3u);
        bd.enabled = (type & 4u) != 0;
        Body* body = world->CreateBody(&bd);
        if (body == nullptr) return "a body could not be created";
        bodies[k] = body;
        std::vector<std::size_t> fixtureAt;
        for (uint32_t f = 0; f < fixtureCount; ++f) {
            fixtureAt.push_back(b.Offset());
            const uint32_t shapeType = b.U8();
            b.Float();
            const uint32_t floats = shapeType == Shape::e_circle ? 2u : shapeType == Shape::e_edge ? 8u : 0u;
            for (uint32_t i = 0; i < floats; ++i)
                b.Float();
            if (shapeType == Shape::e_edge) b.U8();
            if (shapeType == Shape::e_polygon) {
                const uint32_t count = b.Var();
                for (uint32_t i = 0; i < 2 + 4 * count; ++i)
                    b.Float();
            }
            if (shapeType == Shape::e_chain) {
                const uint32_t count = b.Var();
                for (uint32_t i = 0; i < 2 * count + 4; ++i)
                    b.Float();
                b.U8();
            }
        }
        for (std::size_t f = fixtureAt.size(); f-- > 0;) {
            Reader fr = r.At(fixtureAt[f]);
            const uint32_t shapeType = fr.U8();
            const float radius = fr.Float();
            FixtureDef fd;
            CircleShape circle;
            EdgeShape edge;
            PolygonShape polygon;
            ChainShape chain;
            switch (shapeType) {
                case Shape::e_circle:
                    circle.m_radius = radius;
                    circle.m_p = FiniteVec(fr);
                    fd.shape = &circle;
                    break;
                case Shape::e_edge: {
                    edge.m_radius = radius;
                    edge.m_vertex0 = FiniteVec(fr), edge.m_vertex1 = FiniteVec(fr), edge.m_vertex2 = FiniteVec(fr);
                    edge.m_vertex3 = FiniteVec(fr);
                    const uint32_t flags = fr.U8();
                    edge.m_hasVertex0 = (flags & 1u) != 0, edge.m_hasVertex3 = (flags & 2u) != 0;
                    edge.m_oneSided = (flags & 4u) != 0;
                    fd.shape = &edge;
                    break;
                }
                case Shape::e_polygon: {
                    polygon.m_radius = radius;
                    polygon.m_count = static_cast<int32_t>(fr.Var());
                    polygon.m_centroid = FiniteVec(fr);
                    for (int32_t i = 0; i < polygon.m_count; ++i) {
                        polygon.m_vertices[i] = FiniteVec(fr);
                        polygon.m_normals[i] = FiniteVec(fr);
                    }
                    fd.shape = &polygon;
                    break;
                }
                default: {
                    const uint32_t count = fr.Var();
                    std::vector<Vec2> vertices(count);
                    for (Vec2& v : vertices)
                        v = FiniteVec(fr);
                    const Vec2 prev = FiniteVec(fr), next = FiniteVec(fr);
                    const uint32_t flags = fr.U8();
                    // The vertices as they are (a loop's last repeats its first); ghosts and sidedness after.
                    chain.m_vertices = static_cast<Vec2*>(std::malloc(sizeof(Vec2) * count));
                    if (chain.m_vertices == nullptr) return "out of memory for a chain";
                    std::memcpy(chain.m_vertices, vertices.data(), sizeof(Vec2) * count);
                    chain.m_count = static_cast<int32_t>(count);
                    chain.m_radius = radius;
                    chain.m_prevVertex = prev, chain.m_nextVertex = next;
                    chain.m_hasPrevVertex = (flags & 1u) != 0, chain.m_hasNextVertex = (flags & 2u) != 0;
                    chain.m_oneSided = (flags & 4u) != 0;
                    fd.shape = &chain;
                    break;
                }
            }
            if (body->CreateFixture(&fd) == nullptr) return "a fixture could not be created";
        }
    }
    std::vector<Joint*> created(jointCount, nullptr);
    for (uint32_t k = jointCount; k-- > 0;) {
        const uint32_t* j = &joints[5 * k];
        Body* bodyA = bodies[j[1]];
        Body* bodyB = bodies[j[2]];
        const bool collide = (j[0] & 0x80u) != 0;
        Joint* joint = nullptr;
        // Each type from a definition its checks accept; the state's joint record then sets every value.
        const auto make = [&](auto def) {
            def.bodyA = bodyA;
            def.bodyB = bodyB;
            def.collideConnected = collide;
            return world->CreateJoint(&def);
        };
        switch (j[0] & 0x7fu) {
            case e_revoluteJoint:
                joint = make(RevoluteJointDef());
                break;
            case e_prismaticJoint:
                joint = make(PrismaticJointDef());
                break;
            case e_distanceJoint:
                joint = make(DistanceJointDef());
                break;
            case e_pulleyJoint:
                joint = make(PulleyJointDef());
                break;
            case e_mouseJoint:
                joint = make(MouseJointDef());
                break;
            case e_gearJoint: {
                GearJointDef def;
                def.joint1 = created[j[3]];
                def.joint2 = created[j[4]];
                joint = make(def);
                break;
            }
            case e_wheelJoint:
                joint = make(WheelJointDef());
                break;
            case e_weldJoint:
                joint = make(WeldJointDef());
                break;
            case e_frictionJoint:
                joint = make(FrictionJointDef());
                break;
            case e_ropeJoint:
                joint = make(RopeJointDef());
                break;
            default:
                joint = make(MotorJointDef());
                break;
        }
        if (joint == nullptr) return "a joint could not be created";
        created[k] = joint;
    }
    return nullptr;
}

std::unique_ptr<World> WorldSnapshot::Create(const uint8_t* data, std::size_t size) {
    Header h;
    if (!ReadHeader(createCall, "no world made", data, size, &h)) return nullptr;
    if ((h.flags & snapshot::flagDefinitions) == 0) {
        TUMBLE_ERROR(createCall, "the blob holds no definitions (save it with SaveState(true)); no world made");
        return nullptr;
    }
    // Gravity is the state's first record: the world is made with it (it is restored anyway).
    Reader g(h.state, h.stateSize);
    const Vec2 gravity = FiniteVec(g);
    if (g.Failed()) {
        TUMBLE_ERROR(createCall, "the blob's world record is bad; no world made");
        return nullptr;
    }
    auto world = std::make_unique<World>(gravity);
    SnapshotScratch& s = ScratchOf(*world);
    Reader check(h.definitions, h.definitionsSize);
    const char* error = LoadDefinitions<false>(world.get(), check, s);
    if (error == nullptr && !check.AtEnd()) error = "the definitions section has bytes after its end";
    if (error == nullptr) {
        Reader build(h.definitions, h.definitionsSize);
        error = LoadDefinitions<true>(world.get(), build, s);
    }
    if (error != nullptr) {
        TUMBLE_ERROR(createCall, "%s; no world made", error);
        return nullptr;
    }
    if (!Restore(world.get(), data, size)) {
        TUMBLE_ERROR(createCall, "the blob's state does not restore into its own definitions; no world made");
        return nullptr;
    }
    return world;
}

// ---- World's calls ----

std::vector<uint8_t> World::SaveState(bool withDefinitions) const {
    std::vector<uint8_t> blob;
    SaveState(&blob, withDefinitions);
    return blob;
}

bool World::SaveState(std::vector<uint8_t>* blob, bool withDefinitions) const {
    if (blob == nullptr) {
        TUMBLE_ERROR("World::SaveState", "blob is null; nothing saved");
        return false;
    }
    if (m_locked) {
        TUMBLE_ERROR("World::SaveState", "called during %s; refused (record it and do it afterwards)",
                     m_lockedBy != nullptr ? m_lockedBy : "a callback of World::Step");
        blob->clear();
        return false;
    }
    WorldSnapshot::Save(*this, withDefinitions, blob);
    return true;
}

bool World::RestoreState(const uint8_t* data, std::size_t size) {
    if (RefuseWhenLocked("World::RestoreState")) return false;
    return WorldSnapshot::Restore(this, data, size);
}

std::unique_ptr<World> World::CreateFromState(const uint8_t* data, std::size_t size) {
    return WorldSnapshot::Create(data, size);
}

} // namespace tumble
