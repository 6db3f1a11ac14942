// The Cannon Game: drawing (the Render World side). The Object World says what is where; each object is
// drawn as its sprite at its body's position and angle, then the HUD (thermometer and stopwatch, placed from
// the top of the screen) and the messages.
#include "cannon_game.h"

#include <cmath>
#include <string>

namespace tumble::games {

void CannonGame::Draw(kit::RenderWorld& render) {
    using Kind = CannonObject::Kind;
    render.SetBackground("background");
    const float facing = objects_->Setup().facing;
    // Books and balls, then the cannon: wheels behind the mount, the barrel on top.
    for (Kind kind : {Kind::Book, Kind::Ball, Kind::Wheel, Kind::Mount, Kind::Barrel})
        for (const CannonObject& o : objects_->Objects()) {
            if (o.kind != kind) continue;
            const Body* b = o.body;
            const Vec2 at = kit::PW2RW(b->GetPosition());
            const float angle = b->GetAngle();
            switch (kind) {
                case Kind::Book:
                    render.Draw("book" + std::to_string(o.look), at, angle);
                    break;
                case Kind::Ball:
                    render.Draw("cannonball", at, angle);
                    break;
                case Kind::Wheel:
                    render.Draw("wheel", at, angle);
                    break;
                case Kind::Mount: // the body's origin is the triangle's apex; the sprite is centred on its box
                    render.Draw("mount", at + kit::PW2RW(Mul(b->GetTransform().q, Vec2(0.0f, -3.2f))), angle);
                    break;
                case Kind::Barrel:
                    render.Draw(objects_->Setup().polygonBarrel ? "taperedbarrel" : "barrel", at, angle, facing, 1.0f);
                    break;
            }
        }
    feedback_->Draw(render, context_.timer.Time());

    // The HUD: thermometer with the current and maximum needles, the stopwatch.
    render.DrawTop("thermometer", {140.0f, 40.0f});
    const auto needleX = [](float t) { return 25.0f + std::min(300.0f, 256.0f * t / 178.0f); };
    render.DrawTop("maxneedle", {needleX(maxTemperature_), 40.0f - 14.0f});
    render.DrawTop("needle", {needleX(temperature_), 40.0f - 14.0f});
    render.DrawTop("stopwatch", {350.0f, 70.0f - 6.0f});
    render.DrawTop("stopwatchhand", {350.0f, 70.0f}, -Seconds() / 60.0f * 2.0f * pi);

    const float w = static_cast<float>(render.Width()), h = static_cast<float>(render.Height());
    kit::TextStyle info{17.0f, {255, 255, 255, 230}, kit::Align::Right, false, true};
    render.DrawTextTop("Shots: " + std::to_string(shots_), {w - 20.0f, 14.0f}, info);
    if (state_ == Phase::Playing) {
        render.DrawTextTop("\u2191\u2193 aim    \u2190\u2192 drive    Backspace stop    Space fire    Esc quit",
                           {w - 20.0f, 40.0f}, info);
        return;
    }
    const bool won = state_ == Phase::Won;
    kit::TextStyle big{60.0f, won ? kit::Color{255, 240, 150, 255} : kit::Color{255, 150, 130, 255}, kit::Align::Center,
                       true, true};
    render.DrawText(won ? "You Win!" : (objects_->Exploded() ? "Kaboom! You Lose" : "Out of time"),
                    {0.5f * w, 0.62f * h}, big);
    char line[96];
    std::snprintf(line, sizeof line, "%d shot%s in %.1f seconds", shots_, shots_ == 1 ? "" : "s",
                  static_cast<double>(Seconds()));
    kit::TextStyle small{26.0f, {255, 255, 255, 240}, kit::Align::Center, false, true};
    render.DrawText(line, {0.5f * w, 0.62f * h - 50.0f}, small);
    render.DrawText("Enter to play again", {0.5f * w, 0.62f * h - 90.0f}, small);
}

} // namespace tumble::games
