#include "tools/ground/aimpoint_scenario.hpp"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "sim/truth/initial_state.hpp"
#include "sim/truth/moon.hpp"
#include "sim/core/units.hpp"

namespace ground {

AimpointScenario parse_aimpoint_scenario(const std::string& yaml_text, const std::string& file_name,
                                         const std::vector<std::string>& sets) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw cfg::Error(file_name, "", std::string("not valid YAML: ") + e.what());
  }
  if (!root || root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  for (const auto& s : sets) cfg::apply_set(root, file_name, s);
  AimpointScenario sc;
  cfg::load(root, file_name, sc);
  try {
    sim::validate(sc.sim, "sim");
  } catch (const std::invalid_argument& e) {
    throw cfg::Error(file_name, "", e.what());
  }
  return sc;
}

AimpointScenario load_aimpoint_scenario(const std::string& path, const std::vector<std::string>& sets) {
  std::ifstream f(path);
  if (!f) throw cfg::Error(path, "", "cannot open the file");
  std::stringstream ss;
  ss << f.rdbuf();
  return parse_aimpoint_scenario(ss.str(), path, sets);
}

std::string dump_aimpoint_scenario(AimpointScenario& s) { return cfg::dump(s); }

lgc::targeting::AimpointInputs prelaunch_load(const AimpointScenario& s) {
  if (!s.sim.csm.enabled) throw std::invalid_argument("sim.csm.enabled: the aim point program needs the CSM");
  if (!s.sim.lem.enabled || s.sim.lem.initial != sim::LemInitial::on_surface)
    throw std::invalid_argument("sim.lem.initial: the prelaunch program needs the LEM on_surface");
  const sim::MoonProfile moon = sim::moon_profile(s.sim.profile);
  lgc::targeting::AimpointInputs in;
  in.t_ref_s = s.t_ref_s;
  in.moon_radius_m = moon.radius_m;
  in.mu_m3ps2 = moon.mu_m3ps2;
  Eigen::Vector3d r, v;
  if (s.sim.csm.initial == sim::CsmInitial::orbit) {
    // A circular orbit advanced to t_ref by its mean motion.
    sim::OrbitInit o = s.sim.csm.orbit;
    const double a = moon.radius_m + sim::units::nm_to_m(o.altitude_nm);
    o.phase_deg += sim::units::rad_to_deg(std::sqrt(moon.mu_m3ps2 / (a * a * a)) * s.t_ref_s);
    const sim::CartesianState st = sim::circular_orbit(o, moon);
    r = st.r_mci_m;
    v = st.v_mci_mps;
  } else {
    if (s.t_ref_s != 0.0) throw std::invalid_argument("t_ref_s: a CSM given by state needs t_ref_s = 0");
    r = Eigen::Vector3d(s.sim.csm.state.r_mci_m[0], s.sim.csm.state.r_mci_m[1], s.sim.csm.state.r_mci_m[2]);
    v = Eigen::Vector3d(s.sim.csm.state.v_mci_mps[0], s.sim.csm.state.v_mci_mps[1], s.sim.csm.state.v_mci_mps[2]);
  }
  const Eigen::Vector3d site = sim::moon_fixed_to_mci(moon, s.t_ref_s) * sim::site_position_fixed_m(s.sim.lem.site, moon);
  for (int i = 0; i < 3; ++i) {
    in.r_csm_mci_m[static_cast<std::size_t>(i)] = r[i];
    in.v_csm_mci_mps[static_cast<std::size_t>(i)] = v[i];
    in.r_site_mci_m[static_cast<std::size_t>(i)] = site[i];
  }
  return in;
}

}  // namespace ground
