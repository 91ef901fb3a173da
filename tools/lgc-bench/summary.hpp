#pragma once
// Builds summary.json from what crosses the bus: the first and last truth of each vehicle and
// what the programs report. Nothing here reads a component directly, so the summary is the same
// whichever process hosted what.
#include <array>
#include <optional>
#include <utility>
#include <vector>
#include <string>

#include <nlohmann/json.hpp>

#include "lgcb/lgc_downlink_t.hpp"
#include "lgcb/truth_state_t.hpp"
#include "sim/core/bus.hpp"
#include "sim/core/lockstep.hpp"
#include "sim/truth/moon.hpp"
#include "tools/lgc-bench/ascent_report.hpp"
#include "tools/lgc-bench/abort_report.hpp"
#include "tools/lgc-bench/backup_abort_report.hpp"
#include "tools/lgc-bench/retrieval_report.hpp"
#include "tools/lgc-bench/emergency_launch_report.hpp"
#include "tools/lgc-bench/landing_report.hpp"
#include "tools/lgc-bench/rendezvous_report.hpp"
#include "tools/lgc-bench/terminal_report.hpp"
#include "tools/lgc-bench/touchdown_report.hpp"

namespace bench {

// What one computer said about itself on its downlink (<V>_DOWNLINK): the last list and every
// alarm seen. Its JSON block is summary.json's `lem_lgc` (the LEM's LGC) or `csm_cmc` (the CSM's).
class ComputerReport {
 public:
  void on_downlink(const lgcb::lgc_downlink_t& m);
  bool enabled() const { return last_.has_value(); }
  const lgcb::lgc_downlink_t& last() const { return *last_; }
  // t_s, program, alarms, restarts, duty (mean, max), stolen_mean and the downlinked values.
  nlohmann::ordered_json json() const;

 private:
  std::optional<lgcb::lgc_downlink_t> last_;
  std::vector<std::pair<std::int32_t, std::int64_t>> alarms_;
};

// A monitor component: it steps frame k once the truth of every vehicle for frame k has arrived,
// so in a multi-process run the main node does not finish before the last truth is in.
class SummaryRecorder final : public sim::Component {
 public:
  // lem_site: sim.lem.site, the landing site a touchdown is measured from.
  SummaryRecorder(bus::Bus& b, sim::MoonProfile moon, bool has_lem, bool has_csm, AscentJudge ascent = {},
                  sim::SurfaceSite lem_site = {});
  std::string_view name() const override { return "summary"; }
  bool ready(std::int64_t frame) const override;
  void step(std::int64_t) override {}
  bool sink() const override { return true; }  // publishes nothing
  bool impact_seen() const { return impact_; }
  // Judge the powered landing (summary.json `lem_landing`), when the LGC flies P63.
  void judge_landing(const LandingJudge& j) { landing_ = LandingReport(j, moon_); }
  // Judge an abort (summary.json `lem_abort`), when the LGC carries the abort programs.
  void judge_abort(const AbortJudge& j) { abort_ = AbortReport(j, moon_); }
  // Judge R-446 9.2.2's emergency launch (summary.json `lem_emergency_launch`), when the back-up
  // G&N flies Delta V_1.
  void judge_emergency_launch(const EmergencyLaunchJudge& j) { emergency_ = EmergencyLaunchReport(j, moon_); }
  // Judge R-446 9.2.3.1's first correction flown from the CSM's voice pad (`lem_backup_abort`).
  void judge_backup_abort(const BackupAbortJudge& j) { backup_abort_ = BackupAbortReport(j, moon_); }
  bool backup_abort_done() const { return backup_abort_.done(); }
  // The summary, keys with their unit as a suffix (R-446 units: ft, fps, lb, s).
  nlohmann::ordered_json summary() const;

 private:
  struct Track {
    std::optional<lgcb::truth_state_t> first, last;
  };
  void on_truth(Track& t, const lgcb::truth_state_t& m);
  void on_downlink(const lgcb::lgc_downlink_t& m);
  nlohmann::ordered_json state_json(const lgcb::truth_state_t& m) const;

  sim::MoonProfile moon_;
  bool has_lem_, has_csm_;
  Track lem_, csm_;
  // The LEM's recent truth positions, to compare with the LGC's state at its own epoch (PIPTIME,
  // up to one SERVICER cycle before the downlink that reports it).
  struct Past {
    std::int64_t t_ns = -1;
    std::array<double, 3> r_m{};
  };
  static constexpr std::size_t kPast = 512;
  std::array<Past, kPast> lem_past_{};
  // The LEM's truth states of the last 163.84 s, to judge a mark-time estimate of either computer
  // (the LGC's RNMARK at TMARK, the CMC's CMRLEM at CMTMARK: up to a mark interval old).
  struct PastState {
    std::int64_t t_ns = -1;
    std::array<double, 3> r_m{}, v_mps{};
  };
  static constexpr std::size_t kMarkPast = 16384;
  std::vector<PastState> lem_mark_past_ = std::vector<PastState>(kMarkPast);
  // The estimate NAME (a DP vector on the downlink, in ft and fps) at time T against the truth:
  // adds PREFIX_position_error_ft, PREFIX_velocity_error_fps and PREFIX_error_t_s to out.
  void mark_error(nlohmann::ordered_json& out, const nlohmann::ordered_json& values, const std::string& r_name,
                  const std::string& v_name, const std::string& t_name, const std::string& prefix) const;
  bool impact_ = false;
  AscentReport ascent_;
  LandingReport landing_{{}, {}};
  AbortReport abort_{{}, {}};
  BackupAbortReport backup_abort_{{}, {}};  // R-446 9.2.3.1 (lem_backup_abort)
  RetrievalReport retrieval_;  // R-446 9.3.2 (csm_retrieval), when the CMC flies cmc_retrieval
  EmergencyLaunchReport emergency_{{}, {}};  // R-446 9.2.2 (lem_emergency_launch), truth only
  RendezvousReport rendezvous_;  // P20 (lem_rendezvous), when the downlink has its marks
  TerminalReport terminal_;      // its terminal phase (lem_rendezvous.terminal), with TRMFLAG
  TouchdownReport touchdown_;    // the LEM's landing (lem_touchdown), truth only
  ComputerReport lem_lgc_;  // LEM_DOWNLINK
  ComputerReport csm_cmc_;  // CSM_DOWNLINK (the CSM's computer slot)
};

}  // namespace bench
