// The LGC on the bus without any truth: a feeder publishes FRAME_CLOCK, LEM_IMU and LEM_CDU with
// pulse counts chosen by the test; the downlink's decoded values are checked against what was
// loaded and what was sent (exact numbers worked out by hand below, not read back from the LGC).
// Also: alarms (codes, times), restarts and the duty cycle in the downlink, and that the LGC
// never subscribes to a *_TRUTH channel.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdint>
#include <vector>

#include <lgcb/cdu_pulses_t.hpp>
#include <lgcb/imu_pulses_t.hpp>
#include <lgcb/lgc_downlink_t.hpp>

#include "lgc/lgc_component.hpp"
#include "sim/core/units.hpp"

namespace {

using sim::units::kFtToM;

// FRAME_CLOCK + LEM_IMU (pipa pulses per frame) + LEM_CDU (the pulses of frame 0 bring the CDU
// counters to cdu0; no motion after).
class Feeder final : public sim::Component {
 public:
  Feeder(bus::Bus& b, std::array<int, 3> pipa_per_frame, std::array<int, 3> cdu0)
      : bus_(b), pipa_(pipa_per_frame), cdu0_(cdu0) {}
  std::string_view name() const override { return "feeder"; }
  bool ready(std::int64_t) const override { return true; }
  void step(std::int64_t frame) override {
    lgcb::frame_clock_t c{};
    c.t_ns = frame * sim::kDefaultFrameNs;
    c.frame = frame;
    c.frame_ns = static_cast<std::int32_t>(sim::kDefaultFrameNs);
    bus_.publish("FRAME_CLOCK", c);
    lgcb::imu_pulses_t p{};
    p.t_ns = c.t_ns;
    p.frame = frame;
    p.mode = 3;
    for (int i = 0; i < 3; ++i) p.pipa_pulses[i] = pipa_[i];
    bus_.publish("LEM_IMU", p);
    lgcb::cdu_pulses_t d{};
    d.t_ns = c.t_ns;
    d.frame = frame;
    if (frame == 0)
      for (int i = 0; i < 3; ++i) (cdu0_[i] >= 0 ? d.plus_pulses[i] : d.minus_pulses[i]) = std::abs(cdu0_[i]);
    bus_.publish("LEM_CDU", d);
  }

 private:
  bus::Bus& bus_;
  std::array<int, 3> pipa_, cdu0_;
};

lgc::LgcConfig config() {
  lgc::LgcConfig c = lgc::default_lgc_config();
  // Exact at RN's B24 (LSB 1/16 m) and VN's B7 (LSB 2^-21 m/cs): 1.75e6 m, -250000 m, 375000.5 m;
  // 1638.4 m/s = 16.384 m/cs is not a binary fraction, so it is within half an LSB.
  c.load.lem.r_mci_m = {1.75e6, -2.5e5, 375000.5};
  c.load.lem.v_mci_mps = {1638.4, -100.0, 0.0};
  c.load.csm.r_mci_m = {1.9e6, 0.0, 0.0};
  c.load.csm.v_mci_mps = {0.0, 1600.0, 0.0};
  c.load.csm.epoch_s = 12.5;
  return c;
}

double value(const lgcb::lgc_downlink_t& m, const std::string& name) {
  for (int i = 0; i < m.n_values; ++i)
    if (m.names[i] == name) return m.values[i];
  throw std::runtime_error("no downlink value " + name);
}
std::string unit(const lgcb::lgc_downlink_t& m, const std::string& name) {
  for (int i = 0; i < m.n_values; ++i)
    if (m.names[i] == name) return m.units[i];
  return "";
}

}  // namespace

