// Time of impact (the book's Section 8.1, continuous collision): conservative advancement with
// separating-axis root finding.
//
// At the current time t1, GJK gives the closest features. From them a separating axis is built (two
// points, or a face of A or of B). Along that axis the deepest points at the end time t2 are found; if
// they are separated there, the axis proves no contact before t2 and we are done. Otherwise a root finder
// (alternating bisection and the secant rule) finds the time at which those points reach the target
// separation; that time becomes t2 and the deepest points are found again there (at most one push-back per
// polygon vertex); once the axis holds at t2, t1 advances to it and GJK runs again. The target separation
// sits a little inside the skins so that the solver sees a contact, but never with the cores touching.
#include "tumble/time_of_impact.h"

#include "tumble/error.h"

namespace tumble {

namespace {

// The separation of two shapes along an axis at a time of their sweeps.
struct SeparationFunction {
    enum Type { e_points, e_faceA, e_faceB };

    const DistanceProxy* proxyA;
    const DistanceProxy* proxyB;
    Sweep sweepA, sweepB;
    Type type;
    Vec2 localPoint; // a point of the face (faceA: in A's frame; faceB: in B's frame)
    Vec2 axis;       // world axis (points) or the face normal in its body's frame

    // Builds the axis from the GJK simplex at time t1; returns the separation there.
    float Initialize(const SimplexCache* cache, const DistanceProxy* pA, const Sweep& sA, const DistanceProxy* pB,
                     const Sweep& sB, float t1) {
        proxyA = pA;
        proxyB = pB;
        sweepA = sA;
        sweepB = sB;
        Transform xfA, xfB;
        sweepA.GetTransform(&xfA, t1);
        sweepB.GetTransform(&xfB, t1);

        if (cache->count == 1) {
            type = e_points;
            const Vec2 pointA = Mul(xfA, proxyA->GetVertex(cache->indexA[0]));
            const Vec2 pointB = Mul(xfB, proxyB->GetVertex(cache->indexB[0]));
            axis = pointB - pointA;
            const float s = axis.Normalize();
            localPoint.SetZero();
            return s;
        }
        if (cache->indexA[0] == cache->indexA[1]) {
            // Two points on B, one on A: a face of B.
            type = e_faceB;
            const Vec2 localPointB1 = proxyB->GetVertex(cache->indexB[0]);
            const Vec2 localPointB2 = proxyB->GetVertex(cache->indexB[1]);
            axis = Cross(localPointB2 - localPointB1, 1.0f);
            axis.Normalize();
            const Vec2 normal = Mul(xfB.q, axis);
            localPoint = 0.5f * (localPointB1 + localPointB2);
            const Vec2 pointB = Mul(xfB, localPoint);
            const Vec2 pointA = Mul(xfA, proxyA->GetVertex(cache->indexA[0]));
            float s = Dot(pointA - pointB, normal);
            if (s < 0.0f) {
                axis = -axis;
                s = -s;
            }
            return s;
        }
        // Two points on A (and one or two on B): a face of A.
        type = e_faceA;
        const Vec2 localPointA1 = proxyA->GetVertex(cache->indexA[0]);
        const Vec2 localPointA2 = proxyA->GetVertex(cache->indexA[1]);
        axis = Cross(localPointA2 - localPointA1, 1.0f);
        axis.Normalize();
        const Vec2 normal = Mul(xfA.q, axis);
        localPoint = 0.5f * (localPointA1 + localPointA2);
        const Vec2 pointA = Mul(xfA, localPoint);
        const Vec2 pointB = Mul(xfB, proxyB->GetVertex(cache->indexB[0]));
        float s = Dot(pointB - pointA, normal);
        if (s < 0.0f) {
            axis = -axis;
            s = -s;
        }
        return s;
    }

