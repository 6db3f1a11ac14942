// Eight-Ball Pool End Game (the book's Chapter 3; games.md section 1): the Object World. The rules and the
// physics are classic::PoolGame; this class turns keys into its actions, its events into sounds, keeps the
// aim-assist toggles (Exercise 3.5) and hands the Render World what to draw.
#pragma once

#include <tumble/classic/pool.h>
#include <tumble/kit.h>

#include <string>

namespace tumble::games {

class PoolGameObjects : public kit::Game {
  public:
    /// Reads the options aim_assist and ball_restitution.
    explicit PoolGameObjects(kit::Context& context);

    // ---- init / update: the Object World ----
    void KeyPressed(kit::Key key) override;
    void Update() override;

    // ---- draw: the Render World (pool_render.cpp) ----
    void Draw(kit::RenderWorld& render) override;

    // ---- the summary ----
    std::string State() const override;
    void Summary(kit::Json& summary) const override;

    const classic::PoolGame& Model() const { return game_; }
    /// Shots since the last restart.
    int Shots() const { return shots_; }
    bool GhostShown() const { return showGhost_; }
    bool DirectionShown() const { return showDirection_; }

  private:
    /// The aim assist's prediction, remade when the aim or the balls changed (Object World, not drawing).
    void Predict();

    kit::Context& context_;
    classic::PoolGame game_;
    bool aimAssist_ = false;
    bool showGhost_ = false;
    bool showDirection_ = false;
    int shots_ = 0;
    int restarts_ = 0;
    classic::AimPrediction prediction_;
    float predictedAim_ = 1e9f;
    Vec2 predictedCue_;
};

/// The program `pool`: name, settings, options and how to make the game.
kit::GameInfo PoolInfo();

} // namespace tumble::games
