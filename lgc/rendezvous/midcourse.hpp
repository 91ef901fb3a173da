#pragma once
// Midcourse velocity-correction logic of the rendezvous program (R-446 7.2.4.1, 7.5), as the LGC
// runs it after the marks of each 60 s navigation cycle (Fig. 7.12). Separate from any truth
// model: P20 calls it with the navigator, the CSM ephemeris and the stored target, and feeds the
// correction the IMU measured back through Navigator::apply_velocity_correction.
//
//  - Decision. Either statistical (SVC): apply Delta-V-hat when sqrt(DELU / DELV) < RATIO (0.3,
//    Fig. 7.27; DELU, DELV of Fig. 7.13 from C*, E_LEM and X'); or a fixed-time schedule (TC,
//    7.5.3): 10, 25 and 40 min after injection, then every 20 min, with a threshold (typically
//    1 fps) below which a correction is not applied.
//  - The 180 deg +/- 20 deg band (7.2.4.1, 7.5.2). With the central angle from R-hat_LEM to
//    R_CM(T_A) inside it, Lambert's answer carries a large plane change. Under SVC the correction
//    is held off ("prevent application of the correction until the central angle becomes smaller
//    than 180 degrees", 7.2.4.1; "delayed until the transfer angle is less than 160 degrees",
//    7.5.2; Fig. 7.40's daggers). A fixed-time correction inside the band uses the projection of
//    R-hat_LEM into the original trajectory plane instead (7.5.2). Either policy can be chosen.
//  - Delta-V-hat = V_C - V-hat_LEM, V_C = Lambert(R-hat_LEM, R_CM(T_A), T_A - TIME) (Fig. 7.12),
//    with the original reference trajectory's plane normal giving the direction of motion.
//  - The last midcourse correction when the estimated range reaches 25 nm (7.2.4.1: "the final
//    correction could always be applied at some predetermined range (e.g., 25 nm)"; Fig. 7.22:
//    marks "up to 2050 secs (25 n.m. range)", the last correction at 2050-2052 s, i.e. at the
//    crossing, not at a mark time).
//
// C* is taken on the ORIGINAL reference trajectory (R_LEM)_0, (V_LEM)_0 for the fixed T_A
// (7.2.4.1); `ReferenceTrajectory` computes it and keeps the values of the mark times, so that
// runs of one case share them.
//
// The pieces that touch the state (band test, Lambert correction) are written on lgc/orbit's
// interface types and compile for both arithmetic policies; the orchestration (`MidcourseLogic`)
// works on `Navigator<A>`, which so far exists for RefArith only (docs/lgc-rendezvous.md).
#include <cmath>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "lgc/orbit/orbit.hpp"
#include "lgc/rendezvous/navigator.hpp"
#include "sim/core/config.hpp"
#include "sim/core/units.hpp"

namespace lgc::rendezvous {

using sim::units::kFtPerM;
using sim::units::kNmToM;

// ---- configuration (plain struct with the project's visitor, sim/core/config.hpp) ------------------
// When corrections are decided (R-446 7.2.4.1 SVC, 7.5.3 fixed times).
enum class MidcourseSchedule : std::int8_t { svc, fixed_time };
constexpr auto enum_names(MidcourseSchedule) { return cfg::names("svc", "fixed_time"); }
// Inside the band about 180 deg: by_schedule ("default") inhibits for svc, projects for fixed_time.
enum class BandPolicy : std::int8_t { by_schedule, inhibit, project };
constexpr auto enum_names(BandPolicy) { return cfg::names("default", "inhibit", "project"); }

struct MidcourseConfig {
  MidcourseSchedule schedule = MidcourseSchedule::svc;
  double ratio = 0.3;            // SVC threshold on sqrt(DELU / DELV) (Fig. 7.27)
  double band_deg = 20.0;        // half-width of the band about 180 deg (7.2.4.1)
  // inhibit: no correction inside the band (SVC, 7.2.4.1); project: Lambert from the projection of
  // R-hat into the original plane (fixed time, 7.5.2); default: inhibit for svc, project for
  // fixed_time.
  BandPolicy band_policy = BandPolicy::by_schedule;
  std::vector<double> fixed_times_min{10.0, 25.0, 40.0};  // after injection (7.5.3)
  double repeat_interval_min = 20.0;  // after the last fixed time, until the final range (7.5.3)
  double min_dv_fps = -1.0;           // below this a correction is not applied; < 0: 0 for svc, 1 for fixed_time
  double final_range_nm = 25.0;       // the last midcourse correction (7.2.4.1)

