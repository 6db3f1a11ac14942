// World state for bug reports and determinism checks: Dump writes text (the engine does no I/O) and Hash folds
// the simulation state, bit for bit, into 64 bits.
#include <cstdarg>
#include <cstdio>
#include <cstring>

#include "tumble/chain_shape.h"
#include "tumble/circle_shape.h"
#include "tumble/contact.h"
#include "tumble/edge_shape.h"
#include "tumble/fixture.h"
#include "tumble/polygon_shape.h"
#include "tumble/world.h"

namespace tumble {

namespace {

#if defined(__GNUC__)
__attribute__((format(printf, 2, 3)))
#endif
void Append(std::string* out, const char* format, ...) {
    char line[512];
    va_list args;
    va_start(args, format);
    std::vsnprintf(line, sizeof line, format, args);
    va_end(args);
    out->append(line);
}

// %.9g prints every float exactly enough to read it back bit for bit.
void DumpShape(std::string* out, const Shape* shape) {
    switch (shape->GetType()) {
        case Shape::e_circle: {
            const auto* circle = static_cast<const CircleShape*>(shape);
            Append(out, "    CircleShape shape; shape.m_radius = %.9g; shape.m_p.Set(%.9g, %.9g);\n",
                   double(circle->m_radius), double(circle->m_p.x), double(circle->m_p.y));
            break;
        }
        case Shape::e_edge: {
            const auto* edge = static_cast<const EdgeShape*>(shape);
            Append(out, "    EdgeShape shape; shape.m_radius = %.9g;\n", double(edge->m_radius));
            Append(out, "    shape.m_vertex0.Set(%.9g, %.9g); shape.m_vertex1.Set(%.9g, %.9g);\n",
                   double(edge->m_vertex0.x), double(edge->m_vertex0.y), double(edge->m_vertex1.x),
                   double(edge->m_vertex1.y));
            Append(out, "    shape.m_vertex2.Set(%.9g, %.9g); shape.m_vertex3.Set(%.9g, %.9g);\n",
                   double(edge->m_vertex2.x), double(edge->m_vertex2.y), double(edge->m_vertex3.x),
                   double(edge->m_vertex3.y));
            Append(out, "    shape.m_hasVertex0 = %s; shape.m_hasVertex3 = %s; shape.m_oneSided = %s;\n",
                   edge->m_hasVertex0 ? "true" : "false", edge->m_hasVertex3 ? "true" : "false",
                   edge->m_oneSided ? "true" : "false");
            break;
        }
        case Shape::e_polygon: {
            const auto* polygon = static_cast<const PolygonShape*>(shape);
            Append(out, "    Vec2 vs[%d];\n", int(polygon->m_count));
            for (int32_t i = 0; i < polygon->m_count; ++i)
                Append(out, "    vs[%d].Set(%.9g, %.9g);\n", int(i), double(polygon->m_vertices[i].x),
                       double(polygon->m_vertices[i].y));
            Append(out, "    PolygonShape shape; shape.Set(vs, %d);\n", int(polygon->m_count));
            break;
        }
        case Shape::e_chain: {
            const auto* chain = static_cast<const ChainShape*>(shape);
            Append(out, "    Vec2 vs[%d];\n", int(chain->m_count));
            for (int32_t i = 0; i < chain->m_count; ++i)
                Append(out, "    vs[%d].Set(%.9g, %.9g);\n", int(i), double(chain->m_vertices[i].x),
                       double(chain->m_vertices[i].y));
            // A loop stores its first vertex again at the end, with ghosts that wrap around: reload it with
            // CreateLoop over the distinct vertices so the wrap-around ghosts come back too.
            const bool loop = chain->m_count >= 4 && chain->m_vertices[0] == chain->m_vertices[chain->m_count - 1] &&
                              chain->m_hasPrevVertex && chain->m_prevVertex == chain->m_vertices[chain->m_count - 2];
            if (loop) {
                Append(out, "    ChainShape shape; shape.CreateLoop(vs, %d);\n", int(chain->m_count - 1));
                if (chain->m_oneSided) Append(out, "    shape.m_oneSided = true;\n");
                break;
            }
            Append(out, "    ChainShape shape; shape.CreateChain(vs, %d);\n", int(chain->m_count));
            if (chain->m_hasPrevVertex)
                Append(out, "    shape.SetPrevVertex(Vec2(%.9g, %.9g));\n", double(chain->m_prevVertex.x),
                       double(chain->m_prevVertex.y));
            if (chain->m_hasNextVertex)
                Append(out, "    shape.SetNextVertex(Vec2(%.9g, %.9g));\n", double(chain->m_nextVertex.x),
                       double(chain->m_nextVertex.y));
            if (chain->m_oneSided) Append(out, "    shape.m_oneSided = true;\n");
            break;
        }
        default:
            break;
    }
}

/// FNV-1a, 64 bits, over raw bytes.
struct Hasher {
    uint64_t h = 14695981039346656037ull;
    void Bytes(const void* data, std::size_t size) {
        const unsigned char* p = static_cast<const unsigned char*>(data);
        for (std::size_t i = 0; i < size; ++i) {
            h ^= p[i];
            h *= 1099511628211ull;
        }
    }
    void Float(float x) {
        uint32_t bits;
        std::memcpy(&bits, &x, sizeof bits);
        Bytes(&bits, sizeof bits);
    }
    void Vec(const Vec2& v) {
        Float(v.x);
        Float(v.y);
    }
    void Int(int32_t i) { Bytes(&i, sizeof i); }
};

} // namespace

void World::Dump(std::string* out) const {
    if (out == nullptr) return;
    Append(out, "// tumble world dump: %d bodies, %d joints, %d contacts\n", int(m_bodyCount), int(m_jointCount),
           int(m_contactManager.m_contactCount));
    Append(out, "Vec2 g(%.9g, %.9g);\nworld->SetGravity(g);\n", double(m_gravity.x), double(m_gravity.y));
    Append(out, "Body** bodies = new Body*[%d];\n", int(m_bodyCount));
    int32_t i = 0;
    for (const Body* b = m_bodyList; b != nullptr; b = b->m_next, ++i) {
        Append(out, "{\n  BodyDef bd;\n  bd.type = BodyType(%d);\n", int(b->m_type));
        Append(out, "  bd.position.Set(%.9g, %.9g);\n  bd.angle = %.9g;\n", double(b->m_xf.p.x), double(b->m_xf.p.y),
               double(b->m_sweep.a));
        Append(out, "  bd.linearVelocity.Set(%.9g, %.9g);\n  bd.angularVelocity = %.9g;\n",
               double(b->m_linearVelocity.x), double(b->m_linearVelocity.y), double(b->m_angularVelocity));
        Append(out, "  bd.linearDamping = %.9g;\n  bd.angularDamping = %.9g;\n", double(b->m_linearDamping),
               double(b->m_angularDamping));
        Append(out, "  bd.allowSleep = %s;\n  bd.awake = %s;\n  bd.fixedRotation = %s;\n  bd.bullet = %s;\n",
               b->IsSleepingAllowed() ? "true" : "false", b->IsAwake() ? "true" : "false",
               b->IsFixedRotation() ? "true" : "false", b->IsBullet() ? "true" : "false");
        Append(out, "  bd.enabled = %s;\n  bd.gravityScale = %.9g;\n", b->IsEnabled() ? "true" : "false",
               double(b->m_gravityScale));
        Append(out, "  bodies[%d] = world->CreateBody(&bd);\n", int(i));
        for (const Fixture* f = b->m_fixtureList; f != nullptr; f = f->m_next) {
            Append(out, "  {\n    FixtureDef fd;\n    fd.friction = %.9g;\n    fd.restitution = %.9g;\n",
                   double(f->m_friction), double(f->m_restitution));
            Append(out, "    fd.density = %.9g;\n    fd.isSensor = %s;\n", double(f->m_density),
                   f->m_isSensor ? "true" : "false");
            Append(out, "    fd.filter.categoryBits = uint16_t(%u);\n    fd.filter.maskBits = uint16_t(%u);\n",
                   unsigned(f->m_filter.categoryBits), unsigned(f->m_filter.maskBits));
            Append(out, "    fd.filter.groupIndex = int16_t(%d);\n", int(f->m_filter.groupIndex));
            DumpShape(out, f->m_shape);
            Append(out, "    fd.shape = &shape;\n    bodies[%d]->CreateFixture(&fd);\n  }\n", int(i));
        }
        Append(out, "}\n");
    }
    int32_t j = 0;
    for (const Joint* joint = m_jointList; joint != nullptr; joint = joint->m_next, ++j) {
        Append(out, "// joint %d: type %d, collideConnected %s\n", int(j), int(joint->m_type),
               joint->m_collideConnected ? "true" : "false");
    }
    Append(out, "delete[] bodies;\n");
}

void World::Dump(void (*printLine)(const char* line, void* context), void* context) const {
    if (printLine == nullptr) return;
    std::string text;
    Dump(&text);
    std::size_t start = 0;
    while (start < text.size()) {
        std::size_t end = text.find('\n', start);
        if (end == std::string::npos) end = text.size();
        const std::string line = text.substr(start, end - start);
        printLine(line.c_str(), context);
        start = end + 1;
    }
}

uint64_t World::Hash() const {
    Hasher hasher;
    hasher.Int(m_bodyCount);
    for (const Body* b = m_bodyList; b != nullptr; b = b->m_next) {
        hasher.Vec(b->m_xf.p);
        hasher.Float(b->m_xf.q.s);
        hasher.Float(b->m_xf.q.c);
        hasher.Vec(b->m_sweep.c);
        hasher.Float(b->m_sweep.a);
        hasher.Vec(b->m_linearVelocity);
        hasher.Float(b->m_angularVelocity);
        hasher.Int(static_cast<int32_t>(b->m_flags));
    }
    hasher.Int(m_contactManager.m_contactCount);
    for (const Contact* c = m_contactManager.m_contactList; c != nullptr; c = c->GetNext()) {
        const Manifold* m = c->GetManifold();
        hasher.Int(m->pointCount);
        for (int32_t i = 0; i < m->pointCount; ++i) {
            hasher.Float(m->points[i].normalImpulse);
            hasher.Float(m->points[i].tangentImpulse);
        }
    }
    return hasher.h;
}

} // namespace tumble
