// The Cannon Game: keys, rules and sounds (the Object World; drawing is in cannon_render.cpp).
#include "cannon_game.h"

#include "book_art.h"
#include "cannon_art.h"

#include <algorithm>
#include <cmath>

namespace tumble::games {

namespace {

constexpr int velocityIterations = 8, positionIterations = 3; // the book's Step(1/60, 8, 3)
constexpr float impactSpeed = 4.0f;                           // m/s of sudden change heard as a collision (ours)

bool TouchesGround(const Body* body, const Body* ground) {
    for (const ContactEdge* ce = body->GetContactList(); ce != nullptr; ce = ce->next)
        if (ce->other == ground && ce->contact->IsTouching()) return true;
    return false;
}

} // namespace

const char* ImpactSound(CannonObject::Kind kind) {
    switch (kind) {
        case CannonObject::Kind::Ball:
        case CannonObject::Kind::Wheel:
            return "thump";
        case CannonObject::Kind::Book:
        case CannonObject::Kind::Mount:
            return "thump2";
        case CannonObject::Kind::Barrel:
            return "clang";
    }
    return "thump";
}

void VelocityFeedback::AfterStep(CannonObjectWorld& objects, kit::SoundManager& sound, int timeMs) {
    (void)timeMs;
    // Chapter 7's first version: an object whose velocity changed sharply since the last tick hit something.
    for (CannonObject& o : objects.Objects()) {
        const Vec2 v = o.body->GetLinearVelocity();
        if ((v - o.lastVelocity).Length() > impactSpeed) sound.Play(ImpactSound(o.kind));
        o.lastVelocity = v;
    }
}

CannonGame::CannonGame(kit::Context& context, std::unique_ptr<CollisionFeedback> feedback)
    : context_(context), feedback_(std::move(feedback)), polygonBarrel_(context.options.GetBool("polygon_barrel")),
      ballLifetime_(context.options.GetFloat("ball_lifetime")),
      crushExplodes_(context.options.GetBool("crush_explodes")), rocketJump_(context.options.GetBool("rocket_jump")) {
    // Exercise 7.6: each level adds three layers to a second tower and takes five seconds and four shots off.
    const int level = context.options.GetInt("level");
    extraLayers_ = 3 * (level - 1);
    timeLimit_ = 60 - 5 * (level - 1);
    shotLimit_ = level > 1 ? 30 - 4 * (level - 1) : 0;
    Start();
}

void CannonGame::Start() {
    const float w = static_cast<float>(context_.settings.width), h = static_cast<float>(context_.settings.height);
    objects_ = std::make_unique<CannonObjectWorld>(w, h);
    objects_->BuildTower(0.7f * w, layers_);
    if (extraLayers_ > 0) objects_->BuildTower(0.85f * w, extraLayers_, 3);
    CannonSetup setup;
    setup.polygonBarrel = polygonBarrel_;
    if (rocketJump_) { // Exercise 7.4: the ball is born closer and kicks twice as hard
        setup.limits = false;
        setup.muzzle = 70.0f;
        setup.recoil = 2.0f;
    }
    objects_->BuildCannon(setup);
    feedback_->Attach(*objects_);
    state_ = Phase::Playing;
    temperature_ = maxTemperature_ = 0.0f;
    shots_ = 0;
    tick_ = 0;
    lastShot_ = -1000000;
    lastTick_ = context_.timer.Time();
    context_.timer.StartLevelTimer();
}

void CannonGame::KeyPressed(kit::Key key) {
    using kit::Key;
    if (state_ != Phase::Playing) {
        if (key == Key::Enter) Start();
        return;
    }
    const float facing = objects_->Setup().facing;
    switch (key) {
        case Key::Up:
            if (!objects_->Exploded()) objects_->TurnBarrel(0.01f * facing);
            break;
        case Key::Down:
            if (!objects_->Exploded()) objects_->TurnBarrel(-0.01f * facing);
            break;
        case Key::Left:
            objects_->Drive(2.0f);
            break;
        case Key::Right:
            objects_->Drive(-2.0f);
            break;
        case Key::Backspace:
            objects_->Drive(0.0f, false);
            break;
        case Key::Space:
            Fire();
            break;
        default:
            break;
    }
}

void CannonGame::Fire() {
    const int now = context_.timer.Time();
    if (objects_->Exploded() || now - lastShot_ < 250) return; // at most once per 250 ms
    if (shotLimit_ > 0 && shots_ >= shotLimit_) return;
    if (!rocketJump_ && objects_->MuzzlePoint().y < 0.0f) { // the barrel points into the ground
        Explode();
        return;
    }
    objects_->Drive(0.0f); // stop driving
    CannonObject* ball = objects_->Fire(tick_);
    ball->lastVelocity = ball->body->GetLinearVelocity(); // the shot is not a collision
    if (!rocketJump_) temperature_ += 50.0f;
    ++shots_;
    lastShot_ = now;
    context_.sound.Play("fire");
}

void CannonGame::Explode() {
    objects_->Explode();
    context_.sound.Play("fire");
}

void CannonGame::GameOver(bool won) {
    state_ = won ? Phase::Won : Phase::Lost;
    context_.timer.StopLevelTimer();
    context_.sound.Play(won ? "win" : "lose");
}

void CannonGame::Update() {
    objects_->Step(kit::tickSeconds, velocityIterations, positionIterations);
    ++tick_;
    feedback_->AfterStep(*objects_, context_.sound, context_.timer.Time());

    // Exercise 7.2: cannonballs vanish after ball_lifetime seconds.
    if (ballLifetime_ > 0.0f) {
        const int lifetime = static_cast<int>(ballLifetime_ * static_cast<float>(kit::ticksPerSecond));
        std::vector<CannonObject*> old;
        for (CannonObject& o : objects_->Objects())
            if (o.kind == CannonObject::Kind::Ball && tick_ - o.born >= lifetime) old.push_back(&o);
        for (CannonObject* o : old)
            objects_->Destroy(o);
    }
    if (state_ != Phase::Playing) return;

    if (!rocketJump_) {
        maxTemperature_ = std::max(maxTemperature_, temperature_);
        temperature_ -= temperature_ / 64.0f;
        if (temperature_ >= explodeTemperature && !objects_->Exploded()) Explode();
    }
    // Exercise 7.3: crushed under a pile, the mount touches the ground.
    if (crushExplodes_ && !objects_->Exploded()) {
        const CannonObject* mount = objects_->Part(CannonObject::Kind::Mount);
        if (mount && TouchesGround(mount->body, objects_->Ground())) Explode();
    }
    if (context_.timer.Elapsed(lastTick_, 1000)) context_.sound.Play("tick");

    const bool outOfShots = shotLimit_ > 0 && shots_ >= shotLimit_ && context_.timer.Time() - lastShot_ > 5000;
    if (objects_->Exploded())
        GameOver(false);
    else if (BooksStanding() == 0)
        GameOver(true);
    else if (Seconds() >= static_cast<float>(timeLimit_) || outOfShots)
        GameOver(false);
}

float CannonGame::Seconds() const {
    return static_cast<float>(context_.timer.LevelElapsed()) / 1000.0f;
}

int CannonGame::BooksStanding() const {
    const float quarter = kit::RW2PW(0.25f * static_cast<float>(context_.settings.height));
    int standing = 0;
    for (const CannonObject& o : objects_->Objects())
        standing += o.kind == CannonObject::Kind::Book && o.body->GetPosition().y >= quarter;
    return standing;
}

std::string CannonGame::State() const {
    switch (state_) {
        case Phase::Playing:
            return "playing";
        case Phase::Won:
            return "won";
        case Phase::Lost:
            return "lost";
    }
    return "";
}

void CannonGame::Summary(kit::Json& summary) const {
    summary.Set("seconds", Seconds());
    summary.Set("shots", shots_);
    summary.Set("temperature", temperature_);
    summary.Set("max_temperature", maxTemperature_);
    summary.Set("exploded", objects_->Exploded());
    summary.Set("books", objects_->Count(CannonObject::Kind::Book));
    summary.Set("books_standing", BooksStanding());
    const CannonObject* mount = objects_->Part(CannonObject::Kind::Mount);
    summary.Set("cannon_x", mount ? kit::PW2RW(mount->body->GetPosition().x) : 0.0f);
    summary.Set("barrel_angle", objects_->BarrelAngle() * 180.0f / pi);
    feedback_->Summary(summary);
}

kit::GameInfo CannonInfoWith(const std::string& program, const std::string& settingsFile,
                             std::function<std::unique_ptr<CollisionFeedback>(kit::Context&)> feedback) {
    RegisterBookArt();
    RegisterCannonArt();
    kit::GameInfo info;
    info.program = program;
    info.settingsFile = settingsFile;
    using Kind = kit::OptionSpec::Kind;
    info.options = {
        {"polygon_barrel", Kind::Bool, "0", 0, 0, {}, "Exercise 7.1: a tapered polygon barrel"},
        {"ball_lifetime",
         Kind::Float,
         "0",
         0.0,
         600.0,
         {},
         "Exercise 7.2: cannonballs vanish after this many s (0: never)"},
        {"crush_explodes",
         Kind::Bool,
         "0",
         0,
         0,
         {},
         "Exercise 7.3: the cannon explodes when its mount is crushed onto the ground"},
        {"rocket_jump",
         Kind::Bool,
         "0",
         0,
         0,
         {},
         "Exercise 7.4: no barrel limits or heat, ball born closer, recoil 2x"},
        {"level", Kind::Int, "1", 1, 5, {}, "Exercise 7.6: a second tower, fewer seconds and shots as the level rises"},
    };
    info.create = [feedback](kit::Context& context) {
        return std::make_unique<CannonGame>(context, feedback(context));
    };
    info.demoKeys = "0-40:up,60:space,120:space,180:space,240:space";
    return info;
}

kit::GameInfo CannonInfo() {
    return CannonInfoWith("cannon", TUMBLE_GAME_SETTINGS,
                          [](kit::Context&) { return std::make_unique<VelocityFeedback>(); });
}

} // namespace tumble::games
