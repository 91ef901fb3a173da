#include "lgc/io/bus_adapter.hpp"
#include <algorithm>

#include <lgcb/cdu_drive_t.hpp>
#include <lgcb/effector_cmd_t.hpp>
#if __has_include(<lgcb/rr_data_t.hpp>)
#include <lgcb/rr_data_t.hpp>
#define LGCB_HAVE_RR_DATA 1
#endif
#if __has_include(<lgcb/rr_cmd_t.hpp>) && __has_include(<lgcb/rr_antenna_t.hpp>)
#include <lgcb/rr_antenna_t.hpp>
#include <lgcb/rr_cmd_t.hpp>
#define LGCB_HAVE_RR_CMD 1
#endif
#if __has_include(<lgcb/lr_data_t.hpp>)
#include <lgcb/lr_data_t.hpp>
#define LGCB_HAVE_LR_DATA 1
#endif
#include <lgcb/panel_t.hpp>
#include <lgcb/uplink_words_t.hpp>

#include "lgc/io/dsky_relay.hpp"
#if __has_include(<lgcb/lr_cmd_t.hpp>)
#include <lgcb/lr_cmd_t.hpp>
#define LGCB_HAVE_LR_CMD 1
#endif

namespace lgc::io {
namespace {
// cdu_pulses_t's counter order: CDUX, CDUY, CDUZ, OPTX (RR shaft), OPTY (RR trunnion).
constexpr Counter kCduOrder[5] = {Counter::kCduX, Counter::kCduY, Counter::kCduZ, Counter::kOptX, Counter::kOptY};
constexpr Counter kPipaOrder[3] = {Counter::kPipaX, Counter::kPipaY, Counter::kPipaZ};
}  // namespace

BusAdapter::BusAdapter(bus::Bus& b, Computer& c, BusAdapterConfig cfg)
    : bus_(b), computer_(c), cfg_(std::move(cfg)), name_(cfg_.vehicle + "_LGC"),
      ch_uplink_tx_(cfg_.vehicle + "_UPLINK_TX"), ch_dsky_display_(cfg_.vehicle + "_DSKY_DISPLAY"),
      ch_cdu_drive_(cfg_.vehicle + "_CDU_DRIVE"), ch_effectors_(cfg_.vehicle + "_EFFECTORS"),
      ch_rr_cmd_(cfg_.vehicle + "_RR_CMD"), ch_lr_cmd_(cfg_.vehicle + "_LR_CMD"), clock_(b, "FRAME_CLOCK"),
      cdu_(b, cfg_.vehicle + "_CDU"), imu_(b, cfg_.vehicle + "_IMU"), actuation_(b, cfg_.vehicle + "_CDU_ACTUATION") {
#ifdef LGCB_HAVE_RR_DATA
  bus_.subscribe<lgcb::rr_data_t>(cfg_.vehicle + "_RR_DATA", [this](const lgcb::rr_data_t& m) {
    Channels& ch = computer_.channels();
    ch.set_input(chan::kRrDataGood, m.data_good);
    ch.set_input(chan::kRrRangeLowScale, !m.range_scale_high);
    computer_.radar_word(static_cast<std::uint16_t>(m.word));
  });
#endif
#ifdef LGCB_HAVE_RR_CMD
  // The RR data-good discrete is continuous (channel 33), not only a property of a reading: the
  // radar's per-frame antenna message carries it (its truth fields are not read).
  if (cfg_.publish_rr_cmd)
    bus_.subscribe<lgcb::rr_antenna_t>(cfg_.vehicle + "_RR_ANTENNA", [this](const lgcb::rr_antenna_t& m) {
      computer_.channels().set_input(chan::kRrDataGood, m.data_good);
    });
#endif
#ifdef LGCB_HAVE_LR_DATA
  bus_.subscribe<lgcb::lr_data_t>(cfg_.vehicle + "_LR_DATA", [this](const lgcb::lr_data_t& m) {
    Channels& ch = computer_.channels();
    ch.set_input(chan::kLrRangeDataGood, m.range_data_good);
    ch.set_input(chan::kLrVelocityDataGood, m.velocity_data_good);
    ch.set_input(chan::kLrRangeLowScale, !m.altitude_scale_high);
    ch.set_input(chan::kLrPosition1, m.antenna_position == 1);
    ch.set_input(chan::kLrPosition2, m.antenna_position == 2);
    computer_.radar_word(static_cast<std::uint16_t>(m.word));
  });
#endif
  // The crew's abort pushbuttons (lgcb::panel_t). They latch in; ABORT STAGE also fires the
  // staging sequence: the pyros separate the stages and the engine-on command goes to the ascent
  // engine from then on (the LM's abort stage wiring, outside the LGC).
  // Out until pressed (channel 30 is active low: a bit left at 0 would read as a press).
  computer_.channels().set_input(chan::kAbortWithDescent, false);
  computer_.channels().set_input(chan::kAbortWithAscent, false);
  bus_.subscribe<lgcb::panel_t>(cfg_.vehicle + "_PANEL", [this](const lgcb::panel_t& m) {
    Channels& ch = computer_.channels();
    if (m.abort) ch.set_input(chan::kAbortWithDescent, true);
    if (m.abort_stage) {
      ch.set_input(chan::kAbortWithAscent, true);
      staged_ = true;
    }
  });
  if (cfg_.uplink)
    bus_.subscribe<lgcb::uplink_words_t>(cfg_.vehicle + "_UPLINK", [this](const lgcb::uplink_words_t& m) {
      // Taken whole or not at all; only the first n_words entries are the message's.
      const bool ok = m.n_words >= 0 && m.n_words <= 64 && static_cast<std::size_t>(m.n_words) <= m.word.size();
      if (!ok) {
        ++uplink_refused_;
        return;
      }
      for (int i = 0; i < m.n_words; ++i) uplink_in_.push_back(static_cast<std::uint16_t>(m.word[static_cast<std::size_t>(i)] & 077777));
    });
  if (cfg_.dsky) {
    computer_.channels().set_input(dsky::kProceed, false);  // PRO out until pressed
    bus_.subscribe<lgcb::dsky_keys_t>(cfg_.vehicle + "_DSKY_KEYS", [this](const lgcb::dsky_keys_t& m) { on_dsky_keys(m); });
  }
}

void BusAdapter::on_dsky_keys(const lgcb::dsky_keys_t& m) {
  // A message is taken whole or not at all: a code no DSKY key sends is not a keystroke. Only the
  // first n_keys entries are the message's (LCM's decoder leaves a longer vector from an earlier
  // message as it was when n_keys is 0).
  const std::size_t n = m.n_keys >= 0 ? static_cast<std::size_t>(m.n_keys) : 0;
  bool ok = m.n_keys >= 0 && m.n_keys <= 16 && n <= m.key.size();
  for (std::size_t i = 0; ok && i < n; ++i) ok = dsky::key::valid(m.key[i]);
  if (!ok) {
    ++dsky_rejected_;
    return;
  }
  if (m.seq != last_seq_ + 1) ++dsky_seq_faults_;
  if (m.seq <= last_seq_ && last_seq_ != 0) return;  // a repeat: its keys are already in
  last_seq_ = m.seq;
  for (std::size_t i = 0; i < n; ++i) keys_.push_back(static_cast<std::uint16_t>(m.key[i]));
  computer_.channels().set_input(dsky::kProceed, m.pro);
}

bool BusAdapter::engine_is_ascent() const { return cfg_.ascent_stage || staged_; }

bool BusAdapter::ready(std::int64_t frame) const {
  return clock_.has(frame) && (!cfg_.require_cdu || cdu_.has(frame)) && (!cfg_.require_imu || imu_.has(frame));
}

void BusAdapter::step(std::int64_t frame) {
  const lgcb::frame_clock_t& clock = clock_.msg();
  // Pulses that ended at this frame's start are delivered now; each one steals an MCT. A count
  // of zero (most of a coasting frame's) does nothing, so it is not passed on.
  if (cdu_.frame() == frame && cdu_applied_ != frame) {
    cdu_applied_ = frame;
    const lgcb::cdu_pulses_t& m = cdu_.msg();
    for (int i = 0; i < 5; ++i) {
      if (m.plus_pulses[i] != 0) computer_.pulse(kCduOrder[i], m.plus_pulses[i]);
      if (m.minus_pulses[i] != 0) computer_.pulse(kCduOrder[i], -m.minus_pulses[i]);
    }
  }
  if (imu_.frame() == frame && imu_applied_ != frame) {
    imu_applied_ = frame;
    for (int i = 0; i < 3; ++i)
      if (imu_.msg().pipa_pulses[i] != 0) computer_.pulse(kPipaOrder[i], imu_.msg().pipa_pulses[i]);
    Channels& ch = computer_.channels();
    ch.set_input(chan::kImuOperate, imu_.msg().mode == 3);
    ch.set_input(chan::kImuCage, imu_.msg().mode == 0);
  }
  if (cfg_.dsky && !keys_.empty()) {
    // One keystroke a frame: channel 15 holds one code, and KEYRUPT1 reads it.
    const std::uint16_t k = keys_.front();
    keys_.pop_front();
    computer_.key_code(k);
    ++dsky_keys_delivered_;
    if (k == dsky::key::kRset) restart_lamp_ = false;
  }
  if (!uplink_in_.empty()) {
    // One word a frame: INLINK holds one, and UPRUPT reads it.
    computer_.uplink_word(uplink_in_.front());
    uplink_in_.pop_front();
    ++uplink_words_in_;
  }
  computer_.run_frame(clock.t_ns, clock.frame_ns);
  publish_outputs(clock);
  if (cfg_.dsky) publish_dsky(clock);
  if (cfg_.uplink_tx) publish_uplink_tx(clock);
}

void BusAdapter::publish_uplink_tx(const lgcb::frame_clock_t& clock) {
  lgcb::uplink_words_t m{};
  for (const ChannelEvent& ev : computer_.channels().events())
    if (ev.channel == 034 && ev.new_value != 0) m.word.push_back(static_cast<std::int16_t>(ev.new_value));
  if (m.word.empty()) return;
  m.t_ns = clock.t_ns;
  m.frame = clock.frame;
  m.seq = ++uplink_tx_seq_;
  m.n_words = static_cast<std::int16_t>(m.word.size());
  uplink_words_out_ += m.n_words;
  bus_.publish(ch_uplink_tx_, m);
}

void BusAdapter::publish_dsky(const lgcb::frame_clock_t& clock) {
  const Channels& ch = computer_.channels();
  bool changed = false;
  for (const ChannelEvent& ev : ch.events()) {
    if (ev.channel != chan::kDskyRelay) continue;
    const int row = dsky::select_of(ev.new_value);
    if (row < 1 || row > dsky::kRows) continue;  // relays off (select 0)
    if (relay_[static_cast<std::size_t>(row - 1)] != ev.new_value) changed = true;
    relay_[static_cast<std::size_t>(row - 1)] = ev.new_value;
  }
  if (computer_.restarts().hardware > hw_restarts_seen_) {
    hw_restarts_seen_ = computer_.restarts().hardware;
    restart_lamp_ = true;
  }
  lgcb::dsky_display_t& d = dsky_msg_;
  const std::int16_t ch11 = static_cast<std::int16_t>(ch.read(chan::kDsalmout));
  const bool comp_acty = computer_.duty().last_frame().job > 0;
  changed = changed || ch11 != d.ch11 || comp_acty != d.comp_acty || restart_lamp_ != d.restart;
  const sim::time_ns period = static_cast<sim::time_ns>(cfg_.dsky_display_period_s * 1e9 + 0.5);
  if (!changed && dsky_last_pub_ns_ >= 0 && clock.t_ns < dsky_last_pub_ns_ + period) return;
  dsky_last_pub_ns_ = clock.t_ns;
  d.t_ns = clock.t_ns;
  d.frame = clock.frame;
  for (int i = 0; i < dsky::kRows; ++i) d.relay[i] = static_cast<std::int16_t>(relay_[static_cast<std::size_t>(i)]);
  d.ch11 = ch11;
  const dsky::Decoded x = dsky::decode(relay_);
  d.prog = x.prog;
  d.verb = x.verb;
  d.noun = x.noun;
  d.r1 = x.r1;
  d.r2 = x.r2;
  d.r3 = x.r3;
  d.flash = ch.test(chan::kVerbNounFlash);
  d.comp_acty = comp_acty;
  d.uplink_acty = ch.test(chan::kUplinkActivity);
  d.temp = ch.test(chan::kTempCaution);
  d.key_rel = ch.test(chan::kKeyRelease);
  d.opr_err = ch.test(chan::kOperatorError);
  d.prog_lamp = x.prog_lamp;
  d.restart = restart_lamp_;
  d.stby = false;
  d.gimbal_lock = x.gimbal_lock;
  d.no_att = x.no_att;
  d.tracker = x.tracker;
  d.alt = x.alt;
  d.vel = x.vel;
  bus_.publish(ch_dsky_display_, d);
}

void BusAdapter::publish_outputs(const lgcb::frame_clock_t& clock) {
  const Channels& ch = computer_.channels();
  lgcb::cdu_drive_t d{};
  d.t_ns = clock.t_ns;
  d.frame = clock.frame;
  d.attitude_drive_enabled = ch.test(chan::kEnableImuErrorCounters);
  d.attitude_error_counts[0] = computer_.take_drive_pulses(Counter::kCduXCmd);
  d.attitude_error_counts[1] = computer_.take_drive_pulses(Counter::kCduYCmd);
  d.attitude_error_counts[2] = computer_.take_drive_pulses(Counter::kCduZCmd);
  d.rr_drive_enabled = ch.test(chan::kEnableRrErrorCounters);
  d.rr_error_counts[0] = computer_.take_drive_pulses(Counter::kOptXCmd);
  d.rr_error_counts[1] = computer_.take_drive_pulses(Counter::kOptYCmd);
  bus_.publish(ch_cdu_drive_, d);
  if (cfg_.publish_rr_cmd) publish_rr_cmd(clock);
  if (cfg_.publish_lr_cmd) publish_lr_cmd(clock);

  if (!cfg_.publish_effectors) return;
  lgcb::effector_cmd_t e{};
  e.t_ns = clock.t_ns;
  e.frame = clock.frame;
  const bool on = ch.test(chan::kEngineOn) && !ch.test(chan::kEngineOff);
  // Channel 11's engine-on bit: on the LEM the ascent or the descent engine (the stage wiring);
  // on the CSM (bus.vehicle CSM) the service propulsion system, its only main engine (R-446 9.3.2:
  // "the service module propulsion system (SPS) must make all midcourse and terminal velocity
  // corrections").
  const bool csm = cfg_.vehicle == "CSM";
  e.ascent_engine_on = on && !csm && engine_is_ascent();
  e.descent_engine_on = on && !csm && !engine_is_ascent();
  e.sps_on = on && csm;
  e.stage = staged_;
  e.descent_throttle = cfg_.descent_throttle;
  if (cfg_.auto_throttle) {
    thrust_pulses_ += computer_.take_drive_pulses(Counter::kThrust);
    if (ch.test(chan::kDriveThrust)) auto_engaged_ = true;
  }
  if (auto_engaged_) {
    const double lbf = cfg_.throttle_manual_lbf + static_cast<double>(thrust_pulses_) * cfg_.thrust_pulse_lbf;
    e.descent_throttle = std::clamp(lbf / cfg_.throttle_full_lbf, 0.0, 1.0);  // the throttle's stops
  }
  e.rcs_jets = static_cast<std::int32_t>(ch.read(05) & 0377) | static_cast<std::int32_t>((ch.read(06) & 0377) << 8);
  // The attitude loop is outside the LGC here: the truth slews to the attitude the CDU drive
  // commands (cdu_actuation_t), at the vehicle's rate limit.
  const lgcb::cdu_actuation_t& act = actuation_.msg();
  e.attitude_cmd_valid = actuation_.has(0) && act.attitude_cmd_valid;
  if (e.attitude_cmd_valid) {
    for (int i = 0; i < 4; ++i) e.q_cmd_body_to_mci[i] = act.q_cmd_body_to_mci[i];
  } else {
    e.q_cmd_body_to_mci[0] = 1.0;
  }
  bus_.publish(ch_effectors_, e);
}

void BusAdapter::publish_rr_cmd([[maybe_unused]] const lgcb::frame_clock_t& clock) {
#ifdef LGCB_HAVE_RR_CMD
  const Channels& ch = computer_.channels();
  const lgcb::cdu_actuation_t& act = actuation_.msg();
  if (actuation_.has(0) && act.rr_designate_valid) {
    rr_shaft_cmd_rad_ = act.rr_shaft_cmd_rad;
    rr_trunnion_cmd_rad_ = act.rr_trunnion_cmd_rad;
  }
  // A read starts on the activity bit's rising edge (the program raises it, RADARUPT's handler
  // drops it), for the RR quantity the select bits name.
  const bool activity = ch.test(chan::kRadarActivity);
  const int select = ch.read(chan::kChan13) & chan::kRadarSelectMask;
  if (activity && !rr_activity_ && (select == chan::kRadarSelectRrRange || select == chan::kRadarSelectRrRangeRate)) {
    ++rr_read_seq_;
    rr_read_quantity_ = static_cast<std::int8_t>(select == chan::kRadarSelectRrRange ? 1 : 2);
  }
  rr_activity_ = activity;
  const bool track = ch.test(chan::kRrAutotrackEnable), designate = ch.test(chan::kEnableRrErrorCounters);
  lgcb::rr_cmd_t c{};
  c.t_ns = clock.t_ns;
  c.mode = static_cast<std::int8_t>(track ? (designate ? 3 : 2) : (designate ? 1 : 0));
  c.antenna_mode = 1;
  c.shaft_cmd_rad = rr_shaft_cmd_rad_;
  c.trunnion_cmd_rad = rr_trunnion_cmd_rad_;
  c.range_scale = 0;
  c.read_quantity = rr_read_quantity_;
  c.read_seq = rr_read_seq_;
  bus_.publish(ch_rr_cmd_, c);
#endif
}

void BusAdapter::publish_lr_cmd([[maybe_unused]] const lgcb::frame_clock_t& clock) {
#ifdef LGCB_HAVE_LR_CMD
  Channels& ch = computer_.channels();
  // As for the RR: a read starts on the activity bit's rising edge, for the LR quantity the
  // select bits name (an RR code starts no LR reading). The edge is this adapter's own view of
  // the bit, so an RR read and an LR read never share one.
  const bool activity = ch.test(chan::kRadarActivity);
  const int select = ch.read(chan::kChan13) & chan::kRadarSelectMask;
  if (activity && !lr_activity_ && select >= chan::kRadarSelectLrAltitude && select <= chan::kRadarSelectLrVz) {
    ++lr_read_seq_;
    lr_read_quantity_ = static_cast<std::int8_t>(1 + select - chan::kRadarSelectLrAltitude);
  }
  lr_activity_ = activity;
  const std::int8_t position = ch.test(chan::kLrPosition2Command) ? 2 : 1;
  // The bench's LR takes the position at once and reports it only with a reading: the discretes
  // follow the command (bus_adapter.hpp).
  ch.set_input(chan::kLrPosition1, position == 1);
  ch.set_input(chan::kLrPosition2, position == 2);
  lgcb::lr_cmd_t c{};
  c.t_ns = clock.t_ns;
  c.power_on = true;
  c.antenna_position = position;
  c.read_quantity = lr_read_quantity_;
  c.read_seq = lr_read_seq_;
  bus_.publish(ch_lr_cmd_, c);
#endif
}

}  // namespace lgc::io
