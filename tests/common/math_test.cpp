// The math library of the book's Tables 6.3-6.11, checked against values computed by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include "tumble/math.h"

namespace {

using tumble::Mat22;
using tumble::Mat33;
using tumble::Rot;
using tumble::Transform;
using tumble::Vec2;
using tumble::Vec3;

constexpr float tol = 1e-6f;
constexpr float nan = std::numeric_limits<float>::quiet_NaN();
constexpr float inf = std::numeric_limits<float>::infinity();

#define EXPECT_VEC2_NEAR(v, ex, ey, t)                                                                                 \
    do {                                                                                                               \
        EXPECT_NEAR((v).x, (ex), (t));                                                                                 \
        EXPECT_NEAR((v).y, (ey), (t));                                                                                 \
    } while (0)
#define EXPECT_VEC3_NEAR(v, ex, ey, ez, t)                                                                             \
    do {                                                                                                               \
        EXPECT_NEAR((v).x, (ex), (t));                                                                                 \
        EXPECT_NEAR((v).y, (ey), (t));                                                                                 \
        EXPECT_NEAR((v).z, (ez), (t));                                                                                 \
    } while (0)

// ---- Constants ----

TEST(MathConstants, PiIsTheNearestFloatWithTheBooksBitPattern) {
    std::uint32_t bits = 0;
    std::memcpy(&bits, &tumble::pi, sizeof bits);
    EXPECT_EQ(bits, 1078530011u); // 0x40490fdb, Appendix C
    EXPECT_EQ(tumble::pi, 3.1415927f);
    EXPECT_EQ(tumble::pi, static_cast<float>(3.14159265358979323846));
}

// ---- Vec2 ----

TEST(Vec2, ConstructSetAndZero) {
    Vec2 v;
    EXPECT_EQ(v.x, 0.0f);
    EXPECT_EQ(v.y, 0.0f);
    v.Set(3.0f, -4.0f);
    EXPECT_EQ(v, Vec2(3.0f, -4.0f));
    v.SetZero();
    EXPECT_EQ(v, Vec2(0.0f, 0.0f));
}

TEST(Vec2, ArithmeticOperators) {
    const Vec2 a(1.0f, 2.0f);
    const Vec2 b(3.0f, -5.0f);
    EXPECT_EQ(a + b, Vec2(4.0f, -3.0f));
    EXPECT_EQ(a - b, Vec2(-2.0f, 7.0f));
    EXPECT_EQ(2.5f * a, Vec2(2.5f, 5.0f));
    EXPECT_EQ(-a, Vec2(-1.0f, -2.0f));
    Vec2 c = a;
    c += b;
    EXPECT_EQ(c, Vec2(4.0f, -3.0f));
    c -= a;
    EXPECT_EQ(c, b);
    c *= -2.0f;
    EXPECT_EQ(c, Vec2(-6.0f, 10.0f));
    EXPECT_TRUE(a != b);
    EXPECT_FALSE(a != a);
    EXPECT_FALSE(a == b);
}

TEST(Vec2, IndexOperatorReadsAndWrites) {
    Vec2 v(7.0f, 9.0f);
    EXPECT_EQ(v(0), 7.0f);
    EXPECT_EQ(v(1), 9.0f);
    v(0) = -1.0f;
    v(1) = 2.0f;
    EXPECT_EQ(v, Vec2(-1.0f, 2.0f));
    const Vec2& cv = v;
    EXPECT_EQ(cv(1), 2.0f);
}

TEST(Vec2, LengthOfAThreeFourFiveTriangle) {
    const Vec2 v(3.0f, 4.0f);
    EXPECT_EQ(v.Length(), 5.0f);
    EXPECT_EQ(v.LengthSquared(), 25.0f);
}

TEST(Vec2, NormalizeReturnsTheLengthAndMakesAUnitVector) {
    Vec2 v(3.0f, -4.0f);
    EXPECT_FLOAT_EQ(v.Normalize(), 5.0f);
    EXPECT_FLOAT_EQ(v.x, 0.6f);
    EXPECT_FLOAT_EQ(v.y, -0.8f);
    EXPECT_NEAR(v.Length(), 1.0f, tol);
}

TEST(Vec2, NormalizeOfZeroOrTinyVectorGivesNoNaN) {
    Vec2 zero;
    EXPECT_EQ(zero.Normalize(), 0.0f);
    EXPECT_EQ(zero, Vec2(0.0f, 0.0f));
    EXPECT_TRUE(zero.IsValid());
    Vec2 tiny(1e-8f, -1e-8f); // shorter than epsilon: left as it is
    EXPECT_EQ(tiny.Normalize(), 0.0f);
    EXPECT_EQ(tiny, Vec2(1e-8f, -1e-8f));
    Vec2 bad(nan, 1.0f); // NaN length: not normalised, reported as 0
    EXPECT_EQ(bad.Normalize(), 0.0f);
}

TEST(Vec2, SkewIsThePerpendicularCrossOneV) {
    const Vec2 v(2.0f, 3.0f);
    EXPECT_EQ(v.Skew(), Vec2(-3.0f, 2.0f));
    EXPECT_EQ(v.Skew(), tumble::Cross(1.0f, v));
    EXPECT_EQ(tumble::Dot(v, v.Skew()), 0.0f);
}

TEST(Vec2, IsValidRejectsNaNAndInfinity) {
    EXPECT_TRUE(Vec2(1.0f, -2.0f).IsValid());
    EXPECT_TRUE(Vec2(std::numeric_limits<float>::max(), -std::numeric_limits<float>::max()).IsValid());
    EXPECT_FALSE(Vec2(nan, 0.0f).IsValid());
    EXPECT_FALSE(Vec2(0.0f, nan).IsValid());
    EXPECT_FALSE(Vec2(inf, 0.0f).IsValid());
    EXPECT_FALSE(Vec2(0.0f, -inf).IsValid());
}

TEST(ScalarIsValid, RejectsNaNAndBothInfinities) {
    EXPECT_TRUE(tumble::IsValid(0.0f));
    EXPECT_TRUE(tumble::IsValid(-0.0f));
    EXPECT_TRUE(tumble::IsValid(std::numeric_limits<float>::max()));
    EXPECT_TRUE(tumble::IsValid(std::numeric_limits<float>::denorm_min()));
    EXPECT_FALSE(tumble::IsValid(nan));
    EXPECT_FALSE(tumble::IsValid(-nan));
    EXPECT_FALSE(tumble::IsValid(inf));
    EXPECT_FALSE(tumble::IsValid(-inf));
    EXPECT_FALSE(tumble::IsValid(std::numeric_limits<float>::max() * 2.0f));
}

// ---- Vec3 ----

TEST(Vec3, OperatorsDotAndCross) {
    Vec3 a(1.0f, 2.0f, 3.0f);
    const Vec3 b(4.0f, 5.0f, 6.0f);
    const Vec3 sum = a + b;
    EXPECT_VEC3_NEAR(sum, 5.0f, 7.0f, 9.0f, 0.0f);
    const Vec3 diff = b - a;
    EXPECT_VEC3_NEAR(diff, 3.0f, 3.0f, 3.0f, 0.0f);
    const Vec3 scaled = 2.0f * a;
    EXPECT_VEC3_NEAR(scaled, 2.0f, 4.0f, 6.0f, 0.0f);
    const Vec3 neg = -a;
    EXPECT_VEC3_NEAR(neg, -1.0f, -2.0f, -3.0f, 0.0f);
    EXPECT_EQ(tumble::Dot(a, b), 32.0f);
    const Vec3 c = tumble::Cross(a, b); // (2*6-3*5, 3*4-1*6, 1*5-2*4)
    EXPECT_VEC3_NEAR(c, -3.0f, 6.0f, -3.0f, 0.0f);
    EXPECT_EQ(tumble::Dot(c, a), 0.0f);
    a += b;
    EXPECT_VEC3_NEAR(a, 5.0f, 7.0f, 9.0f, 0.0f);
    a -= b;
    EXPECT_VEC3_NEAR(a, 1.0f, 2.0f, 3.0f, 0.0f);
    a *= 3.0f;
    EXPECT_VEC3_NEAR(a, 3.0f, 6.0f, 9.0f, 0.0f);
    a.Set(-1.0f, 0.5f, 2.0f);
    EXPECT_VEC3_NEAR(a, -1.0f, 0.5f, 2.0f, 0.0f);
    a.SetZero();
    EXPECT_VEC3_NEAR(a, 0.0f, 0.0f, 0.0f, 0.0f);
}

// ---- Mat22 ----

// A = [1 2; 3 4]: det -2, A^-1 = [-2 1; 1.5 -0.5].
const Mat22 A22(1.0f, 2.0f, 3.0f, 4.0f);

TEST(Mat22, ConstructorsAndSetters) {
    EXPECT_EQ(A22.ex, Vec2(1.0f, 3.0f)); // columns
    EXPECT_EQ(A22.ey, Vec2(2.0f, 4.0f));
    Mat22 m;
    EXPECT_EQ(m.ex, Vec2(1.0f, 0.0f)); // identity by default
    EXPECT_EQ(m.ey, Vec2(0.0f, 1.0f));
    m.Set(Vec2(5.0f, 6.0f), Vec2(7.0f, 8.0f));
    EXPECT_EQ(m.ex, Vec2(5.0f, 6.0f));
    EXPECT_EQ(m.ey, Vec2(7.0f, 8.0f));
    m.SetZero();
    EXPECT_EQ(m.ex, Vec2(0.0f, 0.0f));
    EXPECT_EQ(m.ey, Vec2(0.0f, 0.0f));
    m.SetIdentity();
    EXPECT_EQ(m.ex, Vec2(1.0f, 0.0f));
    EXPECT_EQ(m.ey, Vec2(0.0f, 1.0f));
    const Mat22 cols(Vec2(1.0f, 2.0f), Vec2(3.0f, 4.0f));
    EXPECT_EQ(cols.ex, Vec2(1.0f, 2.0f));
    EXPECT_EQ(cols.ey, Vec2(3.0f, 4.0f));
}

TEST(Mat22, GetInverseByHand) {
    const Mat22 inv = A22.GetInverse();
    EXPECT_VEC2_NEAR(inv.ex, -2.0f, 1.5f, tol);
    EXPECT_VEC2_NEAR(inv.ey, 1.0f, -0.5f, tol);
    const Mat22 product = tumble::Mul(A22, inv);
    EXPECT_VEC2_NEAR(product.ex, 1.0f, 0.0f, tol);
    EXPECT_VEC2_NEAR(product.ey, 0.0f, 1.0f, tol);
}

TEST(Mat22, SolveByHand) {
    const Vec2 x = A22.Solve(Vec2(5.0f, 6.0f)); // x = (-4, 4.5): 1*-4 + 2*4.5 = 5, 3*-4 + 4*4.5 = 6
    EXPECT_VEC2_NEAR(x, -4.0f, 4.5f, tol);
}

TEST(Mat22, SingularMatrixGivesZeroInverseAndZeroSolution) {
    const Mat22 singular(1.0f, 2.0f, 2.0f, 4.0f);
    const Mat22 inv = singular.GetInverse();
    EXPECT_EQ(inv.ex, Vec2(0.0f, 0.0f));
    EXPECT_EQ(inv.ey, Vec2(0.0f, 0.0f));
    EXPECT_EQ(singular.Solve(Vec2(1.0f, 1.0f)), Vec2(0.0f, 0.0f));
    Mat22 zero;
    zero.SetZero();
    EXPECT_EQ(zero.Solve(Vec2(3.0f, 4.0f)), Vec2(0.0f, 0.0f));
    EXPECT_TRUE(zero.GetInverse().ex.IsValid());
}

TEST(Mat22, MulMulTAddAbs) {
    const Vec2 v(1.0f, 1.0f);
    EXPECT_EQ(tumble::Mul(A22, v), Vec2(3.0f, 7.0f));  // rows (1 2), (3 4)
    EXPECT_EQ(tumble::MulT(A22, v), Vec2(4.0f, 6.0f)); // columns (1 3), (2 4)
    const Mat22 B(0.0f, 1.0f, -1.0f, 2.0f);            // [0 1; -1 2]
    const Mat22 AB = tumble::Mul(A22, B);              // [1*0+2*-1, 1*1+2*2; 3*0+4*-1, 3*1+4*2]
    EXPECT_EQ(AB.ex, Vec2(-2.0f, -4.0f));
    EXPECT_EQ(AB.ey, Vec2(5.0f, 11.0f));
    const Mat22 AtB = tumble::MulT(A22, B); // A^T = [1 3; 2 4]: [1*0+3*-1, 1*1+3*2; 2*0+4*-1, 2*1+4*2]
    EXPECT_EQ(AtB.ex, Vec2(-3.0f, -4.0f));
    EXPECT_EQ(AtB.ey, Vec2(7.0f, 10.0f));
    const Mat22 sum = A22 + B;
    EXPECT_EQ(sum.ex, Vec2(1.0f, 2.0f));
    EXPECT_EQ(sum.ey, Vec2(3.0f, 6.0f));
    const Mat22 absB = tumble::Abs(B);
    EXPECT_EQ(absB.ex, Vec2(0.0f, 1.0f));
    EXPECT_EQ(absB.ey, Vec2(1.0f, 2.0f));
}

TEST(Mat22, MulAndMulTRoundTripThroughTheInverse) {
    const Vec2 v(-2.5f, 0.75f);
    const Vec2 back = tumble::Mul(A22.GetInverse(), tumble::Mul(A22, v));
    EXPECT_VEC2_NEAR(back, v.x, v.y, 1e-5f);
    // For a rotation matrix the transpose is the inverse.
    const float c = std::cos(0.7f), s = std::sin(0.7f);
    const Mat22 R(c, -s, s, c);
    const Vec2 r = tumble::MulT(R, tumble::Mul(R, v));
    EXPECT_VEC2_NEAR(r, v.x, v.y, 1e-6f);
}

// ---- Mat33 ----

// Symmetric A = [4 1 2; 1 3 0; 2 0 5], det 43, A^-1 = [15 -5 -6; -5 16 2; -6 2 11] / 43.
const Mat33 A33(Vec3(4.0f, 1.0f, 2.0f), Vec3(1.0f, 3.0f, 0.0f), Vec3(2.0f, 0.0f, 5.0f));

TEST(Mat33, Solve33ByHand) {
    const Vec3 x = A33.Solve33(Vec3(12.0f, 7.0f, 17.0f)); // A (1, 2, 3)
    EXPECT_VEC3_NEAR(x, 1.0f, 2.0f, 3.0f, 1e-5f);
    const Vec3 b = tumble::Mul(A33, Vec3(1.0f, 2.0f, 3.0f));
    EXPECT_VEC3_NEAR(b, 12.0f, 7.0f, 17.0f, 0.0f);
}

TEST(Mat33, Solve22UsesTheUpperLeftBlock) {
    const Vec2 x = A33.Solve22(Vec2(6.0f, 7.0f)); // [4 1; 1 3] (1, 2)
    EXPECT_VEC2_NEAR(x, 1.0f, 2.0f, 1e-6f);
    EXPECT_EQ(tumble::Mul22(A33, Vec2(1.0f, 2.0f)), Vec2(6.0f, 7.0f));
}

TEST(Mat33, GetInverse22ByHand) {
    Mat33 m;
    A33.GetInverse22(&m); // [4 1; 1 3]^-1 = [3 -1; -1 4] / 11, zeros elsewhere
    EXPECT_VEC3_NEAR(m.ex, 3.0f / 11.0f, -1.0f / 11.0f, 0.0f, tol);
    EXPECT_VEC3_NEAR(m.ey, -1.0f / 11.0f, 4.0f / 11.0f, 0.0f, tol);
    EXPECT_VEC3_NEAR(m.ez, 0.0f, 0.0f, 0.0f, 0.0f);
}

TEST(Mat33, GetSymInverse33ByHand) {
    Mat33 m;
    A33.GetSymInverse33(&m);
    EXPECT_VEC3_NEAR(m.ex, 15.0f / 43.0f, -5.0f / 43.0f, -6.0f / 43.0f, tol);
    EXPECT_VEC3_NEAR(m.ey, -5.0f / 43.0f, 16.0f / 43.0f, 2.0f / 43.0f, tol);
    EXPECT_VEC3_NEAR(m.ez, -6.0f / 43.0f, 2.0f / 43.0f, 11.0f / 43.0f, tol);
    // M A = I
    const Vec3 c1 = tumble::Mul(m, A33.ex), c2 = tumble::Mul(m, A33.ey), c3 = tumble::Mul(m, A33.ez);
    EXPECT_VEC3_NEAR(c1, 1.0f, 0.0f, 0.0f, 1e-6f);
    EXPECT_VEC3_NEAR(c2, 0.0f, 1.0f, 0.0f, 1e-6f);
    EXPECT_VEC3_NEAR(c3, 0.0f, 0.0f, 1.0f, 1e-6f);
}

TEST(Mat33, SingularMatricesGiveZero) {
    // Symmetric and singular: the first two columns are equal.
    const Mat33 s(Vec3(1.0f, 1.0f, 0.0f), Vec3(1.0f, 1.0f, 0.0f), Vec3(0.0f, 0.0f, 1.0f));
    const Vec3 x = s.Solve33(Vec3(1.0f, 2.0f, 3.0f));
    EXPECT_VEC3_NEAR(x, 0.0f, 0.0f, 0.0f, 0.0f);
    const Vec2 y = s.Solve22(Vec2(1.0f, 2.0f));
    EXPECT_VEC2_NEAR(y, 0.0f, 0.0f, 0.0f);
    Mat33 m;
    s.GetInverse22(&m);
    EXPECT_VEC3_NEAR(m.ex, 0.0f, 0.0f, 0.0f, 0.0f);
    EXPECT_VEC3_NEAR(m.ey, 0.0f, 0.0f, 0.0f, 0.0f);
    EXPECT_VEC3_NEAR(m.ez, 0.0f, 0.0f, 0.0f, 0.0f);
    s.GetSymInverse33(&m);
    EXPECT_VEC3_NEAR(m.ex, 0.0f, 0.0f, 0.0f, 0.0f);
    EXPECT_VEC3_NEAR(m.ey, 0.0f, 0.0f, 0.0f, 0.0f);
    EXPECT_VEC3_NEAR(m.ez, 0.0f, 0.0f, 0.0f, 0.0f);
    // Singular as a whole but with a regular 2x2 block: Solve22 still works.
    const Mat33 t(Vec3(2.0f, 0.0f, 0.0f), Vec3(0.0f, 2.0f, 0.0f), Vec3(0.0f, 0.0f, 0.0f));
    const Vec3 z = t.Solve33(Vec3(1.0f, 1.0f, 1.0f));
    EXPECT_VEC3_NEAR(z, 0.0f, 0.0f, 0.0f, 0.0f);
    const Vec2 w = t.Solve22(Vec2(1.0f, 1.0f));
    EXPECT_VEC2_NEAR(w, 0.5f, 0.5f, 0.0f);
}

TEST(Mat33, DefaultIsIdentityAndSetZero) {
    Mat33 m;
    EXPECT_VEC3_NEAR(m.ex, 1.0f, 0.0f, 0.0f, 0.0f);
    EXPECT_VEC3_NEAR(m.ey, 0.0f, 1.0f, 0.0f, 0.0f);
    EXPECT_VEC3_NEAR(m.ez, 0.0f, 0.0f, 1.0f, 0.0f);
    m.SetZero();
    EXPECT_VEC3_NEAR(m.ex, 0.0f, 0.0f, 0.0f, 0.0f);
    EXPECT_VEC3_NEAR(m.ez, 0.0f, 0.0f, 0.0f, 0.0f);
}

// ---- Rot ----

TEST(Rot, SetGetAngleAndAxes) {
    Rot q;
    EXPECT_EQ(q.s, 0.0f);
    EXPECT_EQ(q.c, 1.0f);
    q.Set(tumble::pi / 2.0f);
    EXPECT_NEAR(q.s, 1.0f, tol);
    EXPECT_NEAR(q.c, 0.0f, tol);
    EXPECT_VEC2_NEAR(q.GetXAxis(), 0.0f, 1.0f, tol);
    EXPECT_VEC2_NEAR(q.GetYAxis(), -1.0f, 0.0f, tol);
    EXPECT_NEAR(q.GetAngle(), tumble::pi / 2.0f, tol);
    const Rot r(0.5f);
    EXPECT_NEAR(r.GetAngle(), 0.5f, tol);
    EXPECT_FLOAT_EQ(r.s, std::sin(0.5f));
    EXPECT_FLOAT_EQ(r.c, std::cos(0.5f));
    EXPECT_NEAR(Rot(-3.0f).GetAngle(), -3.0f, tol);
    EXPECT_NEAR(Rot(4.0f).GetAngle(), 4.0f - 2.0f * tumble::pi, 1e-5f); // wrapped into (-pi, pi]
    q.SetIdentity();
    EXPECT_EQ(q.s, 0.0f);
    EXPECT_EQ(q.c, 1.0f);
    EXPECT_EQ(q.GetAngle(), 0.0f);
}

TEST(Rot, MulAddsAnglesAndMulTSubtracts) {
    const Rot a(0.3f), b(0.4f);
    EXPECT_NEAR(tumble::Mul(a, b).GetAngle(), 0.7f, tol);
    EXPECT_NEAR(tumble::MulT(a, b).GetAngle(), 0.1f, tol);
    EXPECT_NEAR(tumble::MulT(b, a).GetAngle(), -0.1f, tol);
    const Rot id = tumble::MulT(a, a);
    EXPECT_NEAR(id.s, 0.0f, tol);
    EXPECT_NEAR(id.c, 1.0f, tol);
}

TEST(Rot, RotatesVectorsAndRoundTrips) {
    const Rot q(tumble::pi / 2.0f);
    EXPECT_VEC2_NEAR(tumble::Mul(q, Vec2(1.0f, 0.0f)), 0.0f, 1.0f, tol);
    EXPECT_VEC2_NEAR(tumble::Mul(q, Vec2(2.0f, 1.0f)), -1.0f, 2.0f, tol);
    EXPECT_VEC2_NEAR(tumble::MulT(q, Vec2(-1.0f, 2.0f)), 2.0f, 1.0f, tol);
    const Rot r(1.234f);
    const Vec2 v(0.3f, -7.0f);
    EXPECT_VEC2_NEAR(tumble::MulT(r, tumble::Mul(r, v)), v.x, v.y, 1e-5f);
    EXPECT_NEAR(tumble::Mul(r, v).Length(), v.Length(), 1e-5f);
}

// ---- Transform ----

TEST(Transform, SetIdentityAndConstruct) {
    Transform xf;
    EXPECT_EQ(xf.p, Vec2(0.0f, 0.0f));
    EXPECT_EQ(xf.q.c, 1.0f);
    xf.Set(Vec2(1.0f, 2.0f), tumble::pi / 2.0f);
    EXPECT_EQ(xf.p, Vec2(1.0f, 2.0f));
    EXPECT_NEAR(xf.q.GetAngle(), tumble::pi / 2.0f, tol);
    xf.SetIdentity();
    EXPECT_EQ(xf.p, Vec2(0.0f, 0.0f));
    EXPECT_EQ(xf.q.s, 0.0f);
    EXPECT_EQ(xf.q.c, 1.0f);
    const Transform t(Vec2(3.0f, 4.0f), Rot(0.25f));
    EXPECT_EQ(t.p, Vec2(3.0f, 4.0f));
    EXPECT_NEAR(t.q.GetAngle(), 0.25f, tol);
}

TEST(Transform, MapsPointsLocalToWorldAndBack) {
    Transform xf;
    xf.Set(Vec2(1.0f, 2.0f), tumble::pi / 2.0f);
    EXPECT_VEC2_NEAR(tumble::Mul(xf, Vec2(1.0f, 0.0f)), 1.0f, 3.0f, tol);
    EXPECT_VEC2_NEAR(tumble::Mul(xf, Vec2(0.0f, 2.0f)), -1.0f, 2.0f, tol);
    EXPECT_VEC2_NEAR(tumble::MulT(xf, Vec2(1.0f, 3.0f)), 1.0f, 0.0f, tol);
    const Vec2 v(-0.5f, 8.0f);
    EXPECT_VEC2_NEAR(tumble::MulT(xf, tumble::Mul(xf, v)), v.x, v.y, 1e-5f);
}

TEST(Transform, CompositionMatchesApplyingInTurn) {
    const Transform A(Vec2(1.0f, -2.0f), Rot(0.6f));
    const Transform B(Vec2(-3.0f, 0.5f), Rot(-1.1f));
    const Vec2 v(2.0f, 1.0f);
    const Transform AB = tumble::Mul(A, B);
    const Vec2 lhs = tumble::Mul(AB, v), rhs = tumble::Mul(A, tumble::Mul(B, v));
    EXPECT_VEC2_NEAR(lhs, rhs.x, rhs.y, 1e-5f);
    EXPECT_NEAR(AB.q.GetAngle(), 0.6f - 1.1f, tol);
    // MulT(A, B) is B seen from A: A * (A^-1 B) = B.
    const Transform AtB = tumble::MulT(A, B);
    const Transform back = tumble::Mul(A, AtB);
    EXPECT_VEC2_NEAR(back.p, B.p.x, B.p.y, 1e-5f);
    EXPECT_NEAR(back.q.GetAngle(), -1.1f, tol);
    const Vec2 l2 = tumble::Mul(AtB, v), r2 = tumble::MulT(A, tumble::Mul(B, v));
    EXPECT_VEC2_NEAR(l2, r2.x, r2.y, 1e-5f);
}

// ---- Free functions ----

TEST(FreeFunctions, DotAndTheThreeCrosses) {
    const Vec2 a(1.0f, 2.0f), b(3.0f, 4.0f);
    EXPECT_EQ(tumble::Dot(a, b), 11.0f);
    EXPECT_EQ(tumble::Cross(a, b), -2.0f); // 1*4 - 2*3
    EXPECT_EQ(tumble::Cross(b, a), 2.0f);
    EXPECT_EQ(tumble::Cross(a, 3.0f), Vec2(6.0f, -3.0f)); // (s a.y, -s a.x)
    EXPECT_EQ(tumble::Cross(3.0f, a), Vec2(-6.0f, 3.0f)); // (-s a.y, s a.x)
    EXPECT_EQ(tumble::Cross(a, 3.0f), -tumble::Cross(3.0f, a));
    // Consistent with the 3D cross product with z-axis vectors.
    const Vec3 w = tumble::Cross(Vec3(0.0f, 0.0f, 3.0f), Vec3(a.x, a.y, 0.0f));
    EXPECT_VEC3_NEAR(w, -6.0f, 3.0f, 0.0f, 0.0f);
    const Vec3 z = tumble::Cross(Vec3(a.x, a.y, 0.0f), Vec3(b.x, b.y, 0.0f));
    EXPECT_EQ(z.z, tumble::Cross(a, b));
}

TEST(FreeFunctions, AbsMinMaxClampOnScalarsAndVectors) {
    EXPECT_EQ(tumble::Abs(-2.5f), 2.5f);
    EXPECT_EQ(tumble::Abs(3), 3);
    EXPECT_EQ(tumble::Abs(-3), 3);
    EXPECT_EQ(tumble::Min(2.0f, -1.0f), -1.0f);
    EXPECT_EQ(tumble::Max(2.0f, -1.0f), 2.0f);
    EXPECT_EQ(tumble::Min(7, 9), 7);
    EXPECT_EQ(tumble::Max(7, 9), 9);
    EXPECT_EQ(tumble::Clamp(5.0f, 0.0f, 3.0f), 3.0f);
    EXPECT_EQ(tumble::Clamp(-1.0f, 0.0f, 3.0f), 0.0f);
    EXPECT_EQ(tumble::Clamp(1.5f, 0.0f, 3.0f), 1.5f);
    EXPECT_EQ(tumble::Clamp(10, 1, 4), 4);
    const Vec2 a(-1.0f, 5.0f), b(2.0f, -3.0f);
    EXPECT_EQ(tumble::Abs(a), Vec2(1.0f, 5.0f));
    EXPECT_EQ(tumble::Min(a, b), Vec2(-1.0f, -3.0f));
    EXPECT_EQ(tumble::Max(a, b), Vec2(2.0f, 5.0f));
    EXPECT_EQ(tumble::Clamp(Vec2(-5.0f, 0.5f), Vec2(-1.0f, 0.0f), Vec2(1.0f, 1.0f)), Vec2(-1.0f, 0.5f));
    EXPECT_EQ(tumble::Clamp(Vec2(5.0f, -2.0f), Vec2(-1.0f, 0.0f), Vec2(1.0f, 1.0f)), Vec2(1.0f, 0.0f));
    float x = 1.0f, y = 2.0f;
    tumble::Swap(x, y);
    EXPECT_EQ(x, 2.0f);
    EXPECT_EQ(y, 1.0f);
}

TEST(FreeFunctions, DistanceAndDistanceSquared) {
    const Vec2 a(1.0f, 1.0f), b(4.0f, 5.0f);
    EXPECT_EQ(tumble::Distance(a, b), 5.0f);
    EXPECT_EQ(tumble::DistanceSquared(a, b), 25.0f);
    EXPECT_EQ(tumble::Distance(a, a), 0.0f);
}

TEST(FreeFunctions, NextPowerOfTwoEdgeCases) {
    EXPECT_EQ(tumble::NextPowerOfTwo(0u), 1u);
    EXPECT_EQ(tumble::NextPowerOfTwo(1u), 1u);
    EXPECT_EQ(tumble::NextPowerOfTwo(2u), 2u);
    EXPECT_EQ(tumble::NextPowerOfTwo(3u), 4u);
    EXPECT_EQ(tumble::NextPowerOfTwo(4u), 4u);
    EXPECT_EQ(tumble::NextPowerOfTwo(5u), 8u);
    EXPECT_EQ(tumble::NextPowerOfTwo(1000u), 1024u);
    EXPECT_EQ(tumble::NextPowerOfTwo(1025u), 2048u);
    EXPECT_EQ(tumble::NextPowerOfTwo(0x40000001u), 0x80000000u);
    EXPECT_EQ(tumble::NextPowerOfTwo(0x80000000u), 0x80000000u);
    EXPECT_EQ(tumble::NextPowerOfTwo(0x80000001u), 0u); // no uint32 power of two is that large
    EXPECT_EQ(tumble::NextPowerOfTwo(0xffffffffu), 0u);
    static_assert(tumble::NextPowerOfTwo(17u) == 32u);
}

TEST(FreeFunctions, IsPowerOfTwoEdgeCases) {
    EXPECT_FALSE(tumble::IsPowerOfTwo(0u));
    EXPECT_TRUE(tumble::IsPowerOfTwo(1u));
    EXPECT_TRUE(tumble::IsPowerOfTwo(2u));
    EXPECT_FALSE(tumble::IsPowerOfTwo(3u));
    EXPECT_TRUE(tumble::IsPowerOfTwo(4u));
    EXPECT_FALSE(tumble::IsPowerOfTwo(6u));
    EXPECT_TRUE(tumble::IsPowerOfTwo(1024u));
    EXPECT_TRUE(tumble::IsPowerOfTwo(0x80000000u));
    EXPECT_FALSE(tumble::IsPowerOfTwo(0x80000001u));
    EXPECT_FALSE(tumble::IsPowerOfTwo(0xffffffffu));
    for (std::uint32_t x = 1; x < 5000; ++x)
        ASSERT_EQ(tumble::IsPowerOfTwo(x), tumble::NextPowerOfTwo(x) == x) << x;
}

TEST(FreeFunctions, InvSqrtOnSimpleValuesAndBadInput) {
    for (const float x : {1.0f, 4.0f, 0.25f, 2.0f, 100.0f, 1e-20f, 1e20f}) {
        const float exact = 1.0f / std::sqrt(x);
        EXPECT_NEAR(tumble::InvSqrt(x), exact, 0.00176f * exact) << x;
    }
    EXPECT_EQ(tumble::InvSqrt(0.0f), 0.0f);
    EXPECT_EQ(tumble::InvSqrt(-4.0f), 0.0f);
    EXPECT_EQ(tumble::InvSqrt(inf), 0.0f);
    EXPECT_EQ(tumble::InvSqrt(nan), 0.0f);
}

} // namespace
