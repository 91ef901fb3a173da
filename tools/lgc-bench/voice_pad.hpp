#pragma once
// The voice link of R-446 9.2.1 / 9.2.3 ("This data is transmitted from the CSM to the LEM by voice
// or data link"; scenario key `voice_pad`, docs/emergency-launch.md "Figs. 9.3/9.4 in the loop"):
// the CSM crew reads the CMC's pad (program cmc_backup_targeting: BGFLAG, BGSEQ, BGTIG, BGDELV,
// BGTARR, BGDVT as the CMC's downlink shows them, in R-446's units) and the LEM crew copies it;
// read_s after the pad first shows, the copy goes out on LEM_VOICE_PAD (lgcb::voice_pad_t) with
// the digits read: Delta V to 0.1 fps, times to 0.01 s. The back-up G&N (sim/backup_gn) takes it.
// Runs after the computers in the lockstep order. Reads nothing but the CMC's downlink.
#include <cstdint>
#include <optional>

#include <lgcb/frame_clock_t.hpp>
#include <lgcb/lgc_downlink_t.hpp>
#include <lgcb/voice_pad_t.hpp>

#include "sim/core/bus.hpp"
#include "sim/core/config.hpp"
#include "sim/core/lockstep.hpp"

namespace bench {

struct VoicePadConfig {
  // From the pad on the CMC's display to the LEM crew's read-back: R-446 gives none; ours, a pad of
  // six numbers read and read back.
  double read_s = 30.0;
  template <class A>
  void visit(A& a) {
    a.field("read_s", read_s, "the pad reaches the LEM this long after the CMC shows it [s]");
    a.check(read_s >= 0.0 && read_s <= 3600.0, "must be within 0..3600 s");
  }
};

// The pad as read off one downlink list (the CMC's words in R-446 units); nullopt when the list
// shows no ready pad (BGFLAG bit 4) or lacks its values.
std::optional<lgcb::voice_pad_t> pad_on_downlink(const lgcb::lgc_downlink_t& m);

class VoicePad final : public sim::Component {
 public:
  VoicePad(bus::Bus& b, const VoicePadConfig& cfg);
  std::string_view name() const override { return "VOICE_PAD"; }
  bool ready(std::int64_t frame) const override { return clock_.has(frame); }
  void step(std::int64_t frame) override;

 private:
  bus::Bus& bus_;
  VoicePadConfig cfg_;
  sim::Latest<lgcb::frame_clock_t> clock_;
  std::optional<lgcb::voice_pad_t> reading_;  // the pad being read, stamped when first seen
  std::int32_t voiced_seq_ = 0;
};

}  // namespace bench
