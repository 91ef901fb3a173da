#pragma once
// Sim time for the whole bench: an integer count of nanoseconds since scenario start.
// Integer time keeps runs bit-reproducible; doubles appear only at the edges (integrator, reports).
#include <cstdint>

namespace sim {

using time_ns = std::int64_t;

inline constexpr time_ns kNsPerSecond = 1'000'000'000;
inline constexpr time_ns kNsPerCentisecond = 10'000'000;
// One AGC TIME3 tick, and the default bench frame.
inline constexpr time_ns kDefaultFrameNs = kNsPerCentisecond;

// Division, not multiplication by 1e-9, so whole seconds and centiseconds come out exact.
constexpr double to_seconds(time_ns t) { return static_cast<double>(t) / 1e9; }
// Rounds to the nearest nanosecond.
constexpr time_ns from_seconds(double s) {
  const double ns = s * 1e9;
  return static_cast<time_ns>(ns < 0 ? ns - 0.5 : ns + 0.5);
}
// LCM log event timestamps are microseconds: the log is stamped with sim time.
constexpr std::int64_t to_log_us(time_ns t) { return t / 1000; }

}  // namespace sim
