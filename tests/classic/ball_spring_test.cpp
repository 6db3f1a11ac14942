// Chapter 4: the Ball and Spring Toy's bodies and manager.
#include <cmath>

#include <gtest/gtest.h>

#include "error_capture.h"
#include "tumble/classic.h"

using namespace tumble;
using namespace tumble::classic;

namespace {

// Runs until no particle moves faster than 0.5 px per tick for 60 ticks; returns the ticks taken.
int Settle(BallSpringToy& toy, int maxTicks = 3000) {
    int quiet = 0;
    while (toy.Tick() < maxTicks && quiet < 60) {
        toy.Step();
        float speed = 0.0f;
        for (const Body& b : toy.Bodies())
            speed = Max(speed, b.MaxSpeed());
        quiet = speed < 0.5f ? quiet + 1 : 0;
    }
    return toy.Tick();
}

bool AllFinite(const Body& body) {
    for (const Particle& p : body.Particles())
        if (!p.position.IsValid() || !p.oldPosition.IsValid()) return false;
    return true;
}

// Signed areas that flip when Woodie folds inside out: his torso frame and his head over his shoulders.
float TorsoTurn(const Body& w) {
    const auto& p = w.Particles();
    const Vec2 hips = 0.5f * (p[ragdollLeftHip].position + p[ragdollRightHip].position);
    return Cross(p[ragdollRightShoulder].position - p[ragdollLeftShoulder].position, p[ragdollSternum].position - hips);
}
float HeadTurn(const Body& w) {
    const auto& p = w.Particles();
    return Cross(p[ragdollRightShoulder].position - p[ragdollLeftShoulder].position,
                 p[ragdollHead].position - p[ragdollSternum].position);
}

} // namespace

TEST(ClassicBodies, CountsOfEachType) {
    struct Expect {
        BodyKind kind;
        int particles, springs;
    };
    const Expect table[] = {{BodyKind::Chain2, 2, 1},   {BodyKind::Chain3, 3, 2},   {BodyKind::Chain4, 4, 3},
                            {BodyKind::Triangle, 3, 3}, {BodyKind::Square, 4, 6},   {BodyKind::Wheel5, 6, 10},
                            {BodyKind::Wheel6, 7, 12},  {BodyKind::Ragdoll, 14, 29}};
    for (const Expect& e : table) {
        const Body b = MakeBody(e.kind, true, {512.0f, 384.0f});
        EXPECT_EQ(static_cast<int>(b.Particles().size()), e.particles) << BodyKindName(e.kind);
        EXPECT_EQ(static_cast<int>(b.Springs().size()), e.springs) << BodyKindName(e.kind);
        EXPECT_EQ(b.MaxRestError(), 0.0f);
        for (const Spring& s : b.Springs())
            EXPECT_GT(s.restLength, 0.0f);
    }
}

TEST(ClassicBodies, WoodieConstruction) {
    const Body w = MakeBody(BodyKind::Ragdoll, true, {512.0f, 384.0f});
    int drawn = 0, soft = 0;
    for (const Spring& s : w.Springs()) {
        drawn += s.drawn;
        soft += s.soft;
        EXPECT_TRUE(s.soft ? !s.drawn : s.IsStick());
    }
    EXPECT_EQ(soft, 12);
    EXPECT_EQ(drawn, 16); // 11 bones + 5 bracers; the hip bracer and the soft springs are invisible
    const auto& p = w.Particles();
    EXPECT_NEAR(Distance(p[ragdollHead].position, p[ragdollSternum].position), 78.0f, 1e-4f);
    EXPECT_NEAR(Distance(p[ragdollLeftElbow].position, p[ragdollLeftHand].position), 100.0f, 1e-4f);
    EXPECT_NEAR(p[ragdollRightShoulder].position.x - p[ragdollLeftShoulder].position.x, 180.0f, 1e-4f);
    EXPECT_GT(TorsoTurn(w), 0.0f);
    EXPECT_GT(HeadTurn(w), 0.0f);
    EXPECT_GT(p[ragdollHead].position.y, p[ragdollLeftFoot].position.y);
    EXPECT_GT(p[ragdollLeftFoot].position.y, 32.0f); // starts clear of the floor
}

