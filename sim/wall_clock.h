// Wall-clock milliseconds on std::chrono::steady_clock: what the planner's timings (result.json's *_ms
// fields, the SQP's statistics, the arm schedule) are measured in.
#pragma once

#include <chrono>

namespace switchopt {

using WallClock = std::chrono::steady_clock;

// Milliseconds from `t0` to `t1`.
inline double MsBetween(WallClock::time_point t0, WallClock::time_point t1) {
  return std::chrono::duration<double, std::milli>(t1 - t0).count();
}

// Milliseconds from `t0` to now.
inline double MsSince(WallClock::time_point t0) { return MsBetween(t0, WallClock::now()); }

}  // namespace switchopt
