// Eight-Ball Pool End Game: drawing (the Render World side). Reads the Object World, changes nothing.
#include "pool_game.h"

#include <cmath>

namespace tumble::games {

void PoolGameObjects::Draw(kit::RenderWorld& render) {
    render.SetBackground("background");
    const classic::PoolBall* balls[] = {&game_.Cue(), &game_.Eight()};
    const char* sprites[] = {"cueball", "eightball"};

    // Shadows first, cast down and to the right by the lamp above the table.
    for (const classic::PoolBall* ball : balls)
        if (!ball->inPocket) render.Draw("shadow", ball->position + Vec2(4.0f, -5.0f));

    const bool assist = aimAssist_ && game_.ShowAim() && prediction_.hit;
    if (assist && showGhost_) render.Draw("ghostball", prediction_.cueContact);
    if (assist && showDirection_)
        render.Draw("direction", prediction_.eightContact,
                    std::atan2(prediction_.eightDirection.y, prediction_.eightDirection.x));

    for (int i = 0; i < 2; ++i)
        if (!balls[i]->inPocket) render.Draw(sprites[i], balls[i]->position);

    if (game_.ShowAim()) render.Draw("arrow", game_.Cue().position, game_.Aim());

    // The messages of the book, and a line of help on the bottom rail.
    const float w = static_cast<float>(render.Width()), h = static_cast<float>(render.Height());
    kit::TextStyle big{64.0f, {255, 240, 160, 255}, kit::Align::Center, true, true};
    kit::TextStyle small{17.0f, {235, 245, 225, 200}, kit::Align::Center, false, true};
    switch (game_.State()) {
        case classic::PoolState::Won:
            render.DrawText("You Win!", {0.5f * w, 0.5f * h + 40.0f}, big);
            if (game_.Table().AllAtRest()) render.DrawText("Space to play again", {0.5f * w, 0.5f * h - 10.0f}, small);
            break;
        case classic::PoolState::Lost:
            big.color = {255, 150, 130, 255};
            render.DrawText("Loser!", {0.5f * w, 0.5f * h + 40.0f}, big);
            if (game_.Table().AllAtRest()) render.DrawText("Space to play again", {0.5f * w, 0.5f * h - 10.0f}, small);
            break;
        case classic::PoolState::Initial:
            render.DrawText("\u2191\u2193 place the cue ball    \u2190\u2192 aim    Space shoot    Esc quit",
                            {0.5f * w, 80.0f}, small);
            break;
        case classic::PoolState::SettingUpShot:
            render.DrawText(aimAssist_ ? "\u2190\u2192 aim    Space shoot    C ghost ball    V direction"
                                       : "\u2190\u2192 aim    Space shoot",
                            {0.5f * w, 80.0f}, small);
            break;
        case classic::PoolState::BallsMoving:
            break;
    }
    kit::TextStyle hud{17.0f, {250, 236, 210, 235}, kit::Align::Left, false, true};
    render.DrawTextTop("Shots: " + std::to_string(shots_), {100.0f, 12.0f}, hud);
}

} // namespace tumble::games
