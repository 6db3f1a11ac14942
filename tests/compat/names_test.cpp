// The names a renamed Box2D program needs (box2d_compat.h, user_data.h): they exist, with Box2D's meaning.
#include <cfloat>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <type_traits>

#include <gtest/gtest.h>

#include "error_capture.h"
#include "tumble/tumble.h"

namespace tumble {
namespace {

// Box2D's bare names, as a 2.4 program writes them, from one using-directive.
namespace ported {
using namespace tumble::unprefixed;
// A function as the book's listings write it (float32, int32) and one as 2.4's (e_revoluteJoint bare).
inline float32 Half(float32 x, int32 n) {
    TUMBLE_NOT_USED(n);
    return 0.5f * x;
}
inline bool IsHinge(JointType type) {
    return type == e_revoluteJoint;
}
} // namespace ported

TEST(Box2DNames, ScalarTypesAreTable62s) {
    static_assert(std::is_same_v<float32, float>);
    static_assert(std::is_same_v<float64, double>);
    static_assert(std::is_same_v<int8, std::int8_t> && std::is_same_v<uint8, std::uint8_t>);
    static_assert(std::is_same_v<int16, std::int16_t> && std::is_same_v<uint16, std::uint16_t>);
    static_assert(std::is_same_v<int32, std::int32_t> && std::is_same_v<uint32, std::uint32_t>);
    EXPECT_FLOAT_EQ(ported::Half(3.0f, 1), 1.5f);
    EXPECT_TRUE(ported::IsHinge(e_revoluteJoint));
    EXPECT_FALSE(ported::IsHinge(e_prismaticJoint));
}

TEST(Box2DNames, LimitsAndConstants) {
    EXPECT_EQ(maxFloat, FLT_MAX);
    EXPECT_EQ(epsilon, FLT_EPSILON);
    EXPECT_EQ(Vec2_zero.x, 0.0f);
    EXPECT_EQ(Vec2_zero.y, 0.0f);
    EXPECT_EQ(lengthUnitsPerMeter, 1.0f);
    EXPECT_EQ(huge, 100000.0f);
    EXPECT_EQ(version.major, 2);
    EXPECT_EQ(version.minor, 4);
    EXPECT_EQ(version.revision, 1);
}

TEST(Box2DNames, AllocAndFree) {
    void* memory = Alloc(64);
    ASSERT_NE(memory, nullptr);
    static_cast<unsigned char*>(memory)[63] = 7; // usable to its end (ASan checks)
    Free(memory);
    Free(nullptr);
    EXPECT_EQ(Alloc(0), nullptr);
    testing::ErrorCapture errors;
    EXPECT_EQ(Alloc(-1), nullptr);
    EXPECT_TRUE(errors.Saw("Alloc"));
}

struct Actor {
    int id = 0;
};

TEST(UserData, BothSpellingsReachTheSameValue) {
    World world(Vec2(0.0f, -10.0f));
    Actor actor{7};
    // The book's: a pointer in, a pointer out.
    BodyDef bd;
    bd.userData = &actor;
    Body* body = world.CreateBody(&bd);
    EXPECT_EQ(static_cast<Actor*>(body->GetUserData())->id, 7);
    EXPECT_EQ(body->GetUserData(), &actor);
    // 2.4's: the integer pointer member.
    EXPECT_EQ(body->GetUserData().pointer, reinterpret_cast<uintptr_t>(&actor));
    Actor other{9};
    body->GetUserData().pointer = reinterpret_cast<uintptr_t>(&other);
    EXPECT_EQ(static_cast<const Actor*>(body->GetUserData())->id, 9);
    body->SetUserData(nullptr);
    EXPECT_EQ(body->GetUserData(), nullptr);
    EXPECT_FALSE(body->GetUserData());
    // Old code's NULL and 0 mean no data too.
    BodyDef old;
    old.userData = &actor;
    old.userData = NULL;
    EXPECT_EQ(old.userData.pointer, 0u);
    old.userData = 0;
    EXPECT_EQ(old.userData, nullptr);

    // Fixtures and joints alike.
    FixtureDef fd;
    CircleShape circle;
    circle.m_radius = 0.5f;
    fd.shape = &circle;
    fd.userData.pointer = 42;
    Fixture* fixture = body->CreateFixture(&fd);
    EXPECT_EQ(fixture->GetUserData().pointer, 42u);
    fixture->SetUserData(&actor);
    EXPECT_EQ(static_cast<Actor*>(fixture->GetUserData()), &actor);

    BodyDef bd2;
    bd2.type = dynamicBody;
    Body* other2 = world.CreateBody(&bd2);
    DistanceJointDef jd;
    jd.Initialize(body, other2, Vec2(0.0f, 0.0f), Vec2(1.0f, 0.0f));
    jd.userData = &other;
    Joint* joint = world.CreateJoint(&jd);
    ASSERT_NE(joint, nullptr);
    EXPECT_EQ(static_cast<Actor*>(joint->GetUserData())->id, 9);
    EXPECT_EQ(joint->GetUserData().pointer, reinterpret_cast<uintptr_t>(&other));
}

TEST(Stiffness, LinearAndAngularStiffnessAreBox2D24s) {
    World world(Vec2(0.0f, 0.0f));
    BodyDef gd;
    Body* ground = world.CreateBody(&gd);
    BodyDef bd;
    bd.type = dynamicBody;
    Body* light = world.CreateBody(&bd); // a unit square: 1 kg, 1/6 kg m^2 about its origin
    PolygonShape unit;
    unit.SetAsBox(0.5f, 0.5f);
    light->CreateFixture(&unit, 1.0f);
    Body* heavy = world.CreateBody(&bd); // a 2 m square: 4 kg
    PolygonShape big;
    big.SetAsBox(1.0f, 1.0f);
    heavy->CreateFixture(&big, 1.0f);

    const float omega = 2.0f * pi * 2.0f;
    float k = 0.0f, c = 0.0f;
    LinearStiffness(k, c, 2.0f, 0.5f, light, heavy); // m = 1 * 4 / 5
    EXPECT_NEAR(k, 0.8f * omega * omega, 1e-3f);
    EXPECT_NEAR(c, 2.0f * 0.8f * 0.5f * omega, 1e-4f);
    LinearStiffness(k, c, 2.0f, 0.5f, ground, heavy); // the static body has no mass: m = 4
    EXPECT_NEAR(k, 4.0f * omega * omega, 1e-2f);
    AngularStiffness(k, c, 2.0f, 0.5f, ground, light);
    EXPECT_NEAR(k, (1.0f / 6.0f) * omega * omega, 1e-3f);
    EXPECT_NEAR(c, 2.0f * (1.0f / 6.0f) * 0.5f * omega, 1e-4f);

    testing::ErrorCapture errors;
    LinearStiffness(k, c, -1.0f, 0.5f, light, heavy);
    EXPECT_EQ(k, 0.0f);
    EXPECT_EQ(c, 0.0f);
    AngularStiffness(k, c, 1.0f, NAN, light, heavy);
    LinearStiffness(k, c, 1.0f, 0.5f, nullptr, heavy);
    EXPECT_EQ(errors.Count(), 3u);
}

} // namespace
} // namespace tumble
