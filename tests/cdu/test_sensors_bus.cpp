// Integration: the truth simulation, the IMU and the CDUs as bus components in one lockstep
// node on memq://. The LEM rests at its landing site (default SimConfig), so its accelerometers
// sense the surface reaction (about 1.62 m/s^2 up).
//   - PIPA pulses summed from LEM_IMU equal the truth's sensed velocity change (LEM_TRUTH,
//     dv_sensed_mci_mps; platform on the MCI axes) within one pulse per axis.
//   - An LGC-style coarse-align command on LEM_IMU_CMD slews the gimbals, and the LGC's counters
//     (sum of LEM_CDU pulses) end within one count of the commanded angles.
#include <gtest/gtest.h>

#include <cmath>

#include "cdu/cdu_component.hpp"
#include "imu_model/imu_component.hpp"
#include "sim/truth/truth_component.hpp"

namespace {

struct Observer {
  double dv0[3] = {0, 0, 0}, dv[3] = {0, 0, 0};
  bool have_dv0 = false;
  long long pipa[3] = {0, 0, 0};
  long long cdu[5] = {0, 0, 0, 0, 0};
  long long frames = 0;
  explicit Observer(bus::Bus& b) {
    b.subscribe<lgcb::truth_state_t>("LEM_TRUTH", [this](const lgcb::truth_state_t& m) {
      for (int i = 0; i < 3; ++i) {
        dv[i] = m.dv_sensed_mci_mps[i];
        if (!have_dv0) dv0[i] = dv[i];
      }
      have_dv0 = true;
    });
    b.subscribe<lgcb::imu_pulses_t>("LEM_IMU", [this](const lgcb::imu_pulses_t& m) {
      for (int i = 0; i < 3; ++i) pipa[i] += m.pipa_pulses[i];
      ++frames;
    });
    b.subscribe<lgcb::cdu_pulses_t>("LEM_CDU", [this](const lgcb::cdu_pulses_t& m) {
      for (int i = 0; i < 5; ++i) cdu[i] += m.plus_pulses[i] - m.minus_pulses[i];
    });
  }
};

}  // namespace

TEST(SensorsOnBus, PipaPulsesMatchTruthSensedVelocity) {
  bus::Bus b("memq://");
  const long long frames = 1000;
  sim::TruthComponent truth(b, sim::SimConfig{}, 11, sim::kDefaultFrameNs, frames, {});
  imu::ImuComponent imu_c(b, imu::ImuConfig::perfect(), 11);
  cdu::CduComponent cdu_c(b, cdu::CduConfig{});
  Observer obs(b);
  sim::LockstepOptions opt;
  opt.frames = frames;
  sim::run_lockstep(b, {&truth, &imu_c, &cdu_c}, opt);
  b.deliver();
  EXPECT_EQ(obs.frames, frames);
  double total = 0.0;
  for (int i = 0; i < 3; ++i) {
    const double want = (obs.dv[i] - obs.dv0[i]) / 0.01;
    total += want * want;
    EXPECT_LT(std::fabs(static_cast<double>(obs.pipa[i]) - want), 1.0) << i;
  }
  // ~10 s of the surface reaction, about 1.62 m/s^2: ~1,620 pulses in all.
  EXPECT_GT(std::sqrt(total), 1500.0);
}

TEST(SensorsOnBus, CoarseAlignThroughBusEndsOnCommandedCounts) {
  bus::Bus b("memq://");
  const long long frames = 600;  // 6 s: 45 deg at 10 deg/s takes 4.5 s
  sim::TruthComponent truth(b, sim::SimConfig{}, 12, sim::kDefaultFrameNs, frames, {});
  imu::ImuComponent imu_c(b, imu::ImuConfig::perfect(), 12);
  cdu::CduComponent cdu_c(b, cdu::CduConfig{});
  Observer obs(b);
  lgcb::imu_cmd_t cmd{};
  cmd.mode = 1;  // coarse align
  const int want[3] = {2731, -4096, 1820};  // CDUX outer 30.0, CDUY inner -45, CDUZ middle 20.0 deg
  for (int i = 0; i < 3; ++i) cmd.coarse_align_counts[i] = want[i];
  b.publish("LEM_IMU_CMD", cmd);
  sim::LockstepOptions opt;
  opt.frames = frames;
  sim::run_lockstep(b, {&truth, &imu_c, &cdu_c}, opt);
  b.deliver();
  for (int i = 0; i < 3; ++i) {
    long long d = (obs.cdu[i] - want[i]) % 32768;
    if (d > 16384) d -= 32768;
    if (d < -16384) d += 32768;
    EXPECT_LE(std::llabs(d), 1) << i;
  }
  EXPECT_EQ(obs.cdu[3], 0);
  EXPECT_EQ(obs.cdu[4], 0);
}