TEST(NodeDownlink, DecodedValuesMatchLoadAndPulses) {
  bus::Bus b("memq://");
  lgc::LgcComponent lgc_c(b, config());
  // CDU counts small enough that frame 0's 650 increments (650 stolen MCT) leave the first
  // READACCS on tick 0: CDUX 2.197, CDUY -3.296, CDUZ 1.648 deg.
  Feeder feed(b, {3, -2, 0}, {200, -300, 150});
  std::vector<lgcb::lgc_downlink_t> got;
  b.subscribe<lgcb::lgc_downlink_t>("LEM_DOWNLINK", [&](const lgcb::lgc_downlink_t& m) { got.push_back(m); });
  sim::LockstepOptions opt;
  opt.frames = 301;  // 0 .. 3.00 s: one downlink at 0, 1, 2 and 3 s
  sim::run_lockstep(b, {&feed, &lgc_c}, opt);
  b.deliver();
  ASSERT_EQ(got.size(), 4u);
  EXPECT_EQ(got[0].t_ns, 0);
  EXPECT_EQ(got[2].t_ns, 2'000'000'000);
  EXPECT_EQ(got[2].erasable_t_ns, 2'010'000'000);

  // t = 0 (after frame 0): the load itself.
  const auto& m0 = got[0];
  EXPECT_EQ(unit(m0, "RN.x"), "ft");
  EXPECT_EQ(unit(m0, "VN.x"), "fps");
  EXPECT_DOUBLE_EQ(value(m0, "RN.x"), 1.75e6 / kFtToM);
  EXPECT_DOUBLE_EQ(value(m0, "RN.y"), -2.5e5 / kFtToM);
  EXPECT_DOUBLE_EQ(value(m0, "RN.z"), 375000.5 / kFtToM);
  const double vn_lsb_fps = std::ldexp(1.0, -21) * 100.0 / kFtToM;
  EXPECT_NEAR(value(m0, "VN.x"), 1638.4 / kFtToM, 0.5 * vn_lsb_fps);
  EXPECT_NEAR(value(m0, "VN.y"), -100.0 / kFtToM, 0.5 * vn_lsb_fps);
  EXPECT_DOUBLE_EQ(value(m0, "PIPTIME"), 0.0);
  EXPECT_DOUBLE_EQ(value(m0, "RCSM.x"), 1.9e6 / kFtToM);  // B27: LSB 0.5 m, exact
  EXPECT_NEAR(value(m0, "VCSM.y"), 1600.0 / kFtToM, std::ldexp(1.0, -23) * 100.0 / kFtToM);
  EXPECT_DOUBLE_EQ(value(m0, "TCSM"), 12.5);
  EXPECT_DOUBLE_EQ(value(m0, "MODREG"), 0.0);
  EXPECT_EQ(m0.program, 0);

  // t = 2 s: READACCS at tick 200 read the pulses of frames 1..200 (frame 0's were zeroed by
  // the first READACCS at tick 0): 600, -400, 0 cm/s; and the CDUs at their counts. SERVICER,
  // started by it, has not completed yet in this frame (its MCTs span frames): PIPTIME is 0.
  const auto& m2 = got[2];
  EXPECT_DOUBLE_EQ(value(m2, "PIPTIME"), 0.0);
  EXPECT_NEAR(value(m2, "DELV.x"), 6.0 / kFtToM, 1e-12);
  EXPECT_NEAR(value(m2, "DELV.y"), -4.0 / kFtToM, 1e-12);
  EXPECT_DOUBLE_EQ(value(m2, "DELV.z"), 0.0);
  EXPECT_NEAR(value(m2, "CDUTEMP.x"), 200 * 360.0 / 32768, 1e-9);
  EXPECT_NEAR(value(m2, "CDUTEMP.y"), -300 * 360.0 / 32768, 1e-9);
  EXPECT_NEAR(value(m2, "CDUTEMP.z"), 150 * 360.0 / 32768, 1e-9);
  // t = 3 s: SERVICER of the 2 s reading has completed.
  const auto& m3 = got[3];
  EXPECT_DOUBLE_EQ(value(m3, "PIPTIME"), 2.0);
  // UNITX from CDUY (inner) -300 counts and CDUZ (middle) 150 counts, REFSMMAT = identity:
  // (cos i cos m, sin m, -sin i cos m).
  const double in = -300 * 2 * M_PI / 32768, mid = 150 * 2 * M_PI / 32768;
  EXPECT_NEAR(value(m3, "UNITX.x"), std::cos(in) * std::cos(mid), 1e-7);
  EXPECT_NEAR(value(m3, "UNITX.y"), std::sin(mid), 1e-7);
  EXPECT_NEAR(value(m3, "UNITX.z"), -std::sin(in) * std::cos(mid), 1e-7);
  // RN after 2 s: r0 + 2 s (v0 + dv/2) + g t^2/2 with the point-mass g at r0 (|r0| = 1.807e6 m,
  // |g| = 1.50 m/s^2); the change of g over 2 s is below 1 cm here.
  const double r0 = std::sqrt(1.75e6 * 1.75e6 + 2.5e5 * 2.5e5 + 375000.5 * 375000.5);
  const double gx = -4.904e12 * 1.75e6 / (r0 * r0 * r0);
  EXPECT_NEAR(value(m3, "RN.x"), (1.75e6 + 2 * (1638.4 + 3.0) + 0.5 * gx * 4.0) / kFtToM, 0.2 / kFtToM);
  EXPECT_NEAR(value(m3, "VN.x"), (1638.4 + 6.0 + gx * 2.0) / kFtToM, 0.01 / kFtToM);
  // Health: no alarm, no restart; SERVICER's load is small: the duty cycle is well under 10%.
  EXPECT_EQ(m3.alarm_count, 0);
  EXPECT_EQ(m3.n_new_alarms, 0);
  EXPECT_EQ(m3.restarts_software, 0);
  EXPECT_GT(m3.duty_mean, 0.0);
  EXPECT_LT(m3.duty_mean, 0.1);
  EXPECT_GE(m3.duty_last, 0.0);
  EXPECT_LE(m3.duty_last, 1.0);
  std::printf("duty mean %.4f, average %.4f, max %.4f over 3 s\n", m3.duty_mean, m3.duty_average, m3.duty_max);
}

// A Waitlist overflow (1203) from the bench side: the alarm's code and time appear once, in the
// next downlink's new alarms; the software restart is counted; SERVICER (restart groups 1 and 2)
// goes on navigating after it.
TEST(NodeDownlink, AlarmAndRestartReported) {
  bus::Bus b("memq://");
  lgc::LgcComponent lgc_c(b, config());
  Feeder feed(b, {0, 0, 0}, {0, 0, 0});
  std::vector<lgcb::lgc_downlink_t> got;
  b.subscribe<lgcb::lgc_downlink_t>("LEM_DOWNLINK", [&](const lgcb::lgc_downlink_t& m) { got.push_back(m); });
  sim::LockstepOptions opt;
  opt.frames = 601;
  opt.on_frame_done = [&](std::int64_t f) {
    if (f == 250) {  // after frame 250 (2.50 s): fill the Waitlist to overflow
      for (int i = 0; i < 9; ++i) lgc_c.computer().schedule_task(1000 + i, "FILLER", [](lgc::Context&) {});
    }
  };
  sim::run_lockstep(b, {&feed, &lgc_c}, opt);
  b.deliver();
  ASSERT_EQ(got.size(), 7u);
  int reported = 0;
  for (const auto& m : got) {
    for (int i = 0; i < m.n_new_alarms; ++i) {
      ++reported;
      EXPECT_EQ(m.new_alarm_codes[i], 1203);
      EXPECT_EQ(m.t_ns, 3'000'000'000);  // the first list after it
      EXPECT_GE(m.new_alarm_t_ns[i], 2'500'000'000);
      EXPECT_LT(m.new_alarm_t_ns[i], 2'520'000'000);
    }
  }
  EXPECT_EQ(reported, 1);
  EXPECT_EQ(got.back().alarm_count, 1);
  EXPECT_EQ(got.back().last_alarm_code, 1203);
  EXPECT_EQ(got.back().restarts_software, 1);
  // READACCS was re-established by the restart (group 1) and SERVICER keeps cycling: PIPTIME
  // advanced past the restart.
  EXPECT_GT(value(got.back(), "PIPTIME"), 4.0);
}

// The LGC never subscribes to a truth channel. A message that does not decode is dropped and
// counted as undecodable for a subscriber of its channel: garbage on every *_TRUTH channel
// reaches no subscriber and counts nothing, while the same garbage on LEM_IMU (which the LGC
// does read) is counted once. Then the LGC runs with no truth publisher at all (the tests above).
TEST(NodeTruthIsolation, NoTruthSubscription) {
  bus::Bus b("memq://");
  lgc::LgcComponent lgc_c(b, config());
  const std::uint8_t junk[20] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20};
  for (const char* ch : {"LEM_TRUTH", "CSM_TRUTH", "SIM_TRUTH"}) b.publish_raw(ch, junk, sizeof junk);
  EXPECT_NO_THROW(b.deliver());
  EXPECT_EQ(b.faults().total(), 0);
  b.publish_raw("LEM_IMU", junk, sizeof junk);
  EXPECT_NO_THROW(b.deliver());
  EXPECT_EQ(b.faults().count("LEM_IMU", bus::Fault::undecodable), 1);
  EXPECT_EQ(b.faults().total(), 1);
}

// The guidance hook (AVEGEXIT): runs in the SERVICER job after each navigation, sees the state
// just navigated (PIPTIME = the reading's time), and its steps follow one another.
TEST(NodeDownlink, GuidanceRunsAfterEachNavigation) {
  bus::Bus b("memq://");
  lgc::LgcComponent lgc_c(b, config());
  Feeder feed(b, {0, 0, 0}, {0, 0, 0});
  struct Seen {
    double piptime_s;
    sim::time_ns done_ns;
    int step;
  };
  std::vector<Seen> seen;
  const lgc::ErasableVar& piptime = lgc_c.computer().registry().at("PIPTIME");
  lgc_c.servicer()->set_guidance([&](lgc::Context& ctx, int step) {
    lgc::mct::charge(500);  // a guidance step's worth of work
    const double t = lgc::read_dp(ctx.erasable(), piptime) / 100.0;
    ctx.at_completion([&seen, t, step](sim::time_ns done) { seen.push_back({t, done, step}); });
    return step == 0 ? lgc::Step::next(1) : lgc::Step::done();
  });
  sim::LockstepOptions opt;
  opt.frames = 701;  // readings at 2, 4, 6 s (the one at 0 only zeroes the PIPAs)
  sim::run_lockstep(b, {&feed, &lgc_c}, opt);
  ASSERT_EQ(seen.size(), 6u);
  for (int k = 0; k < 3; ++k) {
    const double t = 2.0 * (k + 1);
    EXPECT_EQ(seen[2 * k].step, 0);
    EXPECT_EQ(seen[2 * k + 1].step, 1);
    EXPECT_DOUBLE_EQ(seen[2 * k].piptime_s, t);  // navigation of this reading is done
    EXPECT_GT(seen[2 * k].done_ns, sim::from_seconds(t));
    EXPECT_GT(seen[2 * k + 1].done_ns, seen[2 * k].done_ns);
    EXPECT_LT(seen[2 * k + 1].done_ns, sim::from_seconds(t + 0.2));
  }
}
