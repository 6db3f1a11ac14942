// Continuous collision (spec/solver.md step 5; the book's Section 8.1 for time of impact): after the soft step,
// a body that moved more than half its smallest size is swept from its pose at the start of the step to its new
// pose, and moved back to the first time of impact against static bodies (a bullet: against kinematic and
// non-bullet dynamic bodies too, at their final poses). Its velocity is kept, so the next step's contact stops
// it; the rest of its motion in this step is given up. There is no second solve: that is what makes this cheap
// enough to leave on, where Box2D 2.4's sub-stepping re-solved a small island per event.
#include "body_category.h"
#include "tumble/chain_shape.h"
#include "tumble/contact.h"
#include "tumble/edge_shape.h"
#include "tumble/fixture.h"
#include "tumble/time_of_impact.h"
#include "tumble/world.h"
#include "world_solver.h"

namespace tumble {

namespace {

/// The segment of an edge or a chain's child, in world coordinates, and whether it collides on one side only;
/// false for any other shape.
bool SegmentOf(const Shape* shape, int32_t child, const Transform& xf, Vec2* p1, Vec2* p2, bool* oneSided) {
    if (shape->GetType() == Shape::e_edge) {
        const EdgeShape* edge = static_cast<const EdgeShape*>(shape);
        *p1 = Mul(xf, edge->m_vertex1), *p2 = Mul(xf, edge->m_vertex2);
        *oneSided = edge->m_oneSided;
        return true;
    }
    if (shape->GetType() == Shape::e_chain) {
        const ChainShape* chain = static_cast<const ChainShape*>(shape);
        *p1 = Mul(xf, chain->m_vertices[child]), *p2 = Mul(xf, chain->m_vertices[child + 1]);
        *oneSided = chain->m_oneSided;
        return true;
    }
    return false;
}

struct SweepQuery {
    World* world;
    CollisionStatistics* statistics; ///< the world's counters
    Body* body;
    Fixture* fixture;
    int32_t childIndex;
    Sweep sweep;
    bool bullet;
    float fraction; // the earliest time of impact so far, a fraction of the step
    float core;     // a quarter of the body's smallest size (m)
    const BroadPhase* broadPhase;
    ContactFilter* filter;

    bool QueryCallback(int32_t proxyId) {
        const FixtureProxy* proxy = static_cast<const FixtureProxy*>(broadPhase->GetUserData(proxyId));
        Fixture* other = proxy->fixture;
        Body* otherBody = other->GetBody();
        if (otherBody == body || other->IsSensor()) return true;
        const BodyType type = otherBody->GetType();
        if (!bullet && type != staticBody) return true;
        if (bullet && type == dynamicBody && otherBody->IsBullet()) return true;
        if (!otherBody->IsEnabled()) return true;
        if (!WorldSolver::ShouldCollide(body, otherBody) || !filter->ShouldCollide(fixture, other)) return true;

        // A segment is passed over when the body's centre comes no nearer to its line than a quarter of the body's
        // smallest size and ends farther than that from it, on the side it started: then the body cannot have
        // crossed it, the contact stops it, and a fast body sliding along a wall is not held back at every step.
        // A one-sided segment (which collides on its front only) is passed over too when the centre starts behind
        // it. (Box2D v3's rule for its chain segments; here also from behind a two-sided one.)
        Vec2 p1, p2;
        bool oneSided = false;
        if (SegmentOf(other->GetShape(), proxy->childIndex, otherBody->GetTransform(), &p1, &p2, &oneSided)) {
            Vec2 e = p2 - p1;
            if (e.Normalize() > linearSlop) {
                float separation1 = Cross(sweep.c0 - p1, e);
                float separation2 = Cross(sweep.c - p1, e);
                if (separation1 < 0.0f) {
                    if (oneSided) return true;
                    separation1 = -separation1, separation2 = -separation2;
                }
                if (separation1 - separation2 < core && separation2 > core) return true;
            }
        }

        TOIInput input;
        input.proxyA.Set(fixture->GetShape(), childIndex);
        input.proxyB.Set(other->GetShape(), proxy->childIndex);
        input.sweepA = sweep;
        // Other bodies stand still at their final pose.
        Sweep still;
        still.localCenter = otherBody->GetLocalCenter();
        still.c0 = still.c = otherBody->GetWorldCenter();
        still.a0 = still.a = otherBody->GetAngle();
        input.sweepB = still;
        input.tMax = fraction;
        TOIOutput output;
        TimeOfImpact(&output, &input, statistics);
        // t = 0 means the shapes already overlap at the start: the contact solver owns that pair.
        if (output.state == TOIOutput::e_touching && 0.0f < output.t && output.t < fraction) fraction = output.t;
        return true;
    }
};

} // namespace

bool WorldSolver::ShouldCollide(const Body* a, const Body* b) {
    return a->ShouldCollide(b);
}

void WorldSolver::SweepBody(World* world, int32_t solverIndex, bool bullet) {
    WorldScratch& s = *world->m_scratch;
    const BodySim& sim = s.sims[static_cast<std::size_t>(solverIndex)];
    Body* b = sim.body;
    const Transform xf0 = sim.xf0;
    const Transform xf1 = b->m_xf;

    SweepQuery query;
    query.world = world;
    query.body = b;
    query.sweep = b->m_sweep;
    query.sweep.alpha0 = 0.0f;
    query.bullet = bullet;
    query.fraction = 1.0f;
    query.core = 0.25f * sim.minExtent;
    query.broadPhase = &world->m_contactManager.m_broadPhase;
    query.statistics = &world->m_contactManager.m_statistics;
    query.filter = world->m_contactManager.m_contactFilter;
    for (Fixture* f = b->m_fixtureList; f != nullptr; f = f->m_next) {
        if (f->IsSensor()) continue;
        const int32_t childCount = f->m_shape->GetChildCount();
        for (int32_t child = 0; child < childCount; ++child) {
            AABB box0, box1;
            f->m_shape->ComputeAABB(&box0, xf0, child);
            f->m_shape->ComputeAABB(&box1, xf1, child);
            AABB box;
            box.Combine(box0, box1);
            query.fixture = f;
            query.childIndex = child;
            // A non-bullet meets static bodies only: their tree alone.
            if (bullet)
                query.broadPhase->Query(&query, box);
            else
                query.broadPhase->QueryTree(ProxyTree::fixed, &query, box);
        }
    }
    if (query.fraction >= 1.0f) return;

    // Back to the time of impact, along the sweep.
    Sweep& sweep = b->m_sweep;
    const float t = query.fraction;
    sweep.c = (1.0f - t) * sweep.c0 + t * sweep.c;
    sweep.a = (1.0f - t) * sweep.a0 + t * sweep.a;
    b->SynchronizeTransform();
}

void WorldSolver::SolveContinuous(World* world, StepContext* context) {
    (void)context;
    WorldScratch& s = *world->m_scratch;
    // Non-bullets first: bullets then meet them at their final poses.
    for (const int32_t index : s.fastBodies)
        SweepBody(world, index, false);
    for (const int32_t index : s.bulletBodies)
        SweepBody(world, index, true);
}

} // namespace tumble
