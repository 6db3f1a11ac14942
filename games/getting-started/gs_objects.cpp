// Getting Started: the Object World and its Physics World (Sections 5.3-5.4).
#include "gs_objects.h"

#include <algorithm>
#include <unordered_set>
#include <vector>

namespace tumble::games {

ToyObjectWorld::ToyObjectWorld(float width, float height, float gravity)
    : width_(width), height_(height), world_(std::make_unique<World>(Vec2(0.0f, -gravity))),
      edges_(CreateWorldEdges(*world_, width_, height_)) {}

ToyObjectWorld::~ToyObjectWorld() {
    Clear();
}

ToyObject* ToyObjectWorld::Create(ToyObject::Kind kind, Vec2 centre, const Material& material, int look, float scale) {
    if (Count() >= capacity) return nullptr;
    ToyObject& object = objects_.emplace_back();
    object.kind = kind;
    object.look = look;
    object.scale = scale;
    object.body = kind == ToyObject::Kind::Book ? CreateBook(*world_, centre, material, &object, scale)
                                                : CreateBall(*world_, centre, ballRadius * scale, material, &object);
    return &object;
}

void ToyObjectWorld::Clear() {
    // Destroying a game object destroys its physics body.
    for (ToyObject& object : objects_)
        world_->DestroyBody(object.body);
    objects_.clear();
}

void ToyObjectWorld::SetMaterial(ToyObject::Kind kind, const Material& material) {
    for (ToyObject& object : objects_) {
        if (object.kind != kind) continue;
        for (Fixture* f = object.body->GetFixtureList(); f != nullptr; f = f->GetNext()) {
            f->SetDensity(material.density);
            f->SetRestitution(material.restitution);
        }
        object.body->ResetMassData();
        object.body->SetAwake(true);
    }
}

void ToyObjectWorld::Step(float dt, int velocityIterations, int positionIterations) {
    world_->Step(dt, velocityIterations, positionIterations);
}

int ToyObjectWorld::Count(ToyObject::Kind kind) const {
    return static_cast<int>(
        std::count_if(objects_.begin(), objects_.end(), [kind](const ToyObject& o) { return o.kind == kind; }));
}

bool ToyObjectWorld::Settled() const {
    return std::none_of(objects_.begin(), objects_.end(), [](const ToyObject& o) { return o.body->IsAwake(); });
}

float ToyObjectWorld::MaxPenetration() const {
    float deepest = 0.0f;
    for (const Contact* c = world_->GetContactList(); c != nullptr; c = c->GetNext()) {
        if (!c->IsTouching()) continue;
        const Fixture* a = c->GetFixtureA();
        const Fixture* b = c->GetFixtureB();
        WorldManifold wm;
        wm.Initialize(c->GetManifold(), a->GetBody()->GetTransform(), a->GetShape()->m_radius,
                      b->GetBody()->GetTransform(), b->GetShape()->m_radius);
        for (int32_t i = 0; i < c->GetManifold()->pointCount; ++i)
            deepest = std::max(deepest, -wm.separations[i]);
    }
    return deepest;
}

namespace {

// Whether a box overlaps any dynamic object's own box (the broad phase reports fattened boxes, which are larger).
class ObjectOverlap : public QueryCallback {
  public:
    explicit ObjectOverlap(const AABB& box) : box_(box) {}
    bool ReportFixture(Fixture* fixture) override {
        const Body* body = fixture->GetBody();
        if (body->GetType() != dynamicBody) return true;
        AABB own;
        fixture->GetShape()->ComputeAABB(&own, body->GetTransform(), 0);
        if (!TestOverlap(own, box_)) return true;
        found = true;
        return false;
    }
    bool found = false;

  private:
    AABB box_;
};

} // namespace

bool ToyObjectWorld::IsClear(Vec2 centre, Vec2 halfExtents) const {
    AABB box;
    box.lowerBound = kit::RW2PW(centre - halfExtents);
    box.upperBound = kit::RW2PW(centre + halfExtents);
    ObjectOverlap query(box);
    world_->QueryAABB(&query, box);
    return !query.found;
}

float ToyObjectWorld::PileTop() const {
    // The pile is what rests on the ground: the objects reached from the edges through touching contacts.
    // Objects still falling, alone or bumping into each other, are not part of it.
    float top = 0.0f;
    std::vector<const Body*> stack = {edges_};
    std::unordered_set<const Body*> reached = {edges_};
    while (!stack.empty()) {
        const Body* body = stack.back();
        stack.pop_back();
        for (const ContactEdge* e = body->GetContactList(); e != nullptr; e = e->next) {
            const Body* other = e->other;
            if (!e->contact->IsTouching() || other->GetType() != dynamicBody || !reached.insert(other).second) continue;
            stack.push_back(other);
            const auto* o = static_cast<const ToyObject*>(other->GetUserData());
            const float extent = o->kind == ToyObject::Kind::Book ? 42.0f * o->scale : ballRadius * o->scale;
            top = std::max(top, kit::PW2RW(other->GetPosition().y) + extent);
        }
    }
    return top;
}

int ToyObjectWorld::Escaped() const {
    const float w = kit::RW2PW(width_);
    return static_cast<int>(std::count_if(objects_.begin(), objects_.end(), [w](const ToyObject& o) {
        const Vec2 p = o.body->GetPosition();
        return p.x < 0.0f || p.x > w || p.y < 0.0f;
    }));
}

} // namespace tumble::games
