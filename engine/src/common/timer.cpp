#include "tumble/timer.h"

#include <chrono>

namespace tumble {

namespace {
using Clock = std::chrono::steady_clock;
static_assert(Clock::is_steady, "Timer needs a monotonic clock");

std::int64_t Now() {
    return static_cast<std::int64_t>(Clock::now().time_since_epoch().count());
}
} // namespace

Timer::Timer() : start_(Now()) {}

void Timer::Reset() {
    start_ = Now();
}

float Timer::Lap() {
    const std::int64_t now = Now();
    const Clock::duration elapsed(static_cast<Clock::rep>(now - start_));
    start_ = now;
    return std::chrono::duration<float, std::milli>(elapsed).count();
}

float Timer::GetMilliseconds() const {
    const Clock::duration elapsed(static_cast<Clock::rep>(Now() - start_));
    return std::chrono::duration<float, std::milli>(elapsed).count();
}

} // namespace tumble