TEST(ClassicBodies, EveryCycleEntrySettlesKeepingRestLengths) {
    for (int entry = 0; entry < toyBodyCycleLength; ++entry) {
        BallSpringToy toy;
        toy.RestartWith(entry);
        const int ticks = Settle(toy);
        const Body& body = toy.GetBody(0);
        const char* name = BodyKindName(body.Kind());
        EXPECT_LT(ticks, 3000) << name << " did not settle";
        EXPECT_TRUE(AllFinite(body)) << name;
        EXPECT_LT(body.MaxRestError(false), 1.0f) << name << (body.IsStiff() ? " stiff" : " springy");
        EXPECT_NEAR(body.Bottom(), 32.0f, 1e-3f) << name << " rests on the floor";
    }
}

TEST(ClassicBodies, WoodieSettlesAndSurvivesPokesWithoutFoldingInsideOut) {
    for (std::uint64_t seed : {1u, 2u, 3u, 4u, 5u}) {
        BallSpringToy toy({}, seed);
        toy.RestartWith(toyBodyCycleLength - 1);
        ASSERT_EQ(toy.GetBody(0).Kind(), BodyKind::Ragdoll);
        Settle(toy);
        EXPECT_GT(TorsoTurn(toy.GetBody(0)), 0.0f) << "seed " << seed;
        for (int poke = 0; poke < 6; ++poke) {
            toy.Poke();
            for (int t = 0; t < 90; ++t) {
                toy.Step();
                ASSERT_GT(TorsoTurn(toy.GetBody(0)), 0.0f) << "seed " << seed << " poke " << poke << " tick " << t;
            }
        }
        Settle(toy, toy.Tick() + 3000);
        const Body& w = toy.GetBody(0);
        EXPECT_TRUE(AllFinite(w));
        EXPECT_GT(TorsoTurn(w), 0.0f) << "seed " << seed;
        EXPECT_LT(w.MaxRestError(false), 1.0f) << "seed " << seed;
    }
}

TEST(ClassicBodies, SoundsByBodyType) {
    const ToySound expected[] = {ToySound::Boing, ToySound::Thump, ToySound::Ow};
    const int entries[] = {0, 1, toyBodyCycleLength - 1};
    for (int k = 0; k < 3; ++k) {
        BallSpringToy toy;
        toy.RestartWith(entries[k]);
        int count = 0;
        for (int t = 0; t < 200; ++t) {
            toy.Step();
            for (const ToyEvent& e : toy.Events()) {
                EXPECT_EQ(e.sound, expected[k]);
                EXPECT_GT(e.speed, 2.0f);
                EXPECT_EQ(e.otherBody, -1);
                ++count;
            }
        }
        EXPECT_GT(count, 0) << "entry " << entries[k] << " hit the floor without a sound";
    }
}

