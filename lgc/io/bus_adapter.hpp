#pragma once
// The LGC's side of the bus: the only way the world reaches the computer and the computer reaches
// the world. Bus messages become counter increments (which steal cycles) and input channel bits;
// after the frame, output channels and drive counters become bus messages.
//
//   in   <V>_CDU        cdu_pulses_t   PCDU/MCDU on CDUX/Y/Z, OPTX/OPTY (plus, then minus)
//        <V>_IMU        imu_pulses_t   PINC/MINC on PIPAX/Y/Z; IMU mode -> channel 30 bits
//        <V>_RR_DATA    rr_data_t      RNRAD + RADARUPT; channel 33 RR data good / low scale
//        <V>_LR_DATA    lr_data_t      RNRAD + RADARUPT; channel 33 LR data good / scale
//        FRAME_CLOCK    frame_clock_t  the frame to run
//        <V>_UPLINK     uplink_words_t only if uplink: the data link's INLINK words, queued and
//                                      shifted into INLINK with UPRUPT one a frame, in order
//                                      (docs/csm-computer.md). A message with n_words outside
//                                      0..64 is refused whole and counted (uplink_refused).
//        <V>_DSKY_KEYS  dsky_keys_t    only if dsky: each key code to channel 15 + KEYRUPT1, one a
//                                      frame (the keyboard's pace), in press order; PRO held ->
//                                      channel 32 bit 14 (active low). A message with a code the
//                                      DSKY has no key for, or n_keys outside 0..16, is refused
//                                      whole and counted (dsky_rejected); a sequence number that
//                                      repeats or skips is counted (dsky_seq_faults).
//   out  <V>_CDU_DRIVE  cdu_drive_t    drive-counter pulses sent this frame, channel 12 enables
//        <V>_EFFECTORS  effector_cmd_t engine on/off (channel 11) and RCS jets (channels 5, 6),
//                                      the descent throttle (auto_throttle: the THRUST counter's
//                                      pulses summed by the DECA over the manual setting),
//                                      only if publish_effectors (else a sequencer owns them),
//                                      with the attitude command of the latest
//                                      <V>_CDU_ACTUATION (the CDU error-counter drive: the
//                                      attitude at which the gimbals read the commanded angles)
//        <V>_RR_CMD     rr_cmd_t       only if publish_rr_cmd (else nothing commands the RR), from
//                                      the LGC's own outputs each frame:
//                                        mode: channel 12 RR autotrack enable and RR error
//                                        counters enabled -> 3 search about the designation;
//                                        autotrack alone -> 2 auto-track; error counters alone
//                                        -> 1 designate; neither -> 0 off. Antenna mode 1.
//                                        designation: the latest <V>_CDU_ACTUATION rr_designate
//                                        (the CDU drive of OPTX/OPTY), held when not valid.
//                                        read: each rising edge of channel 13 radar activity with
//                                        an RR select code (chan::kRadarSelectRrRange /
//                                        kRadarSelectRrRangeRate) starts one reading: a new
//                                        read_seq. Its rr_data_t answer comes back on
//                                        <V>_RR_DATA as RNRAD + RADARUPT (above).
//        <V>_RR_ANTENNA rr_antenna_t   only if publish_rr_cmd: its data_good discrete -> channel 33
//                                      RR data good every frame (nothing else of it is read)
//        <V>_DSKY_DISPLAY dsky_display_t only if dsky: the last channel-10 word of each relay row,
//                                      channel 11, the lamps; in a frame where any changed and at
//                                      dsky_display_period_s. COMP ACTY is the frame's job
//                                      cycles (the flown Executive lit it out of DUMMYJOB); the
//                                      RESTART lamp lights at a GOJAM and goes out with RSET.
//        <V>_UPLINK_TX  uplink_words_t only if uplink_tx: the words the computer wrote to channel 34
//                                      this frame (its uplink transmitter: each change of the
//                                      channel to a non-zero word is one word sent), in a frame
//                                      that sent any.
//        <V>_LR_CMD     lr_cmd_t       only if publish_lr_cmd (else nothing commands the LR), from
//                                      the LGC's own outputs each frame:
//                                        power_on: always (the LR's power is the crew's switch;
//                                        the LGC has no discrete for it).
//                                        antenna_position: 2 while channel 12 bit 13 (LR
//                                        position 2 command) is set, else 1. The bench's LR moves
//                                        at once (docs/sensors-radar.md) and sends no status
//                                        between readings, so the adapter also sets channel 33's
//                                        LR position 1 / position 2 discretes from it each frame
//                                        (each lr_data_t sets them again from the radar's report).
//                                        read: each rising edge of channel 13 radar activity with
//                                        an LR select code (chan::kRadarSelectLrAltitude, LrVx,
//                                        LrVy, LrVz) starts one reading: a new read_seq, its
//                                        read_quantity 1 altitude, 2 VX, 3 VY, 4 VZ. Its
//                                        lr_data_t answer comes back on <V>_LR_DATA (above).
//
// The radar messages are compiled in when their generated headers exist (the radar engineer's
// lcmtypes); they are not frame-periodic, each new read_seq is one word.
#include <array>
#include <cstdint>
#include <deque>
#include <string>
#include <string_view>

