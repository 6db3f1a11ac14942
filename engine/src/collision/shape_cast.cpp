// Shape cast: conservative advancement of B along a straight line towards A, on top of GJK.
// The core distance d(lambda) of two convex shapes, one translating, is a convex function of lambda, so the
// tangent-line step lambda += (d - target) / (-d'(lambda)) never passes the first contact: every step is
// safe, and the steps converge (in one or two for face contacts).
#include "tumble/distance.h"

namespace tumble {

namespace {
constexpr int32_t maxShapeCastIterations = 20;
}

bool ShapeCast(ShapeCastOutput* output, const ShapeCastInput* input) {
    output->iterations = 0;
    output->lambda = 1.0f;
    output->normal.SetZero();
    output->point.SetZero();

    const float radiusA = input->proxyA.m_radius;
    const float radius = radiusA + input->proxyB.m_radius;
    const float tolerance = 0.25f * linearSlop;
    // Stop at the surfaces touching; shapes with no radius stop just short (a core distance of 0 has no
    // normal).
    const float target = Max(radius, tolerance);
    const Vec2 r = input->translationB;

    DistanceInput distanceInput;
    distanceInput.proxyA = input->proxyA;
    distanceInput.proxyB = input->proxyB;
    distanceInput.transformA = input->transformA;
    distanceInput.transformB = input->transformB;
    distanceInput.useRadii = false;
    SimplexCache cache;

    float lambda = 0.0f;
    for (int32_t iteration = 0; iteration < maxShapeCastIterations; ++iteration) {
        output->iterations = iteration + 1;
        distanceInput.transformB.p = input->transformB.p + lambda * r;
        DistanceOutput distanceOutput;
        Distance(&distanceOutput, &cache, &distanceInput);
        const float d = distanceOutput.distance;
        if (d < 10.0f * 1.1920929e-7f) {
            // The cores overlap: at the start that is an initial overlap; later it cannot happen, as every
            // step stops short of the target, but never report a contact without a normal.
            output->lambda = lambda;
            return false;
        }
        const Vec2 n = (1.0f / d) * (distanceOutput.pointB - distanceOutput.pointA);
        if (d < target + tolerance) {
            output->lambda = lambda;
            output->normal = n;
            output->point = distanceOutput.pointA + radiusA * n;
            return true;
        }
        const float rate = Dot(n, r);     // d'(lambda): negative while closing
        if (!(rate < 0.0f)) return false; // not approaching; by convexity it never will
        lambda += (d - target) / -rate;
        if (lambda > 1.0f) return false; // contact lies beyond the translation
    }
    output->lambda = lambda;
    return false;
}

} // namespace tumble
