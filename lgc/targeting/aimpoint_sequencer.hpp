#pragma once
// The sequencer of R-446 Fig. 5.6, for one family of aim points (central angle above or below
// 180 deg), in two stages as Sec. 5.4 describes them with Fig. 5.7:
//  1. theta_0 held at its first value: t_A is stepped from the first aim point (Point 1) toward
//     180 deg; the first trial passing both checks is Point 2; the sequencer goes on until Delta
//     V_T stops falling (Point 3, the minimum-Delta V aim point), refined by golden section; if the
//     trials leave the acceptable zone first, the minimum is the zone's edge, found by bisection.
//  2. phi held (the aim point and the time of arrival fixed): theta_0 is swept down and up until a
//     check fails (Points 4 and 5), each limit refined by bisection. t_ndl and t_ldl follow from
//     the limits' injection times less the powered ascent time.
#include "lgc/targeting/aimpoint_search.hpp"
#include "lgc/targeting/aimpoint_setup.hpp"

namespace lgc::targeting {

enum class Family { above, below };

template <class A>
struct SequencerOutcome {
  bool found = false;
  const char* reason = "";
  int candidates = 0;
  bool constrained = false;
  CsmAtInjection<A> csm_nominal;   // the CSM at t_1 for theta0_initial
  Candidate<A> aim;                // Point 3
  typename Scaled<A>::Time t_arrival{};  // t_1 + t_A, from t_ref
  typename Scaled<A>::Angle theta0_nominal{}, theta0_min{}, theta0_max{};
  const char* limit_low = "";
  const char* limit_high = "";
  Candidate<A> first, last;        // at theta0_min and theta0_max
  typename Scaled<A>::Time t1_min{}, t1_max{};
};

// The checks a rejected trial failed: "dv", "perilune", "dv+perilune", or "conic" when Kepler or
// Lambert did not converge.
template <class A>
const char* failed_check(const Candidate<A>& c) {
  if (!c.solved) return "conic";
  if (!c.dv_ok && !c.perilune_ok) return "dv+perilune";
  if (!c.dv_ok) return "dv";
  if (!c.perilune_ok) return "perilune";
  return "";
}

template <class A>
class Sequencer {
 public:
  using S = Scaled<A>;
  using Time = typename S::Time;
  using Angle = typename S::Angle;

  Sequencer(const Setup<A>& setup, const AimpointConfig& cfg, Family family)
      : s_(setup), cfg_(cfg), family_(family) {}

  SequencerOutcome<A> run() {
    SequencerOutcome<A> out;
    out.theta0_nominal = scale_angle<A>(cfg_.theta0_initial_deg);
    theta0_ = out.theta0_nominal;
    out.csm_nominal = csm_at_separation<A>(s_, out.theta0_nominal, A::template q<S::kT, dim::Cs>(0.0));
    if (!out.csm_nominal.ok) return fail(out, "kepler failed placing the CSM at theta0_initial");
    if (!stage1(out)) return out;
    stage2(out);
    out.found = true;
    out.candidates = count_;
    return out;
  }

 private:
  SequencerOutcome<A>& fail(SequencerOutcome<A>& out, const char* why) {
    out.reason = why;
    out.candidates = count_;
    return out;
  }

  // Fig. 5.6 with the CSM advanced from t_1 by t_A (the Kepler step of the figure).
  // A trial whose Kepler step fails is rejected (not solved) but keeps its place on the walk: its
  // central angle is estimated from the CSM's rate, so one failure does not end the search.
  Candidate<A> trial(const CsmAtInjection<A>& csm, Time t_a) {
    ++count_;
    const auto st = OrbitCalls<A>::kepler(csm.r, csm.v, t_a, s_.k.mu);
    if (st.ok) return evaluate_candidate<A>(s_.k, s_.r_injection, s_.n, st.r, st.v, t_a);
    Candidate<A> c;
    c.t_a = t_a;
    c.phi = theta0_ + fx::rescale<0>(csm.omega * fx::rescale<20>(t_a));  // B-19 * B20 = B1 -> B0 rev
    return c;
  }

  // Inside the family's band, clear of the 180-deg plane-change singularity (Sec. 7.5.2).
  bool in_band(const Candidate<A>& c) const {
    const auto edge = scale_angle<A>(180.0 + (family_ == Family::above ? 1 : -1) * cfg_.phi_exclusion_deg);
    return family_ == Family::above ? c.phi > edge : c.phi < edge && c.phi > scale_angle<A>(1.0);
  }

