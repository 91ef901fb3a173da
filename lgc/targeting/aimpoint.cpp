// The program's entry points: scale the prelaunch load, run the sequencer per family in the
// arithmetic asked for, and convert the scaled results to R-446 units once.
#include "lgc/targeting/aimpoint.hpp"

#include <cmath>
#include <stdexcept>

#include "lgc/targeting/launch_window_map.hpp"
#include "sim/core/units.hpp"

namespace lgc::targeting {
namespace {

using F = fx::FlightArith;
using R = fx::RefArith;

using sim::units::kFtPerM;
using sim::units::kFpsPerMPerCs;

template <class A, class X>
double val(const X& x) {
  return A::value(x);
}

template <class A>
std::array<double, 3> vec_ft(const typename Scaled<A>::Pos& r) {
  return {val<A>(r[0]) * kFtPerM, val<A>(r[1]) * kFtPerM, val<A>(r[2]) * kFtPerM};
}

double rev_to_deg(double rev) { return rev * 360.0; }

template <class A>
CandidateReport report_of(const Candidate<A>& c, double theta0_deg) {
  CandidateReport r;
  r.theta0_deg = theta0_deg;
  r.phi_deg = rev_to_deg(val<A>(c.phi));
  r.t_a_s = val<A>(c.t_a) / 100.0;
  r.solved = c.solved;
  if (!c.solved) return r;
  r.v1_fps = val<A>(c.dv1) * kFpsPerMPerCs;
  r.gamma1_deg = rev_to_deg(val<A>(c.gamma1));
  r.dv2_fps = val<A>(c.dv2) * kFpsPerMPerCs;
  r.dvt_fps = val<A>(c.dvt) * kFpsPerMPerCs;
  r.perilune_ft = val<A>(c.perilune_alt) * kFtPerM;
  r.aim_miss_ft = val<A>(c.aim_miss) * kFtPerM;
  r.dv_ok = c.dv_ok;
  r.perilune_ok = c.perilune_ok;
  return r;
}

void check_inputs(const AimpointInputs& in) {
  auto norm = [](const std::array<double, 3>& v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); };
  if (!(in.mu_m3ps2 > 0.0)) throw std::invalid_argument("aimpoint.mu_m3ps2: must be positive");
  if (!(in.moon_radius_m > 0.0)) throw std::invalid_argument("aimpoint.moon_radius_m: must be positive");
  if (!(norm(in.r_csm_mci_m) > in.moon_radius_m))
    throw std::invalid_argument("aimpoint.r_csm_mci_m: CSM position is not above the lunar surface");
  if (!(norm(in.v_csm_mci_mps) > 0.0)) throw std::invalid_argument("aimpoint.v_csm_mci_mps: CSM velocity is zero");
  if (!(norm(in.r_site_mci_m) > 0.5 * in.moon_radius_m))
    throw std::invalid_argument("aimpoint.r_site_mci_m: landing site is not on the Moon");
}

template <class A>
FamilyResult run_family(const Setup<A>& s, const AimpointConfig& cfg, const AimpointInputs& in, Family fam) {
  FamilyResult r;
  r.family = fam == Family::above ? "above" : "below";
  Sequencer<A> seq(s, cfg, fam);
  const SequencerOutcome<A> o = seq.run();
  r.found = o.found;
  r.reason = o.reason;
  r.candidates = o.candidates;
  if (!o.found) return r;
  r.aim = report_of<A>(o.aim, cfg.theta0_initial_deg);
  r.aim_constrained = o.constrained;
  r.t_injection_s = in.t_ref_s + val<A>(o.csm_nominal.t1) / 100.0;
  r.t_arrival_s = in.t_ref_s + val<A>(o.t_arrival) / 100.0;
  r.aim_point_mci_ft = vec_ft<A>(o.aim.r_aim);
  r.theta0_min_deg = rev_to_deg(val<A>(o.theta0_min));
  r.theta0_max_deg = rev_to_deg(val<A>(o.theta0_max));
  r.limit_low = o.limit_low;
  r.limit_high = o.limit_high;
  r.first = report_of<A>(o.first, r.theta0_min_deg);
  r.last = report_of<A>(o.last, r.theta0_max_deg);
  r.t_ndl_s = in.t_ref_s + val<A>(o.t1_min) / 100.0 - cfg.ascent_time_s;
  r.t_ldl_s = in.t_ref_s + val<A>(o.t1_max) / 100.0 - cfg.ascent_time_s;
  r.t_lpo_s = r.t_ndl_s + cfg.parking_orbit_limit_after_ndl_s;
  r.window_s = r.t_ldl_s - r.t_ndl_s;
  return r;
}

template <class A>
AimpointResult run(const AimpointInputs& in, const AimpointConfig& cfg) {
  AimpointResult r;
  r.arithmetic = A::kFlight ? "flight" : "reference";
  r.t_ref_s = in.t_ref_s;
  const Setup<A> s = make_setup<A>(in, cfg);
  r.injection_point_mci_ft = vec_ft<A>(s.r_injection);
  r.site_out_of_plane_deg = rev_to_deg(val<A>(s.site_out_of_plane));
  const auto omega = angular_rate<A>(s.r_csm0, s.v_csm0);
  r.seconds_per_deg_theta0 = 1.0 / (val<A>(omega) * 100.0 * 360.0);
  if (cfg.family != FamilySearch::below) r.above = run_family<A>(s, cfg, in, Family::above);
  if (cfg.family != FamilySearch::above) r.below = run_family<A>(s, cfg, in, Family::below);
  return r;
}

template <class A>
WindowMap map(const AimpointInputs& in, const AimpointConfig& cfg, Family fam, double lo, double hi, double step,
              double phi_step) {
  WindowMap m;
  m.family = fam == Family::above ? "above" : "below";
  const Setup<A> s = make_setup<A>(in, cfg);
  WindowMapper<A> mapper(s, cfg, fam, phi_step);
  auto guess = A::template q<Scaled<A>::kT, dim::Cs>(0.0);
  bool have_free = false, have_ok = false;
  for (double th = lo; th <= hi + 1e-9; th += step) {
    const MapRow<A> row = mapper.row(scale_angle<A>(th), guess);
    if (row.csm.ok) guess = row.csm.t1;
    WindowMapRow w;
    w.theta0_deg = th;
    w.t1_s = in.t_ref_s + val<A>(row.csm.t1) / 100.0;
    w.optimum = report_of<A>(row.optimum, th);
    w.any_ok = row.any_ok;
    if (row.any_ok) {
      w.phi_ok_min_deg = rev_to_deg(val<A>(row.ok_first.phi));
      w.phi_ok_max_deg = rev_to_deg(val<A>(row.ok_last.phi));
      std::string before = row.has_before ? failed_check(row.before_first) : "";
      std::string after = row.has_after ? failed_check(row.after_last) : "";
      if (w.phi_ok_min_deg > w.phi_ok_max_deg) {  // the scan ran toward smaller phi
        std::swap(w.phi_ok_min_deg, w.phi_ok_max_deg);
        std::swap(before, after);
      }
      w.limit_phi_low = before;
      w.limit_phi_high = after;
    }
    if (w.optimum.solved && (!have_free || w.optimum.dvt_fps < m.best_free.dvt_fps)) {
      m.best_free = w.optimum;
      have_free = true;
    }
    const bool opt_ok = w.optimum.dv_ok && w.optimum.perilune_ok;
    if (opt_ok && (!have_ok || w.optimum.dvt_fps < m.best_acceptable.dvt_fps)) {
      m.best_acceptable = w.optimum;
      have_ok = true;
    }
    m.rows.push_back(w);
  }
  // Longest runs of rows; a window's length is the difference of the injection times at its ends
  // (grid-resolved: one theta0 step either way).
  auto longest = [&](auto pred) {
    WindowSpan best;
    std::size_t i = 0;
    while (i < m.rows.size()) {
      if (!pred(m.rows[i])) { ++i; continue; }
      std::size_t j = i;
      while (j + 1 < m.rows.size() && pred(m.rows[j + 1])) ++j;
      const double len = m.rows[j].t1_s - m.rows[i].t1_s;
      if (!best.exists || len > best.window_s)
        best = {true, m.rows[i].theta0_deg, m.rows[j].theta0_deg, len};
      i = j + 1;
    }
    return best;
  };
  m.optimum_dv = longest([](const WindowMapRow& w) { return w.optimum.dv_ok && w.optimum.perilune_ok; });
  m.maximum = longest([](const WindowMapRow& w) { return w.any_ok; });
  return m;
}

}  // namespace

