#pragma once
// The truth simulation on the bus, and the frame master: at frame k it applies the effector
// commands of frame k-1, integrates to t_k, and publishes FRAME_CLOCK and each vehicle's truth,
// and LEM_TOUCHDOWN in a frame where the LEM's landing record changed.
#include <memory>
#include <string>
#include <vector>

#include "lgcb/effector_cmd_t.hpp"
#include "lgcb/frame_clock_t.hpp"
#include "lgcb/touchdown_t.hpp"
#include "lgcb/truth_state_t.hpp"
#include "sim/core/lockstep.hpp"
#include "sim/truth/truth_sim.hpp"

namespace sim {

class TruthComponent final : public Component {
 public:
  // `commanded` lists the effector channels (LEM_EFFECTORS, CSM_EFFECTORS) that some component
  // publishes each frame: the truth waits for each before integrating past that frame.
  TruthComponent(bus::Bus& b, const SimConfig& cfg, std::uint64_t seed, time_ns frame_ns, std::int64_t frames,
                 const std::vector<std::string>& commanded);
  std::string_view name() const override { return "truth"; }
  bool ready(std::int64_t frame) const override;
  void step(std::int64_t frame) override;
  bool impact() const { return impact_; }

 private:
  struct Commander {
    Vehicle vehicle;
    std::unique_ptr<Latest<lgcb::effector_cmd_t>> latest;
  };
  bus::Bus& bus_;
  TruthSim sim_;
  time_ns frame_ns_;
  std::int64_t frames_;
  std::vector<Commander> commanders_;
  lgcb::frame_clock_t clock_{};
  lgcb::truth_state_t truth_{};
  bus::Channel ch_clock_{"FRAME_CLOCK"}, ch_lem_truth_{"LEM_TRUTH"}, ch_csm_truth_{"CSM_TRUTH"};
  bool impact_ = false;
  int touchdown_sent_ = 0;  // the landing record's revision last published
};

}  // namespace sim
