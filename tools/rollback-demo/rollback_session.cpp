// The rollback session (rollback_session.h).
#include "rollback_session.h"

#include <chrono>
#include <climits>
#include <deque>

#include "tumble/scenes/bodies.h"

namespace tumble::rollback {

namespace {

constexpr float timeStep = 1.0f / 60.0f;

// The two players' inputs for one tick: confirmed (received, or one's own) or predicted.
struct TickInputs {
    Input inputs[2];
    bool confirmed[2] = {false, false};
};

class Peer {
  public:
    Peer(int player, int ringSize, bool rollBack)
        : m_player(player), m_rollBack(rollBack), m_arena(BuildArena()), m_snapshots(std::size_t(ringSize)) {}

    void SetLocalInput(int tick, Input input) {
        Inputs(tick).inputs[m_player] = input;
        Inputs(tick).confirmed[m_player] = true;
    }

    /// The other player's true input for a tick, arriving now.
    void ReceiveRemote(int tick, Input input) {
        TickInputs& t = Inputs(tick);
        const int remote = 1 - m_player;
        if (tick < m_tick && t.inputs[remote] != input) { // simulated with a wrong guess: go back to it
            ++m_stats.mispredictions;
            if (m_rollBack && tick < m_rollbackFrom) m_rollbackFrom = tick;
        }
        t.inputs[remote] = input;
        t.confirmed[remote] = true;
        if (tick > m_lastConfirmedRemote) m_lastConfirmedRemote = tick;
    }