// AOT through the bus: a mark request on a star that the landed LEM's forward detent sees is
// answered with one mark whose reticle angles match the truth attitude of that frame; a star
// outside the field gets no mark.
#include "imu_model/aot_component.hpp"
#include "imu_model/star_catalog.hpp"
#include "lgcb/aot_mark_request_t.hpp"

TEST(SensorsOnBus, AotMarkRequestAnsweredWithMark) {
  bus::Bus b("memq://");
  const long long frames = 5;
  sim::TruthComponent truth(b, sim::SimConfig{}, 13, sim::kDefaultFrameNs, frames, {});
  imu::AotComponent aot_c(b, imu::AotConfig{}, 13);
  // Find, from the first truth, a star in the forward detent's field and one outside every detent.
  lgcb::truth_state_t first{};
  bool have_first = false;
  b.subscribe<lgcb::truth_state_t>("LEM_TRUTH", [&](const lgcb::truth_state_t& m) {
    if (!have_first) first = m;
    have_first = true;
  });
  std::vector<lgcb::aot_mark_t> marks;
  b.subscribe<lgcb::aot_mark_t>("LEM_AOT_MARK", [&](const lgcb::aot_mark_t& m) { marks.push_back(m); });
  sim::LockstepOptions opt;
  opt.frames = 1;
  sim::run_lockstep(b, {&truth, &aot_c}, opt);
  ASSERT_TRUE(have_first);
  const Eigen::Quaterniond q(first.q_body_to_mci[0], first.q_body_to_mci[1], first.q_body_to_mci[2],
                             first.q_body_to_mci[3]);
  // Forward detent line of sight from the documented geometry: 45 deg up from +Z toward +X.
  const Eigen::Vector3d los_mci = q * Eigen::Vector3d(std::sqrt(0.5), 0.0, std::sqrt(0.5));
  int in_view = 0, best = 0;
  double best_cos = -2.0;
  for (const auto& s : imu::star_catalog()) {
    const double c = imu::star_direction_mci(s).dot(los_mci);
    if (c > best_cos) {
      best_cos = c;
      best = s.id;
    }
  }
  if (best_cos > std::cos(30.0 * 3.14159265358979323846 / 180.0)) in_view = best;
  if (in_view == 0) GTEST_SKIP() << "no navigation star in the forward detent at this site and time";
  lgcb::aot_mark_request_t req{};
  req.star_id = static_cast<std::int16_t>(in_view);
  req.detent = 2;
  b.publish("LEM_AOT_REQUEST", req);
  req.star_id = 99;  // rejected
  b.publish("LEM_AOT_REQUEST", req);
  b.deliver();
  ASSERT_TRUE(aot_c.ready(0));
  aot_c.step(1);  // the AOT's next step answers (frame 0's truth is still the latest here)
  b.deliver();
  ASSERT_EQ(marks.size(), 1u);
  EXPECT_EQ(marks[0].star_id, in_view);
  EXPECT_EQ(marks[0].detent, 2);
  EXPECT_EQ(aot_c.rejected(), 1);
  // Perfect AOT: the mark's off-axis angle equals the truth angle between star and line of sight.
  const double off = std::atan(std::hypot(std::tan(marks[0].reticle_x_rad), std::tan(marks[0].reticle_y_rad)));
  EXPECT_NEAR(off, std::acos(best_cos), 1e-9);
}

// Two LGC commands in one frame: both torque-pulse counts are applied (their sum), the mode is
// the latest.
TEST(SensorsOnBus, ImuCommandsAccumulateTorquePulses) {
  bus::Bus b("memq://");
  const long long frames = 10;
  sim::TruthComponent truth(b, sim::SimConfig{}, 14, sim::kDefaultFrameNs, frames, {});
  imu::ImuComponent imu_c(b, imu::ImuConfig::perfect(), 14);
  lgcb::imu_cmd_t cmd{};
  cmd.mode = 2;  // fine align
  cmd.gyro_torque_pulses[1] = 120;
  b.publish("LEM_IMU_CMD", cmd);
  cmd.gyro_torque_pulses[1] = 80;
  b.publish("LEM_IMU_CMD", cmd);
  sim::LockstepOptions opt;
  opt.frames = frames;
  sim::run_lockstep(b, {&truth, &imu_c}, opt);
  EXPECT_EQ(imu_c.model().output().mode, imu::Mode::fine_align);
  EXPECT_EQ(imu_c.model().pending_torque_pulses()[1], 0);
  // The SM started on the MCI axes and turned 200 pulses (2^-21 rev each) about Y.
  const Eigen::AngleAxisd aa(imu_c.model().output().q_sm_to_mci);
  EXPECT_NEAR(aa.angle(), 200.0 * 2.0 * 3.14159265358979323846 / 2097152.0, 1e-12);
  EXPECT_NEAR(std::fabs(aa.axis().y()), 1.0, 1e-12);
}
