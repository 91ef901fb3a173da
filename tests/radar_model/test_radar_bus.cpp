// Integration: the truth simulation and the rendezvous radar as bus components in one lockstep
// node on memq://. Default SimConfig: the LEM rests upright at its site (lat 0, lon 0, body +x
// up) with the CSM in an 80 nm circular orbit starting overhead. The RR, in antenna mode 2,
// locks on and answers range and range-rate read requests sent on LEM_RR_CMD; every word
// decodes to the truth range / range rate (from LEM_TRUTH and CSM_TRUTH at the word's sample
// time) within half a bit.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <vector>

#include "radar_model/radar_components.hpp"
#include "radar_model/radar_words.hpp"
#include "sim/truth/truth_component.hpp"

using namespace radar;

TEST(RadarOnBus, RendezvousRadarTracksTheCsmFromTheSurface) {
  bus::Bus b("memq://");
  const long long frames = 1500;
  sim::TruthComponent truth(b, sim::SimConfig{}, 21, sim::kDefaultFrameNs, frames, {});
  RrComponent rr(b, RrConfig{}, 21);  // perfect errors
  rr.model().set_pointing({-90.0 * kPi / 180.0, kPi});  // mode-2 stow: boresight up

  std::map<long long, std::pair<Eigen::Vector3d, Eigen::Vector3d>> lem, csm;  // t_ns -> (r, v)
  auto keep = [](auto& m) {
    return [&m](const lgcb::truth_state_t& s) {
      m[s.t_ns] = {Eigen::Vector3d(s.r_mci_m[0], s.r_mci_m[1], s.r_mci_m[2]),
                   Eigen::Vector3d(s.v_mci_mps[0], s.v_mci_mps[1], s.v_mci_mps[2])};
    };
  };
  b.subscribe<lgcb::truth_state_t>("LEM_TRUTH", keep(lem));
  b.subscribe<lgcb::truth_state_t>("CSM_TRUTH", keep(csm));
  std::vector<lgcb::rr_data_t> data;
  long long locked_frames = 0;
  b.subscribe<lgcb::rr_data_t>("LEM_RR_DATA", [&](const lgcb::rr_data_t& m) { data.push_back(m); });
  b.subscribe<lgcb::rr_antenna_t>("LEM_RR_ANTENNA", [&](const lgcb::rr_antenna_t& m) { locked_frames += m.locked; });

  lgcb::rr_cmd_t cmd{};
  cmd.mode = 2;  // auto-track
  cmd.antenna_mode = 2;
  b.publish("LEM_RR_CMD", cmd);
  sim::LockstepOptions opt;
  opt.frames = frames;
  opt.on_frame_done = [&](std::int64_t k) {
    if (k >= 100 && k % 100 == 0) {  // a reading request every second, alternating
      cmd.t_ns = (k + 1) * sim::kDefaultFrameNs;
      cmd.read_quantity = (k / 100) % 2 ? 1 : 2;
      cmd.read_seq = static_cast<std::int32_t>(k);
      b.publish("LEM_RR_CMD", cmd);
    }
  };
  sim::run_lockstep(b, {&truth, &rr}, opt);
  b.deliver();

  EXPECT_GT(locked_frames, frames - 50);
  ASSERT_GE(data.size(), 12u);
  for (const auto& d : data) {
    ASSERT_TRUE(d.data_good);
    ASSERT_TRUE(lem.count(d.t_sample_ns) && csm.count(d.t_sample_ns));
    const Eigen::Vector3d dr = csm[d.t_sample_ns].first - lem[d.t_sample_ns].first;
    const Eigen::Vector3d dv = csm[d.t_sample_ns].second - lem[d.t_sample_ns].second;
    const double range_ft = dr.norm() / 0.3048, rate_fps = dr.dot(dv) / dr.norm() / 0.3048;
    // 80 nm and more: above the 50 nm switch, so range words are on the high scale.
    if (d.quantity == 1) {
      EXPECT_TRUE(d.range_scale_high);
    }
    if (d.quantity == 1) {
      const double lsb = d.range_scale_high ? 75.04 : 9.38;
      EXPECT_LE(std::abs(d.word * lsb - range_ft), lsb / 2 + 1e-6);
    } else {
      EXPECT_LE(std::abs((17000 - d.word) * 0.6278 - rate_fps), 0.6278 / 2 + 1e-9);
    }
    // Delivered 80 ms after the request (the request frame + 8 frames).
    EXPECT_EQ(d.t_ns - (d.read_seq + 1) * sim::kDefaultFrameNs, 80'000'000);
  }
}

