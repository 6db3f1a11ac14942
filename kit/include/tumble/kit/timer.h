// The book's timer, driven by the fixed tick instead of the wall clock so that every run is reproducible
// (games.md conventions: a tick reads as 1000/60 ms).
#pragma once

namespace tumble::kit {

class Timer {
  public:
    /// Advances the clock by one tick. The frame loop calls it once before each game update.
    void Tick() { ++ticks_; }

    /// Back to time 0 (a restarted program).
    void Reset() { *this = Timer(); }

    /// Ticks since start.
    int Ticks() const { return ticks_; }

    /// Milliseconds since start, rounded down, as the book's `time()`.
    int Time() const { return static_cast<int>((static_cast<long long>(ticks_) * 1000) / 60); }

    /// Length of a frame (tick) in milliseconds, as the book's `frametime()`.
    float FrameTime() const { return 1000.0f / 60.0f; }

    /// The book's `elapsed(start, interval)`: true when at least `interval` ms passed since `start`, and then
    /// `start` becomes now.
    bool Elapsed(int& start, int interval) const {
        if (Time() - start < interval) return false;
        start = Time();
        return true;
    }

    /// Starts (or restarts) the level timer.
    void StartLevelTimer() {
        levelStart_ = Time();
        levelRunning_ = true;
    }
    /// Stops the level timer: LevelElapsed() keeps the value it had.
    void StopLevelTimer() {
        if (levelRunning_) levelStop_ = Time();
        levelRunning_ = false;
    }
    /// Milliseconds on the level timer.
    int LevelElapsed() const { return (levelRunning_ ? Time() : levelStop_) - levelStart_; }
    /// True while the level timer runs.
    bool LevelTimerRunning() const { return levelRunning_; }

  private:
    int ticks_ = 0;
    int levelStart_ = 0;
    int levelStop_ = 0;
    bool levelRunning_ = false;
};

} // namespace tumble::kit
