#pragma once
// The LEM crew at the abort pushbuttons and the DSKY (crew_config.hpp): watches the LEM's truth
// and the DSKY's display for each action's cue, acts delay_s later, and publishes the buttons
// every frame on LEM_PANEL (lgcb::panel_t) from the first frame, and the DSKY keys on
// LEM_DSKY_KEYS (lgcb::dsky_keys_t) in the frames it keys or changes PRO. Placed after the computers in the lockstep
// order, so the LGC reads a press one frame (10 ms) after the frame it was made in, as it reads
// every discrete: at its next sampling.
//
// In a paced udpm run the crew also keys for a person at the browser DSKY (tools/lgc-dsky,
// docs/lgc-dsky.md): `external_keys` makes the bus hold what an outside process sends on
// LEM_DSKY_KEYS stamped with the run's id (Bus::accept_external), and each step publishes each
// held message as one of the crew's own, in the crew's one `seq` numbering, with the frame's t_ns.
// One numbering on the channel is what the computer's adapter checks (it drops a message whose
// seq is not above the last as a repeat): two publishers each counting from 1 would lose one's
// keys. The log records what the crew published, so such a run replays from its log.
#include <string>
#include <vector>

#include "lgcb/dsky_display_t.hpp"
#include "lgcb/dsky_keys_t.hpp"
#include "lgcb/frame_clock_t.hpp"
#include "lgcb/panel_t.hpp"
#include "lgcb/truth_state_t.hpp"
#include "sim/core/lockstep.hpp"
#include "sim/truth/moon.hpp"
#include "tools/lgc-bench/crew_config.hpp"

namespace bench {

class Crew final : public sim::Component {
 public:
  // `site_radius_m`: the landing site's distance from the Moon's centre (the hover cue's datum).
  // `landing_tig_s`: the landing's TIG on the crew's pad (cue landing_ignition).
  // `external_keys`: also take the LEM_DSKY_KEYS messages from outside the run (see above).
  Crew(bus::Bus& b, const std::vector<CrewAction>& actions, const sim::MoonProfile& moon, double site_radius_m,
       double landing_tig_s, bool external_keys = false);
  std::string_view name() const override { return "crew"; }
  bool ready(std::int64_t frame) const override { return clock_.has(frame) && lem_.has(frame); }
  void step(std::int64_t frame) override;
  std::int64_t external_taken() const { return external_taken_; }

 private:
  struct Pending {
    CrewAction action;
    double press_at_s = -1.0;  // set when the cue is seen
    bool pressed = false;
  };
  bool cue_seen(const CrewAction& a, const lgcb::truth_state_t& s, double t_s) const;
  void publish_keys(std::int64_t frame, const std::vector<std::int8_t>& keys, bool pro);
  void take_external(std::int64_t frame, bool crew_pro);

  bus::Bus& bus_;
  sim::Latest<lgcb::frame_clock_t> clock_;
  sim::Latest<lgcb::truth_state_t> lem_;
  std::vector<Pending> pending_;
  sim::MoonProfile moon_;
  double site_radius_m_;
  double landing_tig_s_;
  bool descent_was_on_ = false;
  bool descent_out_ = false;  // the descent engine stopped while firing (latched)
  lgcb::panel_t panel_{};
  sim::Latest<lgcb::dsky_display_t> dsky_;
  std::vector<std::int8_t> keys_out_;  // keyed this frame
  double pro_until_s_ = -1.0;          // PRO held until then
  bool pro_sent_ = false;
  std::int64_t seq_ = 0;          // the one numbering of LEM_DSKY_KEYS, the crew's and outside keys'
  bool external_keys_ = false;
  bool external_pro_ = false;     // PRO as the last message from outside left it
  std::int64_t external_taken_ = 0;
  lgcb::dsky_keys_t external_msg_{};
};

}  // namespace bench