TEST(ClassicBodies, ImpulseTorqueTeleport) {
    Body b = MakeBody(BodyKind::Wheel5, true, {512.0f, 384.0f});
    b.ApplyImpulse(0.5f * pi, 10.0f);
    for (const Particle& p : b.Particles()) {
        EXPECT_NEAR(p.Velocity().x, 0.0f, 1e-4f);
        EXPECT_NEAR(p.Velocity().y, 10.0f, 1e-4f);
    }
    b.ApplyImpulse(0.0f, 0.0f);
    b.ApplyTorque(pi, 6.0f);
    for (int i = 0; i < static_cast<int>(b.Particles().size()); ++i) {
        const Vec2 v = b.Particles()[static_cast<std::size_t>(i)].Velocity();
        EXPECT_NEAR(v.x, i == b.EdgeParticle() ? -6.0f : 0.0f, 1e-4f);
    }
    const Vec2 before = b.Particles()[1].Velocity();
    b.Teleport({100.0f, -50.0f});
    EXPECT_EQ(b.Particles()[1].Velocity(), before);
    EXPECT_NEAR(b.Centre().x, 612.0f, 0.1f);
    // A torque sets the wheel spinning: after a few ticks of relaxation the rim moves round the hub.
    BallSpringToy toy;
    toy.Clear();
    toy.AddBody(BodyKind::Wheel6, true, {512.0f, 384.0f});
    toy.Settings().gravity = 0.0f;
    toy.GetBody(0).ApplyTorque(0.0f, 10.0f);
    for (int t = 0; t < 30; ++t)
        toy.Step();
    EXPECT_LT(toy.GetBody(0).MaxRestError(), 1.0f);
    EXPECT_GT(toy.GetBody(0).MaxSpeed(), 0.5f);
}

TEST(ClassicBodies, PokeIsDeterministicBySeed) {
    BallSpringToy a({}, 42), b({}, 42), c({}, 43);
    EXPECT_EQ(a.Poke(), b.Poke());
    for (int t = 0; t < 50; ++t)
        a.Step(), b.Step();
    EXPECT_EQ(a.GetBody(0).Particles()[0].position, b.GetBody(0).Particles()[0].position);
    EXPECT_NE(BallSpringToy({}, 42).Poke(), c.Poke());
}

TEST(ClassicBodies, CycleWalksEveryShapeAndWraps) {
    BallSpringToy toy;
    EXPECT_EQ(toy.GetBody(0).Kind(), BodyKind::Chain2);
    EXPECT_FALSE(toy.GetBody(0).IsStiff());
    for (int i = 1; i < toyBodyCycleLength; ++i)
        toy.RestartNext();
    EXPECT_EQ(toy.GetBody(0).Kind(), BodyKind::Ragdoll);
    toy.RestartNext();
    EXPECT_EQ(toy.CycleIndex(), 0);
    EXPECT_EQ(toy.BodyCount(), 1);
}

// Exercise 4.1: in relaxation the heavier particle moves less.
TEST(ClassicExercises, MassHeavierMovesLess) {
    Body b(BodyKind::Chain2, true);
    b.AddParticle({400.0f, 400.0f}, 1.0f);
    b.AddParticle({500.0f, 400.0f}, 4.0f);
    b.AddSpring(0, 1, 0.5f);
    b.Particles()[1].position.x = 520.0f; // stretched by 20
    b.Relax(ToySettings{});
    EXPECT_NEAR(b.Particles()[0].position.x, 416.0f, 1e-3f);
    EXPECT_NEAR(b.Particles()[1].position.x, 516.0f, 1e-3f);
}

// Exercise 4.2: expand-only springs ignore stretching, contract-only ones ignore compression.
TEST(ClassicExercises, ExpandOnlyAndContractOnly) {
    const ToySettings settings;
    for (SpringMode mode : {SpringMode::ExpandOnly, SpringMode::ContractOnly}) {
        Body b(BodyKind::Chain2, true);
        b.AddParticle({400.0f, 400.0f});
        b.AddParticle({500.0f, 400.0f});
        b.AddSpring(0, 1, 0.5f);
        b.Springs()[0].mode = mode;
        b.Particles()[1].position.x = 520.0f; // stretched
        b.Relax(settings);
        EXPECT_NEAR(b.SpringLength(0), mode == SpringMode::ContractOnly ? 100.0f : 120.0f, 1e-3f);
        b.Particles()[1].position.x = 470.0f; // compressed
        b.Particles()[0].position.x = 400.0f;
        b.Relax(settings);
        EXPECT_NEAR(b.SpringLength(0), mode == SpringMode::ExpandOnly ? 100.0f : 70.0f, 1e-3f);
    }
}

