// The Ball and Spring Toy's body manager (Chapter 4, Exercise 4.4): the tick, the keys, and particle-particle
// collision between bodies (Exercise 4.6).
#include "tumble/classic/ball_spring.h"

#include <cmath>

#include "tumble/error.h"

namespace tumble::classic {

BallSpringToy::BallSpringToy(const ToySettings& settings, std::uint64_t seed) : settings_(settings), rng_(seed) {
    events_.reserve(64);
    Restart();
}

void BallSpringToy::Step() {
    events_.clear();
    for (Body& body : bodies_)
        body.Move(settings_);
    for (std::size_t i = 0; i < bodies_.size(); ++i)
        bodies_[i].EdgeCollide(settings_, static_cast<int>(i), events_);
    // Gauss-Seidel: every spring of every body in turn, repeated (Section 2.4).
    for (int pass = 0; pass < settings_.iterations; ++pass)
        for (Body& body : bodies_)
            body.Relax(settings_);
    if (settings_.collideBodies) CollideBodies();
    ++tick_;
}

float BallSpringToy::Poke() {
    const float angle = rng_.Uniform(0.0f, 2.0f * pi);
    if (!bodies_.empty()) bodies_.front().ApplyImpulse(angle, settings_.impulse);
    return angle;
}

void BallSpringToy::Restart() {
    Clear();
    const BodyChoice choice = toyBodyCycle[cycleIndex_];
    AddBody(choice.kind, choice.stiff, Vec2(0.5f * settings_.width, 0.5f * settings_.height));
}

void BallSpringToy::RestartNext() {
    RestartWith((cycleIndex_ + 1) % toyBodyCycleLength);
}

void BallSpringToy::RestartWith(int cycleIndex) {
    if (cycleIndex < 0 || cycleIndex >= toyBodyCycleLength) {
        TUMBLE_ERROR("BallSpringToy::RestartWith", "cycle index %d outside 0..%d; wrapped", cycleIndex,
                     toyBodyCycleLength - 1);
        cycleIndex = ((cycleIndex % toyBodyCycleLength) + toyBodyCycleLength) % toyBodyCycleLength;
    }
    cycleIndex_ = cycleIndex;
    Restart();
}

int BallSpringToy::AddBody(BodyKind kind, bool stiff, Vec2 centre) {
    return AddBody(MakeBody(kind, stiff, centre, settings_));
}

int BallSpringToy::AddBody(const Body& body) {
    bodies_.push_back(body);
    return static_cast<int>(bodies_.size()) - 1;
}

void BallSpringToy::Clear() {
    bodies_.clear();
    events_.clear();
    tick_ = 0;
}

const Body& BallSpringToy::GetBody(int i) const {
    if (i < 0 || i >= static_cast<int>(bodies_.size())) {
        TUMBLE_ERROR("BallSpringToy::GetBody", "index %d outside %zu bodies", i, bodies_.size());
        static const Body empty;
        return bodies_.empty() ? empty : bodies_.front();
    }
    return bodies_[static_cast<std::size_t>(i)];
}

Body& BallSpringToy::GetBody(int i) {
    if (i < 0 || i >= static_cast<int>(bodies_.size())) {
        TUMBLE_ERROR("BallSpringToy::GetBody", "index %d outside %zu bodies", i, bodies_.size());
        if (bodies_.empty()) Restart();
        return bodies_.front();
    }
    return bodies_[static_cast<std::size_t>(i)];
}

void BallSpringToy::CollideBodies() {
    // Exercise 4.6: particles of different bodies that overlap are pushed apart along their line of centres,
    // shared by mass. Moving positions without the old positions gives them the separating velocity (Verlet).
    for (std::size_t i = 0; i < bodies_.size(); ++i) {
        for (std::size_t j = i + 1; j < bodies_.size(); ++j) {
            std::vector<Particle>& pi = bodies_[i].Particles();
            std::vector<Particle>& pj = bodies_[j].Particles();
            for (std::size_t a = 0; a < pi.size(); ++a) {
                for (Particle& q : pj) {
                    Particle& p = pi[a];
                    Vec2 n = q.position - p.position;
                    const float distance = n.Normalize();
                    const float touching = p.radius + q.radius;
                    if (!(distance < touching) || distance == 0.0f) continue;
                    const float approach = Dot(p.Velocity() - q.Velocity(), n);
                    const float overlap = touching - distance;
                    const float shareP = q.mass / (p.mass + q.mass);
                    p.position -= (shareP * overlap) * n;
                    q.position += ((1.0f - shareP) * overlap) * n;
                    if (approach > settings_.soundSpeed) {
                        const Body& body = bodies_[i];
                        const ToySound sound = body.Kind() == BodyKind::Ragdoll
                                                   ? ToySound::Ow
                                                   : (body.IsStiff() ? ToySound::Thump : ToySound::Boing);
                        events_.push_back({sound, static_cast<int>(i), static_cast<int>(a), static_cast<int>(j),
                                           p.position, approach});
                    }
                }
            }
        }
    }
}

} // namespace tumble::classic
