#pragma once
// Angles the programs drive the CDUs to, kept in erasable in the CDU counters' own 15-bit two's
// complement form (2^15 counts per revolution), where 180 deg (-16384) exists. As SP
// ones'-complement words (+/-16383) a command at 180 deg is clamped by one count, and each cycle's
// difference then drives one more count: P20's outer gimbal crept 8-13 counts (2.5 mr) that way.
// Shared by P12 and P20, which both drive the error counters by differences from these angles.
#include <cstdint>

#include "lgc/erasable/erasable.hpp"
#include "lgc/io/counters.hpp"

namespace lgc::programs {

inline constexpr std::int32_t kCduCountsPerRev = 32768;

// The short way round between two CDU angles, in counts.
inline std::int32_t wrap_counts(std::int32_t d) {
  d %= kCduCountsPerRev;
  if (d > kCduCountsPerRev / 2) d -= kCduCountsPerRev;
  if (d < -kCduCountsPerRev / 2) d += kCduCountsPerRev;
  return d;
}
inline void put_cdu(Erasable& e, addr::address_t a, std::int32_t counts) {
  e.write(a, static_cast<word_t>(counts & 077777));
}
inline std::int32_t get_cdu(const Erasable& e, addr::address_t a) { return io::cdu_count(e.read(a)); }

}  // namespace lgc::programs