// Exercise 4.3: a springy spring never stays shorter than its minimum length.
TEST(ClassicExercises, MinimumCompressedLength) {
    Body b(BodyKind::Chain2, false);
    b.AddParticle({400.0f, 400.0f});
    b.AddParticle({500.0f, 400.0f});
    b.AddSpring(0, 1, 0.1f);
    b.Springs()[0].minLength = 80.0f;
    b.Particles()[1].position.x = 440.0f;
    b.Relax(ToySettings{});
    EXPECT_NEAR(b.SpringLength(0), 80.0f, 1e-3f);
    b.Particles()[1].position.x = b.Particles()[0].position.x + 90.0f; // above the minimum: a soft correction
    b.Relax(ToySettings{});
    EXPECT_NEAR(b.SpringLength(0), 92.0f, 1e-3f);
}

// Exercises 4.4 and 4.6: several bodies; with particle-particle collision one lands on the other.
TEST(ClassicExercises, SeveralBodiesAndBodyCollision) {
    for (bool collide : {false, true}) {
        BallSpringToy toy;
        toy.Clear();
        toy.Settings().collideBodies = collide;
        toy.AddBody(BodyKind::Square, true, {512.0f, 150.0f});
        toy.AddBody(BodyKind::Square, true, {512.0f, 450.0f});
        EXPECT_EQ(toy.BodyCount(), 2);
        bool hitEvent = false;
        float closest = 1e9f; // the closest two particles of different bodies came after the first hit
        for (int t = 0; t < 900; ++t) {
            toy.Step();
            for (const ToyEvent& e : toy.Events())
                hitEvent |= e.otherBody >= 0;
            for (const Particle& p : toy.GetBody(0).Particles())
                for (const Particle& q : toy.GetBody(1).Particles())
                    closest = Min(closest, Distance(p.position, q.position));
        }
        EXPECT_EQ(hitEvent, collide);
        if (collide)
            EXPECT_GT(closest, 40.0f) << "particles of different bodies keep apart (touching is 64)";
        else
            EXPECT_LT(closest, 32.0f) << "without collision they pass through each other";
        EXPECT_TRUE(AllFinite(toy.GetBody(0)) && AllFinite(toy.GetBody(1)));
    }
}

TEST(ClassicBodies, BadInputSurvives) {
    tumble::testing::ErrorCapture errors;
    Body b = MakeBody(BodyKind::Triangle, false, {512.0f, 384.0f});
    const Body copy = b;
    b.ApplyImpulse(NAN, 10.0f);
    b.ApplyTorque(0.0f, INFINITY);
    b.Teleport({NAN, 0.0f});
    EXPECT_EQ(b.Particles()[0].position, copy.Particles()[0].position);
    EXPECT_EQ(b.Particles()[0].oldPosition, copy.Particles()[0].oldPosition);
    EXPECT_EQ(b.AddSpring(0, 0, 0.5f), -1);
    EXPECT_EQ(b.AddSpring(0, 9, 0.5f), -1);
    EXPECT_EQ(b.Springs().size(), 3u);
    b.AddParticle({NAN, 1.0f}, -2.0f);
    EXPECT_TRUE(AllFinite(b));
    EXPECT_EQ(b.Particles().back().mass, 1.0f);
    // Coincident spring ends must not produce NaN in relaxation.
    Body c(BodyKind::Chain2, true);
    c.AddParticle({100.0f, 100.0f});
    c.AddParticle({150.0f, 100.0f});
    c.AddSpring(0, 1, 0.5f);
    c.Particles()[1].position = c.Particles()[0].position;
    c.Relax(ToySettings{});
    EXPECT_TRUE(AllFinite(c));
    BallSpringToy toy;
    EXPECT_EQ(&toy.GetBody(5), &toy.GetBody(0));
    EXPECT_EQ(errors.Count(), 7u);
}
