// The aim point program in the LGC (lgc/programs/aimpoint_program.hpp) across a restart: a GOJAM
// in the middle of the search drops its job, restart group 4 re-enters AIMSETUP, and the search
// starts over from the same load. Truth: the same program without the restart gives the same
// words (the load is unchanged), released no earlier than the restart time plus the search's own
// cycles. A bare lgc::Computer with SERVICER on the surface (no PIPA pulses: it stands still).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "lgc/exec/computer.hpp"
#include "lgc/lgc_config.hpp"
#include "lgc/programs/aimpoint_program.hpp"
#include "lgc/programs/servicer.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;

// The Fig. 5.7 geometry (scenarios/r446/fig5_7.yaml): 80 nm circular CSM at phase -2 deg in the
// MCI x-y plane, site at latitude 0.5 deg, injection at 50,000 ft.
lgc::LgcConfig fig57_config() {
  lgc::LgcConfig cfg;
  cfg.programs = {"servicer", "aimpoint"};
  cfg.load.lem_initial = lgc::LemLoad::surface;
  const double r_moon = 1741.6e3, a = r_moon + 80 * 1852.0, vc = std::sqrt(cfg.moon.mu_m3ps2 / a);
  const double ph = -2.0 * kPi / 180, lat = 0.5 * kPi / 180;
  cfg.load.csm.r_mci_m = {a * std::cos(ph), a * std::sin(ph), 0};
  cfg.load.csm.v_mci_mps = {-vc * std::sin(ph), vc * std::cos(ph), 0};
  cfg.load.site_fixed_m = {r_moon * std::cos(lat), 0, r_moon * std::sin(lat)};
  cfg.aimpoint.search.injection_altitude_ft = 50000;
  cfg.aimpoint.choose = lgc::programs::AimpointChoice::above;
  return cfg;
}

struct Outcome {
  lgc::programs::AimpointReadout ro;
  double phi_a = 0, t_ndl_a = 0, t_ldl_b = 0;
  int flag = 0, restarts = 0;
};

Outcome run(double restart_at_s) {
  const lgc::LgcConfig cfg = fig57_config();
  lgc::Computer c(cfg.computer);
  lgc::programs::Servicer servicer(c, cfg);
  servicer.start();
  lgc::programs::AimpointProgram program(c, cfg);
  program.start();
  const sim::time_ns frame = sim::kDefaultFrameNs;
  bool restarted = restart_at_s < 0;
  for (sim::time_ns t = 0; t < sim::from_seconds(900.0) && !program.readout().done; t += frame) {
    if (!restarted && t >= sim::from_seconds(restart_at_s)) {
      c.hardware_restart();
      restarted = true;
    }
    c.run_frame(t, frame);
  }
  Outcome o;
  o.ro = program.readout();
  const lgc::ErasableRegistry& reg = c.registry();
  o.phi_a = lgc::read_dp(c.erasable(), reg.at("PHIA"));
  o.t_ndl_a = lgc::read_dp(c.erasable(), reg.at("TNDLA"));
  o.t_ldl_b = lgc::read_dp(c.erasable(), reg.at("TLDLB"));
  o.flag = static_cast<int>(lgc::read_sp(c.erasable(), reg.at("AIMFLAG")));
  o.restarts = c.restarts().total();
  return o;
}

TEST(NodeAimpointRestart, SearchStartsOverAndGivesTheSameWords) {
  const Outcome plain = run(-1.0);
  const Outcome again = run(100.0);
  std::printf("no restart: started %.2f s, done %.2f s, %lld MCT; GOJAM at 100 s: AIMSETUP again at %.2f s, done "
              "%.2f s (%d restart), %lld MCT after it\n",
              plain.ro.t_start_s, plain.ro.t_done_s, static_cast<long long>(plain.ro.mct), again.ro.t_start_s,
              again.ro.t_done_s, again.restarts, static_cast<long long>(again.ro.mct));
  ASSERT_TRUE(plain.ro.done && again.ro.done);
  EXPECT_EQ(again.restarts, 1);
  EXPECT_EQ(plain.flag, 15);
  EXPECT_EQ(again.flag, 15);
  // Started over after the restart, and not done before a whole search's cycles after it.
  EXPECT_GE(again.ro.t_start_s, 100.0);
  const double search_s = static_cast<double>(plain.ro.mct) * lgc::kMctSeconds;
  EXPECT_GE(again.ro.t_done_s, 100.0 + search_s);
  // Same load, same fixed-point search: the same words.
  EXPECT_EQ(again.phi_a, plain.phi_a);
  EXPECT_EQ(again.t_ndl_a, plain.t_ndl_a);
  EXPECT_EQ(again.t_ldl_b, plain.t_ldl_b);
  EXPECT_EQ(again.ro.chosen, 1);
}

}  // namespace
