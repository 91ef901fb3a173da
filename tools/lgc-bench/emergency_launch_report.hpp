#pragma once
// R-446 9.2.2's emergency launch judged from the LEM's truth, for summary.json's
// `lem_emergency_launch`: every column of Tables 9.1 / 9.2 (H_P1, H_A1 after injection; phi_1, the
// central angle from injection to the Delta V_1 point; H_dV1, the altitude there; alpha_1, the
// direction of the sensed Delta V_1 above the local horizontal; H_P2, H_A2 after Delta V_1; phi_A2,
// the central angle from the Delta V_1 point to the new apolune, positive ahead). Truth only: the
// injection is the run's first LEM state, the orbits the two-body conics of the truth's states
// before and after the burn (gravity is a point mass in the truth: they are its exact orbits).
#include <array>
#include <optional>

#include <nlohmann/json.hpp>

#include "lgcb/truth_state_t.hpp"
#include "sim/truth/moon.hpp"

namespace bench {

struct EmergencyLaunchJudge {
  bool enabled = false;  // the back-up G&N flies Delta V_1 (lem.backup_gn)
  double t_dv1_s = 0.0;  // R-446's t: the Delta V_1 point is the LEM's position then
};

class EmergencyLaunchReport {
 public:
  EmergencyLaunchReport(EmergencyLaunchJudge j, sim::MoonProfile moon) : judge_(j), moon_(std::move(moon)) {}
  void on_lem(const lgcb::truth_state_t& m);
  bool enabled() const { return judge_.enabled && injection_.has_value(); }
  nlohmann::ordered_json json() const;

 private:
  struct State {
    double t_s = 0.0;
    std::array<double, 3> r_m{}, v_mps{}, dv_sensed_mps{};
    double mass_kg = 0.0;
  };
  static State state_of(const lgcb::truth_state_t& m);
  EmergencyLaunchJudge judge_;
  sim::MoonProfile moon_;
  std::optional<State> injection_, previous_, at_t_, before_burn_, after_burn_;
  bool burning_ = false;
};

}  // namespace bench