  template <class V>
  void visit(V& a) {
    a.field("schedule", schedule, "svc | fixed_time (R-446 7.2.4.1, 7.5.3)");
    a.field("ratio", ratio, "SVC threshold on sqrt(DELU/DELV) (Fig. 7.27: 0.3)");
    a.check(ratio >= 0.0, "must not be negative");
    a.field("band_deg", band_deg, "half-width of the band about 180 deg [deg] (7.2.4.1: 20)");
    a.check(band_deg >= 0.0 && band_deg < 90.0, "must be in [0, 90)");
    a.field("band_policy", band_policy, "default | inhibit | project (7.2.4.1, 7.5.2)");
    a.field("fixed_times_min", fixed_times_min, "fixed-time corrections after injection [min] (7.5.3)");
    bool increasing = true;
    for (std::size_t i = 0; i < fixed_times_min.size(); ++i)
      if (fixed_times_min[i] <= 0.0 || (i > 0 && fixed_times_min[i] <= fixed_times_min[i - 1])) increasing = false;
    a.check(increasing, "must be positive and increasing");
    a.field("repeat_interval_min", repeat_interval_min, "then every this many minutes [min] (7.5.3: 20; 0: none)");
    a.check(repeat_interval_min >= 0.0, "must not be negative");
    a.field("min_dv_fps", min_dv_fps, "threshold below which a correction is not applied [fps]; < 0: 0 for svc, 1 for fixed_time");
    a.field("final_range_nm", final_range_nm, "estimated range of the last midcourse correction [nm] (7.2.4.1: 25)");
    a.check(final_range_nm > 0.0, "must be positive");
  }

  bool svc() const { return schedule == MidcourseSchedule::svc; }
  bool project_in_band() const {
    return band_policy == BandPolicy::by_schedule ? !svc() : band_policy == BandPolicy::project;
  }
  double threshold_fps() const { return min_dv_fps >= 0.0 ? min_dv_fps : (svc() ? 0.0 : 1.0); }
  // The n-th scheduled time after injection (7.5.3), n = 0, 1, ...; a negative value past the end.
  double scheduled_time_s(int n) const {
    const int k = static_cast<int>(fixed_times_min.size());
    if (n < k) return 60.0 * fixed_times_min[static_cast<std::size_t>(n)];
    if (k == 0 || repeat_interval_min <= 0.0) return -1.0;
    return 60.0 * (fixed_times_min.back() + repeat_interval_min * (n - k + 1));
  }
};

// ---- the pieces on lgc/orbit's types (both policies) ------------------------------------------

// Whether the central angle from r_lem to r_aim is within `band` of 180 deg (7.2.4.1): the same
// test, on the same scales, as lgc::orbit::lambert's projection.
template <class A>
bool in_band(const orbit::Pos<A>& r_lem, const orbit::Pos<A>& r_aim, typename A::template Q<0, fixed::dim::Rev> band) {
  const auto u1 = fixed::unit(fixed::rescale<3>(orbit::detail::times_pow2<-orbit::kLog2L, fixed::dim::None>(r_lem)));
  const auto u2 = fixed::unit(fixed::rescale<3>(orbit::detail::times_pow2<-orbit::kLog2L, fixed::dim::None>(r_aim)));
  return fixed::dot(u1, u2) < -fixed::rescale<2>(fixed::cos(band));
}

template <class A>
struct LambertCorrection {
  orbit::Status status = orbit::Status::bad_input;
  orbit::Vel<A> dv{};  // Delta-V-hat = V_C - V-hat_LEM, B7 m/cs
  orbit::Vel<A> v_c{};  // V_C
  bool projected = false;  // R-hat projected into the original plane (7.5.2)
};

// Delta-V-hat of Fig. 7.12: Lambert from R-hat_LEM to the aim point R_CM(T_A) in T_A - TIME, the
// direction of motion about the original trajectory's normal; with project_in_band the 7.5.2
// projection is used inside the band.
template <class A>
LambertCorrection<A> lambert_correction(const orbit::Pos<A>& r_hat, const orbit::Vel<A>& v_hat, const orbit::Pos<A>& r_aim,
                                        orbit::Time<A> t_go, orbit::Mu<A> mu, const orbit::Unit<A>& ref_normal,
                                        bool project_in_band, typename A::template Q<0, fixed::dim::Rev> band) {
  orbit::LambertOptions<A> o;
  o.transfer = orbit::Transfer::by_normal;
  o.normal = ref_normal;
  o.has_normal = project_in_band;
  o.band = band;
  const auto l = orbit::lambert<A>(r_hat, r_aim, t_go, mu, o);
  LambertCorrection<A> c;
  c.status = l.status;
  if (l.status != orbit::Status::ok) return c;
  c.v_c = l.v1;
  c.dv = l.v1 - v_hat;
  c.projected = l.projected;
  return c;
}

// ---- the original reference trajectory and C* (Figs. 7.12, 7.13) ------------------------------
template <class A>
struct MidcourseTarget {
  Vec<A> r_ref0_m, v_ref0_mps;  // (R_LEM)_0, (V_LEM)_0 at t = 0 (injection)
  Scalar<A> t_arrival_s{};      // T_A, from injection
  Vec<A> r_aim_m;               // R_CM(T_A), the aim point
  Scalar<A> mu_m3ps2{};         // the LGC's lunar mu
};

// C*(t) along the original reference for the fixed T_A. Values are kept by time, so runs that
// share a target share them (7.2.4.1: C* depends only on the original reference and T_A).
template <class A>
class ReferenceTrajectory {
 public:
  explicit ReferenceTrajectory(const MidcourseTarget<A>& tg) : tg_(tg) { states_[0] = {tg.r_ref0_m, tg.v_ref0_mps}; }
  const MidcourseTarget<A>& target() const { return tg_; }