#include <lgcb/cdu_actuation_t.hpp>
#include <lgcb/cdu_pulses_t.hpp>
#include <lgcb/dsky_display_t.hpp>
#include <lgcb/dsky_keys_t.hpp>
#include <lgcb/frame_clock_t.hpp>
#include <lgcb/imu_pulses_t.hpp>

#include "lgc/exec/computer.hpp"
#include "sim/core/bus.hpp"
#include "sim/core/lockstep.hpp"

namespace lgc::io {

struct BusAdapterConfig {
  std::string vehicle = "LEM";
  bool require_cdu = true;          // a frame waits for its <V>_CDU message
  bool require_imu = false;         // a frame waits for its <V>_IMU message
  bool publish_effectors = false;   // the LGC commands engines and jets on <V>_EFFECTORS
  bool ascent_stage = false;        // which LEM engine channel 11's engine-on bit fires
  double descent_throttle = 1.0;    // fraction of full thrust while the descent engine is on
  // The DECA (descent engine control assembly): with auto_throttle, from the first frame the LGC
  // enables the THRUST drive (channel 14 bit 4: P63's ignition, the throttle switched to AUTO),
  // the THRUST counter's pulses move the throttle up from the crew's manual setting
  // throttle_manual_lbf; before that descent_throttle holds (a DOI before the landing burns at
  // it). Luminary THROTTLE: FEXTRA = 4096 pulses = 5.13309e4 N, 2.8173 lbf a pulse.
  bool auto_throttle = false;
  double throttle_manual_lbf = 1050.0;   // the manual throttle's setting the pulses add to (10 %)
  double throttle_full_lbf = 10500.0;    // full thrust: the throttle fraction's denominator
  double thrust_pulse_lbf = 5.13309e4 / 4096.0 / 4.4482216152605;
  bool publish_rr_cmd = false;      // the LGC commands the rendezvous radar on <V>_RR_CMD
  bool publish_lr_cmd = false;      // the LGC commands the landing radar on <V>_LR_CMD
  // The DSKY: keys in from <V>_DSKY_KEYS (channel 15 + KEYRUPT1, PRO on channel 32 bit 14), the
  // display out on <V>_DSKY_DISPLAY (channel 10's relay words and channel 11).
  bool dsky = false;
  double dsky_display_period_s = 1.0;  // the display is published on a change and at this period
  // The data link (docs/csm-computer.md): words in on <V>_UPLINK to INLINK and UPRUPT; words out
  // from channel 34 on <V>_UPLINK_TX.
  bool uplink = false;
  bool uplink_tx = false;

