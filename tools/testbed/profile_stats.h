// The profile overlay's numbers: for each phase of World::Step (World::GetProfile), the last step's time, the
// running average and the maximum since the sample started, and the recent history of the whole step and its
// two big parts for the graph.
#pragma once

#include <tumble/time_step.h>

#include <array>
#include <cstddef>
#include <vector>

namespace tumble::testbed {

class ProfileStats {
  public:
    /// One phase as the overlay lists it.
    struct Phase {
        const char* name;
        float Profile::*field;
    };
    /// The phases in the order of the step (step first: the whole).
    static const std::vector<Phase>& Phases();

    /// Steps of history kept for the graph.
    static constexpr std::size_t historyLength = 240;

    void Reset();
    /// Records one step's profile.
    void Add(const Profile& profile);

    int Count() const { return m_count; }
    const Profile& Last() const { return m_last; }
    /// Mean over the steps recorded (ms); zeros before the first.
    Profile Average() const;
    const Profile& Max() const { return m_max; }
    /// The whole step's time (ms) over the last steps, oldest first, for ImGui::PlotLines.
    const std::vector<float>& StepHistory() const { return m_stepHistory; }
    const std::vector<float>& CollideHistory() const { return m_collideHistory; }
    const std::vector<float>& SolveHistory() const { return m_solveHistory; }

  private:
    static void Push(std::vector<float>& history, float value);

    Profile m_last{};
    Profile m_sum{};
    Profile m_max{};
    int m_count = 0;
    std::vector<float> m_stepHistory, m_collideHistory, m_solveHistory;
};

} // namespace tumble::testbed