    /// Re-simulates from the earliest mispredicted tick, if any, up to the present.
    void Reconcile(std::vector<double>* restoreMs, std::vector<double>* saveMs) {
        if (m_rollbackFrom >= m_tick) return;
        const auto start = std::chrono::steady_clock::now();
        m_arena.world->RestoreState(m_snapshots[Slot(m_rollbackFrom)]);
        restoreMs->push_back(
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
        ++m_stats.rollbacks;
        const int present = m_tick;
        m_tick = m_rollbackFrom;
        m_rollbackFrom = INT_MAX;
        while (m_tick < present) {
            SimulateOne(saveMs);
            ++m_stats.resimulatedTicks;
        }
    }

    /// Simulates the next tick, predicting the remote input where it has not arrived.
    void Advance(std::vector<double>* restoreMs, std::vector<double>* saveMs) {
        Reconcile(restoreMs, saveMs);
        SimulateOne(saveMs);
    }

    PeerStats Finish() {
        m_stats.hash = m_arena.world->Hash();
        return m_stats;
    }
    std::size_t LastSnapshotBytes() const { return m_snapshots[Slot(m_tick - 1)].size(); }

  private:
    // The state before a tick is kept in the ring, so that the tick can be simulated again.
    void SimulateOne(std::vector<double>* saveMs) {
        const auto start = std::chrono::steady_clock::now();
        m_arena.world->SaveState(&m_snapshots[Slot(m_tick)]); // into the ring's own vector: no allocation once warm
        saveMs->push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
        TickInputs& t = Inputs(m_tick);
        const int remote = 1 - m_player;
        // The usual prediction: the other player keeps doing what they last did.
        if (!t.confirmed[remote])
            t.inputs[remote] = m_lastConfirmedRemote >= 0 ? Inputs(m_lastConfirmedRemote).inputs[remote] : Input{};
        SimulateTick(m_arena, t.inputs);
        ++m_tick;
    }
    std::size_t Slot(int tick) const { return std::size_t(tick) % m_snapshots.size(); }
    TickInputs& Inputs(int tick) {
        if (std::size_t(tick) >= m_inputs.size()) m_inputs.resize(std::size_t(tick) + 1);
        return m_inputs[std::size_t(tick)];
    }

    int m_player;
    bool m_rollBack;
    Arena m_arena;
    std::vector<std::vector<uint8_t>> m_snapshots;
    std::vector<TickInputs> m_inputs;
    int m_tick = 0;
    int m_rollbackFrom = INT_MAX;
    int m_lastConfirmedRemote = -1;
    PeerStats m_stats;
};

struct Message {
    int arrival; // the tick at whose start it is delivered
    int to;
    int tick;
    Input input;
};

double Mean(const std::vector<double>& v) {
    double sum = 0.0;
    for (double x : v)
        sum += x;
    return v.empty() ? 0.0 : sum / double(v.size());
}

} // namespace

Arena BuildArena() {
    Arena arena;
    arena.world = std::make_unique<World>(Vec2(0.0f, -10.0f));
    World& world = *arena.world;
    BodyDef groundDef;
    Body* ground = world.CreateBody(&groundDef);
    EdgeShape edge;
    edge.SetTwoSided(Vec2(-20.0f, 0.0f), Vec2(20.0f, 0.0f));
    ground->CreateFixture(&edge, 0.0f);
    edge.SetTwoSided(Vec2(-20.0f, 0.0f), Vec2(-20.0f, 20.0f));
    ground->CreateFixture(&edge, 0.0f);
    edge.SetTwoSided(Vec2(20.0f, 0.0f), Vec2(20.0f, 20.0f));
    ground->CreateFixture(&edge, 0.0f);
    for (int row = 0; row < 5; ++row)
        for (int i = 0; i < 6 - row; ++i)
            scenes::Box(&world, Vec2(-3.0f + float(i) * 1.1f + 0.55f * float(row), 0.5f + float(row)), 0.5f, 0.5f,
                        {.friction = 0.2f});
    for (int p = 0; p < 2; ++p) {
        arena.players[p] =
            scenes::Ball(&world, Vec2(p == 0 ? -12.0f : 12.0f, 1.0f), 0.7f, {.density = 2.0f, .friction = 0.8f});
    }
    return arena;
}

void SimulateTick(Arena& arena, const Input inputs[2]) {
    for (int p = 0; p < 2; ++p) {
        Body* ball = arena.players[p];
        ball->ApplyForceToCenter(Vec2(60.0f * float(inputs[p].move), 0.0f), true);
        if (inputs[p].jump && Abs(ball->GetLinearVelocity().y) < 0.05f)
            ball->ApplyLinearImpulseToCenter(Vec2(0.0f, 12.0f), true);
    }
    arena.world->Step(timeStep, 8, 3);
}

Input ScriptedInput(int player, int tick) {
    // A hash of (player, tick / 9): the input holds for 9 ticks (0.15 s), then changes.
    uint32_t h = uint32_t(tick / 9) * 2654435761u ^ uint32_t(player + 1) * 40503u;
    h ^= h >> 15;
    h *= 2246822519u;
    h ^= h >> 13;
    Input input;
    input.move = int8_t(int(h % 3u) - 1);
    input.jump = (h >> 8) % 5u == 0u;
    return input;
}

SessionResult RunSession(int ticks, int delay, bool rollBack) {
    if (delay < 0) delay = 0;
    if (delay > 60) delay = 60;
    if (ticks < 0) ticks = 0;
    SessionResult result;
    std::vector<double> saveMs, restoreMs;
    Peer peers[2] = {Peer(0, delay + 4, rollBack), Peer(1, delay + 4, rollBack)};
    std::deque<Message> network;
    for (int tick = 0; tick < ticks; ++tick) {
        // Each player's input for this tick leaves now and arrives `delay` ticks later (at once for 0).
        for (int p = 0; p < 2; ++p) {
            const Input input = ScriptedInput(p, tick);
            peers[p].SetLocalInput(tick, input);
            network.push_back({tick + delay, 1 - p, tick, input});
        }
        while (!network.empty() && network.front().arrival <= tick) {
            const Message m = network.front();
            network.pop_front();
            peers[m.to].ReceiveRemote(m.tick, m.input);
        }
        for (Peer& peer : peers)
            peer.Advance(&restoreMs, &saveMs);
    }
    // The last inputs arrive; both peers catch up.
    for (const Message& m : network)
        peers[m.to].ReceiveRemote(m.tick, m.input);
    for (Peer& peer : peers)
        peer.Reconcile(&restoreMs, &saveMs);
    for (int p = 0; p < 2; ++p)
        result.peers[p] = peers[p].Finish();
    result.snapshotBytes = ticks > 0 ? peers[0].LastSnapshotBytes() : 0;
    result.meanSaveMs = Mean(saveMs);
    result.meanRestoreMs = Mean(restoreMs);

    Arena reference = BuildArena();
    for (int tick = 0; tick < ticks; ++tick) {
        const Input inputs[2] = {ScriptedInput(0, tick), ScriptedInput(1, tick)};
        SimulateTick(reference, inputs);
    }
    result.referenceHash = reference.world->Hash();
    return result;
}

} // namespace tumble::rollback
