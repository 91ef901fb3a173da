#pragma once
// Scripted effector commands for scenarios flown without a computer (engine tests, coasts):
// the scenario's `sequence` applied on the frame that contains each step's time.
#include <string>
#include <vector>

#include "lgcb/effector_cmd_t.hpp"
#include "lgcb/frame_clock_t.hpp"
#include "sim/core/lockstep.hpp"
#include "tools/lgc-bench/scenario.hpp"

namespace bench {

class Sequencer final : public sim::Component {
 public:
  Sequencer(bus::Bus& b, const std::vector<SequenceStep>& steps, sim::time_ns frame_ns);
  std::string_view name() const override { return "sequencer"; }
  bool ready(std::int64_t frame) const override { return clock_.has(frame); }
  void step(std::int64_t frame) override;

 private:
  struct Commanded {
    std::string channel;
    lgcb::effector_cmd_t cmd{};
    bool used = false;
  };
  bus::Bus& bus_;
  sim::Latest<lgcb::frame_clock_t> clock_;
  std::vector<SequenceStep> steps_;
  std::size_t next_step_ = 0;
  sim::time_ns frame_ns_;
  Commanded lem_{"LEM_EFFECTORS"}, csm_{"CSM_EFFECTORS"};
};

}  // namespace bench
