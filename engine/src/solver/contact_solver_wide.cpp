// The contact solver on SIMD lanes: see contact_solver_wide.h. The formulas are those of contact_solver.cpp
// (and of contact_constraint.h's comment), written once over a lane type W.
#include "contact_solver_wide.h"

#include <cstring>

namespace tumble {

namespace {

/// The states of W lanes' bodies, one register per field. flags holds BodyState::flags' bits (moved, never
/// computed with), so that Scatter can write each body's first 16 bytes whole.
template <typename W>
struct WideBody {
    W vx, vy, w, flags;
    W dpx, dpy, dqs, dqc;
};

template <typename W>
const BodyState* LaneState(const BodyState* states, int32_t index) {
    return index >= 0 ? states + index : &identityBodyState;
}

/// Gathers any width lane by lane.
template <typename W>
WideBody<W> Gather(const BodyState* states, const int32_t* indices) {
    alignas(32) float f[8][W::width];
    for (int i = 0; i < W::width; ++i) {
        const BodyState* s = LaneState<W>(states, indices[i]);
        f[0][i] = s->v.x;
        f[1][i] = s->v.y;
        f[2][i] = s->w;
        std::memcpy(&f[3][i], &s->flags, sizeof(float));
        f[4][i] = s->dp.x;
        f[5][i] = s->dp.y;
        f[6][i] = s->dq.s;
        f[7][i] = s->dq.c;
    }
    return WideBody<W>{W::Load(f[0]), W::Load(f[1]), W::Load(f[2]), W::Load(f[3]),
                       W::Load(f[4]), W::Load(f[5]), W::Load(f[6]), W::Load(f[7])};
}

/// Writes the velocities back to the lanes' dynamic bodies (static and kinematic bodies are not changed by
/// contacts, and empty lanes have no body).
template <typename W>
void Scatter(BodyState* states, const int32_t* indices, const WideBody<W>& b) {
    alignas(32) float f[3][W::width];
    b.vx.Store(f[0]);
    b.vy.Store(f[1]);
    b.w.Store(f[2]);
    for (int i = 0; i < W::width; ++i) {
        const int32_t index = indices[i];
        if (index < 0) continue;
        BodyState& s = states[index];
        if ((s.flags & e_stateDynamic) == 0) continue;
        s.v.x = f[0][i];
        s.v.y = f[1][i];
        s.w = f[2][i];
    }
}

#if TUMBLE_HAVE_SSE2
// SSE2: each BodyState is two quads (vx vy w flags | dpx dpy dqs dqc); a 4x4 transpose turns four bodies' quads
// into one register per field, and back.

/// The lanes whose body is dynamic (bit i for lane i), from the gathered flags: only those are written back. An
/// empty lane's identity state and a kinematic body are not dynamic; a static body has no lane state at all.
inline int DynamicLanes(__m128 flags) {
    const __m128i dynamic = _mm_set1_epi32(static_cast<int>(e_stateDynamic));
    return _mm_movemask_ps(_mm_castsi128_ps(_mm_cmpeq_epi32(_mm_and_si128(_mm_castps_si128(flags), dynamic), dynamic)));
}

template <>
inline WideBody<simd::FloatW4Sse> Gather<simd::FloatW4Sse>(const BodyState* states, const int32_t* indices) {
    const BodyState* s0 = LaneState<simd::FloatW4Sse>(states, indices[0]);
    const BodyState* s1 = LaneState<simd::FloatW4Sse>(states, indices[1]);
    const BodyState* s2 = LaneState<simd::FloatW4Sse>(states, indices[2]);
    const BodyState* s3 = LaneState<simd::FloatW4Sse>(states, indices[3]);
    __m128 a0 = _mm_loadu_ps(&s0->v.x), a1 = _mm_loadu_ps(&s1->v.x);
    __m128 a2 = _mm_loadu_ps(&s2->v.x), a3 = _mm_loadu_ps(&s3->v.x);
    __m128 b0 = _mm_loadu_ps(&s0->dp.x), b1 = _mm_loadu_ps(&s1->dp.x);
    __m128 b2 = _mm_loadu_ps(&s2->dp.x), b3 = _mm_loadu_ps(&s3->dp.x);
    _MM_TRANSPOSE4_PS(a0, a1, a2, a3);
    _MM_TRANSPOSE4_PS(b0, b1, b2, b3);
    return WideBody<simd::FloatW4Sse>{{a0}, {a1}, {a2}, {a3}, {b0}, {b1}, {b2}, {b3}};
}

template <>
inline void Scatter<simd::FloatW4Sse>(BodyState* states, const int32_t* indices, const WideBody<simd::FloatW4Sse>& b) {
    const int dynamic = DynamicLanes(b.flags.v);
    __m128 r0 = b.vx.v, r1 = b.vy.v, r2 = b.w.v, r3 = b.flags.v;
    _MM_TRANSPOSE4_PS(r0, r1, r2, r3);
    // Each dynamic body's (vx vy w flags), its flags as gathered.
    if ((dynamic & 1) != 0) _mm_storeu_ps(&states[indices[0]].v.x, r0);
    if ((dynamic & 2) != 0) _mm_storeu_ps(&states[indices[1]].v.x, r1);
    if ((dynamic & 4) != 0) _mm_storeu_ps(&states[indices[2]].v.x, r2);
    if ((dynamic & 8) != 0) _mm_storeu_ps(&states[indices[3]].v.x, r3);
}
#endif

#if TUMBLE_HAVE_AVX2
// AVX2: each BodyState is one octet (vx vy w flags dpx dpy dqs dqc); an 8x8 transpose turns eight bodies' octets
// into one register per field.
template <>
inline WideBody<simd::FloatW8Avx> Gather<simd::FloatW8Avx>(const BodyState* states, const int32_t* indices) {
    __m256 r[8];
    for (int i = 0; i < 8; ++i)
        r[i] = _mm256_loadu_ps(&LaneState<simd::FloatW8Avx>(states, indices[i])->v.x);
    // Pairs of rows interleaved, then quads, then the two 128-bit halves exchanged.
    const __m256 t0 = _mm256_unpacklo_ps(r[0], r[1]), t1 = _mm256_unpackhi_ps(r[0], r[1]);
    const __m256 t2 = _mm256_unpacklo_ps(r[2], r[3]), t3 = _mm256_unpackhi_ps(r[2], r[3]);
    const __m256 t4 = _mm256_unpacklo_ps(r[4], r[5]), t5 = _mm256_unpackhi_ps(r[4], r[5]);
    const __m256 t6 = _mm256_unpacklo_ps(r[6], r[7]), t7 = _mm256_unpackhi_ps(r[6], r[7]);
    const __m256 q0 = _mm256_shuffle_ps(t0, t2, 0x44), q1 = _mm256_shuffle_ps(t0, t2, 0xEE);
    const __m256 q2 = _mm256_shuffle_ps(t1, t3, 0x44), q3 = _mm256_shuffle_ps(t1, t3, 0xEE);
    const __m256 q4 = _mm256_shuffle_ps(t4, t6, 0x44), q5 = _mm256_shuffle_ps(t4, t6, 0xEE);
    const __m256 q6 = _mm256_shuffle_ps(t5, t7, 0x44), q7 = _mm256_shuffle_ps(t5, t7, 0xEE);
    // Fields 0-3 (vx vy w flags) are the low halves, 4-7 (dpx dpy dqs dqc) the high ones.
    return WideBody<simd::FloatW8Avx>{{_mm256_permute2f128_ps(q0, q4, 0x20)}, {_mm256_permute2f128_ps(q1, q5, 0x20)},
                                      {_mm256_permute2f128_ps(q2, q6, 0x20)}, {_mm256_permute2f128_ps(q3, q7, 0x20)},
                                      {_mm256_permute2f128_ps(q0, q4, 0x31)}, {_mm256_permute2f128_ps(q1, q5, 0x31)},
                                      {_mm256_permute2f128_ps(q2, q6, 0x31)}, {_mm256_permute2f128_ps(q3, q7, 0x31)}};
}

template <>
inline void Scatter<simd::FloatW8Avx>(BodyState* states, const int32_t* indices, const WideBody<simd::FloatW8Avx>& b) {
    const __m256i dynamicBit = _mm256_set1_epi32(static_cast<int>(e_stateDynamic));
    const int dynamic = _mm256_movemask_ps(_mm256_castsi256_ps(
        _mm256_cmpeq_epi32(_mm256_and_si256(_mm256_castps_si256(b.flags.v), dynamicBit), dynamicBit)));
    // Lanes i and i + 4 of each row pair up into one (vx vy w flags) quad per half.
    const __m256 t0 = _mm256_unpacklo_ps(b.vx.v, b.vy.v), t1 = _mm256_unpackhi_ps(b.vx.v, b.vy.v);
    const __m256 t2 = _mm256_unpacklo_ps(b.w.v, b.flags.v), t3 = _mm256_unpackhi_ps(b.w.v, b.flags.v);
    const __m256 q[4] = {_mm256_shuffle_ps(t0, t2, 0x44), _mm256_shuffle_ps(t0, t2, 0xEE),
                         _mm256_shuffle_ps(t1, t3, 0x44), _mm256_shuffle_ps(t1, t3, 0xEE)};
    for (int i = 0; i < 4; ++i) {
        if ((dynamic >> i & 1) != 0) _mm_storeu_ps(&states[indices[i]].v.x, _mm256_castps256_ps128(q[i]));
        if ((dynamic >> (i + 4) & 1) != 0) _mm_storeu_ps(&states[indices[i + 4]].v.x, _mm256_extractf128_ps(q[i], 1));
    }
}
#endif

/// The velocity of B's anchor relative to A's, lane by lane.
template <typename W>
inline void RelativeVelocity(const WideBody<W>& A, const WideBody<W>& B, const WidePoint<W>& p, W* dvx, W* dvy) {
    *dvx = B.vx - B.w * p.anchorBy - A.vx + A.w * p.anchorAy;
    *dvy = B.vy + B.w * p.anchorBx - A.vy - A.w * p.anchorAx;
}

/// Applies the impulse (Px, Py) at a point's anchors: minus to A, plus to B.
template <typename W>
inline void ApplyImpulse(const WideContact<W>& c, const WidePoint<W>& p, W Px, W Py, WideBody<W>* A, WideBody<W>* B) {
    A->vx = A->vx - c.invMassA * Px;
    A->vy = A->vy - c.invMassA * Py;
    A->w = A->w - c.invIA * (p.anchorAx * Py - p.anchorAy * Px);
    B->vx = B->vx + c.invMassB * Px;
    B->vy = B->vy + c.invMassB * Py;
    B->w = B->w + c.invIB * (p.anchorBx * Py - p.anchorBy * Px);
}

/// Lane i of a wide float: every lane type stores its lanes in order, so the bytes say which.
template <typename W>
inline void SetLane(W* w, int lane, float value) {
    std::memcpy(reinterpret_cast<unsigned char*>(w) + sizeof(float) * static_cast<std::size_t>(lane), &value,
                sizeof(float));
}

template <typename W>
inline float GetLane(const W& w, int lane) {
    float value;
    std::memcpy(&value, reinterpret_cast<const unsigned char*>(&w) + sizeof(float) * static_cast<std::size_t>(lane),
                sizeof(float));
    return value;
}

} // namespace

template <typename W>
void WideContactSolver<W>::Write(const ContactConstraint* cc, WideContact<W>* out) {
    constexpr int width = W::width;
    WideContact<W>& wc = *out;
    // One field of every lane, gathered and stored as one register.
    const auto pack = [cc](W* field, auto valueOf) {
        alignas(32) float lanes[W::width];
        for (int lane = 0; lane < width; ++lane)
            lanes[lane] = valueOf(cc[lane]);
        *field = W::Load(lanes);
    };
    for (int lane = 0; lane < width; ++lane) {
        wc.indexA[lane] = cc[lane].indexA;
        wc.indexB[lane] = cc[lane].indexB;
    }
    pack(&wc.invMassA, [](const ContactConstraint& c) { return c.invMassA; });
    pack(&wc.invIA, [](const ContactConstraint& c) { return c.invIA; });
    pack(&wc.invMassB, [](const ContactConstraint& c) { return c.invMassB; });
    pack(&wc.invIB, [](const ContactConstraint& c) { return c.invIB; });
    pack(&wc.normalX, [](const ContactConstraint& c) { return c.normal.x; });
    pack(&wc.normalY, [](const ContactConstraint& c) { return c.normal.y; });
    pack(&wc.friction, [](const ContactConstraint& c) { return c.friction; });
    pack(&wc.tangentSpeed, [](const ContactConstraint& c) { return c.tangentSpeed; });
    pack(&wc.restitution, [](const ContactConstraint& c) { return c.restitution; });
    pack(&wc.restitutionThreshold, [](const ContactConstraint& c) { return -c.restitutionThreshold; });
    pack(&wc.biasRate, [](const ContactConstraint& c) { return c.softness.biasRate; });
    pack(&wc.massScale, [](const ContactConstraint& c) { return c.softness.massScale; });
    pack(&wc.impulseScale, [](const ContactConstraint& c) { return c.softness.impulseScale; });
    for (int j = 0; j < 2; ++j) {
        WidePoint<W>& wp = wc.points[j];
        pack(&wp.anchorAx, [j](const ContactConstraint& c) { return c.points[j].anchorA.x; });
        pack(&wp.anchorAy, [j](const ContactConstraint& c) { return c.points[j].anchorA.y; });
        pack(&wp.anchorBx, [j](const ContactConstraint& c) { return c.points[j].anchorB.x; });
        pack(&wp.anchorBy, [j](const ContactConstraint& c) { return c.points[j].anchorB.y; });
        pack(&wp.baseSeparation, [j](const ContactConstraint& c) { return c.points[j].baseSeparation; });
        pack(&wp.relativeVelocity, [j](const ContactConstraint& c) { return c.points[j].relativeVelocity; });
        pack(&wp.normalImpulse, [j](const ContactConstraint& c) { return c.points[j].normalImpulse; });
        pack(&wp.tangentImpulse, [j](const ContactConstraint& c) { return c.points[j].tangentImpulse; });
        pack(&wp.totalNormalImpulse, [j](const ContactConstraint& c) { return c.points[j].totalNormalImpulse; });
        pack(&wp.totalTangentImpulse, [j](const ContactConstraint& c) { return c.points[j].totalTangentImpulse; });
        pack(&wp.normalMass, [j](const ContactConstraint& c) { return c.points[j].normalMass; });
        pack(&wp.tangentMass, [j](const ContactConstraint& c) { return c.points[j].tangentMass; });
    }
}

template <typename W>
ContactImpulses WideContactSolver<W>::ReadLane(const WideContact<W>& wc, int lane) {
    ContactImpulses impulses;
    for (int j = 0; j < 2; ++j) {
        const WidePoint<W>& wp = wc.points[j];
        impulses.normal[j] = GetLane(wp.normalImpulse, lane);
        impulses.tangent[j] = GetLane(wp.tangentImpulse, lane);
        impulses.totalNormal[j] = GetLane(wp.totalNormalImpulse, lane);
        impulses.totalTangent[j] = GetLane(wp.totalTangentImpulse, lane);
    }
    return impulses;
}

template <typename W>
void WideContactSolver<W>::WarmStart(StepContext* context, WideContact<W>* contacts, int32_t wideCount) {
    BodyState* states = context->states;
    for (int32_t wi = 0; wi < wideCount; ++wi) {
        WideContact<W>& c = contacts[wi];
        WideBody<W> A = Gather<W>(states, c.indexA);
        WideBody<W> B = Gather<W>(states, c.indexB);
        const W tx = c.normalY;
        const W ty = W::Zero() - c.normalX;
        for (int j = 0; j < 2; ++j) {
            const WidePoint<W>& p = c.points[j];
            const W Px = p.normalImpulse * c.normalX + p.tangentImpulse * tx;
            const W Py = p.normalImpulse * c.normalY + p.tangentImpulse * ty;
            ApplyImpulse(c, p, Px, Py, &A, &B);
        }
        Scatter<W>(states, c.indexA, A);
        Scatter<W>(states, c.indexB, B);
    }
}

template <typename W>
void WideContactSolver<W>::Solve(StepContext* context, WideContact<W>* contacts, int32_t wideCount, bool useBias) {
    BodyState* states = context->states;
    const W inv_h = W::Splat(context->inv_h);
    const W minBias = W::Splat(-context->maxContactPushSpeed);
    const W slop = W::Splat(contactSlop);
    const W zero = W::Zero();
    const W one = W::Splat(1.0f);
    for (int32_t wi = 0; wi < wideCount; ++wi) {
        WideContact<W>& c = contacts[wi];
        WideBody<W> A = Gather<W>(states, c.indexA);
        WideBody<W> B = Gather<W>(states, c.indexB);
        const W dpx = B.dpx - A.dpx;
        const W dpy = B.dpy - A.dpy;
        const W nx = c.normalX, ny = c.normalY;

        for (int j = 0; j < 2; ++j) {
            WidePoint<W>& p = c.points[j];
            // Current separation: the anchors turned by the rotations since the start of the step.
            const W prAx = A.dqc * p.anchorAx - A.dqs * p.anchorAy;
            const W prAy = A.dqs * p.anchorAx + A.dqc * p.anchorAy;
            const W prBx = B.dqc * p.anchorBx - B.dqs * p.anchorBy;
            const W prBy = B.dqs * p.anchorBx + B.dqc * p.anchorBy;
            const W dx = dpx + prBx - prAx;
            const W dy = dpy + prBy - prAy;
            const W s = p.baseSeparation + (dx * nx + dy * ny) + slop;
            const W apart = GreaterThan(s, zero);
            const W speculative = s * inv_h;
            W bias, massScale, impulseScale;
            if (useBias) {
                bias = Select(apart, speculative, Max(c.biasRate * s, minBias));
                massScale = Select(apart, one, c.massScale);
                impulseScale = Select(apart, zero, c.impulseScale);
            } else {
                bias = Select(apart, speculative, zero);
                massScale = one;
                impulseScale = zero;
            }
            W dvx, dvy;
            RelativeVelocity(A, B, p, &dvx, &dvy);
            const W vn = dvx * nx + dvy * ny;
            if (useBias) p.relativeVelocity = Min(p.relativeVelocity, vn);
            W impulse = zero - p.normalMass * massScale * (vn + bias) - impulseScale * p.normalImpulse;
            const W newImpulse = Max(p.normalImpulse + impulse, zero);
            impulse = newImpulse - p.normalImpulse;
            p.normalImpulse = newImpulse;
            const W Px = impulse * nx, Py = impulse * ny;
            ApplyImpulse(c, p, Px, Py, &A, &B);
        }

        const W tx = ny;
        const W ty = zero - nx;
        for (int j = 0; j < 2; ++j) {
            WidePoint<W>& p = c.points[j];
            W dvx, dvy;
            RelativeVelocity(A, B, p, &dvx, &dvy);
            const W vt = dvx * tx + dvy * ty - c.tangentSpeed;
            W impulse = zero - p.tangentMass * vt;
            const W maxFriction = c.friction * p.normalImpulse;
            const W newImpulse = Max(zero - maxFriction, Min(p.tangentImpulse + impulse, maxFriction));
            impulse = newImpulse - p.tangentImpulse;
            p.tangentImpulse = newImpulse;
            const W Px = impulse * tx, Py = impulse * ty;
            ApplyImpulse(c, p, Px, Py, &A, &B);
        }

        if (!useBias) {
            for (int j = 0; j < 2; ++j) {
                c.points[j].totalNormalImpulse = c.points[j].totalNormalImpulse + c.points[j].normalImpulse;
                c.points[j].totalTangentImpulse = c.points[j].totalTangentImpulse + c.points[j].tangentImpulse;
            }
        }
        Scatter<W>(states, c.indexA, A);
        Scatter<W>(states, c.indexB, B);
    }
}

template <typename W>
void WideContactSolver<W>::Restitution(StepContext* context, WideContact<W>* contacts, int32_t wideCount) {
    BodyState* states = context->states;
    const W zero = W::Zero();
    const W one = W::Splat(1.0f);
    for (int32_t wi = 0; wi < wideCount; ++wi) {
        WideContact<W>& c = contacts[wi];
        // Most contacts do not bounce: skip a wide contact none of whose lanes does.
        alignas(32) float restitution[W::width];
        c.restitution.Store(restitution);
        bool any = false;
        for (int lane = 0; lane < W::width; ++lane)
            any = any || restitution[lane] != 0.0f;
        if (!any) continue;
        WideBody<W> A = Gather<W>(states, c.indexA);
        WideBody<W> B = Gather<W>(states, c.indexB);
        const W nx = c.normalX, ny = c.normalY;
        const W bouncy = GreaterThan(c.restitution, zero);
        for (int j = 0; j < 2; ++j) {
            WidePoint<W>& p = c.points[j];
            // Lanes that approached fast enough, were pushed, and bounce.
            const W fast = Select(GreaterThan(c.restitutionThreshold, p.relativeVelocity), one, zero);
            const W pushed = Select(GreaterThan(p.totalNormalImpulse, zero), fast, zero);
            const W apply = GreaterThan(Select(bouncy, pushed, zero), zero);
            W dvx, dvy;
            RelativeVelocity(A, B, p, &dvx, &dvy);
            const W vn = dvx * nx + dvy * ny;
            W impulse = Select(apply, zero - p.normalMass * (vn + c.restitution * p.relativeVelocity), zero);
            const W newImpulse = Max(p.normalImpulse + impulse, zero);
            impulse = newImpulse - p.normalImpulse;
            p.normalImpulse = newImpulse;
            p.totalNormalImpulse = p.totalNormalImpulse + impulse;
            const W Px = impulse * nx, Py = impulse * ny;
            ApplyImpulse(c, p, Px, Py, &A, &B);
        }
        Scatter<W>(states, c.indexA, A);
        Scatter<W>(states, c.indexB, B);
    }
}

template struct WideContactSolver<simd::FloatW>;
#if !TUMBLE_SIMD_IS_PORTABLE
template struct WideContactSolver<simd::FloatWPortable>;
#endif

} // namespace tumble
