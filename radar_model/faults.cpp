#include "radar_model/faults.hpp"

namespace radar {

ChannelFaults faults_in_windows(const std::vector<FaultWindow>& faults, FaultChannel channel, sim::time_ns t) {
  ChannelFaults out;
  for (const auto& f : faults) {
    if (!f.active(t) || !f.hits(channel)) continue;
    switch (f.fault_kind()) {
      case FaultKind::kDropout: out.dropout = true; break;
      case FaultKind::kLossOfLock: out.loss_of_lock = true; break;
      case FaultKind::kStuck: out.stuck = true; break;
      case FaultKind::kNoisy: out.noise_factor *= f.noise_factor; break;
    }
  }
  return out;
}

}  // namespace radar
