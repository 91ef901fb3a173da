#pragma once
// Closed-loop powered ascent for the acceptance tests: the E guidance (either arithmetic) flies
// the truth simulation with perfect navigation (the truth state, as the LGC's SERVICER would have
// it with error-free sensors), commanding attitude and the ascent engine through
// lgcb::effector_cmd_t every 2 s guidance cycle. Measures the injection state and the coast to the
// aim point.
#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <array>
#include <vector>

#include "tools/ground/ascent_case.hpp"
#include "lgc/guidance/ascent_intercept.hpp"
#include "lgc/guidance/ascent_targets.hpp"
#include "lgc/guidance/e_guidance.hpp"
#include "lgc/mct.hpp"
#include "sim/truth/truth_sim.hpp"
#include "sim/core/units.hpp"

namespace ascent_test {

namespace fx = lgc::fixed;
namespace lg = lgc::guidance;
using Eigen::Vector3d;

using sim::units::kFtToM;
inline constexpr double kDeg = std::numbers::pi / 180.0;

// ---- an independent double-precision Lambert (universal variables, bisection on z) ----------
// Test-side only: the ascent-to-intercept targeting uses it until lgc/orbit's Lambert lands.
inline double stumpff_c(double z) {
  if (z > 1e-8) return (1 - std::cos(std::sqrt(z))) / z;
  if (z < -1e-8) return (std::cosh(std::sqrt(-z)) - 1) / (-z);
  return 0.5 - z / 24;
}
inline double stumpff_s(double z) {
  if (z > 1e-8) { const double s = std::sqrt(z); return (s - std::sin(s)) / (s * s * s); }
  if (z < -1e-8) { const double s = std::sqrt(-z); return (std::sinh(s) - s) / (s * s * s); }
  return 1.0 / 6 - z / 120;
}
// Velocity at r1 for the single-revolution transfer to r2 in time t, prograde about n.
inline Vector3d lambert_v1(const Vector3d& r1, const Vector3d& r2, double t, const Vector3d& n, double mu) {
  const double r1n = r1.norm(), r2n = r2.norm();
  double dth = std::acos(std::clamp(r1.dot(r2) / (r1n * r2n), -1.0, 1.0));
  if (r1.cross(r2).dot(n) < 0) dth = 2 * std::numbers::pi - dth;
  const double a = std::sin(dth) * std::sqrt(r1n * r2n / (1 - std::cos(dth)));
  auto y = [&](double z) { return r1n + r2n + a * (z * stumpff_s(z) - 1) / std::sqrt(stumpff_c(z)); };
  auto f = [&](double z) {
    const double yy = y(z);
    return std::pow(yy / stumpff_c(z), 1.5) * stumpff_s(z) + a * std::sqrt(yy) - std::sqrt(mu) * t;
  };
  double lo = -4 * std::numbers::pi * std::numbers::pi, hi = 4 * std::numbers::pi * std::numbers::pi * 0.9999;
  while (y(lo) < 0) lo += 0.01;
  for (int i = 0; i < 200; ++i) {
    const double m = 0.5 * (lo + hi);
    (f(m) > 0 ? hi : lo) = m;
  }
  const double yy = y(0.5 * (lo + hi));
  const double fl = 1 - yy / r1n, g = a * std::sqrt(yy / mu);
  return (r2 - fl * r1) / g;
}

struct Conic {
  double speed_mps, gamma_deg, r_peri_m, true_anomaly_deg;
};
inline Conic conic(const Vector3d& r, const Vector3d& v, double mu) {
  const Vector3d h = r.cross(v);
  const Vector3d e = v.cross(h) / mu - r.normalized();
  const double p = h.squaredNorm() / mu;
  // True anomaly: cos f = e.r / (|e||r|), sin f = h_hat.(e x r) / (|e||r|).
  double f = std::atan2(h.normalized().dot(e.cross(r)), e.dot(r)) / kDeg;
  if (f < 0) f += 360;
  return {v.norm(), std::asin(v.dot(r.normalized()) / v.norm()) / kDeg, p / (1 + e.norm()), f};
}

enum class Targeting { intercept, orbit_insertion, parking_orbit, emergency };

struct FlightSetup {
  ground::AscentCaseSpec spec;
  double launch_delay_s = 0.0;
  Targeting targeting = Targeting::intercept;
  double vertical_rise_s = 10.0;   // R-446 Sec. 6.3
  double cycle_s = 2.0;            // guidance cycle
  double rdot_d_fps = 0.0;         // orbit insertion targets
  double vtheta_d_fps = 0.0;
  lg::AscentMode mode = lg::AscentMode::radius_control;
  double sin_alpha_d = 0.0;
  double overspeed_fps = 0.0;        // emergency launch
  double freeze_s = lgc::guidance::EGuidanceParams{}.freeze_s;
  std::uint64_t seed = 1;
  bool lgc_lambert = true;  // targeting through lgc::guidance::AscentIntercept (lgc/orbit Lambert);
                            // false: the test's own double Lambert
};

struct FlightResult {
  bool cut_off = false;
  double burn_s = 0, v1_fps = 0, gamma_deg = 0, h_perilune_ft = 0, dv2_fps = 0, miss_ft = 0;
  bool perilune_before_aim = false;
  double a_initial_fps2 = 0, a_final_fps2 = 0, dv_thrust_fps = 0, dv_lost_fps = 0;
  double alt_bo_ft = 0, rdot_bo_fps = 0, vtheta_bo_fps = 0;
  double y_bo_ft = 0, ydot_bo_fps = 0;  // out of the target plane at burnout
  double ve_est_mps = 0, ve_true_mps = 0, tgo_at_first_s = 0;
  double mct_per_cycle_max = 0, mct_per_cycle_mean = 0;
  double t_ff_s = 0;
  int lambert_failures = 0;
  double powered_range_deg = 0;            // central angle from the site (at ignition) to injection
  std::vector<std::array<double, 3>> profile;  // t - t_ign [s], altitude [ft], inertial thrust angle above the launch horizontal [deg]
  double sin_alpha_final = 0, alt_bo_pred_ft = 0, h_apolune_ft = 0, r_peri_m = 0;
  double rbo_pred_err_ft = 0, rdot_d_final_fps = 0;
  double v_err_fps = 0, v_err_radial_fps = 0, v_err_horiz_fps = 0;  // injection minus the Lambert velocity
  Vector3d r_inj, v_inj;
};

inline Eigen::Quaterniond attitude_for(const Vector3d& x_body, const Vector3d& n_plane) {
  const Vector3d x = x_body.normalized();
  const Vector3d y = -(n_plane - n_plane.dot(x) * x).normalized();
  Eigen::Matrix3d c;
  c.col(0) = x;
  c.col(1) = y;
  c.col(2) = x.cross(y);
  return Eigen::Quaterniond(c).normalized();
}

template <class A>
FlightResult fly(const FlightSetup& fs) {
  using G = lg::EGuidance<A>;
  const ground::AscentCase kase = ground::make_ascent_case(fs.spec);
  sim::SimConfig cfg;
  cfg.profile = sim::LunarProfile::r446;
  cfg.lem.initial = sim::LemInitial::on_surface;
  cfg.lem.staged = true;  // the ascent stage alone, 10,500 lb (sim defaults)
  cfg.lem.site = kase.site;
  cfg.lem.thrust_termination_sigma_fps = 0.0;  // the guidance's own cutoff error only
  cfg.csm.orbit = kase.csm;
  sim::TruthSim truth(cfg, fs.seed);
  const double mu = truth.moon().mu_m3ps2;

  lg::EGuidanceParams gp;
  gp.mu_m3ps2 = mu;
  gp.ve_nominal_mps = cfg.lem.ascent.isp_s * 9.80665;
  gp.freeze_s = fs.freeze_s;
  G guid(gp);
  const Vector3d n(kase.n_plane[0], kase.n_plane[1], kase.n_plane[2]);
  const Vector3d r_aim(kase.r_aim_mci_m[0], kase.r_aim_mci_m[1], kase.r_aim_mci_m[2]);

  auto to_ns = [](double s) { return static_cast<sim::time_ns>(std::llround(s * 1e9)); };
  const double t_ign = fs.launch_delay_s;
  lgcb::truth_state_t ts{};
  truth.advance_to(to_ns(t_ign));
  truth.fill_truth(sim::Vehicle::lem, ts);
  const Vector3d up0 = Vector3d(ts.r_mci_m[0], ts.r_mci_m[1], ts.r_mci_m[2]).normalized();
  const double m0 = ts.mass_kg;
  lgcb::effector_cmd_t cmd{};
  cmd.t_ns = to_ns(t_ign);
  cmd.ascent_engine_on = true;
  cmd.attitude_cmd_valid = true;
  const Eigen::Quaterniond q0 = attitude_for(up0, n);
  cmd.q_cmd_body_to_mci[0] = q0.w(); cmd.q_cmd_body_to_mci[1] = q0.x();
  cmd.q_cmd_body_to_mci[2] = q0.y(); cmd.q_cmd_body_to_mci[3] = q0.z();
  truth.command(sim::Vehicle::lem, cmd);

  typename G::Targets tg;
  tg.mode = fs.mode;
  tg.r_d = A::template q<24, fx::dim::M>(kase.r_burnout_m);
  tg.n_plane = A::template v<1>(n.x(), n.y(), n.z());
  tg.sin_alpha_d = A::template q<1>(fs.sin_alpha_d);
  tg.rdot_d = A::template q<7, fx::dim::MPerCs>(fs.rdot_d_fps * kFtToM / 100);
  tg.vtheta_d = A::template q<7, fx::dim::MPerCs>(fs.vtheta_d_fps * kFtToM / 100);

  if (fs.targeting == Targeting::parking_orbit || fs.targeting == Targeting::emergency) {
    const auto over = A::template q<7, fx::dim::MPerCs>(
        fs.targeting == Targeting::emergency ? fs.overspeed_fps * kFtToM / 100 : 0.0);
    tg = lg::circular_insertion_targets<A>(tg.r_d, A::template q<30, lg::gdim::M3PerCs2>(mu * 1e-4), tg.n_plane, over);
  }
  FlightResult res;
  res.t_ff_s = kase.t_ff_s;
  Vector3d dv_prev(ts.dv_sensed_mci_mps[0], ts.dv_sensed_mci_mps[1], ts.dv_sensed_mci_mps[2]);
  Vector3d r_bo_pred = Vector3d(ts.r_mci_m[0], ts.r_mci_m[1], ts.r_mci_m[2]);
  double t_bo_pred = t_ign + fs.spec.powered_time_s;  // predicted burnout time (t + T_go)
  lg::AscentIntercept<A> intercept(
      A::template v<24, fx::dim::M>(r_aim.x(), r_aim.y(), r_aim.z()),
      A::template q<19, fx::dim::Cs>(kase.tof_s * 100), lgc::orbit::mu_m3ps2<A>(mu));
  intercept.predict(A::template v<24, fx::dim::M>(r_bo_pred.x(), r_bo_pred.y(), r_bo_pred.z()),
                    A::template q<19, fx::dim::Cs>(t_bo_pred * 100));
  int lambert_failures = 0;
  double t_cut = -1;
  Eigen::Quaterniond q_prev(ts.q_body_to_mci[0], ts.q_body_to_mci[1], ts.q_body_to_mci[2], ts.q_body_to_mci[3]);
  double mct_sum = 0;
  int cycles = 0;
  const int max_cycles = static_cast<int>(2.0 * fs.spec.powered_time_s / fs.cycle_s);
  for (int k = 0; k < max_cycles; ++k) {
    const double t = t_ign + k * fs.cycle_s;
    truth.advance_to(to_ns(t));
    truth.fill_truth(sim::Vehicle::lem, ts);
    const Vector3d r(ts.r_mci_m[0], ts.r_mci_m[1], ts.r_mci_m[2]);
    const Vector3d v(ts.v_mci_mps[0], ts.v_mci_mps[1], ts.v_mci_mps[2]);
    const Vector3d dvs(ts.dv_sensed_mci_mps[0], ts.dv_sensed_mci_mps[1], ts.dv_sensed_mci_mps[2]);
    const Vector3d dv = dvs - dv_prev;
    dv_prev = dvs;
    if (k == 1) res.a_initial_fps2 = ts.thrust_n / m0 / kFtToM;  // F / m at lift-off

    lgc::CycleMeter meter;  // the guidance cycle's cost in MCT: targeting and E guidance
    if (fs.targeting == Targeting::intercept && fs.lgc_lambert) {
      lgc::mct::Scope scope(meter);
      if (intercept.update(A::template q<19, fx::dim::Cs>(t * 100), tg) != lgc::orbit::Status::ok)
        ++lambert_failures;
    } else if (fs.targeting == Targeting::intercept) {
      // R-446 Eqs. 6.70-6.71: T_ff = TOF - (t + T_go); Lambert from the predicted burnout point.
      const double t_ff = kase.tof_s - t_bo_pred;
      const Vector3d vl = lambert_v1(r_bo_pred, r_aim, t_ff, n, mu);
      const Vector3d rh = r_bo_pred.normalized();
      const Vector3d th = n.cross(rh).normalized();
      tg.rdot_d = A::template q<7, fx::dim::MPerCs>(vl.dot(rh) / 100);
      tg.vtheta_d = A::template q<7, fx::dim::MPerCs>(vl.dot(th) / 100);
    }
    typename G::Nav nav;
    nav.t = A::template q<19, fx::dim::Cs>(t * 100);
    nav.r = A::template v<24, fx::dim::M>(r.x(), r.y(), r.z());
    nav.v = A::template v<7, fx::dim::MPerCs>(v.x() / 100, v.y() / 100, v.z() / 100);
    nav.dv = A::template v<1, fx::dim::MPerCs>(dv.x() / 100, dv.y() / 100, dv.z() / 100);
    nav.dt = A::template q<17, fx::dim::Cs>(fs.cycle_s * 100);
    // A sample of |dv| over a cycle in which the thrust axis turned reads the chord, not the arc:
    // keep such cycles (the pitch-over) out of the 1/a_T filter.
    const Eigen::Quaterniond q_now(ts.q_body_to_mci[0], ts.q_body_to_mci[1], ts.q_body_to_mci[2], ts.q_body_to_mci[3]);
    const double turn_deg = q_now.angularDistance(q_prev) / kDeg;
    q_prev = q_now;
    nav.thrusting_whole_cycle = k > 0 && turn_deg < 1.0;
    typename G::Output o;
    {
      lgc::mct::Scope scope(meter);
      o = guid.step(nav, tg);
    }
    mct_sum += static_cast<double>(meter.used());
    res.mct_per_cycle_max = std::max(res.mct_per_cycle_max, static_cast<double>(meter.used()));
    ++cycles;
    if (k == 1) res.tgo_at_first_s = A::value(o.t_go) / 100;
    if (k > 0) {
      t_bo_pred = t + A::value(o.t_go) / 100;
      intercept.predict(o.r_bo, nav.t + fx::rescale<19>(o.t_go));
      r_bo_pred = Vector3d(A::value(o.r_bo[0]), A::value(o.r_bo[1]), A::value(o.r_bo[2]));
      res.ve_est_mps = A::value(o.v_e) * 100;
      res.rdot_d_final_fps = A::value(tg.rdot_d) * 100 / kFtToM;
      res.sin_alpha_final = A::value(o.sin_alpha);
      res.alt_bo_pred_ft = (A::value(o.r_bo_mag) - truth.moon().radius_m) / kFtToM;
    }
    lgcb::effector_cmd_t c{};
    c.t_ns = to_ns(t);
    c.ascent_engine_on = true;
    c.attitude_cmd_valid = true;
    Eigen::Quaterniond q = q0;
    if (t - t_ign >= fs.vertical_rise_s && k > 0) {
      const Vector3d u(A::value(o.u_thrust[0]), A::value(o.u_thrust[1]), A::value(o.u_thrust[2]));
      q = attitude_for(u, n);
    }
    {
      // Fig. 6.9's quantity: the commanded thrust direction's angle above the launch horizontal.
      const Vector3d x = q * Vector3d::UnitX();
      const Vector3d east0 = n.cross(up0).normalized();
      res.profile.push_back({t - t_ign, (r.norm() - truth.moon().radius_m) / kFtToM,
                             std::atan2(x.dot(up0), x.dot(east0)) / kDeg});
    }
    c.q_cmd_body_to_mci[0] = q.w(); c.q_cmd_body_to_mci[1] = q.x();
    c.q_cmd_body_to_mci[2] = q.y(); c.q_cmd_body_to_mci[3] = q.z();
    truth.command(sim::Vehicle::lem, c);
    if (o.cutoff_due) t_cut = A::value(o.t_cutoff) / 100;
    if (t_cut >= 0 && t + fs.cycle_s >= t_cut) {
      // The LGC puts the cutoff on the Waitlist: the engine-off command carries its exact time.
      lgcb::effector_cmd_t off = c;
      off.t_ns = to_ns(t_cut);
      off.ascent_engine_on = false;
      truth.command(sim::Vehicle::lem, off);
      break;
    }
  }
  res.mct_per_cycle_mean = mct_sum / std::max(cycles, 1);
  res.lambert_failures = lambert_failures;
  if (t_cut < 0) return res;
  res.cut_off = true;
  res.burn_s = t_cut - t_ign;
  // State just before cutoff for the final acceleration, then at cutoff.
  truth.advance_to(to_ns(t_cut) - 1000000);
  truth.fill_truth(sim::Vehicle::lem, ts);
  res.a_final_fps2 = ts.thrust_n / ts.mass_kg / kFtToM;
  truth.advance_to(to_ns(t_cut) + 1000000);
  truth.fill_truth(sim::Vehicle::lem, ts);
  const Vector3d r1(ts.r_mci_m[0], ts.r_mci_m[1], ts.r_mci_m[2]);
  const Vector3d v1(ts.v_mci_mps[0], ts.v_mci_mps[1], ts.v_mci_mps[2]);
  res.r_inj = r1;
  res.powered_range_deg = std::acos(std::clamp(r1.normalized().dot(up0), -1.0, 1.0)) / kDeg;
  res.rbo_pred_err_ft = (r1 - r_bo_pred).dot(n.cross(r1.normalized())) / kFtToM;
  res.v_inj = v1;
  const Conic cn = conic(r1, v1, mu);
  const double r_moon = truth.moon().radius_m;
  res.v1_fps = cn.speed_mps / kFtToM;
  res.gamma_deg = cn.gamma_deg;
  res.h_perilune_ft = (cn.r_peri_m - r_moon) / kFtToM;
  res.r_peri_m = cn.r_peri_m;
  {
    const double a_sm = 1.0 / (2.0 / r1.norm() - v1.squaredNorm() / mu);
    res.h_apolune_ft = (2 * a_sm - cn.r_peri_m - r_moon) / kFtToM;
  }
  res.alt_bo_ft = (r1.norm() - r_moon) / kFtToM;
  const Vector3d rh = r1.normalized();
  res.rdot_bo_fps = v1.dot(rh) / kFtToM;
  res.vtheta_bo_fps = v1.dot(n.cross(rh).normalized()) / kFtToM;
  res.y_bo_ft = r1.dot(n) / kFtToM;
  res.ydot_bo_fps = v1.dot(n) / kFtToM;
  const double ve = cfg.lem.ascent.isp_s * 9.80665;
  res.ve_true_mps = ve;
  res.dv_thrust_fps = ve * std::log(m0 / ts.mass_kg) / kFtToM;
  res.dv_lost_fps = res.dv_thrust_fps - res.v1_fps;
  // Perilune before the aim point if the conic reaches true anomaly 360 within the transfer.
  double transfer = std::acos(std::clamp(rh.dot(r_aim.normalized()), -1.0, 1.0)) / kDeg;
  if (r1.cross(r_aim).dot(n) < 0) transfer = 360 - transfer;
  res.perilune_before_aim = (360.0 - cn.true_anomaly_deg) < transfer;
  if (fs.targeting == Targeting::intercept) {
    // The velocity the aim point needed from the actual injection point (diagnostic).
    const Vector3d vn = lambert_v1(r1, r_aim, kase.tof_s - t_cut, n, mu);
    res.v_err_fps = (v1 - vn).norm() / kFtToM;
    res.v_err_radial_fps = (v1 - vn).dot(rh) / kFtToM;
    res.v_err_horiz_fps = (v1 - vn).dot(n.cross(rh).normalized()) / kFtToM;
    truth.advance_to(to_ns(kase.tof_s));
    lgcb::truth_state_t tl{}, tc{};
    truth.fill_truth(sim::Vehicle::lem, tl);
    truth.fill_truth(sim::Vehicle::csm, tc);
    const Vector3d dvv(tc.v_mci_mps[0] - tl.v_mci_mps[0], tc.v_mci_mps[1] - tl.v_mci_mps[1],
                       tc.v_mci_mps[2] - tl.v_mci_mps[2]);
    const Vector3d drr(tc.r_mci_m[0] - tl.r_mci_m[0], tc.r_mci_m[1] - tl.r_mci_m[1], tc.r_mci_m[2] - tl.r_mci_m[2]);
    res.dv2_fps = dvv.norm() / kFtToM;
    res.miss_ft = drr.norm() / kFtToM;
  }
  return res;
}

inline void print(const char* name, const FlightResult& r) {
  std::printf("%s: burn %.2f s, V1 %.2f fps, gamma %+.3f deg, h_per %.0f ft (%s aim), dV2 %.1f fps, "
              "miss %.0f ft, alt_bo %.0f ft, a0 %.2f af %.2f fps2, dV_thrust %.1f dV_lost %.1f fps, "
              "ve_est %.2f (true %.2f) m/s, MCT/cycle max %.0f mean %.0f, v_err %.2f fps (radial %+.2f horiz %+.2f), r_bo pred along-track err %+.0f ft, rdot_D %.2f fps, rdot_bo %.2f fps, Lambert failures %d\n",
              name, r.burn_s, r.v1_fps, r.gamma_deg, r.h_perilune_ft, r.perilune_before_aim ? "before" : "after",
              r.dv2_fps, r.miss_ft, r.alt_bo_ft, r.a_initial_fps2, r.a_final_fps2, r.dv_thrust_fps,
              r.dv_lost_fps, r.ve_est_mps, r.ve_true_mps, r.mct_per_cycle_max, r.mct_per_cycle_mean,
              r.v_err_fps, r.v_err_radial_fps, r.v_err_horiz_fps, r.rbo_pred_err_ft, r.rdot_d_final_fps, r.rdot_bo_fps, r.lambert_failures);
}

}  // namespace ascent_test