    // The deepest points along the axis at time t, and their separation.
    float FindMinSeparation(int32_t* indexA, int32_t* indexB, float t) const {
        Transform xfA, xfB;
        sweepA.GetTransform(&xfA, t);
        sweepB.GetTransform(&xfB, t);
        switch (type) {
            case e_points: {
                *indexA = proxyA->GetSupport(MulT(xfA.q, axis));
                *indexB = proxyB->GetSupport(MulT(xfB.q, -axis));
                const Vec2 pointA = Mul(xfA, proxyA->GetVertex(*indexA));
                const Vec2 pointB = Mul(xfB, proxyB->GetVertex(*indexB));
                return Dot(pointB - pointA, axis);
            }
            case e_faceA: {
                const Vec2 normal = Mul(xfA.q, axis);
                const Vec2 pointA = Mul(xfA, localPoint);
                *indexA = -1;
                *indexB = proxyB->GetSupport(MulT(xfB.q, -normal));
                const Vec2 pointB = Mul(xfB, proxyB->GetVertex(*indexB));
                return Dot(pointB - pointA, normal);
            }
            default: {
                const Vec2 normal = Mul(xfB.q, axis);
                const Vec2 pointB = Mul(xfB, localPoint);
                *indexB = -1;
                *indexA = proxyA->GetSupport(MulT(xfA.q, -normal));
                const Vec2 pointA = Mul(xfA, proxyA->GetVertex(*indexA));
                return Dot(pointA - pointB, normal);
            }
        }
    }

