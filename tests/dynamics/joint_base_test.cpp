// The generic joint machinery, before the joint types exist: a test joint (a frictionless pin, the point
// constraint of the book's Section 6.6 revolute joint) is created through World::SetJointFactory and exercises
// the island builder, the solver hooks on the SolverBody array, sleep through joints and destruction.
#include <cmath>
#include <new>

#include <gtest/gtest.h>

#include "error_capture.h"
#include "scenes.h"
#include "tumble/block_allocator.h"
#include "tumble/joint.h"

namespace tumble {
namespace {

constexpr JointType pinJoint = static_cast<JointType>(100);

struct PinJointDef : JointDef {
    PinJointDef() { type = pinJoint; }
    Vec2 localAnchorA, localAnchorB;
};

/// C = pB - pA = cB + rB - cA - rA = 0; Cdot = vB + wB x rB - vA - wA x rA; K = J M^-1 J^T (2x2).
class PinJoint : public Joint {
  public:
    explicit PinJoint(const PinJointDef* def)
        : Joint(def), m_localAnchorA(def->localAnchorA), m_localAnchorB(def->localAnchorB) {
        m_allocationSize = static_cast<int32_t>(sizeof(PinJoint));
    }
    Vec2 GetAnchorA() const override { return m_bodyA->GetWorldPoint(m_localAnchorA); }
    Vec2 GetAnchorB() const override { return m_bodyB->GetWorldPoint(m_localAnchorB); }
    Vec2 GetReactionForce(float inv_dt) const override { return inv_dt * m_impulse; }
    float GetReactionTorque(float) const override { return 0.0f; }

    int inits = 0, warmStarts = 0, velocitySolves = 0, positionSolves = 0;

  protected:
    Mat22 Mass(const SolverBody& a, const SolverBody& b) const {
        const float mA = a.invMass, mB = b.invMass, iA = a.invI, iB = b.invI;
        Mat22 K;
        K.ex.x = mA + mB + iA * m_rA.y * m_rA.y + iB * m_rB.y * m_rB.y;
        K.ey.x = -iA * m_rA.y * m_rA.x - iB * m_rB.y * m_rB.x;
        K.ex.y = K.ey.x;
        K.ey.y = mA + mB + iA * m_rA.x * m_rA.x + iB * m_rB.x * m_rB.x;
        return K;
    }
    void Arms(const SolverBody& a, const SolverBody& b) {
        m_rA = Mul(Rot(a.a), m_localAnchorA - m_bodyA->GetLocalCenter());
        m_rB = Mul(Rot(b.a), m_localAnchorB - m_bodyB->GetLocalCenter());
    }
    void Apply(SolverBody& a, SolverBody& b, const Vec2& P) {
        a.v -= a.invMass * P;
        a.w -= a.invI * Cross(m_rA, P);
        b.v += b.invMass * P;
        b.w += b.invI * Cross(m_rB, P);
    }
    void InitVelocityConstraints(const SolverData& data) override {
        ++inits;
        Arms(data.bodies[m_indexA], data.bodies[m_indexB]);
        m_K = Mass(data.bodies[m_indexA], data.bodies[m_indexB]);
        if (!data.step.warmStarting) m_impulse.SetZero();
    }
    void WarmStart(const SolverData& data) override {
        ++warmStarts;
        m_impulse *= data.step.dtRatio;
        Apply(data.bodies[m_indexA], data.bodies[m_indexB], m_impulse);
    }
    void SolveVelocityConstraints(const SolverData& data) override {
        ++velocitySolves;
        SolverBody& a = data.bodies[m_indexA];
        SolverBody& b = data.bodies[m_indexB];
        const Vec2 Cdot = b.v + Cross(b.w, m_rB) - a.v - Cross(a.w, m_rA);
        const Vec2 impulse = m_K.Solve(-Cdot);
        m_impulse += impulse;
        Apply(a, b, impulse);
    }
    bool SolvePositionConstraints(const SolverData& data) override {
        ++positionSolves;
        SolverBody& a = data.bodies[m_indexA];
        SolverBody& b = data.bodies[m_indexB];
        Arms(a, b);
        const Vec2 C = b.c + m_rB - a.c - m_rA;
        const Vec2 impulse = -Mass(a, b).Solve(C);
        a.c -= a.invMass * impulse;
        a.a -= a.invI * Cross(m_rA, impulse);
        b.c += b.invMass * impulse;
        b.a += b.invI * Cross(m_rB, impulse);
        return C.Length() <= linearSlop;
    }

