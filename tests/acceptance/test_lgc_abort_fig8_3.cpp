// R-446 Fig. 8.3, the general abort trajectories during the Hohmann landing (aborts at 0, 100, 300,
// 459 and 519 s; burnout at 50,000 ft; minimum perilune 30,000 ft; coplanar): at each abort's
// burnout point, flown on the bench (scenarios/r446/abort_hohmann_*.yaml: P63 and P71 in the LGC,
// the truth's state at the cutoff), the aim point of R-446 8.2's single near-minimum search
// (lgc/targeting/abort_aimpoint.hpp, the LGC's code in its double instance) with Delta V1 = |V1|,
// the required injection velocity itself: the minimum of V_co + Delta V2 within the perilune limit.
// That reading of the figure ("REQUIRED V_co", "Delta V2") is ours; it is what the columns fit.
// Tolerances: the (V_co +-15 fps, phi +-5 deg, Delta V2 +-15 fps, perilune +-1 nm).
//
// The bench flies its aborts on the precomputed aim point (R-446 8.3.2); this figure's trajectories
// are the optimum from the same burnout points. The search in flight is not flown: one search
// costs 7-17 M MCT (82-201 s of the LGC's time; docs/lgc-abort-targeting.md), longer than the
// abort's powered flight leaves the LGC free (docs/lgc-abort.md).
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "lgc/targeting/abort_aimpoint.hpp"
#include "sim/core/units.hpp"
#include "tests/acceptance/r446_registry.hpp"
#include "tools/lgc-bench/run.hpp"
#include "tools/lgc-bench/scenario.hpp"

namespace {

namespace lt = lgc::targeting;

std::array<double, 3> vec3(const nlohmann::ordered_json& j) { return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()}; }

struct Row {
  const char* file;
  const char* id;
  double phi_deg, v_co_fps, dv2_fps, h_per_nm;
};

void judge(const Row& row) {
  bench::Scenario sc = bench::load_scenario(std::string(LGCB_SOURCE_DIR) + "/scenarios/r446/" + row.file, {});
  const nlohmann::ordered_json s = bench::run_scenario(sc, bench::RunOptions{}).summary;
  const auto& a = s["lem_abort"];
  ASSERT_TRUE(a["cut_off"].get<bool>()) << row.file;
  const auto& inj = a["injection_state"];
  const auto& csm = a["csm_at_injection"];
  lt::AbortAimInputs in;
  in.r_lem_mci_m = vec3(inj["r_mci_m"]);
  in.v_lem_mci_mps = {0.0, 0.0, 0.0};  // Delta V1 = |V1|: V_co
  in.t1_s = inj["t_s"].get<double>();
  in.r_csm_mci_m = vec3(csm["r_mci_m"]);
  in.v_csm_mci_mps = vec3(csm["v_mci_mps"]);
  in.t_csm_s = csm["t_s"].get<double>();
  in.moon_radius_m = sim::moon_profile(sc.sim.profile).radius_m;
  in.mu_m3ps2 = sim::moon_profile(sc.sim.profile).mu_m3ps2;
  lt::AbortAimConfig cfg;
  cfg.dv_limit_fps = 9999.0;  // Delta V1 is the whole V_co here: R-446 states no limit
  cfg.phi_start_deg = 350.0;
  cfg.phi_stop_deg = 100.0;   // Fig. 8.3's phi run from 157 to 250 deg
  const lt::AbortAimResult r = lt::abort_aimpoint(in, cfg, lt::Arithmetic::reference);
  ASSERT_TRUE(r.found) << row.file << ": " << r.status;
  const double h_per_nm = r.perilune_ft * sim::units::kFtToM / sim::units::kNmToM;
  std::printf("%s: phi %.1f deg, V_co %.1f fps, Delta V2 %.1f fps, perilune %.2f nm (%s, %d trials)\n", row.file,
              r.phi2_deg, r.dv1_fps, r.dv2_fps, h_per_nm, r.status.c_str(), r.trials);
  const std::string id = row.id;
  r446::check(id + ".phi_deg", r.phi2_deg, row.phi_deg, 5.0);
  r446::check(id + ".v_co_fps", r.dv1_fps, row.v_co_fps, 15.0);
  r446::check(id + ".dv2_fps", r.dv2_fps, row.dv2_fps, 15.0);
  r446::check(id + ".h_per_nm", h_per_nm, row.h_per_nm, 1.0);
}

TEST(LgcAbortFig8_3, GeneralAbortTrajectories) {
  judge({"abort_hohmann_0.yaml", "fig8_3.t0", 245, 5664, 374, 5.2});
  judge({"abort_hohmann_100.yaml", "fig8_3.t100", 250, 5670, 382, 5.9});
  judge({"abort_hohmann_300.yaml", "fig8_3.t300", 233, 5630, 294, 5.8});
  judge({"abort_hohmann_459.yaml", "fig8_3.t459", 157, 5577, 101, 5.8});
  judge({"abort_hohmann_519.yaml", "fig8_3.t519", 191, 5580, 98, 7.7});
}

}  // namespace