    // The separation of the given points along the axis at time t.
    float Evaluate(int32_t indexA, int32_t indexB, float t) const {
        Transform xfA, xfB;
        sweepA.GetTransform(&xfA, t);
        sweepB.GetTransform(&xfB, t);
        switch (type) {
            case e_points: {
                const Vec2 pointA = Mul(xfA, proxyA->GetVertex(indexA));
                const Vec2 pointB = Mul(xfB, proxyB->GetVertex(indexB));
                return Dot(pointB - pointA, axis);
            }
            case e_faceA: {
                const Vec2 normal = Mul(xfA.q, axis);
                const Vec2 pointA = Mul(xfA, localPoint);
                const Vec2 pointB = Mul(xfB, proxyB->GetVertex(indexB));
                return Dot(pointB - pointA, normal);
            }
            default: {
                const Vec2 normal = Mul(xfB.q, axis);
                const Vec2 pointB = Mul(xfB, localPoint);
                const Vec2 pointA = Mul(xfA, proxyA->GetVertex(indexA));
                return Dot(pointA - pointB, normal);
            }
        }
    }
};

// The advancement count goes into the statistics however the search ends.
struct TOICounter {
    CollisionStatistics* statistics;
    const TOIOutput* output;
    ~TOICounter() {
        if (statistics == nullptr) return;
        statistics->toiIters += output->iterations;
        statistics->toiMaxIters = Max(statistics->toiMaxIters, output->iterations);
    }
};

} // namespace

void TimeOfImpact(TOIOutput* output, const TOIInput* input, CollisionStatistics* statistics) {
    if (statistics != nullptr) ++statistics->toiCalls;
    const TOICounter counter{statistics, output};
    output->state = TOIOutput::e_unknown;
    output->t = input->tMax;
    output->iterations = 0;

    const auto validSweep = [](const Sweep& s) {
        return s.c0.IsValid() && s.c.IsValid() && IsValid(s.a0) && IsValid(s.a) && s.localCenter.IsValid();
    };
    if (!validSweep(input->sweepA) || !validSweep(input->sweepB) || !IsValid(input->tMax)) {
        TUMBLE_ERROR("TimeOfImpact", "non-finite sweep or tMax (%g)", static_cast<double>(input->tMax));
        output->state = TOIOutput::e_failed;
        output->t = 0.0f;
        return;
    }

    const DistanceProxy* proxyA = &input->proxyA;
    const DistanceProxy* proxyB = &input->proxyB;
    Sweep sweepA = input->sweepA;
    Sweep sweepB = input->sweepB;
    // Small angles keep the interpolated rotations accurate.
    sweepA.Normalize();
    sweepB.Normalize();

    const float tMax = Clamp(input->tMax, 0.0f, 1.0f);
    const float totalRadius = proxyA->m_radius + proxyB->m_radius;
    const float target = Max(linearSlop, totalRadius - 3.0f * linearSlop);
    const float tolerance = 0.25f * linearSlop;

    // A bound on how fast any point of B can approach any point of A (m per unit of t): relative
    // translation plus each body's spin times its farthest vertex from the centre of mass. Used only when
    // the sweeps rotate (see below).
    float rotationRate = 0.0f;
    {
        float radiusA = 0.0f, radiusB = 0.0f;
        for (int32_t i = 0; i < proxyA->m_count; ++i)
            radiusA = Max(radiusA, Distance(proxyA->GetVertex(i), sweepA.localCenter));
        for (int32_t i = 0; i < proxyB->m_count; ++i)
            radiusB = Max(radiusB, Distance(proxyB->GetVertex(i), sweepB.localCenter));
        rotationRate = Abs(sweepA.a - sweepA.a0) * radiusA + Abs(sweepB.a - sweepB.a0) * radiusB;
    }
    const float approachBound = ((sweepB.c - sweepB.c0) - (sweepA.c - sweepA.c0)).Length() + rotationRate;

    float t1 = 0.0f;
    SimplexCache cache;
    DistanceInput distanceInput;
    distanceInput.proxyA = input->proxyA;
    distanceInput.proxyB = input->proxyB;
    distanceInput.useRadii = false;

    int32_t iteration = 0;
    for (;;) {
        Transform xfA, xfB;
        sweepA.GetTransform(&xfA, t1);
        sweepB.GetTransform(&xfB, t1);
        distanceInput.transformA = xfA;
        distanceInput.transformB = xfB;
        DistanceOutput distanceOutput;
        Distance(&distanceOutput, &cache, &distanceInput, statistics);

        if (distanceOutput.distance <= 0.0f) {
            // The cores overlap: continuous collision cannot help.
            output->state = TOIOutput::e_overlapped;
            output->t = 0.0f;
            break;
        }
        if (distanceOutput.distance < target + tolerance) {
            output->state = TOIOutput::e_touching;
            output->t = t1;
            break;
        }

        SeparationFunction fcn;
        fcn.Initialize(&cache, proxyA, sweepA, proxyB, sweepB, t1);

        bool done = false;
        float t2 = tMax;
        int32_t pushBackIteration = 0;
        for (;;) {
            int32_t indexA, indexB;
            float s2 = fcn.FindMinSeparation(&indexA, &indexB, t2);

            if (s2 > target + tolerance) {
                // Separated along this axis at t2. Without rotation the separation along a fixed axis is
                // linear in t, so it held all the way: the shapes never touch. With rotation the axis can
                // turn with a body and a shape can pass through the other between t1 and t2 (a spinning
                // stick); then only a conservative step is trusted: no point approaches faster than
                // approachBound, so nothing touches before t1 + (distance - target) / approachBound.
                if (rotationRate > 0.0f) {
                    const float safe = t1 + (distanceOutput.distance - target) / approachBound;
                    if (safe < tMax) {
                        t1 = safe;
                        break;
                    }
                }
                output->state = TOIOutput::e_separated;
                output->t = tMax;
                done = true;
                break;
            }
            if (s2 > target - tolerance) {
                t1 = t2; // close enough: advance
                break;
            }

            float s1 = fcn.Evaluate(indexA, indexB, t1);
            if (s1 < target - tolerance) {
                // The points were already too close at t1: the axis is not separating (numerical trouble).
                output->state = TOIOutput::e_failed;
                output->t = t1;
                done = true;
                break;
            }
            if (s1 <= target + tolerance) {
                output->state = TOIOutput::e_touching;
                output->t = t1;
                done = true;
                break;
            }

            // s1 > target > s2: find the crossing.
            float a1 = t1, a2 = t2;
            int32_t rootIterations = 0;
            for (int32_t rootIteration = 0; rootIteration < maxTOIRootIterations; ++rootIteration) {
                ++rootIterations;
                // The secant rule converges fast on smooth motion; bisection guarantees progress.
                const float t = (rootIteration & 1) ? a1 + (target - s1) * (a2 - a1) / (s2 - s1) : 0.5f * (a1 + a2);
                const float s = fcn.Evaluate(indexA, indexB, t);
                if (Abs(s - target) < tolerance) {
                    t2 = t;
                    break;
                }
                if (s > target) {
                    a1 = t;
                    s1 = s;
                } else {
                    a2 = t;
                    s2 = s;
                }
                t2 = a1; // if the root finder runs out, the last safe time
            }
            if (statistics != nullptr) {
                statistics->toiRootIters += rootIterations;
                statistics->toiRootMaxIters = Max(statistics->toiRootMaxIters, rootIterations);
            }

            ++pushBackIteration;
            if (pushBackIteration == maxPolygonVertices) break;
        }

        ++iteration;
        output->iterations = iteration;
        if (done) break;
        if (iteration == maxTOIIterations) {
            output->state = TOIOutput::e_failed;
            output->t = t1;
            break;
        }
    }
}

} // namespace tumble