  private:
    Vec2 m_localAnchorA, m_localAnchorB, m_rA, m_rB, m_impulse;
    Mat22 m_K;
};

Joint* PinFactory(const JointDef* def, BlockAllocator* allocator, void*) {
    if (def->type != pinJoint) return nullptr;
    void* memory = allocator->Allocate(static_cast<int32_t>(sizeof(PinJoint)));
    return new (memory) PinJoint(static_cast<const PinJointDef*>(def));
}

PinJoint* Pin(World* world, Body* a, Body* b, const Vec2& worldAnchor, bool collideConnected = false) {
    PinJointDef def;
    def.bodyA = a;
    def.bodyB = b;
    def.localAnchorA = a->GetLocalPoint(worldAnchor);
    def.localAnchorB = b->GetLocalPoint(worldAnchor);
    def.collideConnected = collideConnected;
    return static_cast<PinJoint*>(world->CreateJoint(&def));
}

TEST(JointBase, PendulumPeriodIsTheExactOne) {
    // A ball of radius r on a massless rod of length L: T = 2 pi sqrt(I_O / (m g L)), I_O = m r^2 / 2 + m L^2,
    // times 1 + theta0^2 / 16 for the amplitude theta0.
    World world(Vec2(0.0f, -10.0f));
    world.SetJointFactory(&PinFactory, nullptr);
    BodyDef bd;
    Body* pivot = world.CreateBody(&bd);
    const float L = 1.0f, r = 0.1f, theta0 = 0.1f;
    Body* bob = scenes::Ball(&world, Vec2(L * std::sin(theta0), -L * std::cos(theta0)), r);
    PinJoint* pin = Pin(&world, pivot, bob, Vec2(0.0f, 0.0f));
    ASSERT_NE(pin, nullptr);
    EXPECT_EQ(world.GetJointCount(), 1);
    EXPECT_EQ(world.GetJointList(), pin);
    EXPECT_EQ(bob->GetJointList()->joint, pin);
    EXPECT_EQ(bob->GetJointList()->other, pivot);

    // Time the zero crossings of the x velocity (the turning points): two per period.
    const double expected = 2.0 * pi * std::sqrt((0.5 * r * r + L * L) / (10.0 * L)) * (1.0 + theta0 * theta0 / 16.0);
    int32_t crossings = 0;
    double firstCrossing = -1.0, lastCrossing = 0.0;
    float vx = bob->GetLinearVelocity().x;
    for (int32_t i = 1; i <= 60 * 12; ++i) {
        scenes::Run(&world, 1);
        const float v = bob->GetLinearVelocity().x;
        if ((v > 0.0f) != (vx > 0.0f) && i > 1) {
            const double t = i * double(scenes::timeStep);
            if (firstCrossing < 0.0) firstCrossing = t;
            lastCrossing = t;
            ++crossings;
        }
        vx = v;
        ASSERT_NEAR(Distance(bob->GetWorldCenter(), Vec2(0.0f, 0.0f)), L, 2.0f * linearSlop);
    }
    ASSERT_GE(crossings, 10);
    const double period = 2.0 * (lastCrossing - firstCrossing) / (crossings - 1);
    EXPECT_NEAR(period, expected, 0.01 * expected);
    EXPECT_TRUE(bob->IsAwake()); // a swinging pendulum never sleeps
    EXPECT_GT(pin->inits, 0);
    EXPECT_EQ(pin->warmStarts, pin->inits);
    EXPECT_EQ(pin->velocitySolves, 8 * pin->inits);
    EXPECT_GE(pin->positionSolves, pin->inits);
    // The reaction force at the bottom of the swing holds up the weight and more.
    EXPECT_GT(pin->GetReactionForce(60.0f).Length(), 0.9f * bob->GetMass() * 10.0f);
}

TEST(JointBase, JointedBodiesFormOneIslandAndDoNotCollide) {
    World world(Vec2(0.0f, -10.0f));
    world.SetJointFactory(&PinFactory, nullptr);
    scenes::Ground(&world);
    // Two overlapping boxes pinned together lying on the ground: no contact between them (collideConnected is
    // false), and they sleep and wake as one island.
    Body* a = scenes::Box(&world, Vec2(-0.4f, 0.5f + scenes::restGap), 0.5f, 0.5f);
    Body* b = scenes::Box(&world, Vec2(0.4f, 0.5f + scenes::restGap), 0.5f, 0.5f);
    Pin(&world, a, b, Vec2(0.0f, 0.5f));
    scenes::Run(&world, 180);
    for (Contact* c = world.GetContactList(); c != nullptr; c = c->GetNext()) {
        const bool between = (c->GetFixtureA()->GetBody() == a && c->GetFixtureB()->GetBody() == b) ||
                             (c->GetFixtureA()->GetBody() == b && c->GetFixtureB()->GetBody() == a);
        EXPECT_FALSE(between);
    }
    EXPECT_FALSE(a->IsAwake());
    EXPECT_FALSE(b->IsAwake());
    a->SetAwake(true);
    scenes::Run(&world, 1);
    EXPECT_TRUE(b->IsAwake()); // woken through the joint
}

TEST(JointBase, DestroyingAJointLetsItsBodiesCollideAgain) {
    World world(Vec2(0.0f, 0.0f));
    world.SetJointFactory(&PinFactory, nullptr);
    Body* a = scenes::Box(&world, Vec2(0.0f, 0.0f), 0.5f, 0.5f);
    Body* b = scenes::Box(&world, Vec2(0.3f, 0.0f), 0.5f, 0.5f);
    scenes::Run(&world, 1);
    ASSERT_EQ(world.GetContactCount(), 1);
    PinJoint* pin = Pin(&world, a, b, Vec2(0.15f, 0.0f));
    scenes::Run(&world, 1);
    EXPECT_EQ(world.GetContactCount(), 0); // re-filtered away
    world.DestroyJoint(pin);
    EXPECT_EQ(world.GetJointCount(), 0);
    EXPECT_EQ(a->GetJointList(), nullptr);
    scenes::Run(&world, 2);
    EXPECT_EQ(world.GetContactCount(), 1);
}

TEST(JointBase, DestroyingABodyDestroysItsJointsAndTellsTheListener) {
    World world(Vec2(0.0f, -10.0f));
    world.SetJointFactory(&PinFactory, nullptr);
    struct Listener : DestructionListener {
        const Joint* joint = nullptr;
        int fixtures = 0;
        void SayGoodbye(Joint* j) override { joint = j; }
        void SayGoodbye(Fixture*) override { ++fixtures; }
    } listener;
    world.SetDestructionListener(&listener);
    BodyDef bd;
    Body* pivot = world.CreateBody(&bd);
    Body* bob = scenes::Ball(&world, Vec2(1.0f, 0.0f), 0.1f);
    Body* other = scenes::Ball(&world, Vec2(-1.0f, 0.0f), 0.1f);
    PinJoint* pin = Pin(&world, pivot, bob, Vec2(0.0f, 0.0f));
    Pin(&world, pivot, other, Vec2(0.0f, 0.0f));
    scenes::Run(&world, 10);
    world.DestroyBody(bob);
    EXPECT_EQ(listener.joint, pin);
    EXPECT_EQ(listener.fixtures, 1);
    EXPECT_EQ(world.GetJointCount(), 1);
    EXPECT_EQ(pivot->GetJointList()->other, other);
    scenes::Run(&world, 10);
}

TEST(JointBase, UnknownTypesAndBadFactoriesAreCaught) {
    tumble::testing::ErrorCapture errors;
    World world(Vec2(0.0f, -10.0f));
    Body* a = scenes::Box(&world, Vec2(0.0f, 0.0f), 0.5f, 0.5f);
    Body* b = scenes::Box(&world, Vec2(2.0f, 0.0f), 0.5f, 0.5f);
    JointDef def;
    def.type = static_cast<JointType>(99); // no factory knows it
    def.bodyA = a;
    def.bodyB = b;
    EXPECT_EQ(world.CreateJoint(&def), nullptr);
    EXPECT_EQ(errors.Count(), 1u);
    EXPECT_TRUE(errors.Saw("World::CreateJoint"));
    // A factory that forgets m_allocationSize is refused rather than corrupting the allocator later.
    world.SetJointFactory(
        [](const JointDef* d, BlockAllocator* allocator, void*) -> Joint* {
            void* memory = allocator->Allocate(static_cast<int32_t>(sizeof(PinJoint)));
            PinJointDef pd;
            pd.bodyA = d->bodyA;
            pd.bodyB = d->bodyB;
            struct Sloppy : PinJoint {
                explicit Sloppy(const PinJointDef* p) : PinJoint(p) { m_allocationSize = 0; }
            };
            return new (memory) Sloppy(&pd);
        },
        nullptr);
    EXPECT_EQ(world.CreateJoint(&def), nullptr);
    EXPECT_TRUE(errors.Saw("m_allocationSize"));
    EXPECT_EQ(world.GetJointCount(), 0);
}

} // namespace
} // namespace tumble
