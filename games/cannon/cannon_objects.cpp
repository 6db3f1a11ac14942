// The Cannon Game: the Object World and its Physics World (Sections 7.3-7.5).
#include "cannon_objects.h"

#include <algorithm>

namespace tumble::games {

using kit::PW2RW;
using kit::RW2PW;

namespace {

constexpr int16_t cannonGroup = -42; // the cannon's parts never collide with each other while assembled

Body* CreatePart(World& world, Vec2 centre, const Shape& shape, float density, float restitution, void* userData) {
    BodyDef bd;
    bd.type = dynamicBody;
    bd.position = RW2PW(centre);
    bd.userData = userData;
    Body* body = world.CreateBody(&bd);
    FixtureDef fd;
    fd.shape = &shape;
    fd.density = density;
    fd.restitution = restitution;
    fd.filter.groupIndex = cannonGroup;
    body->CreateFixture(&fd);
    return body;
}

} // namespace

CannonObjectWorld::CannonObjectWorld(float width, float height) : world_(std::make_unique<World>(Vec2(0.0f, -10.0f))) {
    ground_ = CreateWorldEdges(*world_, width, height);
    EdgeShape ledge;
    ledge.Set(RW2PW(Vec2(0.0f, 62.0f)), RW2PW(Vec2(0.5f * width, 62.0f)));
    ground_->CreateFixture(&ledge, 0.0f);
}

CannonObjectWorld::~CannonObjectWorld() {
    while (!objects_.empty())
        Destroy(&objects_.front());
}

CannonObject& CannonObjectWorld::Add(CannonObject::Kind kind, int look) {
    CannonObject& object = objects_.emplace_back();
    object.kind = kind;
    object.look = look;
    return object;
}

void CannonObjectWorld::BuildTower(float x, int layers, int firstLook) {
    int look = firstLook;
    for (int i = 0; i < layers; ++i) {
        const float y = 32.0f + 64.0f * static_cast<float>(i);
        const float xs[2] = {i % 2 == 0 ? x : x + 30.0f, x + 60.0f};
        for (int k = 0; k < (i % 2 == 0 ? 2 : 1); ++k) {
            const float bx = xs[k];
            CannonObject& book = Add(CannonObject::Kind::Book, look++ % 6);
            book.body = CreateBook(*world_, Vec2(bx, y), Material{1.0f, 0.3f}, &book);
        }
    }
}

void CannonObjectWorld::BuildCannon(const CannonSetup& setup) {
    setup_ = setup;
    exploded_ = false;
    const float x = setup.x, y0 = setup.y0;
    CannonObject& mount = Add(CannonObject::Kind::Mount);
    PolygonShape triangle;
    const Vec2 v[3] = {RW2PW(Vec2(-64.0f, -64.0f)), RW2PW(Vec2(64.0f, -64.0f)), Vec2(0.0f, 0.0f)};
    triangle.Set(v, 3);
    mount.body = CreatePart(*world_, Vec2(x, y0 + 84.0f), triangle, 1.0f, 0.4f, &mount);

    CannonObject& barrel = Add(CannonObject::Kind::Barrel);
    PolygonShape barrelShape;
    if (setup.polygonBarrel) {
        // Exercise 7.1: thick at the breech, tapering to the muzzle (facing +x in the barrel's frame).
        const float f = setup.facing;
        const Vec2 p[6] = {RW2PW(Vec2(-67.0f * f, -12.0f)), RW2PW(Vec2(-58.0f * f, -22.0f)),
                           RW2PW(Vec2(67.0f * f, -15.0f)),  RW2PW(Vec2(67.0f * f, 15.0f)),
                           RW2PW(Vec2(-58.0f * f, 22.0f)),  RW2PW(Vec2(-67.0f * f, 12.0f))};
        barrelShape.Set(p, 6);
    } else {
        barrelShape.SetAsBox(RW2PW(67.0f), RW2PW(22.0f));
    }
    barrel.body = CreatePart(*world_, Vec2(x, y0 + 72.0f), barrelShape, 1.0f, 0.2f, &barrel);

    for (int i = 0; i < 2; ++i) {
        CannonObject& wheel = Add(CannonObject::Kind::Wheel);
        CircleShape circle;
        circle.m_radius = RW2PW(16.0f);
        wheel.body = CreatePart(*world_, Vec2(x + (i == 0 ? -30.0f : 30.0f), y0 + 16.0f), circle, 0.8f, 0.6f, &wheel);
        WheelJointDef wd;
        wd.Initialize(mount.body, wheel.body, wheel.body->GetPosition(), Vec2(0.0f, 0.9f));
        wd.frequencyHz = 2.0f; // the suspension spring
        wd.dampingRatio = 0.9f;
        wd.enableMotor = true; // at speed 0: resistance on the axle
        wd.motorSpeed = 0.0f;
        wd.maxMotorTorque = 1000.0f;
        wheelJoints_[i] = static_cast<WheelJoint*>(world_->CreateJoint(&wd));
    }
    RevoluteJointDef rd;
    rd.Initialize(barrel.body, mount.body, barrel.body->GetPosition()); // bodyA = barrel, bodyB = mount
    rd.enableMotor = true;
    rd.motorSpeed = 0.0f;
    rd.maxMotorTorque = 1000.0f;
    rd.enableLimit = setup.limits;
    rd.lowerAngle = setup.facing > 0.0f ? -pi / 4.0f : 0.0f; // from horizontal up to 45 degrees
    rd.upperAngle = setup.facing > 0.0f ? 0.0f : pi / 4.0f;
    barrelJoint_ = static_cast<RevoluteJoint*>(world_->CreateJoint(&rd));
}

void CannonObjectWorld::Drive(float speed, bool enabled) {
    for (WheelJoint* j : wheelJoints_) {
        if (j == nullptr) continue;
        j->EnableMotor(enabled);
        j->SetMotorSpeed(speed);
    }
}

float CannonObjectWorld::BarrelAngle() const {
    const CannonObject* barrel = Part(CannonObject::Kind::Barrel);
    const CannonObject* mount = Part(CannonObject::Kind::Mount);
    if (!barrel || !mount) return 0.0f;
    return setup_.facing * (barrel->body->GetAngle() - mount->body->GetAngle());
}

void CannonObjectWorld::TurnBarrel(float delta) {
    CannonObject* barrel = Part(CannonObject::Kind::Barrel);
    if (!barrel) return;
    if (barrelJoint_ && setup_.limits) {
        // Up to the limit and no further, so that the joint never has to pull the barrel back.
        const float angle = BarrelAngle(), up = setup_.facing * delta;
        delta = setup_.facing * (std::clamp(angle + up, 0.0f, pi / 4.0f) - angle);
    }
    barrel->body->SetTransform(barrel->body->GetPosition(), barrel->body->GetAngle() + delta);
}

Vec2 CannonObjectWorld::MuzzlePoint() const {
    const CannonObject* barrel = Part(CannonObject::Kind::Barrel);
    if (!barrel) return Vec2();
    const Vec2 along = Mul(barrel->body->GetTransform().q, Vec2(setup_.facing, 0.0f));
    return PW2RW(barrel->body->GetPosition()) + setup_.muzzle * along;
}

CannonObject* CannonObjectWorld::Fire(int tick) {
    CannonObject* barrel = Part(CannonObject::Kind::Barrel);
    if (!barrel) return nullptr;
    const Vec2 along = Mul(barrel->body->GetTransform().q, Vec2(setup_.facing, 0.0f));
    CannonObject& ball = Add(CannonObject::Kind::Ball);
    ball.born = tick;
    ball.body = CreateBall(*world_, MuzzlePoint(), ballRadius, Material{0.5f, 0.3f}, &ball);
    ball.body->ApplyLinearImpulse(shotImpulse * along, ball.body->GetWorldCenter(), true);
    barrel->body->ApplyLinearImpulse(-setup_.recoil * shotImpulse * along, barrel->body->GetWorldCenter(), true);
    return &ball;
}

void CannonObjectWorld::Explode() {
    if (exploded_) return;
    exploded_ = true;
    for (WheelJoint*& j : wheelJoints_) {
        if (j) world_->DestroyJoint(j);
        j = nullptr;
    }
    if (barrelJoint_) world_->DestroyJoint(barrelJoint_);
    barrelJoint_ = nullptr;
    // Fling the parts apart (impulses and offsets as the book's, Physics World units).
    auto fling = [](CannonObject* part, Vec2 impulse, Vec2 offset) {
        if (!part) return;
        Body* b = part->body;
        b->ApplyLinearImpulse(impulse, b->GetWorldCenter() + RW2PW(offset), true);
        for (Fixture* f = b->GetFixtureList(); f != nullptr; f = f->GetNext()) {
            Filter filter = f->GetFilterData();
            filter.groupIndex = 0; // the parts now collide with each other
            f->SetFilterData(filter);
        }
    };
    fling(Part(CannonObject::Kind::Mount), Vec2(0.0f, 50.0f), Vec2(80.0f, 80.0f));
    fling(Part(CannonObject::Kind::Barrel), Vec2(0.0f, 100.0f), Vec2(40.0f, 40.0f));
    fling(Part(CannonObject::Kind::Wheel, 0), Vec2(-50.0f, 200.0f), Vec2(4.0f, 4.0f));
    fling(Part(CannonObject::Kind::Wheel, 1), Vec2(50.0f, 220.0f), Vec2(-4.0f, 4.0f));
}

void CannonObjectWorld::Destroy(CannonObject* object) {
    for (auto it = objects_.begin(); it != objects_.end(); ++it)
        if (&*it == object) {
            world_->DestroyBody(object->body); // destroying a game object destroys its body (and its joints)
            objects_.erase(it);
            return;
        }
}

void CannonObjectWorld::Step(float dt, int velocityIterations, int positionIterations) {
    world_->Step(dt, velocityIterations, positionIterations);
}

CannonObject* CannonObjectWorld::Part(CannonObject::Kind kind, int index) {
    for (CannonObject& o : objects_)
        if (o.kind == kind && index-- == 0) return &o;
    return nullptr;
}

const CannonObject* CannonObjectWorld::Part(CannonObject::Kind kind, int index) const {
    return const_cast<CannonObjectWorld*>(this)->Part(kind, index);
}

int CannonObjectWorld::Count(CannonObject::Kind kind) const {
    return static_cast<int>(
        std::count_if(objects_.begin(), objects_.end(), [kind](const CannonObject& o) { return o.kind == kind; }));
}

} // namespace tumble::games