  template <class A>
  void visit(A& a) {
    a.field("vehicle", vehicle, "channel prefix (LEM or CSM)");
    a.field("require_cdu", require_cdu, "wait each frame for the CDU pulses");
    a.field("require_imu", require_imu, "wait each frame for the PIPA pulses");
    a.field("publish_effectors", publish_effectors, "the LGC publishes the effector commands");
    a.field("ascent_stage", ascent_stage, "engine-on fires the ascent engine (else descent)");
    a.field("descent_throttle", descent_throttle, "descent throttle while on [fraction of full]");
    a.check(descent_throttle >= 0.1 && descent_throttle <= 1.0, "must be within 0.1..1.0");
    a.field("auto_throttle", auto_throttle, "the LGC's THRUST pulses set the descent throttle (the DECA) [-]");
    a.field("throttle_manual_lbf", throttle_manual_lbf, "manual throttle setting the THRUST pulses add to [lbf]");
    a.field("throttle_full_lbf", throttle_full_lbf, "full descent thrust (the throttle fraction's 1) [lbf]");
    a.check(throttle_manual_lbf > 0.0 && throttle_manual_lbf < throttle_full_lbf,
            "must satisfy 0 < throttle_manual_lbf < throttle_full_lbf (a throttle range in order)");
    a.field("thrust_pulse_lbf", thrust_pulse_lbf, "thrust change of one THRUST pulse [lbf]");
    a.check(thrust_pulse_lbf > 0.1 && thrust_pulse_lbf < 100.0, "must be within 0.1..100 lbf");
    a.field("publish_rr_cmd", publish_rr_cmd, "the LGC publishes the RR command (mode, designation, reads)");
    a.field("publish_lr_cmd", publish_lr_cmd, "the LGC publishes the LR command (antenna position, reads)");
    a.field("dsky", dsky, "the DSKY: keys on <V>_DSKY_KEYS, display on <V>_DSKY_DISPLAY [-]");
    a.field("dsky_display_period_s", dsky_display_period_s, "DSKY display published at least this often [s]");
    a.check(dsky_display_period_s >= 0.01 && dsky_display_period_s <= 60.0, "must be within 0.01..60 s");
    a.field("uplink", uplink, "the data link's words in on <V>_UPLINK (INLINK, UPRUPT) [-]");
    a.field("uplink_tx", uplink_tx, "channel 34's words out on <V>_UPLINK_TX (the uplink transmitter) [-]");
  }
};

class BusAdapter : public sim::Component {
 public:
  BusAdapter(bus::Bus& b, Computer& c, BusAdapterConfig cfg = {});
  std::string_view name() const override { return name_; }
  bool ready(std::int64_t frame) const override;
  void step(std::int64_t frame) override;
  // DSKY key messages refused (bad code or count), and sequence repeats or gaps.
  int dsky_rejected() const { return dsky_rejected_; }
  int dsky_seq_faults() const { return dsky_seq_faults_; }
  int dsky_keys_delivered() const { return dsky_keys_delivered_; }
  // Uplink messages refused (bad n_words), words shifted into INLINK, words sent on channel 34.
  int uplink_refused() const { return uplink_refused_; }
  int uplink_words_in() const { return uplink_words_in_; }
  int uplink_words_out() const { return uplink_words_out_; }
  const lgcb::dsky_display_t& dsky_display() const { return dsky_msg_; }

 private:
  void publish_outputs(const lgcb::frame_clock_t& clock);
  bool engine_is_ascent() const;  // where channel 11's engine-on goes: the ascent stage alone, or staged
  void publish_rr_cmd(const lgcb::frame_clock_t& clock);
  void publish_lr_cmd(const lgcb::frame_clock_t& clock);
  void on_dsky_keys(const lgcb::dsky_keys_t& m);
  void publish_dsky(const lgcb::frame_clock_t& clock);
  void publish_uplink_tx(const lgcb::frame_clock_t& clock);

  bus::Bus& bus_;
  Computer& computer_;
  BusAdapterConfig cfg_;
  std::string name_;
  // The channels published every frame, named once (the bus remembers an id by its name's string).
  bus::Channel ch_uplink_tx_, ch_dsky_display_, ch_cdu_drive_, ch_effectors_, ch_rr_cmd_, ch_lr_cmd_;
  sim::Latest<lgcb::frame_clock_t> clock_;
  sim::Latest<lgcb::cdu_pulses_t> cdu_;
  sim::Latest<lgcb::imu_pulses_t> imu_;
  sim::Latest<lgcb::cdu_actuation_t> actuation_;
  std::int64_t cdu_applied_ = -1;
  std::int64_t imu_applied_ = -1;
  std::int64_t thrust_pulses_ = 0;  // the DECA's count above the manual setting
  bool auto_engaged_ = false;       // the LGC has driven the THRUST counter (the throttle in AUTO)
  bool staged_ = false;             // the crew pressed ABORT STAGE: the stages are separated
  // RR command state: the designation last valid, the read request counter and its quantity.
  double rr_shaft_cmd_rad_ = 0.0, rr_trunnion_cmd_rad_ = 0.0;
  bool rr_activity_ = false;
  std::int32_t rr_read_seq_ = 0;
  std::int8_t rr_read_quantity_ = 0;
  // LR command state: the read request counter and its quantity (lr_cmd_t's codes).
  bool lr_activity_ = false;
  std::int32_t lr_read_seq_ = 0;
  std::int8_t lr_read_quantity_ = 0;
  // DSKY state: keys waiting for the keyboard, the relay rows, what was last published.
  std::deque<std::uint16_t> keys_;
  std::int64_t last_seq_ = 0;
  int dsky_rejected_ = 0, dsky_seq_faults_ = 0, dsky_keys_delivered_ = 0;
  std::array<std::uint16_t, 12> relay_{};
  bool restart_lamp_ = false;
  int hw_restarts_seen_ = 0;
  sim::time_ns dsky_last_pub_ns_ = -1;
  lgcb::dsky_display_t dsky_msg_{};
  // The data link: words waiting for INLINK, what was counted, the transmitter's message number.
  std::deque<std::uint16_t> uplink_in_;
  int uplink_refused_ = 0, uplink_words_in_ = 0, uplink_words_out_ = 0;
  std::int64_t uplink_tx_seq_ = 0;
};

}  // namespace lgc::io
