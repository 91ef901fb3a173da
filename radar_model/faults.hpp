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
#include <string>
#include <vector>

#include "sim/core/time.hpp"

namespace radar {

enum class FaultKind { kDropout, kLossOfLock, kStuck, kNoisy };

struct FaultWindow {
  std::string kind = "dropout";
  std::string channel = "all";
  double start_s = 0.0;
  double end_s = 0.0;
  double noise_factor = 10.0;

  template <class A>
  void visit(A& a) {
    a.field("kind", kind, "dropout | loss_of_lock | stuck | noisy");
    a.check(kind == "dropout" || kind == "loss_of_lock" || kind == "stuck" || kind == "noisy",
            "must be one of dropout, loss_of_lock, stuck, noisy");
    a.field("channel", channel, "channel the fault hits (see radar_model/faults.hpp)");
    a.field("start_s", start_s, "window start, sim time [s]");
    a.field("end_s", end_s, "window end, sim time [s]");
    a.check(end_s >= start_s, "must not be before start_s");
    a.field("noise_factor", noise_factor, "random-error multiplier for kind noisy [-]");
    a.check(noise_factor >= 0.0, "must not be negative");
  }

  FaultKind fault_kind() const;
  bool active(sim::time_ns t) const {
    const double s = sim::to_seconds(t);
    return s >= start_s && s < end_s;
  }
  // True if this window hits `ch` ("all" hits every channel; for the LR "velocity" hits
  // vx, vy and vz).
  bool hits(const std::string& ch) const;
};

// The faults in force at one instant, for one channel.
struct ChannelFaults {
  bool dropout = false;
  bool loss_of_lock = false;
  bool stuck = false;
  double noise_factor = 1.0;
};

ChannelFaults faults_at(const std::vector<FaultWindow>& faults, const std::string& channel,
                        sim::time_ns t);

}  // namespace radar
