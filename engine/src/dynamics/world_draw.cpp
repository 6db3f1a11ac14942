// World::DebugDraw: the shapes, joints, AABBs, broad-phase pairs, centres of mass and contact points, through the
// application's Draw (the engine itself never draws).
#include "tumble/chain_shape.h"
#include "tumble/circle_shape.h"
#include "tumble/contact.h"
#include "tumble/draw.h"
#include "tumble/edge_shape.h"
#include "tumble/fixture.h"
#include "tumble/polygon_shape.h"
#include "tumble/world.h"

namespace tumble {

namespace {

void DrawShape(Draw* draw, const Fixture* fixture, const Transform& xf, const Color& color) {
    const Shape* shape = fixture->GetShape();
    switch (shape->GetType()) {
        case Shape::e_circle: {
            const auto* circle = static_cast<const CircleShape*>(shape);
            draw->DrawSolidCircle(Mul(xf, circle->m_p), circle->m_radius, Mul(xf.q, Vec2(1.0f, 0.0f)), color);
            break;
        }
        case Shape::e_edge: {
            const auto* edge = static_cast<const EdgeShape*>(shape);
            draw->DrawSegment(Mul(xf, edge->m_vertex1), Mul(xf, edge->m_vertex2), color);
            break;
        }
        case Shape::e_chain: {
            const auto* chain = static_cast<const ChainShape*>(shape);
            for (int32_t i = 0; i + 1 < chain->m_count; ++i)
                draw->DrawSegment(Mul(xf, chain->m_vertices[i]), Mul(xf, chain->m_vertices[i + 1]), color);
            break;
        }
        case Shape::e_polygon: {
            const auto* polygon = static_cast<const PolygonShape*>(shape);
            Vec2 vertices[maxPolygonVertices];
            for (int32_t i = 0; i < polygon->m_count; ++i)
                vertices[i] = Mul(xf, polygon->m_vertices[i]);
            draw->DrawSolidPolygon(vertices, polygon->m_count, color);
            break;
        }
        default:
            break;
    }
}

} // namespace

void World::DebugDraw() {
    if (m_debugDraw == nullptr) return;
    Draw* draw = m_debugDraw;
    const uint32_t flags = draw->GetFlags();

    if ((flags & Draw::e_shapeBit) != 0) {
        for (const Body* b = m_bodyList; b != nullptr; b = b->GetNext()) {
            const Transform& xf = b->GetTransform();
            for (const Fixture* f = b->GetFixtureList(); f != nullptr; f = f->GetNext()) {
                Color color(0.9f, 0.7f, 0.7f);
                if (!b->IsEnabled())
                    color = Color(0.5f, 0.5f, 0.3f);
                else if (b->GetType() == staticBody)
                    color = Color(0.5f, 0.9f, 0.5f);
                else if (b->GetType() == kinematicBody)
                    color = Color(0.5f, 0.5f, 0.9f);
                else if (!b->IsAwake())
                    color = Color(0.6f, 0.6f, 0.6f);
                DrawShape(draw, f, xf, color);
            }
        }
    }

    if ((flags & Draw::e_jointBit) != 0) {
        for (const Joint* j = m_jointList; j != nullptr; j = j->GetNext())
            j->Draw(draw);
    }

    if ((flags & Draw::e_pairBit) != 0) {
        const Color color(0.3f, 0.9f, 0.9f);
        for (const Contact* c = GetContactList(); c != nullptr; c = c->GetNext()) {
            const Vec2 cA = c->GetFixtureA()->GetAABB(c->GetChildIndexA()).GetCenter();
            const Vec2 cB = c->GetFixtureB()->GetAABB(c->GetChildIndexB()).GetCenter();
            draw->DrawSegment(cA, cB, color);
        }
    }

    if ((flags & Draw::e_aabbBit) != 0) {
        const Color color(0.9f, 0.3f, 0.9f);
        const BroadPhase& bp = m_contactManager.m_broadPhase;
        for (const Body* b = m_bodyList; b != nullptr; b = b->GetNext()) {
            if (!b->IsEnabled()) continue;
            for (const Fixture* f = b->GetFixtureList(); f != nullptr; f = f->GetNext()) {
                for (int32_t i = 0; i < f->GetProxyCount(); ++i) {
                    const AABB aabb = bp.GetFatAABB(f->m_proxies[i].proxyId);
                    const Vec2 vs[4] = {aabb.lowerBound, Vec2(aabb.upperBound.x, aabb.lowerBound.y), aabb.upperBound,
                                        Vec2(aabb.lowerBound.x, aabb.upperBound.y)};
                    draw->DrawPolygon(vs, 4, color);
                }
            }
        }
    }

    if ((flags & Draw::e_centerOfMassBit) != 0) {
        for (const Body* b = m_bodyList; b != nullptr; b = b->GetNext()) {
            Transform xf = b->GetTransform();
            xf.p = b->GetWorldCenter();
            draw->DrawTransform(xf);
        }
    }

    if ((flags & (Draw::e_contactPointBit | Draw::e_contactNormalBit)) != 0) {
        for (const Contact* c = GetContactList(); c != nullptr; c = c->GetNext()) {
            if (!c->IsTouching()) continue;
            WorldManifold wm;
            c->GetWorldManifold(&wm);
            for (int32_t i = 0; i < c->GetManifold()->pointCount; ++i) {
                if ((flags & Draw::e_contactPointBit) != 0)
                    draw->DrawPoint(wm.points[i], 5.0f, Color(0.3f, 0.95f, 0.3f));
                if ((flags & Draw::e_contactNormalBit) != 0)
                    draw->DrawSegment(wm.points[i], wm.points[i] + 0.3f * wm.normal, Color(0.9f, 0.9f, 0.9f));
            }
        }
    }
}

} // namespace tumble
