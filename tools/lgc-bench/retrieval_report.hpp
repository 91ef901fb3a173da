#pragma once
// summary.json `csm_retrieval` (R-446 9.3.2; docs/csm-computer.md, "CSM retrieval after a normal
// ascent (9.3.2)"): the CSM's retrieval judged from the truth (the SPS burns, the relative range
// and range rate, the time from 5 nm to 500 ft) beside what the CMC said on its downlink (its
// decisions, corrections made and held, its terminal phase's start). Enabled when the CMC's
// downlink carries RTFLAG (the program cmc_retrieval).
#include <array>
#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

#include "lgcb/lgc_downlink_t.hpp"
#include "lgcb/truth_state_t.hpp"
#include "sim/truth/moon.hpp"

namespace bench {

class RetrievalReport {
 public:
  // moon: the truth's (the post-burn conic's apolune and perilune altitudes, R-446 9.3.2 Fig. 9.9).
  explicit RetrievalReport(sim::MoonProfile moon = {}) : moon_(std::move(moon)) {}
  void on_lem(const lgcb::truth_state_t& m);
  void on_csm(const lgcb::truth_state_t& m);
  void on_cmc_downlink(const lgcb::lgc_downlink_t& m);
  bool enabled() const { return enabled_; }
  nlohmann::ordered_json json() const;

 private:
  struct Burn {
    double t_on_s = 0, t_off_s = -1;
    std::array<double, 3> dv_on{}, dv_after{};  // the CSM truth's sensed velocity at ignition, 1 s after cutoff
    double range_on_ft = 0, rdot_on_fps = 0;     // truth, at ignition
    double range_after_ft = 0, rdot_after_fps = 0;  // truth, 1 s after cutoff
    bool after_taken = false;
    std::array<double, 3> r_csm_on{};            // truth, at ignition
    std::array<double, 3> r_csm_after{}, v_csm_after{}, r_lem_after{}, v_lem_after{};  // truth, 1 s after cutoff
    double t_after_s = -1;
  };
  void relative(std::int64_t frame);

  bool enabled_ = false;
  std::optional<lgcb::truth_state_t> lem_, csm_;
  std::vector<Burn> burns_;
  bool sps_on_ = false;
  double t_5nm_s_ = -1, rdot_5nm_fps_ = 0, t_500_s_ = -1, rdot_500_fps_ = 0, range_500_ft_ = 0;
  double min_range_ft_ = 1e30, min_range_t_s_ = -1;
  // The range has been seen above 5 nm: the approach's crossings of 5 nm and 500 ft, and its
  // closest approach, are judged from then (Fig. 9.6 case 1a: the vehicles start together at the
  // equal-period descent's injection and separate before the approach).
  bool outside_5nm_ = false;
  // The CMC's words (the last downlink).
  double decisions_ = 0, corrections_ = 0, held_ = 0, skipped_ = 0, dv_sensed_mid_fps_ = 0, term_start_s_ = -1, mass_lb_ = 0;
  double term_periods_ = 0;
  // Each decision that called for a correction (the statistical test passed, or the final): its
  // mark time, |Delta-V-hat| (the LEM's, reversed for the CSM) and whether the CSM made it (over
  // the minimum) or held it.
  struct Called {
    double t_s, dv_fps;
    bool made;
  };
  std::vector<Called> called_;
  // The CSM's own aim point (R-446 9.3.2 Fig. 9.9; the downlink carries RTATIG): the CMC's search
  // result and its Delta V1 (the first SPS burn), the approach judged from that burn on.
  sim::MoonProfile moon_;
  bool aim_mode_ = false, aim_failed_ = false;
  double aim_t1_s_ = -1, aim_tnav_s_ = -1, aim_tarr_s_ = -1, aim_phi_deg_ = 0, aim_dv1_fps_ = 0, aim_dvt_fps_ = 0,
         aim_dv2_fps_ = 0, aim_per_ft_ = 0, aim_trials_ = 0, aim_ign_s_ = -1, aim_dvc_fps_ = 0, aim_dvm_fps_ = 0, aim_done_s_ = -1;
  std::array<double, 3> aim_d_ft_{};
  // The catch-up injection (R-446 9.3.3.1 Fig. 9.12; the downlink carries RTCUIGN): the first SPS
  // burn, Delta V1 the second; the CMC's words of it.
  bool catch_up_mode_ = false;
  double cu_t1_s_ = -1, cu_ign_s_ = -1, cu_dvc_fps_ = 0, cu_dvm_fps_ = 0;
  std::size_t aim_k() const { return catch_up_mode_ ? 1 : 0; }  // Delta V1's burn
  bool aim_burn_done() const { return burns_.size() > aim_k() && burns_[aim_k()].after_taken; }
  // Before Delta V1 (the pass at B with no terminal phase); from it on (the approach to D).
  double min_range_before_ft_ = 1e30, min_range_before_t_s_ = -1, max_range_after_ft_ = 0, max_range_after_t_s_ = -1;
  bool arrival_taken_ = false;
  double arrival_t_s_ = -1, arrival_range_ft_ = 0, arrival_lem_alt_ft_ = 0;
};

}  // namespace bench
