#pragma once
// The AOT on the bus (library lgcb::imu_bus): each <V>_AOT_REQUEST (aot_mark_request_t) is
// answered at the next frame with one <V>_AOT_MARK (aot_mark_t) made at that frame's truth
// attitude, or with nothing if the star is out of the detent's field (the crew sees no star).
// Requests with a star or detent out of range are ignored and counted (rejected()).
#include <cstdint>
#include <string>

#include "imu_model/aot.hpp"
#include "lgcb/aot_mark_t.hpp"
#include "lgcb/truth_state_t.hpp"
#include "sim/core/lockstep.hpp"

namespace imu {

class AotComponent final : public sim::Component {
 public:
  AotComponent(bus::Bus& b, const AotConfig& cfg, std::uint64_t scenario_seed, const std::string& vehicle = "LEM");
  std::string_view name() const override { return name_; }
  bool ready(std::int64_t frame) const override { return truth_.has(frame); }
  void step(std::int64_t frame) override;
  long long marks() const { return marks_; }
  long long rejected() const { return rejected_; }

 private:
  bus::Bus& bus_;
  std::string name_, ch_mark_;
  Aot aot_;
  sim::Latest<lgcb::truth_state_t> truth_;
  bool pending_ = false;
  int star_ = 0;
  Detent detent_ = Detent::forward;
  long long marks_ = 0, rejected_ = 0;
  lgcb::aot_mark_t msg_{};
};

}  // namespace imu
