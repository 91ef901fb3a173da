#pragma once
// R-446 9.2.3.1, Figs. 9.3/9.4 flown in the loop, for summary.json's `lem_backup_abort`: what the
// CMC computed (its pad on its downlink: Delta V1, t1, t_A, phi_2, Delta V2, Delta V_T), what the
// LEM was read (LEM_VOICE_PAD, and why the back-up G&N refused it, if it did), and what the truth
// flew: the injection orbit (H_P1, H_A1), phi_1 to the LEM at t1, the sensed Delta V1, the orbit
// after it (H_P2, H_A2, two-body conics of the truth, whose gravity is a point mass), and at the
// CMC's t_A the miss (the truth LEM against the truth CSM) and the Delta V2 that would match
// their velocities, the closest approach, Delta V_T = sensed Delta V1 + Delta V2.
#include <array>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "lgcb/lgc_downlink_t.hpp"
#include "lgcb/truth_state_t.hpp"
#include "lgcb/voice_pad_t.hpp"
#include "sim/backup_gn/backup_gn_config.hpp"
#include "sim/truth/moon.hpp"

namespace bench {

struct BackupAbortJudge {
  bool enabled = false;  // the back-up G&N flies the CSM's voice pad (lem.backup_gn.guidance voice_pad)
  sim::backup_gn::VoicePadBurn pad;  // its checks (sim/backup_gn refuse_pad)
  double stop_after_arrival_s = 120.0;  // the run may end this long after t_A
};

class BackupAbortReport {
 public:
  BackupAbortReport(BackupAbortJudge j, sim::MoonProfile moon) : judge_(j), moon_(std::move(moon)) {}
  void on_lem(const lgcb::truth_state_t& m);
  void on_csm(const lgcb::truth_state_t& m);
  void on_cmc_downlink(const lgcb::lgc_downlink_t& m);
  void on_voice_pad(const lgcb::voice_pad_t& m);
  bool enabled() const { return judge_.enabled && injection_.has_value(); }
  // The arrival is stop_after_arrival_s behind: nothing more to judge.
  bool done() const { return done_; }
  nlohmann::ordered_json json() const;

 private:
  struct State {
    double t_s = 0.0;
    std::array<double, 3> r_m{}, v_mps{}, dv_sensed_mps{};
  };
  static State state_of(const lgcb::truth_state_t& m);
  static State between(const State& a, const State& b, double t_s);

  BackupAbortJudge judge_;
  sim::MoonProfile moon_;
  std::optional<lgcb::lgc_downlink_t> pad_list_;  // the CMC's downlink once its pad is ready
  double pad_shown_s_ = -1.0, cmc_flag_ = 0.0;
  std::optional<lgcb::voice_pad_t> voice_;
  std::string refused_;
  int refused_count_ = 0, last_seq_ = 0;
  std::optional<State> injection_, lem_prev_, lem_now_, csm_prev_, lem_t1_, before_burn_, after_burn_;
  std::optional<State> lem_ta_, csm_ta_;
  double closest_m_ = -1.0, t_closest_s_ = 0.0;
  bool burning_ = false, burn_started_ = false, done_ = false;
  double t1_s() const;
  double t_arrival_s() const;
};

}  // namespace bench
