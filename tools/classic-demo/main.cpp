// tumble-classic-demo: Part I's physics by hand, headless (Chapters 3 and 4 of the book).
//
// 1. The Ball and Spring Toy: every body of the toy's cycle is dropped from the screen centre and run until it
//    settles on the floor; one line per body with its settled height, the ticks and relaxation passes it took,
//    and the largest rest-length error once settled.
// 2. The Pool End Game: the opening shot straight at the eight ball, run until both balls stop.
#include <cstdio>

#include "tumble/classic.h"

namespace {

using namespace tumble::classic;

constexpr int maxTicks = 3000;     // 50 s of toy time; every body settles long before
constexpr int quietTicks = 60;     // settled = no particle faster than quietSpeed for this long
constexpr float quietSpeed = 0.5f; // pixels per tick

void RunToy() {
    std::printf("Ball and Spring Toy: drop from (512, 384), gravity 0.2 px/tick^2, %d relaxation passes per tick\n",
                ToySettings{}.iterations);
    std::printf("  %-9s %-7s %8s %8s %8s %9s %10s\n", "body", "version", "centre y", "bottom y", "ticks", "passes",
                "rest err");
    for (int entry = 0; entry < toyBodyCycleLength; ++entry) {
        BallSpringToy toy;
        toy.RestartWith(entry);
        int quiet = 0;
        int sounds = 0;
        while (toy.Tick() < maxTicks && quiet < quietTicks) {
            toy.Step();
            sounds += static_cast<int>(toy.Events().size());
            quiet = toy.GetBody(0).MaxSpeed() < quietSpeed ? quiet + 1 : 0;
        }
        const Body& body = toy.GetBody(0);
        const int settledAt = toy.Tick() - quiet;
        std::printf("  %-9s %-7s %8.1f %8.1f %8d %9d %7.2f px  (%d sounds)%s\n", BodyKindName(body.Kind()),
                    body.IsStiff() ? "stiff" : "springy", static_cast<double>(body.Centre().y),
                    static_cast<double>(body.Bottom()), settledAt, settledAt * toy.Settings().iterations,
                    static_cast<double>(body.MaxRestError(false)), sounds, quiet < quietTicks ? "  NOT SETTLED" : "");
    }
}

void RunPool() {
    // (Woodie's rest error above is over his bones and bracers; his 12 soft springs give by design.)
    PoolGame game;
    const AimPrediction aim = game.PredictShot();
    game.Shoot();
    int clicks = 0, thumps = 0, pockets = 0;
    while (game.State() == PoolState::BallsMoving && game.Tick() < 60 * 60) {
        game.Step();
        for (const PoolEvent& e : game.Events()) {
            clicks += e.sound == PoolSound::BallClick;
            thumps += e.sound == PoolSound::Thump;
            pockets += e.sound == PoolSound::Pocket;
        }
    }
    static const char* const states[] = {"Initial", "BallsMoving", "SettingUpShot", "Won", "Lost"};
    std::printf("\nPool End Game: cue ball (295, 265.5) shot at 40 px/20 ms straight at the eight ball (750, 265.5)\n");
    if (aim.hit)
        std::printf("  aim assist: contact with the cue ball at (%.1f, %.1f), eight ball leaves along (%.2f, %.2f)\n",
                    static_cast<double>(aim.cueContact.x), static_cast<double>(aim.cueContact.y),
                    static_cast<double>(aim.eightDirection.x), static_cast<double>(aim.eightDirection.y));
    std::printf("  after %d ticks (%.1f s): state %s, %d clicks, %d thumps, %d pocketed\n", game.Tick(),
                static_cast<double>(game.Tick()) / 60.0, states[static_cast<int>(game.State())], clicks, thumps,
                pockets);
    for (int i = 0; i < 2; ++i) {
        const PoolBall& b = game.Table().GetBall(i);
        std::printf("  %-10s at (%.1f, %.1f)%s\n", i == cueBall ? "cue ball" : "eight ball",
                    static_cast<double>(b.position.x), static_cast<double>(b.position.y),
                    b.inPocket ? ", in a pocket" : (b.atRest ? ", at rest" : ", moving"));
    }
}

} // namespace

int main() {
    RunToy();
    RunPool();
    return 0;
}
