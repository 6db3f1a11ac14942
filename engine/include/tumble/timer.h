// A stopwatch for profiling steps and benchmarks (the Common module, Section 6.2). Cross-platform through
// std::chrono::steady_clock, which never goes backwards; <chrono> stays out of this header.
#pragma once

#include <cstdint>

namespace tumble {

/// Measures elapsed wall-clock time from its construction or its last Reset.
class Timer {
  public:
    /// Starts timing now.
    Timer();
    /// Restarts timing from now.
    void Reset();
    /// Time since construction or the last Reset (ms); never negative and never decreasing.
    float GetMilliseconds() const;
    /// Time since construction, the last Reset or the last Lap (ms), and restarts from now: one clock read per
    /// phase when timing consecutive phases (the per-step profile reads the clock a few times per island).
    float Lap();

  private:
    std::int64_t start_ = 0; // steady_clock ticks (ns on common platforms)
};

} // namespace tumble
