// World::SaveState / RestoreState (docs/snapshots.md): a snapshot taken at step 300 of each scene, restored into a
// fresh world of the same shape and stepped 300 more, equals the original at step 600 bit for bit; bad blobs are
// refused with the world unchanged; restoring inside a callback is refused.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <memory>
#include <vector>

#include "dynamics/snapshot_format.h"
#include "error_capture.h"
#include "tumble/scenes/snapshot_scenes.h"
#include "tumble/tumble.h"

namespace tumble {
namespace {

using scenes::snapshot::Scenes;
using scenes::snapshot::SnapshotScene;

constexpr float dt = 1.0f / 60.0f;

void StepN(World& world, int steps) {
    for (int i = 0; i < steps; ++i)
        world.Step(dt, 8, 3);
}

uint32_t Bits(float x) {
    uint32_t b;
    std::memcpy(&b, &x, sizeof b);
    return b;
}

/// Every body's pose and velocities, bit for bit.
std::vector<uint32_t> BodyBits(const World& world) {
    std::vector<uint32_t> bits;
    for (const Body* b = world.GetBodyList(); b != nullptr; b = b->GetNext()) {
        const Transform& xf = b->GetTransform();
        for (float x : {xf.p.x, xf.p.y, xf.q.s, xf.q.c, b->GetWorldCenter().x, b->GetWorldCenter().y, b->GetAngle(),
                        b->GetLinearVelocity().x, b->GetLinearVelocity().y, b->GetAngularVelocity()})
            bits.push_back(Bits(x));
        bits.push_back(b->IsAwake() ? 1u : 0u);
    }
    return bits;
}

/// The world's contact objects, in list order (a restore keeps some and makes others).
std::vector<const Contact*> ContactObjects(const World& world) {
    std::vector<const Contact*> contacts;
    for (const Contact* c = world.GetContactList(); c != nullptr; c = c->GetNext())
        contacts.push_back(c);
    return contacts;
}

/// Re-seals a payload after a test changed it, so the loader's checks behind the checksum are reached.
void Reseal(std::vector<uint8_t>* blob) {
    const uint64_t checksum =
        snapshot::Checksum(blob->data() + snapshot::headerSize, blob->size() - snapshot::headerSize);
    for (int b = 0; b < 8; ++b)
        (*blob)[36 + static_cast<std::size_t>(b)] = static_cast<uint8_t>(checksum >> (8 * b));
}

class SnapshotSceneTest : public ::testing::TestWithParam<SnapshotScene> {};

TEST_P(SnapshotSceneTest, RestoredWorldStepsOnBitForBit) {
    const SnapshotScene& scene = GetParam();
    World original(Vec2(0.0f, -10.0f));
    scene.build(original);
    StepN(original, 300);
    const std::vector<uint8_t> blob = original.SaveState();
    ASSERT_GT(blob.size(), snapshot::headerSize);
    const uint64_t hashAt300 = original.Hash();
    StepN(original, 300);

    World restored(Vec2(0.0f, -10.0f));
    scene.build(restored);
    ASSERT_TRUE(restored.RestoreState(blob));
    EXPECT_EQ(restored.Hash(), hashAt300);
    // Saving the restored world gives the same bytes.
    EXPECT_EQ(restored.SaveState(), blob);
    StepN(restored, 300);
    EXPECT_EQ(restored.Hash(), original.Hash());
    EXPECT_EQ(BodyBits(restored), BodyBits(original));
    EXPECT_EQ(restored.GetContactCount(), original.GetContactCount());
}

TEST_P(SnapshotSceneTest, WorldMadeFromTheBlobStepsOnBitForBit) {
    const SnapshotScene& scene = GetParam();
    World original(Vec2(0.0f, -10.0f));
    scene.build(original);
    StepN(original, 300);
    const std::vector<uint8_t> full = original.SaveState(true);
    const std::vector<uint8_t> state = original.SaveState();
    EXPECT_GT(full.size(), state.size());
    StepN(original, 300);

    std::unique_ptr<World> made = World::CreateFromState(full);
    ASSERT_NE(made, nullptr);
    EXPECT_EQ(made->GetBodyCount(), original.GetBodyCount());
    EXPECT_EQ(made->GetJointCount(), original.GetJointCount());
    // The made world saves the same state as the one it came from did.
    EXPECT_EQ(made->SaveState(), state);
    StepN(*made, 300);
    EXPECT_EQ(made->Hash(), original.Hash());
    EXPECT_EQ(BodyBits(*made), BodyBits(original));

    // A blob with definitions restores into a world of the same shape too.
    World restored(Vec2(0.0f, -10.0f));
    scene.build(restored);
    ASSERT_TRUE(restored.RestoreState(full));
    StepN(restored, 300);
    EXPECT_EQ(restored.Hash(), original.Hash());
}

TEST_P(SnapshotSceneTest, RollingBackTheSameWorldRepeatsTheRun) {
    const SnapshotScene& scene = GetParam();
    World world(Vec2(0.0f, -10.0f));
    scene.build(world);
    StepN(world, 300);
    const std::vector<uint8_t> blob = world.SaveState();
    StepN(world, 300);
    const uint64_t first = world.Hash();
    const std::vector<uint32_t> firstBits = BodyBits(world);
    // Back to step 300 (the world has moved on: other contacts, another tree) and on again.
    ASSERT_TRUE(world.RestoreState(blob));
    StepN(world, 300);
    EXPECT_EQ(world.Hash(), first);
    EXPECT_EQ(BodyBits(world), firstBits);
}

INSTANTIATE_TEST_SUITE_P(Scenes, SnapshotSceneTest, ::testing::ValuesIn(Scenes()),
                         [](const ::testing::TestParamInfo<SnapshotScene>& info) { return info.param.name; });

TEST(SnapshotScenes, SleepingPileIsAsleepAtTheSnapshotAndWokenAfter) {
    // The scene must exercise what it is meant to: sleeping bodies at step 300, woken before step 600.
    World world(Vec2(0.0f, -10.0f));
    Scenes()[3].build(world);
    StepN(world, 300);
    int asleep = 0;
    for (const Body* b = world.GetBodyList(); b != nullptr; b = b->GetNext())
        asleep += (b->GetType() == dynamicBody && !b->IsAwake()) ? 1 : 0;
    EXPECT_GE(asleep, 15);
    // The ball lands near step 334 and wakes the stack it hits.
    StepN(world, 60);
    int awake = 0;
    for (const Body* b = world.GetBodyList(); b != nullptr; b = b->GetNext())
        awake += b->IsAwake() ? 1 : 0;
    EXPECT_GE(awake, 3);
}

class SnapshotErrors : public ::testing::Test {
  protected:
    void SetUp() override {
        Scenes()[0].build(world);
        StepN(world, 60);
        blob = world.SaveState();
        StepN(world, 20); // the world differs from the blob
        hash = world.Hash();
        bits = BodyBits(world);
    }
    void ExpectRefused(const std::vector<uint8_t>& bad, const char* text) {
        testing::ErrorCapture errors;
        EXPECT_FALSE(world.RestoreState(bad.data(), bad.size()));
        EXPECT_TRUE(errors.Saw(text)) << (errors.Count() > 0 ? errors.Messages()[0] : std::string("no error"));
        EXPECT_TRUE(errors.Saw("World::RestoreState"));
        EXPECT_EQ(world.Hash(), hash);
        EXPECT_EQ(BodyBits(world), bits);
    }
    World world{Vec2(0.0f, -10.0f)};
    std::vector<uint8_t> blob;
    uint64_t hash = 0;
    std::vector<uint32_t> bits;
};

TEST_F(SnapshotErrors, TruncatedBlobsAreRefused) {
    for (std::size_t size : {std::size_t(0), std::size_t(7), std::size_t(snapshot::headerSize - 1),
                             std::size_t(snapshot::headerSize), blob.size() / 2, blob.size() - 1}) {
        std::vector<uint8_t> bad(blob.begin(), blob.begin() + static_cast<std::ptrdiff_t>(size));
        ExpectRefused(bad, size < snapshot::headerSize ? "fewer than" : "truncated");
    }
    testing::ErrorCapture errors;
    EXPECT_FALSE(world.RestoreState(nullptr, 100));
    EXPECT_TRUE(errors.Saw("null"));
}

TEST_F(SnapshotErrors, CorruptBlobsAreRefused) {
    for (std::size_t at : {std::size_t(snapshot::headerSize), std::size_t(snapshot::headerSize + 40), blob.size() / 2,
                           blob.size() - 1}) {
        std::vector<uint8_t> bad = blob;
        bad[at] ^= 0x10;
        ExpectRefused(bad, "checksum");
    }
}

TEST_F(SnapshotErrors, ForeignAndOtherVersionBlobsAreRefused) {
    std::vector<uint8_t> foreign = blob;
    foreign[0] = 'X';
    ExpectRefused(foreign, "not a Tumble snapshot");
    std::vector<uint8_t> text(200, 'a');
    ExpectRefused(text, "not a Tumble snapshot");
    std::vector<uint8_t> newer = blob;
    newer[8] = static_cast<uint8_t>(snapshot::formatVersion + 1);
    ExpectRefused(newer, "version");
    std::vector<uint8_t> flagged = blob;
    flagged[12] = 0x80;
    ExpectRefused(flagged, "header is corrupt");
}

TEST_F(SnapshotErrors, BlobsOfAnotherShapeAreRefused) {
    World other(Vec2(0.0f, -10.0f));
    Scenes()[1].build(other);
    const std::vector<uint8_t> otherBlob = other.SaveState();
    ExpectRefused(otherBlob, "not the same shape");

    // The same body count with a circle where the pyramid has a box.
    World circles(Vec2(0.0f, -10.0f));
    Scenes()[0].build(circles);
    Body* last = circles.GetBodyList();
    last->DestroyFixture(last->GetFixtureList());
    CircleShape circle;
    circle.m_radius = 0.5f;
    last->CreateFixture(&circle, 1.0f);
    ExpectRefused(circles.SaveState(), "not the same shape");
}

TEST_F(SnapshotErrors, ResealedCorruptPayloadsAreRefusedOrRestoreSafely) {
    // Behind the checksum every section is checked: flipping any byte and re-sealing must either be refused with
    // the world unchanged, or restore a world that steps without trouble.
    int refused = 0;
    for (std::size_t at = snapshot::headerSize; at < blob.size(); at += 7) {
        std::vector<uint8_t> bad = blob;
        bad[at] ^= 0x5a;
        Reseal(&bad);
        testing::ErrorCapture errors;
        World target(Vec2(0.0f, -10.0f));
        Scenes()[0].build(target);
        const uint64_t before = target.Hash();
        if (!target.RestoreState(bad)) {
            ++refused;
            EXPECT_EQ(target.Hash(), before);
            EXPECT_GE(errors.Count(), 1u);
        } else {
            StepN(target, 2);
        }
    }
    EXPECT_GT(refused, 0);
}

TEST_F(SnapshotErrors, StructuralCorruptionIsRefused) {
    // The tree's capacity (the payload's first varint after the world record: 9 floats, a byte and the step index,
    // one varint byte at step 60) made too small.
    std::vector<uint8_t> bad = blob;
    ASSERT_EQ(bad[snapshot::headerSize + 37], 60u) << "the step index";
    bad[snapshot::headerSize + 38] = 1;
    Reseal(&bad);
    ExpectRefused(bad, "World::RestoreState");
}

class RestoringListener : public ContactListener {
  public:
    World* world = nullptr;
    const std::vector<uint8_t>* blob = nullptr;
    int refused = 0;
    int saveRefused = 0;
    std::vector<uint8_t> buffer{1, 2, 3};
    int bufferRefused = 0;
    void BeginContact(Contact*) override {
        if (!world->RestoreState(*blob)) ++refused;
        if (world->SaveState().empty()) ++saveRefused;
        if (!world->SaveState(&buffer) && buffer.empty()) ++bufferRefused;
    }
};

TEST(SnapshotLock, RestoreAndSaveInsideACallbackAreRefused) {
    World world(Vec2(0.0f, -10.0f));
    Scenes()[0].build(world);
    const std::vector<uint8_t> blob = world.SaveState();
    RestoringListener listener;
    listener.world = &world;
    listener.blob = &blob;
    world.SetContactListener(&listener);
    testing::ErrorCapture errors;
    world.Step(dt, 8, 3);
    EXPECT_GT(listener.refused, 0);
    EXPECT_EQ(listener.refused, listener.saveRefused);
    EXPECT_EQ(listener.refused, listener.bufferRefused);
    EXPECT_TRUE(errors.Saw("World::RestoreState"));
    EXPECT_TRUE(errors.Saw("called during"));
    world.SetContactListener(nullptr);
    EXPECT_TRUE(world.RestoreState(blob)); // and fine once the step is over
}

TEST(SnapshotFormat, TheStepIndexIsRestored) {
    // The step index picks the steps in which a resting polygon pair searches its separating axis (the others
    // re-clip its features), so a restored world must continue from the original's: into a world of the same
    // shape that has stepped a different number of times, and into a new world.
    World original(Vec2(0.0f, -10.0f));
    Scenes()[0].build(original);
    StepN(original, 37);
    const std::vector<uint8_t> blob = original.SaveState(true);
    World other(Vec2(0.0f, -10.0f));
    Scenes()[0].build(other);
    StepN(other, 5);
    ASSERT_NE(other.GetContactManager().m_stepIndex, original.GetContactManager().m_stepIndex);
    ASSERT_TRUE(other.RestoreState(blob));
    EXPECT_EQ(other.GetContactManager().m_stepIndex, 37u);
    const std::unique_ptr<World> made = World::CreateFromState(blob);
    ASSERT_NE(made, nullptr);
    EXPECT_EQ(made->GetContactManager().m_stepIndex, 37u);
    StepN(original, 1);
    EXPECT_EQ(original.GetContactManager().m_stepIndex, 38u);
}

TEST(SnapshotFormat, CreateFromStateRefusesBlobsWithoutDefinitionsOrBad) {
    World a(Vec2(0.0f, -10.0f));
    Scenes()[1].build(a);
    testing::ErrorCapture errors;
    EXPECT_EQ(World::CreateFromState(a.SaveState()), nullptr);
    EXPECT_TRUE(errors.Saw("no definitions"));
    std::vector<uint8_t> full = a.SaveState(true);
    std::vector<uint8_t> cut(full.begin(), full.end() - 3);
    EXPECT_EQ(World::CreateFromState(cut), nullptr);
    EXPECT_TRUE(errors.Saw("World::CreateFromState"));
    // Every byte of the definitions flipped and re-sealed: refused, or a world that steps.
    int refused = 0;
    for (std::size_t at = snapshot::headerSize + 4; at < snapshot::headerSize + 400 && at < full.size(); ++at) {
        std::vector<uint8_t> bad = full;
        bad[at] ^= 0x41;
        Reseal(&bad);
        std::unique_ptr<World> w = World::CreateFromState(bad);
        if (w == nullptr)
            ++refused;
        else
            StepN(*w, 2);
    }
    EXPECT_GT(refused, 0);
}

TEST(SnapshotFormat, RestoresIntoAWorldWhoseTreeGrewAndShrank) {
    // The target's node pool is larger than the blob's (bodies came and went): the pool is replaced by one of
    // the blob's size, and the run goes on as the saved one.
    World original(Vec2(0.0f, -10.0f));
    Scenes()[0].build(original);
    StepN(original, 100);
    const std::vector<uint8_t> blob = original.SaveState();
    StepN(original, 100);

    World target(Vec2(0.0f, -10.0f));
    Scenes()[0].build(target);
    std::vector<Body*> extra;
    PolygonShape box;
    box.SetAsBox(0.5f, 0.5f);
    for (int i = 0; i < 300; ++i) {
        BodyDef bd;
        bd.type = dynamicBody;
        bd.position = Vec2(float(i % 30) - 15.0f, 30.0f + float(i / 30));
        extra.push_back(target.CreateBody(&bd));
        extra.back()->CreateFixture(&box, 1.0f);
    }
    StepN(target, 30);
    for (auto it = extra.rbegin(); it != extra.rend(); ++it)
        target.DestroyBody(*it);
    EXPECT_GT(target.GetContactManager().m_broadPhase.GetTree(ProxyTree::moving).GetNodeCapacity(),
              original.GetContactManager().m_broadPhase.GetTree(ProxyTree::moving).GetNodeCapacity());
    ASSERT_TRUE(target.RestoreState(blob));
    target.GetContactManager().m_broadPhase.GetTree(ProxyTree::moving).Validate();
    StepN(target, 100);
    EXPECT_EQ(target.Hash(), original.Hash());
    EXPECT_EQ(BodyBits(target), BodyBits(original));
}

TEST(SnapshotFormat, KeptAndRemadeContactsStepOnAsTheSavedWorld) {
    // A rollback target whose contacts partly match the blob's: those with the blob's array place, pair and fixture
    // children are kept in place, the others are freed and made anew. Two bodies disabled and enabled in turn swap
    // their proxy ids, so a pair key can come back on other fixtures. The restored world steps on as the saved one.
    World original(Vec2(0.0f, -10.0f));
    Scenes()[0].build(original);
    StepN(original, 100);
    const std::vector<uint8_t> blob = original.SaveState();
    StepN(original, 60);

    World target(Vec2(0.0f, -10.0f));
    Scenes()[0].build(target);
    StepN(target, 37);
    Body* first = target.GetBodyList()->GetNext();
    Body* second = first->GetNext()->GetNext();
    first->SetEnabled(false);
    second->SetEnabled(false);
    first->SetEnabled(true);
    second->SetEnabled(true);
    StepN(target, 2);
    const std::vector<const Contact*> before = ContactObjects(target);
    ASSERT_TRUE(target.RestoreState(blob));
    const std::vector<const Contact*> after = ContactObjects(target);
    int kept = 0;
    for (const Contact* c : after)
        kept += std::find(before.begin(), before.end(), c) != before.end() ? 1 : 0;
    EXPECT_GT(kept, 0);
    EXPECT_LT(kept, static_cast<int>(after.size()));
    target.GetContactManager().m_broadPhase.GetTree(ProxyTree::moving).Validate();
    StepN(target, 60);
    EXPECT_EQ(target.Hash(), original.Hash());
    EXPECT_EQ(BodyBits(target), BodyBits(original));
}

TEST(SnapshotFormat, RestoringTheBlobJustSavedKeepsEveryContact) {
    // Every contact has the world's pair at its place: all are kept, the contact manager's pair set too, and the
    // world steps on as one that was never restored.
    World restored(Vec2(0.0f, -10.0f));
    World reference(Vec2(0.0f, -10.0f));
    Scenes()[0].build(restored);
    Scenes()[0].build(reference);
    StepN(restored, 100);
    StepN(reference, 100);
    const std::vector<const Contact*> before = ContactObjects(restored);
    ASSERT_GT(before.size(), 10u);
    ASSERT_TRUE(restored.RestoreState(restored.SaveState()));
    EXPECT_EQ(ContactObjects(restored), before); // the same objects, in the same list order
    StepN(restored, 60);
    StepN(reference, 60);
    EXPECT_EQ(restored.Hash(), reference.Hash());
    EXPECT_EQ(BodyBits(restored), BodyBits(reference));
}

TEST(SnapshotFormat, EnabledStateMayDifferBetweenBlobAndWorld) {
    // A body disabled in the target has no proxies; one disabled in the blob has none there. Either way the
    // blob's state wins (found by fuzz_snapshot: the check read the target's missing proxies).
    World original(Vec2(0.0f, -10.0f));
    Scenes()[0].build(original);
    StepN(original, 60);
    const std::vector<uint8_t> enabledBlob = original.SaveState();
    original.GetBodyList()->SetEnabled(false);
    const std::vector<uint8_t> disabledBlob = original.SaveState();
    StepN(original, 60);

    World target(Vec2(0.0f, -10.0f));
    Scenes()[0].build(target);
    target.GetBodyList()->SetEnabled(false);
    ASSERT_TRUE(target.RestoreState(disabledBlob));
    EXPECT_FALSE(target.GetBodyList()->IsEnabled());
    StepN(target, 60);
    EXPECT_EQ(target.Hash(), original.Hash());

    ASSERT_TRUE(target.RestoreState(enabledBlob));
    EXPECT_TRUE(target.GetBodyList()->IsEnabled());
    EXPECT_EQ(target.GetBodyList()->GetFixtureList()->GetProxyCount(), 1);
    World fresh(Vec2(0.0f, -10.0f));
    Scenes()[0].build(fresh);
    ASSERT_TRUE(fresh.RestoreState(enabledBlob));
    StepN(target, 30);
    StepN(fresh, 30);
    EXPECT_EQ(target.Hash(), fresh.Hash());
}

TEST(SnapshotFormat, SavingIntoAVectorGivesTheSameBlobWhateverItHeld) {
    // A vector that held a longer blob, a shorter one, or nothing: the same bytes as SaveState(), its old bytes
    // neither kept nor needed (the writer does not zero-fill room it already has).
    World world(Vec2(0.0f, -10.0f));
    Scenes()[0].build(world);
    for (int32_t i = 0; i < 60; ++i)
        world.Step(dt, 8, 3);
    const std::vector<uint8_t> expected = world.SaveState();
    std::vector<uint8_t> longer(expected.size() * 3, 0xAB), shorter(17, 0xCD), empty;
    for (std::vector<uint8_t>* buffer : {&longer, &shorter, &empty}) {
        ASSERT_TRUE(world.SaveState(buffer));
        EXPECT_EQ(*buffer, expected);
    }
    std::vector<uint8_t> withDefinitions(5, 0xEF);
    ASSERT_TRUE(world.SaveState(&withDefinitions, true));
    EXPECT_EQ(withDefinitions, world.SaveState(true));
    // The reused vector restores as the fresh one does.
    EXPECT_TRUE(world.RestoreState(longer));

    testing::ErrorCapture errors;
    EXPECT_FALSE(world.SaveState(nullptr));
    EXPECT_TRUE(errors.Saw("blob is null"));
}

TEST(SnapshotFormat, EmptyWorldRoundTrips) {
    World a(Vec2(0.0f, -10.0f));
    const std::vector<uint8_t> blob = a.SaveState();
    World b(Vec2(1.0f, 2.0f));
    ASSERT_TRUE(b.RestoreState(blob));
    EXPECT_EQ(b.GetGravity().x, 0.0f);
    EXPECT_EQ(b.GetGravity().y, -10.0f);
    EXPECT_EQ(b.SaveState(), blob);
}

TEST(SnapshotFormat, RestoredBodiesKeepChangedParameters) {
    // Values a program changed after building (damping, materials, a force, a mass override) come back too.
    World a(Vec2(0.0f, -10.0f));
    Scenes()[0].build(a);
    StepN(a, 10);
    Body* b = a.GetBodyList();
    b->SetLinearDamping(0.5f);
    b->GetFixtureList()->SetFriction(0.9f);
    b->ApplyForceToCenter(Vec2(3.0f, 4.0f));
    MassData md;
    b->GetMassData(&md);
    md.mass *= 2.0f;
    b->SetMassData(&md);
    a.SetAutoClearForces(false);
    const std::vector<uint8_t> blob = a.SaveState();
    StepN(a, 30);

    World c(Vec2(0.0f, -10.0f));
    Scenes()[0].build(c);
    ASSERT_TRUE(c.RestoreState(blob));
    EXPECT_EQ(c.GetBodyList()->GetLinearDamping(), 0.5f);
    EXPECT_EQ(c.GetBodyList()->GetFixtureList()->GetFriction(), 0.9f);
    EXPECT_EQ(c.GetBodyList()->GetMass(), md.mass);
    StepN(c, 30);
    EXPECT_EQ(c.Hash(), a.Hash());
}

TEST(SnapshotFormat, RestoredBodyTypesReachTheBroadPhaseCategories) {
    // Continuous collision sweeps a fast body only through the tree's static subtrees (each proxy carries its body
    // type's category). A wall that is static in the blob but dynamic in the target world before the restore must
    // be static to the sweep after it: the shot 1 m before it at 100 m/s stops at the wall.
    const auto build = [](World& world, BodyType wallType) {
        BodyDef wd;
        wd.type = wallType;
        wd.position.Set(10.0f, 0.0f);
        PolygonShape plank;
        plank.SetAsBox(0.05f, 3.0f);
        world.CreateBody(&wd)->CreateFixture(&plank, 1.0f);
        BodyDef bd;
        bd.type = dynamicBody;
        bd.position.Set(9.0f, 0.0f);
        CircleShape ball;
        ball.m_radius = 0.05f;
        return world.CreateBody(&bd)->CreateFixture(&ball, 10.0f)->GetBody();
    };
    World a(Vec2(0.0f, 0.0f));
    Body* shot = build(a, staticBody);
    StepN(a, 1);
    shot->SetLinearVelocity(Vec2(100.0f, 0.0f));
    const std::vector<uint8_t> blob = a.SaveState();

    World b(Vec2(0.0f, 0.0f));
    Body* copy = build(b, dynamicBody);
    StepN(b, 1);
    ASSERT_TRUE(b.RestoreState(blob));
    ASSERT_EQ(b.GetBodyList()->GetNext()->GetType(), staticBody);
    StepN(a, 1);
    StepN(b, 1);
    EXPECT_LT(copy->GetPosition().x, 10.0f - 0.05f) << "the restored static wall stops the shot";
    EXPECT_EQ(b.Hash(), a.Hash());
}

} // namespace
} // namespace tumble