  M3<A> c_star_at(Scalar<A> t_s) {
    const long long key = std::llround(A::value(t_s) * 1000.0);
    if (auto it = cstar_.find(key); it != cstar_.end()) return it->second;
    const State s = state_at(key);
    const M3<A> cs = c_star<A>(s.r, s.v, tg_.t_arrival_s - t_s, tg_.mu_m3ps2);
    cstar_[key] = cs;
    return cs;
  }

 private:
  struct State {
    Vec<A> r, v;
  };
  State state_at(long long key_ms) {
    auto it = states_.upper_bound(key_ms);
    --it;  // the last kept state at or before t (t = 0 is always there)
    if (it->first == key_ms) return it->second;
    const auto p = propagate<A>(it->second.r, it->second.v, Scalar<A>((key_ms - it->first) / 1000.0), tg_.mu_m3ps2);
    const State s{p.r_m, p.v_mps};
    states_[key_ms] = s;
    return s;
  }
  MidcourseTarget<A> tg_;
  std::map<long long, State> states_;
  std::map<long long, M3<A>> cstar_;
};

// ---- the decision after the marks of one time ------------------------------------------------
enum class CorrectionKind { none, svc, scheduled, final_range };

inline const char* to_string(CorrectionKind k) {
  switch (k) {
    case CorrectionKind::none: return "none";
    case CorrectionKind::svc: return "svc";
    case CorrectionKind::scheduled: return "scheduled";
    case CorrectionKind::final_range: return "final_range";
  }
  return "?";
}

template <class A>
struct MidcourseDecision {
  bool apply = false;  // command Delta-V-hat now
  CorrectionKind kind = CorrectionKind::none;  // what called for it (also when held off)
  const char* held = "";                       // why a called-for correction was not applied
  SvcDecision<A> svc;                          // DELU, DELV, ratio (SVC schedule only)
  bool in_band = false;
  bool projected = false;
  orbit::Status lambert = orbit::Status::ok;
  Vec<A> dv_mps;  // Delta-V-hat (m/s), when computed
  M3<A> cstar;    // C* of this time, for Navigator::apply_velocity_correction
};

template <class A>
class MidcourseLogic {
 public:
  // `ref` may be shared by several runs of one target (it only caches C*).
  MidcourseLogic(const MidcourseConfig& cfg, ReferenceTrajectory<A>& ref) : cfg_(cfg), ref_(ref) {
    const auto& tg = ref.target();
    const Vec<A> h = fixed::cross(tg.r_ref0_m, tg.v_ref0_mps);
    const Vec<A> n = h * (1.0 / fixed::abval(h));
    normal_ = A::template v<1>(A::value(n[0]), A::value(n[1]), A::value(n[2]));
    band_ = A::template q<0, fixed::dim::Rev>(cfg.band_deg / 360.0);
  }

  const MidcourseConfig& config() const { return cfg_; }
  bool finished() const { return finished_; }

  // After the marks of time t_s (from injection): the SVC or schedule decision, the band and the
  // Lambert Delta-V-hat (Fig. 7.12).
  MidcourseDecision<A> after_marks(Scalar<A> t_s, const Navigator<A>& nav) {
    MidcourseDecision<A> d;
    if (finished_) return d;
    d.cstar = ref_.c_star_at(t_s);
    if (cfg_.svc()) {
      d.svc = svc_decide<A>(d.cstar, nav.e_lem(), nav.x(), cfg_.ratio);  // Fig. 7.13
      if (!d.svc.apply) return d;
      d.kind = CorrectionKind::svc;
    } else {
      bool due = false;
      for (double ts = cfg_.scheduled_time_s(next_); ts >= 0.0 && ts <= A::value(t_s) + 1e-6;
           ts = cfg_.scheduled_time_s(++next_))
        due = true;  // a scheduled time at or before now (missed ones are not made up twice)
      if (!due) return d;
      d.kind = CorrectionKind::scheduled;
    }
    correction(t_s, nav.state(), d);
    return d;
  }