TEST(RadarOnBus, LandingRadarAnswersReadRequestsOnTheBus) {
  // The LR component alone, fed LEM_TRUTH by hand: 1000 m above a flat site at lat 0, lon 0,
  // upright (body x up, body z north), hover antenna position. An altitude read request on
  // LEM_LR_CMD is answered on LEM_LR_DATA 80 ms later with the analytic slant range.
  bus::Bus b("memq://");
  LrConfig cfg;
  cfg.terrain_file = std::string(LGCB_SOURCE_DIR) + "/scenarios/terrain/flat.glb";
  LrComponent lr(b, cfg, 3);
  std::vector<lgcb::lr_data_t> data;
  b.subscribe<lgcb::lr_data_t>("LEM_LR_DATA", [&](const lgcb::lr_data_t& m) { data.push_back(m); });
  const double h = 1000.0, R = cfg.site.radius_m, w = cfg.moon.rate_radps;
  lgcb::lr_cmd_t cmd{};
  cmd.power_on = true;
  cmd.antenna_position = 2;
  cmd.read_quantity = 1;
  cmd.read_seq = 1;
  b.publish("LEM_LR_CMD", cmd);
  for (int k = 0; k <= 10; ++k) {
    const double t = 0.01 * k, a = w * t;  // Moon-fixed x (site up) turned by the rotation
    lgcb::truth_state_t s{};
    s.t_ns = k * sim::kDefaultFrameNs;
    s.frame = k;
    s.r_mci_m[0] = (R + h) * std::cos(a);
    s.r_mci_m[1] = (R + h) * std::sin(a);
    s.v_mci_mps[0] = -(R + h) * w * std::sin(a);
    s.v_mci_mps[1] = (R + h) * w * std::cos(a);
    // body x = up (fixed x), body z = north (fixed z), body y = east (fixed y), all turned by a.
    const Eigen::Quaterniond q(Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()));
    s.q_body_to_mci[0] = q.w();
    s.q_body_to_mci[1] = q.x();
    s.q_body_to_mci[2] = q.y();
    s.q_body_to_mci[3] = q.z();
    b.publish("LEM_TRUTH", s);
    b.deliver();
    ASSERT_TRUE(lr.ready(k));
    lr.step(k);
    b.deliver();
  }
  ASSERT_EQ(data.size(), 1u);
  EXPECT_EQ(data[0].t_ns, 80'000'000);
  EXPECT_TRUE(data[0].range_data_good);
  const double slant_ft = h / 0.9374036070 / 0.3048;  // Luminary HBEAMNB position 2, x component
  EXPECT_LE(std::abs(data[0].word * 1.079 - slant_ft), 1.079 / 2 + 1e-3);
}

// fuzz_decode's smoke (2026-12-25): an LEM_LR_CMD of read_quantity -90 was taken as a pending
// reading, and LandingRadar::read indexed its last-reading table at -90. A command field outside
// the radar's settings is refused where the command arrives (a bad value, dropped and counted by
// the bus); the settings themselves convert.
TEST(RadarCommands, ASettingTheRadarDoesNotHaveIsABadValue) {
  lgcb::rr_cmd_t rr{};
  for (int v : {0, 3}) {
    rr.mode = static_cast<std::int8_t>(v);
    EXPECT_EQ(static_cast<int>(from_msg(rr).mode), v);
  }
  for (int v : {-1, 4}) {
    rr.mode = static_cast<std::int8_t>(v);
    EXPECT_THROW(from_msg(rr), bus::BadValue) << "mode " << v;
  }
  rr.mode = 0;
  for (int v : {-1, 3}) {
    rr.range_scale = static_cast<std::int8_t>(v);
    EXPECT_THROW(from_msg(rr), bus::BadValue) << "range_scale " << v;
  }
  rr.range_scale = 0;
  for (int v : {-1, 3}) {
    rr.read_quantity = static_cast<std::int8_t>(v);
    EXPECT_THROW(from_msg(rr), bus::BadValue) << "rr read_quantity " << v;
  }
  lgcb::lr_cmd_t lr{};
  for (int v : {0, 4}) {
    lr.read_quantity = static_cast<std::int8_t>(v);
    EXPECT_EQ(static_cast<int>(from_msg(lr).read_quantity), v);
  }
  for (int v : {-90, -1, 5}) {
    lr.read_quantity = static_cast<std::int8_t>(v);
    EXPECT_THROW(from_msg(lr), bus::BadValue) << "lr read_quantity " << v;
  }
}

TEST(RadarCommands, ABadLandingRadarCommandIsCountedAndTheRunGoesOn) {
  bus::Bus b("memq://");
  const long long frames = 3;
  sim::TruthComponent truth(b, sim::SimConfig{}, 21, sim::kDefaultFrameNs, frames, {});
  LrConfig cfg;
  cfg.terrain_file = std::string(LGCB_SOURCE_DIR) + "/scenarios/terrain/flat.obj";
  LrComponent lr(b, cfg, 21);
  truth.step(0);
  b.deliver();
  lgcb::lr_cmd_t bad{};
  bad.power_on = true;
  bad.read_quantity = -90;
  b.publish("LEM_LR_CMD", bad);
  EXPECT_NO_THROW(b.deliver());
  EXPECT_EQ(b.faults().count("LEM_LR_CMD", bus::Fault::bad_value), 1);
  EXPECT_NO_THROW(lr.step(0));
}
