// Chapter 4: particles, springs and soft bodies (games.md section 2), and the builders of each body type.
#include "tumble/classic/soft_body.h"

#include <cmath>

#include "tumble/classic/integration.h"
#include "tumble/error.h"

namespace tumble::classic {

namespace {

std::size_t Index(int i) {
    return static_cast<std::size_t>(i);
}

// Keeps a centre inside the screen inset by the radius (the clip after a spring relaxation).
void ClipToScreen(Particle& p, const ToySettings& settings) {
    p.position.x = Clamp(p.position.x, p.radius, settings.width - p.radius);
    p.position.y = Clamp(p.position.y, p.radius, settings.height - p.radius);
}

} // namespace

const char* BodyKindName(BodyKind kind) {
    switch (kind) {
        case BodyKind::Chain2:
            return "Chain2";
        case BodyKind::Chain3:
            return "Chain3";
        case BodyKind::Chain4:
            return "Chain4";
        case BodyKind::Triangle:
            return "Triangle";
        case BodyKind::Square:
            return "Square";
        case BodyKind::Wheel5:
            return "Wheel5";
        case BodyKind::Wheel6:
            return "Wheel6";
        case BodyKind::Ragdoll:
            return "Ragdoll";
    }
    return "?";
}

int Body::AddParticle(Vec2 position, float mass, float radius) {
    if (!position.IsValid() || !(mass > 0.0f) || !IsValid(mass) || !(radius >= 0.0f) || !IsValid(radius)) {
        TUMBLE_ERROR("Body::AddParticle", "bad particle: position (%g, %g), mass %g, radius %g",
                     static_cast<double>(position.x), static_cast<double>(position.y), static_cast<double>(mass),
                     static_cast<double>(radius));
        if (!position.IsValid()) position = Vec2(0.0f, 0.0f);
        if (!(mass > 0.0f) || !IsValid(mass)) mass = 1.0f;
        if (!(radius >= 0.0f) || !IsValid(radius)) radius = 0.0f;
    }
    particles_.push_back({position, position, mass, radius});
    return static_cast<int>(particles_.size()) - 1;
}

int Body::AddSpring(int a, int b, float restitution, bool drawn) {
    const int count = static_cast<int>(particles_.size());
    if (a < 0 || b < 0 || a >= count || b >= count || a == b || !IsValid(restitution)) {
        TUMBLE_ERROR("Body::AddSpring", "bad spring (%d, %d) on %d particles, restitution %g", a, b, count,
                     static_cast<double>(restitution));
        return -1;
    }
    Spring s;
    s.a = a;
    s.b = b;
    s.restLength = Distance(particles_[Index(a)].position, particles_[Index(b)].position);
    s.restitution = restitution;
    s.drawn = drawn;
    springs_.push_back(s);
    return static_cast<int>(springs_.size()) - 1;
}

void Body::SetEdgeParticle(int index) {
    if (index < 0 || index >= static_cast<int>(particles_.size())) {
        TUMBLE_ERROR("Body::SetEdgeParticle", "index %d outside %zu particles", index, particles_.size());
        return;
    }
    edgeParticle_ = index;
}

void Body::Move(const ToySettings& settings) {
    for (Particle& p : particles_) {
        const Vec2 temp = p.position;
        p.position += p.position - p.oldPosition;
        p.oldPosition = temp;
        p.position.y -= settings.gravity;
    }
}

void Body::EdgeCollide(const ToySettings& settings, int bodyIndex, std::vector<ToyEvent>& events) {
    const ToySound sound = kind_ == BodyKind::Ragdoll ? ToySound::Ow : (stiff_ ? ToySound::Thump : ToySound::Boing);
    const float e = settings.edgeRestitution;
    for (std::size_t i = 0; i < particles_.size(); ++i) {
        Particle& p = particles_[i];
        const VerletHit hits[] = {
            VerletBounce(p.position, p.oldPosition, Wall::Left, 0.0f, p.radius, e),
            VerletBounce(p.position, p.oldPosition, Wall::Right, settings.width, p.radius, e),
            VerletBounce(p.position, p.oldPosition, Wall::Floor, 0.0f, p.radius, e),
            VerletBounce(p.position, p.oldPosition, Wall::Ceiling, settings.height, p.radius, e),
        };
        for (const VerletHit& hit : hits) {
            if (hit.hit && hit.speed > settings.soundSpeed)
                events.push_back({sound, bodyIndex, static_cast<int>(i), -1, p.position, hit.speed});
        }
    }
}

float Body::Relax(const ToySettings& settings) {
    float worst = 0.0f;
    for (const Spring& s : springs_) {
        Particle& pa = particles_[Index(s.a)];
        Particle& pb = particles_[Index(s.b)];
        Vec2 delta = pb.position - pa.position;
        const float length = delta.Length();
        if (!(length > 0.0f)) continue; // coincident ends: no direction to push along
        const float error = length - s.restLength;
        worst = Max(worst, std::fabs(error));

        // Each end's share of the correction: the other's mass over the total (Exercise 4.1); 1/2 and 1/2 in
        // the book, so that restitution 0.5 corrects the whole error in one pass.
        const float shareA = 2.0f * pb.mass / (pa.mass + pb.mass);
        const float shareB = 2.0f - shareA;
        if (s.minLength > 0.0f && length < s.minLength) {
            // Exercise 4.3: a hard floor on the length, corrected fully whatever the restitution.
            delta *= 0.5f * (1.0f - s.minLength / length);
        } else {
            if (std::fabs(error) <= settings.tolerance) continue;
            if (s.mode == SpringMode::ExpandOnly && error > 0.0f) continue;
            if (s.mode == SpringMode::ContractOnly && error < 0.0f) continue;
            delta *= (1.0f - s.restLength / length) * s.restitution;
        }
        pa.position += shareA * delta;
        pb.position -= shareB * delta;
        ClipToScreen(pa, settings);
        ClipToScreen(pb, settings);
    }
    return worst;
}

void Body::ApplyImpulse(float angle, float magnitude) {
    if (!IsValid(angle) || !IsValid(magnitude)) {
        TUMBLE_ERROR("Body::ApplyImpulse", "non-finite angle %g or magnitude %g", static_cast<double>(angle),
                     static_cast<double>(magnitude));
        return;
    }
    const Vec2 velocity = magnitude * Vec2(std::cos(angle), std::sin(angle));
    for (Particle& p : particles_)
        p.oldPosition = p.position - velocity;
}

void Body::ApplyTorque(float angle, float magnitude) {
    if (!IsValid(angle) || !IsValid(magnitude)) {
        TUMBLE_ERROR("Body::ApplyTorque", "non-finite angle %g or magnitude %g", static_cast<double>(angle),
                     static_cast<double>(magnitude));
        return;
    }
    if (particles_.empty()) return;
    Particle& p = particles_[Index(edgeParticle_)];
    p.oldPosition = p.position - magnitude * Vec2(std::cos(angle), std::sin(angle));
}

void Body::Teleport(Vec2 offset) {
    if (!offset.IsValid()) {
        TUMBLE_ERROR("Body::Teleport", "non-finite offset (%g, %g)", static_cast<double>(offset.x),
                     static_cast<double>(offset.y));
        return;
    }
    for (Particle& p : particles_) {
        p.position += offset;
        p.oldPosition += offset;
    }
}

Vec2 Body::Centre() const {
    Vec2 sum(0.0f, 0.0f);
    for (const Particle& p : particles_)
        sum += p.position;
    return particles_.empty() ? sum : (1.0f / static_cast<float>(particles_.size())) * sum;
}

float Body::Bottom() const {
    float y = particles_.empty() ? 0.0f : particles_.front().position.y;
    for (const Particle& p : particles_)
        y = Min(y, p.position.y);
    return y;
}

float Body::Top() const {
    float y = particles_.empty() ? 0.0f : particles_.front().position.y;
    for (const Particle& p : particles_)
        y = Max(y, p.position.y);
    return y;
}

float Body::MaxSpeed() const {
    float speed = 0.0f;
    for (const Particle& p : particles_)
        speed = Max(speed, p.Velocity().Length());
    return speed;
}

float Body::MaxRestError(bool includeSoft) const {
    float worst = 0.0f;
    for (const Spring& s : springs_)
        if (includeSoft || !s.soft)
            worst = Max(worst, std::fabs(Distance(particles_[Index(s.a)].position, particles_[Index(s.b)].position) -
                                         s.restLength));
    return worst;
}

Vec2 Body::SpringCentre(int spring) const {
    if (spring < 0 || spring >= static_cast<int>(springs_.size())) return {};
    const Spring& s = springs_[Index(spring)];
    return 0.5f * (particles_[Index(s.a)].position + particles_[Index(s.b)].position);
}

float Body::SpringAngle(int spring) const {
    if (spring < 0 || spring >= static_cast<int>(springs_.size())) return 0.0f;
    const Spring& s = springs_[Index(spring)];
    const Vec2 d = particles_[Index(s.b)].position - particles_[Index(s.a)].position;
    return std::atan2(d.y, d.x);
}

float Body::SpringLength(int spring) const {
    if (spring < 0 || spring >= static_cast<int>(springs_.size())) return 0.0f;
    const Spring& s = springs_[Index(spring)];
    return Distance(particles_[Index(s.a)].position, particles_[Index(s.b)].position);
}

float Body::ParticleAngle(int particle) const {
    for (std::size_t i = 0; i < springs_.size(); ++i) {
        const Spring& s = springs_[i];
        if (s.drawn && s.IsStick() && (s.a == particle || s.b == particle)) return SpringAngle(static_cast<int>(i));
    }
    return 0.0f;
}

// ---- builders ----

namespace {

constexpr float chainSpacing = 100.0f; // ours
constexpr float chainTilt = 0.5f;      // ours
constexpr float shapeTilt = 0.3f;      // ours
constexpr float triangleSide = 150.0f; // ours
constexpr float squareSide = 150.0f;   // ours
constexpr float wheelRadius = 120.0f;  // ours

Vec2 Polar(float radius, float angle) {
    return {radius * std::cos(angle), radius * std::sin(angle)};
}

// n particles on a circle of radius r around centre, the first at the top turned by tilt.
void AddRing(Body& body, Vec2 centre, int n, float r, float tilt, const ToySettings& settings) {
    for (int i = 0; i < n; ++i) {
        const float angle = 0.5f * pi + tilt + 2.0f * pi * static_cast<float>(i) / static_cast<float>(n);
        body.AddParticle(centre + Polar(r, angle), settings.mass, settings.radius);
    }
}

void BuildRagdoll(Body& body, Vec2 centre, float bone, float soft, const ToySettings& settings) {
    // The book's dimensions (games.md section 2); the layout from them is ours (docs/classic.md).
    constexpr float torso = 170.0f;
    constexpr float collarWidth = 90.0f;
    constexpr float collarDrop = 40.0f;
    constexpr float pelvisWidth = 42.0f;
    constexpr float pelvisDrop = 40.0f;
    constexpr float limb = 100.0f;
    constexpr float neck = 78.0f;
    constexpr float elbowOut = 15.0f;
    constexpr float feetSpread = 5.0f;

    Vec2 p[ragdollPointCount];
    const Vec2 sternum = centre + Vec2(0.0f, 0.5f * torso);
    const Vec2 pelvis = sternum - Vec2(0.0f, torso); // the base of the spine; not a particle
    p[ragdollSternum] = sternum;
    p[ragdollHead] = sternum + Vec2(0.0f, neck);
    for (int side = 0; side < 2; ++side) {
        const float s = side == 0 ? -1.0f : 1.0f; // left is -x
        const int k = side;                       // left and right indices are adjacent, left first
        p[ragdollLeftShoulder + k] = sternum + Vec2(s * collarWidth, -collarDrop);
        p[ragdollLeftElbow + k] = p[ragdollLeftShoulder + k] + Vec2(s * elbowOut, -limb);
        p[ragdollLeftHand + k] = p[ragdollLeftElbow + k] + Vec2(0.0f, -limb);
        p[ragdollLeftHip + k] = pelvis + Vec2(s * pelvisWidth, -pelvisDrop);
        p[ragdollLeftKnee + k] = p[ragdollLeftHip + k] + Vec2(s * feetSpread, -limb);
        p[ragdollLeftFoot + k] = p[ragdollLeftKnee + k] + Vec2(s * feetSpread, -limb);
    }
    for (const Vec2& point : p)
        body.AddParticle(point, settings.mass, settings.radius);

    auto stick = [&](int a, int b, bool drawn = true) { body.AddSpring(a, b, bone, drawn); };
    auto spring = [&](int a, int b) {
        const int i = body.AddSpring(a, b, soft, false);
        if (i >= 0) body.Springs()[static_cast<std::size_t>(i)].soft = true;
    };
    // 11 bones.
    stick(ragdollHead, ragdollSternum); // neck
    for (int k = 0; k < 2; ++k) {
        stick(ragdollSternum, ragdollLeftShoulder + k);       // collar bone
        stick(ragdollLeftShoulder + k, ragdollLeftElbow + k); // humerus
        stick(ragdollLeftElbow + k, ragdollLeftHand + k);     // ulna
        stick(ragdollLeftHip + k, ragdollLeftKnee + k);       // thigh
        stick(ragdollLeftKnee + k, ragdollLeftFoot + k);      // shin
    }
    // 6 torso bracers: they make sternum, shoulders and hips one rigid frame.
    stick(ragdollLeftHip, ragdollRightHip, false);    // hip (not drawn)
    stick(ragdollLeftShoulder, ragdollRightShoulder); // shoulder
    for (int k = 0; k < 2; ++k) {
        stick(ragdollLeftShoulder + k, ragdollLeftHip + k); // left / right shoulder
        stick(ragdollSternum, ragdollLeftHip + k);          // left / right neck
    }
    // 12 soft springs that keep him humanoid; invisible.
    for (int k = 0; k < 2; ++k)
        spring(ragdollHead, ragdollLeftShoulder + k); // left / right head
    spring(ragdollLeftFoot, ragdollRightFoot);        // feet
    for (int k = 0; k < 2; ++k)
        spring(ragdollLeftFoot + k, ragdollLeftHip + k); // left / right foot
    for (int k = 0; k < 2; ++k)
        spring(ragdollLeftKnee + k, ragdollRightHip - k); // left / right knee
    spring(ragdollLeftHand, ragdollRightHand);            // hands
    for (int k = 0; k < 2; ++k)
        spring(ragdollLeftElbow + k, ragdollLeftHip + k); // left / right elbow
    for (int k = 0; k < 2; ++k)
        spring(ragdollLeftHand + k, ragdollLeftShoulder + k); // left / right hand
    body.SetEdgeParticle(ragdollHead);
}

} // namespace

Body MakeBody(BodyKind kind, bool stiff, Vec2 centre, const ToySettings& settings) {
    Body body(kind, stiff);
    if (!centre.IsValid()) {
        TUMBLE_ERROR("classic::MakeBody", "non-finite centre; using the screen centre");
        centre = Vec2(0.5f * settings.width, 0.5f * settings.height);
    }
    const float e = stiff ? settings.stiffRestitution : settings.springyRestitution;
    switch (kind) {
        case BodyKind::Chain2:
        case BodyKind::Chain3:
        case BodyKind::Chain4: {
            const int n = 2 + static_cast<int>(kind) - static_cast<int>(BodyKind::Chain2);
            const Vec2 step = Polar(chainSpacing, chainTilt);
            const Vec2 first = centre - (0.5f * static_cast<float>(n - 1)) * step;
            for (int i = 0; i < n; ++i)
                body.AddParticle(first + static_cast<float>(i) * step, settings.mass, settings.radius);
            for (int i = 0; i + 1 < n; ++i)
                body.AddSpring(i, i + 1, e);
            body.SetEdgeParticle(n - 1);
            break;
        }
        case BodyKind::Triangle: {
            AddRing(body, centre, 3, triangleSide / std::sqrt(3.0f), shapeTilt, settings);
            for (int i = 0; i < 3; ++i)
                body.AddSpring(i, (i + 1) % 3, e);
            break;
        }
        case BodyKind::Square: {
            AddRing(body, centre, 4, squareSide / std::sqrt(2.0f), shapeTilt + 0.25f * pi, settings);
            for (int i = 0; i < 4; ++i)
                body.AddSpring(i, (i + 1) % 4, e);
            body.AddSpring(0, 2, e);
            body.AddSpring(1, 3, e);
            break;
        }
        case BodyKind::Wheel5:
        case BodyKind::Wheel6: {
            const int n = kind == BodyKind::Wheel5 ? 5 : 6;
            body.AddParticle(centre, settings.mass, settings.radius); // the hub, index 0
            AddRing(body, centre, n, wheelRadius, shapeTilt, settings);
            for (int i = 0; i < n; ++i)
                body.AddSpring(1 + i, 1 + (i + 1) % n, e); // rim
            for (int i = 0; i < n; ++i)
                body.AddSpring(0, 1 + i, e); // spokes
            body.SetEdgeParticle(1);
            break;
        }
        case BodyKind::Ragdoll:
            BuildRagdoll(body, centre, e, settings.softRestitution, settings);
            break;
    }
    return body;
}

} // namespace tumble::classic
