#include "tools/ground/scenario_load.hpp"

#include <Eigen/Core>

#include "sim/truth/initial_state.hpp"
#include "sim/truth/moon.hpp"

namespace ground {

void apply_scenario_load(lgc::LgcConfig& cfg, const sim::SimConfig& simcfg, const std::array<double, 4>& q_sm_to_mci) {
  lgc::PrelaunchLoad& L = cfg.load;
  if (!L.from_scenario) return;
  const sim::MoonProfile moon = sim::moon_profile(simcfg.profile);
  const auto set = [](lgc::StateVectorLoad& out, const Eigen::Vector3d& r, const Eigen::Vector3d& v) {
    for (int i = 0; i < 3; ++i) {
      out.r_mci_m[i] = r[i];
      out.v_mci_mps[i] = v[i];
    }
    out.epoch_s = 0.0;
  };
  const sim::LemConfig& lem = simcfg.lem;
  if (lem.initial == sim::LemInitial::on_surface) {
    L.lem_initial = lgc::LemLoad::surface;
    const Eigen::Vector3d site = sim::site_position_fixed_m(lem.site, moon);
    for (int i = 0; i < 3; ++i) L.site_fixed_m[i] = site[i];
  } else {
    L.lem_initial = lgc::LemLoad::orbit;
    if (lem.initial == sim::LemInitial::orbit) {
      const sim::CartesianState s = sim::circular_orbit(lem.orbit, moon);
      set(L.lem, s.r_mci_m, s.v_mci_mps);
    } else if (lem.initial == sim::LemInitial::injection) {
      const sim::CartesianState s = sim::injection_state(lem.injection, moon);
      set(L.lem, s.r_mci_m, s.v_mci_mps);
    } else {
      set(L.lem, Eigen::Vector3d(lem.state.r_mci_m.data()), Eigen::Vector3d(lem.state.v_mci_mps.data()));
    }
  }
  const sim::CsmConfig& csm = simcfg.csm;
  if (csm.enabled) {
    if (csm.initial == sim::CsmInitial::orbit) {
      const sim::CartesianState s = sim::circular_orbit(csm.orbit, moon);
      set(L.csm, s.r_mci_m, s.v_mci_mps);
    } else {
      set(L.csm, Eigen::Vector3d(csm.state.r_mci_m.data()), Eigen::Vector3d(csm.state.v_mci_mps.data()));
    }
  }
  L.q_sm_to_mci = q_sm_to_mci;
}

}  // namespace ground
