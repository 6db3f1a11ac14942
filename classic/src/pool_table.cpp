// The Pool End Game's table (Chapter 3): ball motion, pockets, rails, friction and ball-ball collision with
// the book's constants (games.md section 1).
#include "tumble/classic/pool.h"

#include <cmath>

#include "tumble/classic/reflection.h"
#include "tumble/error.h"

namespace tumble::classic {

namespace {
// The friction timer fires when its clock reaches the interval; a tick of 1000/60 ms is not exact in float,
// so six ticks must count as 100 ms.
constexpr float clockSlack = 1e-3f;
} // namespace

PoolTable::PoolTable(const PoolSettings& settings) : settings_(settings) {
    balls_.reserve(2);
}

int PoolTable::AddBall(Vec2 position) {
    if (!position.IsValid()) {
        TUMBLE_ERROR("PoolTable::AddBall", "non-finite position; using the table centre");
        position = Vec2(0.5f * settings_.width, 0.5f * settings_.height);
    }
    PoolBall ball;
    ball.position = position;
    ball.radius = settings_.ballRadius;
    balls_.push_back(ball);
    return static_cast<int>(balls_.size()) - 1;
}

void PoolTable::Clear() {
    balls_.clear();
    frictionClock_ = 0.0f;
    contact_ = {};
}

void PoolTable::SetVelocity(int i, Vec2 velocity) {
    if (i < 0 || i >= BallCount() || !velocity.IsValid()) {
        TUMBLE_ERROR("PoolTable::SetVelocity", "ball %d of %d, velocity (%g, %g)", i, BallCount(),
                     static_cast<double>(velocity.x), static_cast<double>(velocity.y));
        return;
    }
    PoolBall& ball = balls_[static_cast<std::size_t>(i)];
    if (ball.inPocket) return;
    ball.velocity = velocity;
    ball.atRest = velocity.LengthSquared() == 0.0f;
}

void PoolTable::SetPosition(int i, Vec2 position) {
    if (i < 0 || i >= BallCount() || !position.IsValid()) {
        TUMBLE_ERROR("PoolTable::SetPosition", "ball %d of %d, position (%g, %g)", i, BallCount(),
                     static_cast<double>(position.x), static_cast<double>(position.y));
        return;
    }
    PoolBall& ball = balls_[static_cast<std::size_t>(i)];
    ball.position = position;
    ball.velocity.SetZero();
    ball.atRest = true;
    ball.inPocket = false;
}

bool PoolTable::AllAtRest() const {
    for (const PoolBall& ball : balls_)
        if (!ball.atRest && !ball.inPocket) return false;
    return true;
}

const PoolBall& PoolTable::GetBall(int i) const {
    if (i < 0 || i >= BallCount()) {
        TUMBLE_ERROR("PoolTable::GetBall", "ball %d of %d", i, BallCount());
        static const PoolBall none;
        return none;
    }
    return balls_[static_cast<std::size_t>(i)];
}

void PoolTable::Step(float dtMs, std::vector<PoolEvent>& events) {
    contact_ = {};
    if (!IsValid(dtMs) || dtMs < 0.0f) {
        TUMBLE_ERROR("PoolTable::Step", "bad time step %g ms", static_cast<double>(dtMs));
        return;
    }
    // The book's timer: friction once every frictionInterval ms of table time.
    frictionClock_ += dtMs;
    bool friction = false;
    if (frictionClock_ + clockSlack >= settings_.frictionInterval) {
        frictionClock_ = Max(0.0f, frictionClock_ - settings_.frictionInterval);
        friction = true;
    }
    for (std::size_t i = 0; i < balls_.size(); ++i)
        MoveBall(balls_[i], static_cast<int>(i), dtMs, friction, events);

    // Ball-ball: every pair that overlaps, unless both are at rest (Section 2.2.3's three steps).
    for (std::size_t i = 0; i < balls_.size(); ++i) {
        for (std::size_t j = i + 1; j < balls_.size(); ++j) {
            PoolBall& a = balls_[i];
            PoolBall& b = balls_[j];
            if (a.inPocket || b.inPocket || (a.atRest && b.atRest)) continue;
            const float reach = a.radius + b.radius;
            if (!(DistanceSquared(a.position, b.position) < reach * reach)) continue;
            const Vec2 pa = a.position, va = a.velocity, pb = b.position, vb = b.velocity;
            if (!BallBounce(a.position, a.velocity, a.radius, b.position, b.velocity, b.radius,
                            settings_.ballRestitution))
                continue;
            a.atRest = b.atRest = false;
            events.push_back({PoolSound::BallClick, static_cast<int>(i), 0.5f * (a.position + b.position)});
            if (!contact_.hit) {
                // Recompute the backed-up time BallBounce used, to report where the balls touched.
                const Vec2 relative = va - vb;
                const float t = ImpactDistance(pa, relative, pb, reach) / relative.Length();
                contact_ = {true, static_cast<int>(i), static_cast<int>(j), pa - t * va, pb - t * vb, b.velocity};
            }
        }
    }
}

void PoolTable::MoveBall(PoolBall& ball, int index, float dtMs, bool applyFriction, std::vector<PoolEvent>& events) {
    if (ball.inPocket || ball.atRest) return;
    const PoolSettings& s = settings_;
    const Vec2 previous = ball.position;
    ball.position += (dtMs / 20.0f) * ball.velocity;

    // Pockets first, on the moved centre: a fast ball can cross the 5 px between a rail line and a pocket
    // line in one tick, so testing the rails first would bounce it out of most pockets.
    const bool nearLongEdge = ball.position.y < s.pocketY || ball.position.y > s.height - s.pocketY;
    const bool pocketX = ball.position.x < s.cornerPocketX || ball.position.x > s.width - s.cornerPocketX ||
                         std::fabs(ball.position.x - 0.5f * s.width) < s.sidePocketHalfWidth;
    if (nearLongEdge && pocketX) {
        ball.inPocket = true;
        ball.atRest = true;
        ball.velocity.SetZero();
        events.push_back({PoolSound::Pocket, index, ball.position});
        return;
    }
    // Rails: restore the coordinate that went too far and send it back, slower.
    bool thump = false;
    if (ball.position.x < s.railX || ball.position.x > s.width - s.railX) {
        ball.position.x = previous.x;
        ball.velocity.x = -s.railRestitution * ball.velocity.x;
        thump = true;
    }
    if (ball.position.y < s.railY || ball.position.y > s.height - s.railY) {
        ball.position.y = previous.y;
        ball.velocity.y = -s.railRestitution * ball.velocity.y;
        thump = true;
    }
    if (thump) events.push_back({PoolSound::Thump, index, ball.position});

    if (applyFriction) {
        ball.velocity *= s.friction;
        if (ball.velocity.LengthSquared() < s.restSpeedSquared) {
            ball.velocity.SetZero();
            ball.atRest = true;
        }
    }
}

} // namespace tumble::classic
