// The contact listener's sounds and stars (Chapter 8, Sections 8.2-8.3).
#include "star_feedback.h"

#include <algorithm>

namespace tumble::games {

using Kind = CannonObject::Kind;

namespace {

const CannonObject* ObjectOf(const Fixture* fixture) {
    return static_cast<const CannonObject*>(fixture->GetBody()->GetUserData()); // nullptr: the world's edges
}

bool Is(const CannonObject* object, Kind kind) {
    return object != nullptr && object->kind == kind;
}

StarColor ColorOf(const CannonObject* a, const CannonObject* b) {
    const int books = Is(a, Kind::Book) + Is(b, Kind::Book), balls = Is(a, Kind::Ball) + Is(b, Kind::Ball);
    if (books == 1 && balls == 1) return StarColor::White;
    if (books == 2) return StarColor::Yellow;
    if (balls == 2) return StarColor::Magenta;
    return StarColor::Red;
}

} // namespace

const char* StarColorName(StarColor color) {
    switch (color) {
        case StarColor::White:
            return "white";
        case StarColor::Yellow:
            return "yellow";
        case StarColor::Magenta:
            return "magenta";
        case StarColor::Red:
            return "red";
    }
    return "red";
}

void StarFeedback::Attach(CannonObjectWorld& objects) {
    objects.Physics().SetContactListener(this);
    impacts_.clear();
    stars_.clear(); // a new game: the old world's fixtures are gone
}

void StarFeedback::PreSolve(Contact* contact, const Manifold* oldManifold) {
    PointState state1[maxManifoldPoints], state2[maxManifoldPoints];
    GetPointStates(state1, state2, oldManifold, contact->GetManifold());
    WorldManifold wm;
    bool haveWorldManifold = false;
    for (int i = 0; i < contact->GetManifold()->pointCount; ++i) {
        if (state2[i] != addState) continue;
        if (!haveWorldManifold) {
            contact->GetWorldManifold(&wm);
            haveWorldManifold = true;
        }
        const Fixture *fa = contact->GetFixtureA(), *fb = contact->GetFixtureB();
        // The approach speed along the normal (which points from A to B) at the first world contact point.
        const Vec2 p = wm.points[0];
        const Vec2 vA = fa->GetBody()->GetLinearVelocityFromWorldPoint(p);
        const Vec2 vB = fb->GetBody()->GetLinearVelocityFromWorldPoint(p);
        if (Dot(vA - vB, wm.normal) <= impactSpeed) continue;
        const CannonObject *a = ObjectOf(fa), *b = ObjectOf(fb);
        impacts_.push_back({ColorOf(a, b), kit::PW2RW(wm.points[i]), Is(a, Kind::Ball) || Is(b, Kind::Ball),
                            Is(a, Kind::Book) || Is(b, Kind::Book), Is(a, Kind::Barrel) || Is(b, Kind::Barrel), fa,
                            fb});
    }
}

void StarFeedback::AfterStep(CannonObjectWorld& objects, kit::SoundManager& sound, int timeMs) {
    (void)objects;
    stars_.erase(
        std::remove_if(stars_.begin(), stars_.end(), [timeMs](const Star& s) { return timeMs - s.born >= starLife; }),
        stars_.end());
    for (const Impact& impact : impacts_) {
        if (impact.ball) sound.Play("thump");
        if (impact.book) sound.Play("thump2");
        if (impact.barrel) sound.Play("clang");
        if (noStarInStar_) { // Exercise 8.1: repeated adds of one point would stack stars on each other
            const bool near = std::any_of(stars_.begin(), stars_.end(), [&](const Star& s) {
                return s.fixtureA == impact.fixtureA && s.fixtureB == impact.fixtureB &&
                       (s.position - impact.position).Length() < starSize;
            });
            if (near) {
                ++suppressed_;
                continue;
            }
        }
        stars_.push_back({impact.color, impact.position, timeMs, impact.fixtureA, impact.fixtureB});
        ++counts_[static_cast<std::size_t>(impact.color)];
    }
    impacts_.clear();
}

void StarFeedback::Draw(kit::RenderWorld& render, int timeMs) const {
    static const char* const sprites[4] = {"whitestar", "yellowstar", "magentastar", "redstar"};
    for (const Star& s : stars_) {
        const float age = static_cast<float>(timeMs - s.born) / static_cast<float>(starLife);
        render.Draw(sprites[static_cast<int>(s.color)], s.position, 0.0f, 1.0f, 1.0f,
                    std::clamp(1.0f - age, 0.0f, 1.0f));
    }
}

void StarFeedback::Summary(kit::Json& summary) const {
    kit::Json stars = kit::Json::Object();
    int total = 0;
    for (StarColor c : {StarColor::White, StarColor::Yellow, StarColor::Magenta, StarColor::Red}) {
        stars.Set(StarColorName(c), counts_[static_cast<std::size_t>(c)]);
        total += counts_[static_cast<std::size_t>(c)];
    }
    stars.Set("total", total);
    stars.Set("suppressed", suppressed_);
    summary.Set("stars", stars);
}

} // namespace tumble::games
