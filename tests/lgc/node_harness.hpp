#pragma once
// A one-process lockstep node for the LGC integration tests: truth sim, IMU, CDU, the LGC, and a
// scripted effector publisher (the test's stand-in for a guidance program), all on memq://.
// Samples the truth and the LGC's navigated state at every READACCS time (frames multiple of
// the SERVICER period).
#include <Eigen/Geometry>

#include <cmath>
#include <vector>

#include <lgcb/effector_cmd_t.hpp>
#include <lgcb/truth_state_t.hpp>

#include "cdu/cdu_component.hpp"
#include "imu_model/imu_component.hpp"
#include "lgc/lgc_component.hpp"
#include "sim/truth/initial_state.hpp"
#include "sim/truth/moon.hpp"
#include "sim/truth/truth_component.hpp"
#include "tools/ground/scenario_load.hpp"

namespace node_test {

// Publishes LEM_EFFECTORS every frame: the ascent engine on over [on_s, off_s).
class ScriptedEffectors final : public sim::Component {
 public:
  ScriptedEffectors(bus::Bus& b, double on_s, double off_s, std::array<double, 4> q)
      : bus_(b), clock_(b, "FRAME_CLOCK"), on_ns_(sim::from_seconds(on_s)), off_ns_(sim::from_seconds(off_s)), q_(q) {}
  std::string_view name() const override { return "script"; }
  bool ready(std::int64_t frame) const override { return clock_.has(frame); }
  void step(std::int64_t frame) override {
    lgcb::effector_cmd_t e{};
    e.t_ns = clock_.msg().t_ns;
    e.frame = frame;
    e.ascent_engine_on = e.t_ns >= on_ns_ && e.t_ns < off_ns_;
    e.descent_throttle = 1.0;
    e.attitude_cmd_valid = true;  // hold the initial attitude
    for (int i = 0; i < 4; ++i) e.q_cmd_body_to_mci[i] = q_[i];
    bus_.publish("LEM_EFFECTORS", e);
  }

 private:
  bus::Bus& bus_;
  sim::Latest<lgcb::frame_clock_t> clock_;
  sim::time_ns on_ns_, off_ns_;
  std::array<double, 4> q_;
};

struct Sample {
  Eigen::Vector3d r, v;
};
struct Compared {
  double t_s;
  double dr_m, dv_mps;          // LGC (fixed) - truth
  double ref_dr_m, ref_dv_mps;  // double instance - truth
  double fx_ref_dr_m, fx_ref_dv_mps;  // fixed - double
  double body_x_err_rad;        // UNITX vs truth body +X
  Eigen::Vector3d dr_vec, r_truth, v_truth;  // LGC (fixed) - truth; the truth state
};

struct RunOptions {
  sim::SimConfig sim;
  lgc::LgcConfig lgc = lgc::default_lgc_config();
  double duration_s = 60;
  double burn_on_s = 1e9, burn_off_s = 1e9;
  std::array<double, 4> q_body_to_mci{1, 0, 0, 0};
  std::uint64_t seed = 7;
  std::int64_t hardware_restart_after_frame = -1;  // GOJAM at the start of the next frame
};

struct RunResult {
  std::vector<Compared> samples;  // at every SERVICER cycle
  lgc::Telemetry telemetry;
  std::vector<lgc::RestartRecord> restarts;
  double duty_max = 0;
  int cycles = 0;
};

inline Eigen::Vector3d vec(const double* a) { return {a[0], a[1], a[2]}; }

inline RunResult run_node(RunOptions o) {
  bus::Bus b("memq://");
  const std::int64_t frames = static_cast<std::int64_t>(std::llround(o.duration_s * 100.0)) + 1;
  o.sim.lem.attitude.q_body_to_mci = o.q_body_to_mci;
  sim::TruthComponent truth(b, o.sim, o.seed, sim::kDefaultFrameNs, frames, {"LEM_EFFECTORS"});
  imu::ImuComponent imu_c(b, imu::ImuConfig::perfect(), o.seed);
  cdu::CduComponent cdu_c(b, cdu::CduConfig{});
  o.lgc.servicer.reference_shadow = true;
  lgc::LgcComponent lgc_c(b, o.lgc);
  ScriptedEffectors script(b, o.burn_on_s, o.burn_off_s, o.q_body_to_mci);

  // Every frame's truth (a restart re-times READACCS off the even-second grid).
  std::vector<Sample> truth_at(static_cast<std::size_t>(frames));
  std::vector<Eigen::Quaterniond> q_at(static_cast<std::size_t>(frames));
  b.subscribe<lgcb::truth_state_t>("LEM_TRUTH", [&](const lgcb::truth_state_t& m) {
    const auto k = static_cast<std::size_t>(m.frame);
    truth_at[k] = {vec(m.r_mci_m), vec(m.v_mci_mps)};
    q_at[k] = Eigen::Quaterniond(m.q_body_to_mci[0], m.q_body_to_mci[1], m.q_body_to_mci[2], m.q_body_to_mci[3]);
  });
  RunResult res;
  double last_t = -1;
  const lgc::ErasableVar& unitx = lgc_c.computer().registry().at("UNITX");
  sim::LockstepOptions opt;
  opt.frames = frames;
  opt.on_frame_done = [&](std::int64_t frame) {
    if (frame == o.hardware_restart_after_frame) lgc_c.computer().hardware_restart();
    const lgc::programs::NavReadout s = lgc_c.servicer()->state();
    const auto ref = lgc_c.servicer()->reference();
    if (s.t_s == last_t || !ref || ref->t_s != s.t_s) return;
    last_t = s.t_s;
    const auto f = static_cast<std::int64_t>(std::llround(s.t_s * 100.0));
    if (f < 0 || f >= frames) return;
    const Sample* truth = &truth_at[static_cast<std::size_t>(f)];
    const Eigen::Vector3d r = vec(s.r_mci_m), v = vec(s.v_mci_mps);
    const Eigen::Vector3d rr = vec(ref->r_mci_m), rv = vec(ref->v_mci_mps);
    Eigen::Vector3d ux;
    for (int i = 0; i < 3; ++i) ux[i] = lgc::read_dp(lgc_c.computer().erasable(), unitx, i);
    const Eigen::Vector3d bx = q_at[static_cast<std::size_t>(f)] * Eigen::Vector3d::UnitX();
    res.samples.push_back({s.t_s, (r - truth->r).norm(), (v - truth->v).norm(), (rr - truth->r).norm(),
                           (rv - truth->v).norm(), (r - rr).norm(), (v - rv).norm(),
                           std::acos(std::clamp(ux.normalized().dot(bx), -1.0, 1.0)), r - truth->r,
                           truth->r, truth->v});
  };
  sim::run_lockstep(b, {&truth, &imu_c, &cdu_c, &lgc_c, &script}, opt);
  res.telemetry = lgc_c.computer().telemetry();
  res.restarts = lgc_c.computer().restart_log();
  res.duty_max = lgc_c.duty_max();
  res.cycles = lgc_c.servicer()->cycles();
  return res;
}

// The LGC's pre-launch load for a LEM in the orbit the scenario starts it in: the ground's
// state vector (the scenario's, computed here as the ground would: not read from the truth).
inline void load_orbit(RunOptions& o) {
  o.sim.lem.initial = sim::LemInitial::orbit;
  o.sim.lem.staged = true;
  o.sim.lem.thrust_termination_sigma_fps = 0.0;
  o.sim.csm.enabled = false;
  ground::apply_scenario_load(o.lgc, o.sim, imu::ImuConfig::perfect().initial_q_sm_to_mci);
}

}  // namespace node_test
