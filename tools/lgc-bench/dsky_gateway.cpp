#include "tools/lgc-bench/dsky_gateway.hpp"

namespace bench {

DskyGateway::DskyGateway(bus::Bus& b, const std::string& vehicle_prefix)
    : bus_(b), channel_(vehicle_prefix + "_DSKY_KEYS"), clock_(b, "FRAME_CLOCK") {
  bus_.accept_external(channel_);
}

void DskyGateway::step(std::int64_t frame) {
  for (const auto& payload : bus_.take_external(channel_)) {
    // Checked here as any subscriber checks a message; the key codes are the computer's to judge
    // (its adapter refuses a code no key sends, and counts it).
    if (msg_.decode(payload.data(), 0, static_cast<int>(payload.size())) < 0 || msg_.n_keys < 0 || msg_.n_keys > 16) {
      bus_.count_fault(channel_, bus::Fault::undecodable);
      continue;
    }
    msg_.t_ns = clock_.msg().t_ns;
    msg_.frame = frame;
    msg_.seq = ++seq_;
    bus_.publish(channel_, msg_);
    ++taken_;
  }
}

}  // namespace bench