  // Time offset in (0, dt_max_s] at which the estimated range |R_CM - R-hat_LEM| reaches the final
  // range, both extrapolated on conics from t (the LGC's Kepler); negative when it does not.
  Scalar<A> final_range_crossing_s(Scalar<A> dt_max_s, const NavState<A>& s, const CsmState<A>& cm) const {
    if (finished_) return -1.0;
    const double target_m = cfg_.final_range_nm * kNmToM;
    auto range_at = [&](double dt) {
      if (dt <= 0.0) return A::value(fixed::abval(cm.r_cm_m - s.r_lem_m));
      const auto l = kepler_si(s.r_lem_m, s.v_lem_mps, dt);
      const auto c = kepler_si(cm.r_cm_m, cm.v_cm_mps, dt);
      return A::value(fixed::abval(c - l));
    };
    const double dt_max = A::value(dt_max_s);
    if (range_at(0.0) <= target_m) return 1e-3;  // already inside: now
    if (range_at(dt_max) > target_m) return -1.0;
    double lo = 0.0, hi = dt_max;  // range(lo) > target >= range(hi): range closes monotonically here
    for (int i = 0; i < 40 && hi - lo > 1e-3; ++i) {
      const double mid = 0.5 * (lo + hi);
      (range_at(mid) > target_m ? lo : hi) = mid;
    }
    return hi;
  }

  // The last midcourse correction, at the final range (always computed; applied unless Lambert
  // fails). Afterwards the logic calls for nothing more.
  MidcourseDecision<A> final_correction(Scalar<A> t_s, const Navigator<A>& nav) {
    MidcourseDecision<A> d;
    if (finished_) return d;
    finished_ = true;
    d.kind = CorrectionKind::final_range;
    d.cstar = ref_.c_star_at(t_s);
    correction(t_s, nav.state(), d);
    return d;
  }

 private:
  orbit::Pos<A> pos(const Vec<A>& r) const {
    return orbit::pos_m<A>(A::value(r[0]), A::value(r[1]), A::value(r[2]));
  }
  orbit::Vel<A> vel(const Vec<A>& v) const {
    return orbit::vel_mps<A>(A::value(v[0]), A::value(v[1]), A::value(v[2]));
  }
  Vec<A> kepler_si(const Vec<A>& r, const Vec<A>& v, double dt) const {
    const auto k = orbit::kepler<A>(pos(r), vel(v), orbit::time_s<A>(dt), orbit::mu_m3ps2<A>(A::value(ref_.target().mu_m3ps2)));
    return Vec<A>{{A::value(k.r[0]), A::value(k.r[1]), A::value(k.r[2])}};
  }

  // Band, Lambert, threshold; fills d.dv_mps and d.apply.
  void correction(Scalar<A> t_s, const NavState<A>& s, MidcourseDecision<A>& d) const {
    const auto& tg = ref_.target();
    const orbit::Pos<A> r_hat = pos(s.r_lem_m), r_aim = pos(tg.r_aim_m);
    d.in_band = in_band<A>(r_hat, r_aim, band_);
    const bool project = cfg_.project_in_band();
    if (d.in_band && !project && d.kind != CorrectionKind::final_range) {
      d.held = "inside the 180 deg band (7.2.4.1)";
      return;
    }
    const double t_go = A::value(tg.t_arrival_s - t_s);
    if (t_go <= 0.0) {
      d.held = "past the arrival time";
      return;
    }
    const auto lc = lambert_correction<A>(r_hat, vel(s.v_lem_mps), r_aim, orbit::time_s<A>(t_go),
                                          orbit::mu_m3ps2<A>(A::value(tg.mu_m3ps2)), normal_, project, band_);
    d.lambert = lc.status;
    if (lc.status != orbit::Status::ok) {
      d.held = "Lambert failed";
      return;
    }
    d.projected = lc.projected;
    for (int c = 0; c < 3; ++c) d.dv_mps[c] = A::value(lc.dv[c]) * 100.0;  // m/cs -> m/s
    const double dv_fps = A::value(fixed::abval(d.dv_mps)) * kFtPerM;
    if (d.kind != CorrectionKind::final_range && dv_fps < cfg_.threshold_fps()) {
      d.held = "below the Delta-V threshold (7.5.3)";
      return;
    }
    d.apply = true;
  }

  MidcourseConfig cfg_;
  ReferenceTrajectory<A>& ref_;
  orbit::Unit<A> normal_{};
  typename A::template Q<0, fixed::dim::Rev> band_{};
  int next_ = 0;  // next scheduled time (fixed-time schedule)
  bool finished_ = false;
};

}  // namespace lgc::rendezvous
