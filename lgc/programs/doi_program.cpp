#include "lgc/programs/doi_program.hpp"

#include <stdexcept>

namespace lgc::programs {

AscentBurn doi_burn(const LgcConfig& cfg) {
  const DoiConfig& d = cfg.doi;
  AscentConfig g;
  g.arithmetic = d.arithmetic;
  // R-446 6.1: "No burnout altitude control is required": free altitude (6.2.4), fixed targets.
  g.targeting = AscentTargeting::insertion;
  g.mode = guidance::AscentMode::free_altitude;
  g.t_ignition_nominal_s = d.t_ignition_s;  // the guidance clock counts from TIG
  // The E guidance's thrust always has a forward horizontal part (Eq. 6.26 takes cos(alpha) >= 0)
  // and its T_go (Eq. 6.57) needs a gain of angular momentum (h_D > h). The DOI takes speed off,
  // so it is flown in the reversed plane: normal -n_orbit, v_theta counted against the motion,
  // target -v_theta_D. In those axes the burn gains |h| by (v_theta - v_theta_D) r, as an ascent
  // does, and the forward thrust points back along the track. Out of plane nothing changes sign
  // that matters (y, y' are measured along the normal and steered to zero).
  for (int i = 0; i < 3; ++i) g.n_plane[i] = -d.n_orbit[i];
  g.rdot_d_fps = d.rdot_d_fps;
  g.vtheta_d_fps = -d.vtheta_d_fps;
  g.r_burnout_m = d.r_injection_m;
  // In orbit there is nothing to rise above: steer as soon as the 1/a_T filter has the thrust.
  g.vertical_rise_s = 0.0;
  g.freeze_s = d.freeze_s;
  g.cutoff_s = d.cutoff_s;
  g.ve_nominal_mps = d.ve_nominal_mps;
  // T_go from the speed to be gained (e_guidance.hpp): the equal-period burn is almost radial.
  return AscentBurn{g, d.t_ignition_s, "lgc.doi.t_ignition_s", "DOI", true, true};
}

std::unique_ptr<Started> start_doi(StartContext& ctx) {
  // The bus wiring (the descent engine) is the registry's check_wiring; one E-guidance burn at a time.
  if (ctx.started.find<AscentProgram>())
    throw std::invalid_argument("lgc.programs: doi and p12 are the same program on the same erasable: list one");
  return start_e_guidance_burn(ctx, doi_burn(ctx.cfg), "doi");
}

}  // namespace lgc::programs
