#pragma once
// One CDU counter channel: an angle becomes counter pulses at 2^15 counts per revolution.
// The angle's count code is floor(angle / (2 pi) * 2^15) mod 2^15 (count k covers
// [k, k+1) counts); each update emits the signed change of the code taken the short way round
// the circle, so the pulses emitted so far always equal the code change: no count is lost and
// the wrap at 360 deg is seamless. Limit: less than half a revolution per update.
// At power-up the LGC's counter is zero: the counter then counts from code 0 to the angle's code
// (the short way), at the CDU's maximum count rate if one is set, after which it reads the angle.
#include <cmath>
#include <cstdint>
#include <limits>

namespace cdu {

inline constexpr std::int32_t kCountsPerRev = 32768;  // 2^15: 39.55 arcsec per count
inline constexpr double kTwoPi = 6.283185307179586476925;

// static_cast<std::int64_t>(std::floor(x)), by truncation and a step down for a negative
// non-integer: a third of the instructions of the inlined SSE2 floor. Equal for every x whose
// floor fits; where it does not (and for NaN) both are the truncating conversion's INT64_MIN.
inline std::int64_t floor_to_int64(double x) {
  std::int64_t k = static_cast<std::int64_t>(x);  // toward zero
  if (x < static_cast<double>(k) && k != std::numeric_limits<std::int64_t>::min()) --k;
  return k;
}

// Count code of an angle, 0 .. 2^15-1.
inline std::int32_t count_code(double angle_rad) {
  const std::int64_t k = floor_to_int64(angle_rad * (kCountsPerRev / kTwoPi));
  return static_cast<std::int32_t>(k & (kCountsPerRev - 1));
}

// Signed difference b - a of two codes, the short way: -2^14 .. 2^14-1.
inline std::int32_t code_delta(std::int32_t a, std::int32_t b) {
  return ((b - a + kCountsPerRev / 2) & (kCountsPerRev - 1)) - kCountsPerRev / 2;
}

class AngleCounter {
 public:
  // Emits the change from the counter's code to the angle's code, at most `max_counts` of it
  // (max_counts < 0: no limit); the rest is emitted on later updates.
  std::int32_t update(double angle_rad, std::int64_t max_counts = -1) {
    std::int32_t d = code_delta(code_, count_code(angle_rad));
    if (max_counts >= 0 && d > max_counts) d = static_cast<std::int32_t>(max_counts);
    if (max_counts >= 0 && d < -max_counts) d = static_cast<std::int32_t>(-max_counts);
    code_ = (code_ + d) & (kCountsPerRev - 1);
    return d;
  }
  // The code the LGC's counter holds (the pulses emitted so far, modulo 2^15).
  std::int32_t code() const { return code_; }

 private:
  std::int32_t code_ = 0;
};

}  // namespace cdu
