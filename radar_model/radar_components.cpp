#include "radar_model/radar_components.hpp"

#include <algorithm>
#include <cctype>

namespace radar {

namespace {
std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}
}  // namespace

RrComponent::RrComponent(bus::Bus& b, const RrConfig& cfg, std::uint64_t seed, const std::string& vehicle,
                         const std::string& target)
    : bus_(b),
      name_(vehicle + "_RR"),
      ch_antenna_(vehicle + "_RR_ANTENNA"),
      ch_data_(vehicle + "_RR_DATA"),
      rr_(cfg, seed, lower(vehicle) + ".rr"),
      own_(b, vehicle + "_TRUTH"),
      target_(b, target + "_TRUTH") {
  b.subscribe<lgcb::rr_cmd_t>(vehicle + "_RR_CMD", [this](const lgcb::rr_cmd_t& m) {
    cmd_ = from_msg(m);
    cmd_t_ns_ = m.t_ns;
  });
}

void RrComponent::step(std::int64_t) {
  if (cmd_) {
    rr_.command(*cmd_, cmd_t_ns_);
    cmd_.reset();
  }
  const RrOutput o = rr_.update(from_truth(own_.msg()), from_truth_translation(target_.msg()));
  bus_.publish(ch_antenna_, to_msg(o.antenna));
  if (o.reading) bus_.publish(ch_data_, to_msg(*o.reading));
}

LrComponent::LrComponent(bus::Bus& b, const LrConfig& cfg, std::uint64_t seed, const std::string& vehicle)
    : bus_(b),
      name_(vehicle + "_LR"),
      ch_data_(vehicle + "_LR_DATA"),
      lr_(cfg, seed, lower(vehicle) + ".lr"),
      own_(b, vehicle + "_TRUTH") {
  b.subscribe<lgcb::lr_cmd_t>(vehicle + "_LR_CMD", [this](const lgcb::lr_cmd_t& m) {
    cmd_ = from_msg(m);
    cmd_t_ns_ = m.t_ns;
  });
}

void LrComponent::step(std::int64_t) {
  if (cmd_) {
    lr_.command(*cmd_, cmd_t_ns_);
    cmd_.reset();
  }
  const LrOutput o = lr_.update(from_truth(own_.msg()));
  if (o.reading) bus_.publish(ch_data_, to_msg(*o.reading));
}

}  // namespace radar
