#pragma once
// The CSM's own retrieval aim point (program cmc_retrieval with csm.cmc.retrieval.aim_point; R-446
// 9.3.2 Fig. 9.9: "the CSM primary G&N system determined a new aim point (D) by the technique
// described in Sections 5.4 and 8.2"; the same tool for Figs. 9.11-9.13). The 8.2 search
// (lgc/targeting/abort_aimpoint.hpp: one injection point, a walk in t_A along Fig. 5.7's vertical
// line to the near-minimum Delta V_T = |Delta V1| + |Delta V2| within the perilune and Delta V
// limits) with the roles of 8.2 swapped: the maneuvering vehicle (8.2's LEM, r1 and V'_LEM) is the
// CSM at the ignition t1, from its own state RCSM, VCSM at TCSM (SERVICER's, servicer.vehicle
// csm); the target's orbit (8.2's CSM) is the LEM's as the monitoring navigator estimates it
// (CMRLEM, CMVLEM at CMTMARK). The search's aim point R_CM(t_A) is then the LEM's position D at
// T_A = t1 + t_A, its Delta V1 the CSM's impulse, its Delta V2 the terminal closing speed.
//
// Erasable block (the search's result, written when the search is complete):
//   name      words  scale        what
//   RTATIG    DP     B28 cs       t1: Delta V1's time the search was made for
//   RTATNAV   DP     B28 cs       the monitoring's mark time (CMTMARK) of the LEM estimate used
//   RTATARR   DP     B28 cs       T_A = t1 + t_A (the new time of arrival)
//   RTAPHI    DP     B0 rev       the CSM's central angle from r1 to D (R-446's "covered 297 deg")
//   RTAIMD    DP x3  B27 m        D = R-hat_LEM(T_A)
//   RTADV1    DP x3  B7 m/cs      Delta V1 = V1 - V_CSM(t1), reference axes
//   RTADVT    DP     B7 m/cs      Delta V_T = |Delta V1| + |Delta V2|
//   RTADV2    DP     B7 m/cs      |Delta V2|: the closing speed at D on the conics
//   RTAPER    DP     B22 m        the transfer's perilune altitude (Sec. 5.4's a, e)
//   RTATRL    SP     B14          Fig. 5.6 trials of the walks
// Alarms (the bench's codes): 1650 no aim point within the Delta V_T and perilune limits; 1651 no
// LEM estimate (the monitoring has not marked) or a Kepler failed.
#include <cstdint>
#include <optional>

#include "lgc/orbit/orbit.hpp"
#include "lgc/programs/cmc_retrieval_config.hpp"
#include "lgc/programs/erasable_access.hpp"
#include "lgc/targeting/abort_aimpoint.hpp"

namespace lgc::programs {

namespace retrieval_aim_alarm {
inline constexpr int kNoAimPoint = 1650;
inline constexpr int kNoEstimate = 1651;
}  // namespace retrieval_aim_alarm

namespace retrieval_aim {

namespace lt = lgc::targeting;

// Fig. 5.7's two vertical lines (the phi families): the configured walk first, then its mirror.
constexpr double kMirrorFamily[2] = {10.0, 175.0};

// The words the search reads (cmc_monitor's and SERVICER's) and writes.
struct Words {
  const ErasableVar *rcsm, *vcsm, *tcsm;    // the CSM (RCSM B27 m, VCSM B5 m/cs, TCSM B28 cs)
  const ErasableVar *rlem, *vlem, *tmark;   // the LEM estimate (CMRLEM B24 m, CMVLEM B7 m/cs, CMTMARK)
  const ErasableVar *tig, *tnav, *tarr, *phi, *aim, *dv1, *dvt, *dv2, *per, *trials;  // the result
};

// 8.2's problem at t1 on arithmetic T from the same words (T = the flight words, or the reference's
// doubles read from them): the CSM's state by Kepler to t1, the LEM's estimate as the target.
template <class T>
std::optional<lt::AbortAimProblem<T>> problem(const Erasable& e, const Words& w, const RetrievalAimPointConfig& cfg,
                                              double mu_m3ps2, std::int32_t t1_cs) {
  namespace dim = fx::dim;
  namespace lo = lgc::orbit;
  const double t_mark_cs = read_dp(e, *w.tmark);
  if (t_mark_cs < 0) return std::nullopt;  // the monitoring has not marked
  const auto mu = T::template q<30, lo::MuDim>(mu_m3ps2 * 1e-4);
  const auto t1 = T::template q<28, dim::Cs>(static_cast<double>(t1_cs));
  const auto r_csm = getv<T, 27, dim::M>(e, *w.rcsm);
  const auto v_csm = fx::rescale<7>(getv<T, 5, dim::MPerCs>(e, *w.vcsm));
  const auto dt_csm = t1 - get<T, 28, dim::Cs>(e, *w.tcsm);
  lt::AbortAimProblem<T> p = lt::scale_abort_limits<T>(cfg.search, cfg.moon_radius_m, mu_m3ps2);
  if (!(dt_csm < decltype(dt_csm){}) && !(decltype(dt_csm){} < dt_csm)) {
    p.r1 = r_csm;
    p.v_before = v_csm;
  } else {
    const auto k = lo::kepler<T>(r_csm, v_csm, dt_csm, mu);
    if (k.status != lo::Status::ok) return std::nullopt;
    p.r1 = k.r;
    p.v_before = k.v;
  }
  p.r_csm = fx::rescale<27>(getv<T, 24, dim::M>(e, *w.rlem));
  p.v_csm = getv<T, 7, dim::MPerCs>(e, *w.vlem);
  p.dt_csm = t1 - get<T, 28, dim::Cs>(e, *w.tmark);
  return p;
}

// One walk (family 0: the configured phi_start .. phi_stop; 1: the mirror family).
template <class T>
lt::AbortAimOutcome<T> walk(lt::AbortAimProblem<T> p, const RetrievalAimPointConfig& cfg, int family) {
  if (family == 1) {
    p.phi_start = lt::scale_angle<T>(kMirrorFamily[0]);
    p.phi_stop = lt::scale_angle<T>(kMirrorFamily[1]);
  } else {
    p.phi_start = lt::scale_angle<T>(cfg.search.phi_start_deg);
    p.phi_stop = lt::scale_angle<T>(cfg.search.phi_stop_deg);
  }
  return lt::find_abort_aimpoint<T>(p);
}

template <class T>
bool found(const lt::AbortAimOutcome<T>& o) {
  return o.status == lt::AbortAimStatus::ok || o.status == lt::AbortAimStatus::constrained;
}

// The search's result as the CMC keeps it (the flight words; the reference's doubles are stored
// through write_dp at the same scales).
template <class T>
void store(Erasable& e, const Words& w, const lt::AbortAimOutcome<T>& o, std::int32_t t1_cs, int trials) {
  namespace dim = fx::dim;
  const lt::Candidate<T>& c = o.aim;
  const auto t1 = T::template q<28, dim::Cs>(static_cast<double>(t1_cs));
  put<T>(e, *w.tig, t1);
  put<T>(e, *w.tnav, get<T, 28, dim::Cs>(e, *w.tmark));
  put<T>(e, *w.tarr, t1 + c.t_a);
  put<T>(e, *w.phi, c.phi);
  putv<T>(e, *w.aim, c.r_aim);
  putv<T>(e, *w.dv1, o.dv1);
  put<T>(e, *w.dvt, c.dvt);
  put<T>(e, *w.dv2, c.dv2);
  put<T>(e, *w.per, c.perilune_alt);
  write_sp(e, *w.trials, trials);
}

}  // namespace retrieval_aim
}  // namespace lgc::programs
