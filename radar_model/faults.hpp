#pragma once
// Scheduled faults for the radars, configured from the scenario as a list:
//
//   faults:
//     - {kind: dropout, channel: range, start_s: 100, end_s: 110}
//     - {kind: stuck, channel: vx, start_s: 200, end_s: 1.0e9}
//
// kinds:  dropout       data-good false for that channel inside the window
//         loss_of_lock  (RR) tracker breaks lock and cannot reacquire inside the window;
//                       (LR) all beams unlocked
//         stuck         the channel's word freezes at its last value before the window
//         noisy         the channel's random error is multiplied by noise_factor
// channels: RR  range, range_rate, angles, all;   LR  altitude, vx, vy, vz, velocity, all
#include <cstdint>
#include <vector>

#include "sim/core/config.hpp"
#include "sim/core/time.hpp"

namespace radar {

enum class FaultKind : std::int8_t { kDropout, kLossOfLock, kStuck, kNoisy };
constexpr auto enum_names(FaultKind) { return cfg::names("dropout", "loss_of_lock", "stuck", "noisy"); }

// The channel a fault hits: all of them, one of the RR's (range, range_rate, angles) or one of
// the LR's (altitude, vx, vy, vz, velocity = the three beams).
enum class FaultChannel : std::int8_t { all, range, range_rate, angles, altitude, vx, vy, vz, velocity };
constexpr auto enum_names(FaultChannel) {
  return cfg::names("all", "range", "range_rate", "angles", "altitude", "vx", "vy", "vz", "velocity");
}

struct FaultWindow {
  FaultKind kind = FaultKind::kDropout;
  FaultChannel channel = FaultChannel::all;
  double start_s = 0.0;
  double end_s = 0.0;
  double noise_factor = 10.0;

  template <class A>
  void visit(A& a) {
    a.field("kind", kind, "dropout | loss_of_lock | stuck | noisy");
    a.field("channel", channel, "channel the fault hits (see radar_model/faults.hpp)");
    a.field("start_s", start_s, "window start, sim time [s]");
    a.field("end_s", end_s, "window end, sim time [s]");
    a.check(end_s >= start_s, "must not be before start_s");
    a.field("noise_factor", noise_factor, "random-error multiplier for kind noisy [-]");
    a.check(noise_factor >= 0.0, "must not be negative");
  }

  FaultKind fault_kind() const { return kind; }
  bool active(sim::time_ns t) const {
    const double s = sim::to_seconds(t);
    return s >= start_s && s < end_s;
  }
  // True if this window hits `ch` (all hits every channel; for the LR velocity hits vx, vy and
  // vz). `ch` is the channel a reading is on, never all or velocity.
  bool hits(FaultChannel ch) const {
    if (channel == FaultChannel::all || channel == ch) return true;
    return channel == FaultChannel::velocity &&
           (ch == FaultChannel::vx || ch == FaultChannel::vy || ch == FaultChannel::vz);
  }
};

// The faults in force at one instant, for one channel.
struct ChannelFaults {
  bool dropout = false;
  bool loss_of_lock = false;
  bool stuck = false;
  double noise_factor = 1.0;
};

// The faults in force on `channel` at t, from the windows of `faults` (faults.cpp).
ChannelFaults faults_in_windows(const std::vector<FaultWindow>& faults, FaultChannel channel, sim::time_ns t);

// The same; inline so that a radar without scheduled faults (the usual case, asked several
// times a frame) pays no call.
inline ChannelFaults faults_at(const std::vector<FaultWindow>& faults, FaultChannel channel, sim::time_ns t) {
  return faults.empty() ? ChannelFaults{} : faults_in_windows(faults, channel, t);
}

}  // namespace radar
