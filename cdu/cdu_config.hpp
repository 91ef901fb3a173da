#pragma once
// CDU configuration (scenario key `lem.cdu`).
//
// Presets: `perfect` and `r446_fig6_17` are the same CDU (R-446 Vol. II names no CDU error;
// the CDUs quantize to 2^15 counts per revolution and carry every count). The fault and the
// drive rate below are independent of the preset.
//
// RR flood fault (Apollo 11 RR CDU phase mismatch). Eyles (AAS 04-064) reports that the fault
// "stole approximately 13% of the computer's duty cycle". Each counter pulse costs one MCT
// (11.71875 us, 85,333.3 per second), so 13% is 0.13 * 85,333.3 = 11,093 pulses/s over the two
// RR counters (OPTX shaft, OPTY trunnion): 5,547 pulses/s per counter, the default. (The often
// quoted 6,400 pulses/s, unverified here, taken per counter would steal 2 * 6,400 / 85,333.3 =
// 15.0%; set rr_flood_rate_pps to reproduce that instead.) The flood alternates +1, -1, +1, ... on each
// counter, so the angle the LGC reads only dithers by one count: the cost is real, the net
// angle change is zero.
#include <array>
#include <cstdint>
#include <string>

#include "sim/core/config.hpp"

namespace cdu {

// Channel faults (issue 4 item 6), per counter (CDUX, CDUY, CDUZ, OPTX, OPTY). A stuck counter
// emits nothing while stuck and catches up when released (the CDU re-tracks its angle); a noisy
// one has N(0, sigma^2) added to its angle each frame before quantization, so its pulses jitter
// but still sum to the (noisy) angle's change.
struct CduFaultConfig {
  std::array<bool, 5> stuck{false, false, false, false, false};
  std::array<double, 5> noise_arcsec{0.0, 0.0, 0.0, 0.0, 0.0};

  template <class A>
  void visit(A& a) {
    a.field("stuck", stuck, "counters CDUX, CDUY, CDUZ, OPTX, OPTY stuck");
    a.field("noise_arcsec", noise_arcsec, "angle noise per counter, 1-sigma per frame [arcsec]");
    bool ok = true;
    for (double v : noise_arcsec) ok = ok && v >= 0.0;
    a.check(ok, "must be >= 0");
  }
};

// The CDU's preset (CduConfig::preset): R-446 gives no CDU error, so both are error-free.
enum class CduPreset : std::int8_t { perfect, r446_fig6_17 };
constexpr auto enum_names(CduPreset) { return cfg::names("perfect", "r446_fig6_17"); }

struct CduConfig {
  CduPreset preset = CduPreset::perfect;
  bool rr_flood_fault = false;            // fault on from rr_flood_start_s
  double rr_flood_start_s = 0.0;          // sim time the fault starts [s]
  double rr_flood_rate_pps = 5547.0;      // flood pulses per second, per RR counter
  // Error-counter drain rate: counts from the LGC's drive reach the commanded angle at most this
  // fast, per counter. 3,200 pulses/s is the AGC's CDU drive pulse rate as recalled (AGC interface
  // documentation, not R-446): 35.2 deg/s at 2^15 counts per revolution.
  double drive_rate_pps = 3200.0;
  // Maximum count rate of each CDU's digital output (0: unlimited). A counter whose angle moves
  // faster lags and catches up; no count is lost. Assumption: 6,400 counts/s (70 deg/s), the CDU
  // rate usually quoted in Apollo 11 accounts; R-446 gives none. It also bounds the power-up
  // count from zero to the angle: at most 16,384 counts, 2.56 s, 7.5% of the LGC's cycles.
  double max_count_rate_pps = 6400.0;
  CduFaultConfig faults;

  template <class A>
  void visit(A& a) {
    a.field("preset", preset, "perfect | r446_fig6_17 (identical: R-446 gives no CDU error)");
    a.field("rr_flood_fault", rr_flood_fault, "Apollo 11 RR CDU phase-mismatch flood on");
    a.field("rr_flood_start_s", rr_flood_start_s, "sim time the flood starts [s]");
    a.check(rr_flood_start_s >= 0.0, "must be >= 0");
    a.field("rr_flood_rate_pps", rr_flood_rate_pps, "flood pulses per second per RR counter");
    a.check(rr_flood_rate_pps >= 0.0 && rr_flood_rate_pps <= 100000.0, "must be in [0, 100000]");
    a.field("drive_rate_pps", drive_rate_pps, "CDU error-counter drive rate [pulse/s]");
    a.check(drive_rate_pps > 0.0, "must be positive");
    a.field("max_count_rate_pps", max_count_rate_pps, "CDU maximum count rate per counter, 0 unlimited [count/s]");
    a.check(max_count_rate_pps >= 0.0, "must be >= 0");
    a.child("faults", faults);
  }
};

}  // namespace cdu