AimpointResult run_aimpoint(const AimpointInputs& in, const AimpointConfig& cfg, Arithmetic arith,
                            lgc::mct_t* mct_used) {
  check_inputs(in);
  if (arith == Arithmetic::reference) return run<R>(in, cfg);
  lgc::CycleMeter meter;
  AimpointResult r;
  {
    lgc::mct::Scope scope(meter);
    r = run<F>(in, cfg);
  }
  if (mct_used != nullptr) *mct_used = meter.used();
  return r;
}

AimpointResult run_aimpoint_flight_here(const AimpointInputs& in, const AimpointConfig& cfg) {
  check_inputs(in);
  return run<F>(in, cfg);
}

WindowMap map_launch_window(const AimpointInputs& in, const AimpointConfig& cfg, Family family, double theta0_lo_deg,
                            double theta0_hi_deg, double theta0_step_deg, double phi_step_deg, Arithmetic arith) {
  check_inputs(in);
  if (!(theta0_step_deg > 0.0) || !(phi_step_deg > 0.0) || theta0_hi_deg < theta0_lo_deg)
    throw std::invalid_argument("map_launch_window: theta0 range and steps must be positive and ordered");
  if (arith == Arithmetic::reference) return map<R>(in, cfg, family, theta0_lo_deg, theta0_hi_deg, theta0_step_deg, phi_step_deg);
  return map<F>(in, cfg, family, theta0_lo_deg, theta0_hi_deg, theta0_step_deg, phi_step_deg);
}

}  // namespace lgc::targeting