  bool stage1(SequencerOutcome<A>& out) {
    const auto& csm = out.csm_nominal;
    const double phi_start = family_ == Family::above ? cfg_.phi_start_above_deg : cfg_.phi_start_below_deg;
    // t_A for the first aim point: the CSM must travel phi - theta_0 (Point 1 of Fig. 5.7).
    Time t_a = fx::rescale<S::kT>(fx::rescale<1>(scale_angle<A>(phi_start) - out.theta0_nominal) / csm.omega);
    Time step = fx::rescale<S::kT>(fx::rescale<1>(scale_angle<A>(cfg_.phi_step_deg)) / csm.omega);
    if (family_ == Family::above) step = -step;  // above 180: t_A is lowered; below: raised
    const auto tol = A::template q<S::kT, dim::Cs>(cfg_.t_a_tolerance_s * 100.0);
    const WalkOutcome<A> w = walk_to_minimum<A>([&](Time t) { return trial(csm, t); },
                                                [&](const Candidate<A>& c) { return in_band(c); }, t_a, step, tol);
    if (!w.found) {
      fail(out, "no trial passed both checks between the first aim point and the 180-deg band");
      return false;
    }
    out.constrained = w.constrained;
    out.aim = w.aim;
    return finish_stage1(out);
  }

  bool finish_stage1(SequencerOutcome<A>& out) {
    out.t_arrival = out.csm_nominal.t1 + out.aim.t_a;
    return true;
  }

  // Stage 2: the aim point and arrival time held; theta_0 moves the CSM (and t_1) only.
  Candidate<A> at_theta(Angle theta0, Time guess, CsmAtInjection<A>& csm, const SequencerOutcome<A>& out) {
    ++count_;
    csm = csm_at_separation<A>(s_, theta0, guess);
    if (!csm.ok) return Candidate<A>{};
    return evaluate_candidate<A>(s_.k, s_.r_injection, s_.n, out.aim.r_aim, out.aim.v_csm_aim,
                                 out.t_arrival - csm.t1);
  }

  void stage2(SequencerOutcome<A>& out) {
    const auto step = scale_angle<A>(cfg_.theta0_step_deg);
    const auto tol = scale_angle<A>(cfg_.theta0_tolerance_deg);
    const auto reach = scale_angle<A>(cfg_.theta0_sweep_max_deg);
    for (int side = 0; side < 2; ++side) {
      auto dir = side == 0 ? -step : step;
      int unsolved = 0;
      Angle good = out.theta0_nominal;
      Candidate<A> good_c = out.aim;
      Time good_t1 = out.csm_nominal.t1;
      Angle bad = good;
      Candidate<A> bad_c;
      const char* limit = "sweep";
      bool hit = false;
      CsmAtInjection<A> csm;
      for (int i = 0; i < 4000; ++i) {
        const Angle next = good + dir;
        const Angle dist = next - out.theta0_nominal;
        if ((dist < A::template q<0, dim::Rev>(0.0) ? -dist : dist) > reach) break;
        const Candidate<A> c = at_theta(next, good_t1, csm, out);
        if (!c.solved && unsolved++ < 3) {  // step over a conic-routine failure (at most 3 in a row)
          dir = dir + (side == 0 ? -step : step);
          continue;
        }
        unsolved = 0;
        dir = side == 0 ? -step : step;
        if (c.ok()) {
          good = next; good_c = c; good_t1 = csm.t1;
        } else {
          bad = next; bad_c = c; hit = true;
          break;
        }
      }
      if (hit) {
        CsmAtInjection<A> at_good;
        auto probe = [&](Angle th) {
          const Candidate<A> c = at_theta(th, good_t1, csm, out);
          if (c.ok()) at_good = csm;
          return c;
        };
        at_good.t1 = good_t1;
        good = bisect_edge<A>(probe, good, bad, tol, good_c, bad_c);
        good_t1 = at_good.t1;
        limit = failed_check(bad_c);
      }
      if (side == 0) {
        out.theta0_min = good; out.first = good_c; out.t1_min = good_t1; out.limit_low = limit;
      } else {
        out.theta0_max = good; out.last = good_c; out.t1_max = good_t1; out.limit_high = limit;
      }
    }
  }

  const Setup<A>& s_;
  const AimpointConfig& cfg_;
  Family family_;
  Angle theta0_{};
  int count_ = 0;
};

}  // namespace lgc::targeting
