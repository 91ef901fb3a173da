#pragma once
// The data link sender's configuration (scenario key `<vehicle>.<computer>.uplink_send`, program
// `uplink_send`, docs/csm-computer.md): which loads the computer sends over the data link to the
// other vehicle's computer and when, the character rate, and the pad the target and maneuver loads
// carry. The state-vector loads carry the sender's own words (its load of both states, as its
// programs keep them), so nothing here is a state.
#include <array>
#include <cstdint>
#include <vector>

#include "sim/core/config.hpp"

namespace lgc::programs {

// What a load carries (lgc/uplink/uplink_format.hpp's LoadType, in its order).
enum class UplinkLoad : std::int8_t { lem_state, csm_state, target, maneuver, lem_report, monitor_flag };
constexpr auto enum_names(UplinkLoad) {
  return cfg::names("lem_state", "csm_state", "target", "maneuver", "lem_report", "monitor_flag");
}

struct UplinkSendItem {
  double at_s = 0.0;              // the CMC composes the block at this time and starts sending it
  UplinkLoad load = UplinkLoad::csm_state;
  // 0: the next number (one above the last sent); N: this number (a test resends an old load).
  int sequence = 0;
  // > 0: sent again every repeat_s from at_s on, each with the next number (the monitoring's
  // reports and flags); 0: once.
  double repeat_s = 0.0;

  template <class A>
  void visit(A& a) {
    a.field("at_s", at_s, "time the CMC composes and starts sending the load [s]");
    a.check(at_s >= 0.0, "must not be negative");
    a.field("load", load, "lem_state | csm_state | target | maneuver | lem_report | monitor_flag [-]");
    a.field("sequence", sequence, "the load's sequence number, 0 for the next [-]");
    a.check(sequence >= 0 && sequence <= 16383, "must be within 0..16383");
    a.field("repeat_s", repeat_s, "send again every repeat_s from at_s, 0 for once [s]");
    a.check(repeat_s == 0.0 || (repeat_s >= 1.0 && repeat_s <= 162.0), "must be 0 or within 1..162 s (one Waitlist call)");
    a.check(repeat_s == 0.0 || sequence == 0, "a repeated load takes the next number each time: sequence must be 0");
  }
};

// The LGC's report of each of P20's midcourse corrections (R-446 7.2.4.1) to the CMC, a `maneuver`
// load sent on the burn's completion rather than at a time (docs/csm-computer.md, "The LEM's burns
// reported to the CMC"): the flown CSM took the LM's burns into its LM state by P76 (the LM's
// Delta-V and TIG read to it); here the LGC sends them over the data link.
struct BurnReportConfig {
  bool enabled = false;   // needs p20 (its MCCNT, DVMEAS, TIGNMC, TCUTMC) listed before uplink_send
  double poll_s = 1.0;    // a Waitlist task looks at MCCNT this often

  template <class A>
  void visit(A& a) {
    a.field("enabled", enabled, "send a maneuver load after each of P20's midcourse corrections [-]");
    a.field("poll_s", poll_s, "how often the sender looks for a completed correction [s]");
    a.check(poll_s >= 0.1 && poll_s <= 10.0, "must be within 0.1..10 s");
  }
};

struct UplinkSendConfig {
  // One character (one INLINK word) every char_interval_cs: a state-vector block is 117 characters.
  int char_interval_cs = 10;
  std::vector<UplinkSendItem> loads;
  // The target load's pad: T_A and R_CM(T_A); the maneuver load's: Delta-V (reference axes) and TIG.
  double t_arrival_s = 0.0;
  std::array<double, 3> r_aim_mci_m{0.0, 0.0, 0.0};
  std::array<double, 3> delta_v_mci_mps{0.0, 0.0, 0.0};
  double t_ignition_s = 0.0;
  BurnReportConfig burn_reports;

  template <class A>
  void visit(A& a) {
    a.field("char_interval_cs", char_interval_cs, "time between characters sent [cs]");
    a.check(char_interval_cs >= 1 && char_interval_cs <= 100, "must be within 1..100 cs");
    a.list("loads", loads);
    bool ascending = true;
    for (std::size_t i = 1; i < loads.size(); ++i) ascending = ascending && loads[i].at_s > loads[i - 1].at_s;
    a.check(ascending, "loads: at_s must be ascending");
    a.field("t_arrival_s", t_arrival_s, "target load: T_A [s]");
    a.check(t_arrival_s >= 0.0, "must not be negative");
    a.field("r_aim_mci_m", r_aim_mci_m, "target load: R_CM(T_A), MCI [m]");
    a.field("delta_v_mci_mps", delta_v_mci_mps, "maneuver load: Delta-V, MCI [m/s]");
    a.check(std::abs(delta_v_mci_mps[0]) < 600 && std::abs(delta_v_mci_mps[1]) < 600 && std::abs(delta_v_mci_mps[2]) < 600,
            "each component must be within +-600 m/s (its B7 m/cs word)");
    a.field("t_ignition_s", t_ignition_s, "maneuver load: TIG [s]");
    a.check(t_ignition_s >= 0.0, "must not be negative");
    a.child("burn_reports", burn_reports);
  }
};

}  // namespace lgc::programs
