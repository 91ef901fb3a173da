#pragma once
// Shared by the Fig. 5.7 and 5.8 acceptance tests: load the scenario, run the program in both
// arithmetics and map the (phi, theta_0) plane in double.
#include <cstdio>
#include <string>

#include "lgc/targeting/aimpoint.hpp"
#include "tools/ground/aimpoint_scenario.hpp"

namespace aimpoint_acceptance {

using namespace lgc::targeting;

struct AimRun {
  ground::AimpointScenario sc;
  AimpointInputs in;
  AimpointResult ref, flight;
  lgc::mct_t flight_mct = 0;
};

inline AimRun run_scenario(const std::string& file) {
  AimRun r;
  r.sc = ground::load_aimpoint_scenario(std::string(LGCB_SOURCE_DIR) + "/scenarios/r446/" + file);
  r.in = ground::prelaunch_load(r.sc);
  r.ref = run_aimpoint(r.in, r.sc.aimpoint, Arithmetic::reference);
  r.flight = run_aimpoint(r.in, r.sc.aimpoint, Arithmetic::flight, &r.flight_mct);
  return r;
}

// theta_0 grid of 0.1 deg (about 2 s of launch time) over the zones of Figs. 5.7/5.8; phi every 1 deg.
inline WindowMap map_family(const AimRun& r, Family f, Arithmetic a = Arithmetic::reference) {
  return map_launch_window(r.in, r.sc.aimpoint, f, -6.0, 22.0, 0.1, 1.0, a);
}

inline void print_family(const char* what, const FamilyResult& f) {
  std::printf("%s %s: phi %.2f deg  t_A %.1f s  V1 %.1f fps  gamma1 %+.3f deg  dV2 %.1f fps  dVT %.1f fps  "
              "h_p %.0f ft\n",
              what, f.family.c_str(), f.aim.phi_deg, f.aim.t_a_s, f.aim.v1_fps, f.aim.gamma1_deg, f.aim.dv2_fps,
              f.aim.dvt_fps, f.aim.perilune_ft);
  std::printf("   window at that phi: theta0 %.3f (%s) .. %.3f (%s) deg = %.1f s; t_ndl %.1f t_ldl %.1f t_lpo %.1f s\n",
              f.theta0_min_deg, f.limit_low.c_str(), f.theta0_max_deg, f.limit_high.c_str(), f.window_s, f.t_ndl_s,
              f.t_ldl_s, f.t_lpo_s);
}

inline void print_map(const WindowMap& m) {
  std::printf("map %s: optimum-dV window theta0 %.2f..%.2f deg = %.1f s; maximum window %.2f..%.2f deg = %.1f s\n",
              m.family.c_str(), m.optimum_dv.theta0_min_deg, m.optimum_dv.theta0_max_deg, m.optimum_dv.window_s,
              m.maximum.theta0_min_deg, m.maximum.theta0_max_deg, m.maximum.window_s);
  std::printf("   free minimum: theta0 %.2f phi %.1f dVT %.1f fps\n", m.best_free.theta0_deg, m.best_free.phi_deg,
              m.best_free.dvt_fps);
}

// The map row nearest a theta_0.
inline const WindowMapRow& row_at(const WindowMap& m, double theta0_deg) {
  const WindowMapRow* best = &m.rows.front();
  for (const auto& w : m.rows)
    if (std::abs(w.theta0_deg - theta0_deg) < std::abs(best->theta0_deg - theta0_deg)) best = &w;
  return *best;
}

}  // namespace aimpoint_acceptance
