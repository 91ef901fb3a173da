#pragma once
// An abort from the landing judged from the truth, for summary.json's `lem_abort` (R-446 Figs.
// 8.3-8.6, 8.12 quantities). Times are from the landing's TIG, as R-446's are:
//   t_abort_s (t_1), h_abort_ft (h_1), r_abort_nm (R_1: the arc on the lunar sphere between the
//   Moon-fixed points below the LEM at TIG and at the abort); altitude_loss_ft (Delta h: h_1 less
//   the lowest altitude after the abort); staging_s (t_stage); injection at the engine's cutoff
//   after the abort: injection_s (t_T), theta_t_deg (theta_T: the inertial central angle from the
//   LEM at TIG to the injection point), theta_f_deg (theta_f: the CSM's angle ahead of the LEM about
//   the CSM's orbit normal, negative behind), v_co_fps (V_co), the injection altitude, flight-path
//   angle, perilune and apolune of the conic; and, with the LGC's time of arrival (TARRABT on the
//   downlink), both vehicles coasted to t_A: phi_deg (the powered and free-fall central angle,
//   abort point to the CSM at t_A), phi_free_fall_deg, free_fall_s, delta_v2_fps (their relative
//   speed at t_A: the terminal rendezvous's impulsive Delta V) and miss_at_arrival_ft; and the
//   LGC's navigation error at injection (nav_error_at_injection: its RN, VN of the first SERVICER
//   cycle after the cutoff against the truth at that PIPTIME, on the injection's local axes:
//   range along the motion, altitude up, track along the orbit normal; R-446 Figs. 8.7-8.10's
//   error volumes are these components' spread); the truth's states at the injection
//   (injection_state, csm_at_injection: t_s, r_mci_m, v_mci_mps), for analyses from the burnout point.
// A coast abort (R-446 8.2, before TIG) adds coast_search (the search's state, its injection
// time t1, the impulsive Delta V1, Delta V2 it planned, its duration seen on the downlink and the
// truth's states at t1), delta_v1_fps (the burn against the coast it left: Fig. 8.2's Delta V1) and
// phi_from_t1_deg (from the LEM at t1, Fig. 8.2's point B, to the CSM at t_A: Fig. 8.2's phi_2);
// R_1 and theta_T need the LEM at TIG, which a run ending before it does not reach.
#include <array>
#include <optional>

#include <nlohmann/json.hpp>

#include "lgcb/lgc_downlink_t.hpp"
#include "lgcb/truth_state_t.hpp"
#include "sim/truth/moon.hpp"

namespace bench {

struct AbortJudge {
  bool enabled = false;
  double t_ignition_s = 0;  // the landing's TIG
};

class AbortReport {
 public:
  AbortReport(AbortJudge j, sim::MoonProfile moon) : judge_(j), moon_(std::move(moon)) {}
  void on_lem(const lgcb::truth_state_t& m);
  void on_csm(const lgcb::truth_state_t& m) { csm_ = m; }
  void on_downlink(const lgcb::lgc_downlink_t& d);
  bool enabled() const { return judge_.enabled; }
  nlohmann::ordered_json json() const;

 private:
  AbortJudge judge_;
  sim::MoonProfile moon_;
  std::optional<lgcb::truth_state_t> at_tig_, at_abort_, injection_, csm_at_injection_, csm_;
  std::optional<std::array<double, 6>> nav_error_;  // range, altitude, track [m], then [m/s]
  double t_abort_s_ = -1;   // the LGC's TABORT (downlink)
  double t_cutoff_s_ = -1;  // the LGC's TCUTOFF once scheduled (downlink)
  // The last 4 s of the LEM's truth, every frame: the state at TABORT is found here when the
  // downlink reports it (at most one downlink period, 1 s, later).
  static constexpr std::size_t kRing = 400;
  std::array<lgcb::truth_state_t, kRing> ring_{};
  std::size_t ring_n_ = 0;
  double t_arrive_s_ = 0;   // TARRABT
  int major_mode_ = 0;
  bool free_fall_ = false;  // ABTFLAG's free-fall bit: the equal-period abort without a burn
  double h_min_ft_ = 1e30;
  double t_stage_s_ = -1;
  int search_state_ = 0;  // ABTSRCH: the coast abort's search (R-446 8.2)
  double t1_s_ = -1;      // TIGABT: the injection time it planned
  double search_dv1_fps_ = 0, search_dv2_fps_ = 0;  // DV1ABT, DV2ABT: its impulsive Delta V1, Delta V2
  std::optional<lgcb::truth_state_t> at_t1_, csm_at_t1_;  // the LEM at t1 (Fig. 8.2's point B), the CSM then
  double t_found_s_ = -1;  // the first downlink with ABTSRCH found
};

}  // namespace bench
