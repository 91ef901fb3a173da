#include "tools/ground/descent_case_section.hpp"

#include <Eigen/Geometry>
#include <numbers>
#include <stdexcept>

#include "sim/core/units.hpp"
#include "sim/truth/moon.hpp"

namespace ground {

namespace {
using sim::units::kFtToM;
constexpr double kDeg = std::numbers::pi / 180.0;
// R-446 8.3.1 item 4 and 8.3.2 item 1: the ascent stage, and the weight at which the descent
// stage is jettisoned (so the descent stage dry + unusable is their difference).
constexpr double kAscentStageLb = 8835.0;
constexpr double kStagingWeightLb = 11000.0;

lgc::programs::LandingTargetsConfig targets(std::array<double, 3> r, std::array<double, 3> v, std::array<double, 3> a,
                                            double j, double t_end) {
  lgc::programs::LandingTargetsConfig t;
  t.r_ft = r;
  t.v_fps = v;
  t.a_fps2 = a;
  t.j_z_fps3 = j;
  t.t_end_s = t_end;
  t.t_cgf_s = 20.0;
  return t;
}

std::array<double, 4> wxyz(const Eigen::Matrix3d& cols) {
  const Eigen::Quaterniond q(cols);
  return {q.w(), q.x(), q.y(), q.z()};
}

// Body (or stable-member) axes from X and Y, Z = X x Y; the columns are the axes in MCI.
Eigen::Matrix3d axes(const Eigen::Vector3d& x, const Eigen::Vector3d& y) {
  Eigen::Matrix3d m;
  m.col(0) = x.normalized();
  m.col(1) = y.normalized();
  m.col(2) = m.col(0).cross(m.col(1));
  return m;
}
}  // namespace

// docs/descent-guidance.md section 7 (the prototype's target sets, tools/proto/descent_proto.py):
// pad loads, exact as loaded; frame x up at the site, z downrange, in ft, fps, ft/s^2, ft/s^3.
DescentPadLoad descent_pad_load(DescentKind kind) {
  if (kind == DescentKind::hohmann)
    return {26290.3, 13.8277, 461.5, 64.66,
            targets({5605.4, 0.0, -497.5}, {-161.79, 0.0, 507.25}, {-0.8728, 0.0, -15.0714}, -0.032090, 36.18),
            targets({200.0, 0.0, 0.0}, {0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}, 0.002769, 12.02)};
  return {27303.0, 11.7731, 445.9, 4.32,
          targets({4863.1, 0.0, -4236.0}, {-189.71, 0.0, 503.90}, {0.3589, 0.0, -14.7470}, 0.009441, 35.95),
          targets({200.0, 0.0, 0.0}, {0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}, 0.003582, 11.86)};
}

void apply_descent_case(const DescentCaseSection& c, sim::SimConfig& sim, lgc::LgcConfig& lgc,
                        std::array<double, 4>& imu_q_sm_to_mci) {
  if (!c.enabled) return;
  const sim::MoonProfile moon = sim::moon_profile(sim.profile);
  const DescentPadLoad pad = descent_pad_load(c.kind);
  DescentCaseSpec spec;
  spec.kind = c.kind;
  spec.start = c.start;
  spec.doi_ignition_s = c.doi_ignition_s;
  spec.perilune_s = c.perilune_s;
  spec.site_range_deg = pad.site_range_deg;
  spec.hover_from_ignition_s = pad.hover_from_ignition_s;
  spec.lem_weight_ignition_lb = pad.w0_lb;
  spec.dps_thrust_lbf = sim.lem.descent.thrust_max_lbf;
  spec.dps_isp_s = sim.lem.descent.isp_s;
  spec.moon_radius_m = moon.radius_m;
  spec.mu_m3ps2 = moon.mu_m3ps2;
  spec.moon_rotation_radps = moon.rotation_rate_radps;
  const DescentCase k = make_descent_case(spec);

  sim.csm.enabled = true;
  sim.csm.initial = sim::CsmInitial::orbit;
  sim.csm.orbit = sim::OrbitInit{spec.csm_altitude_nm, 0.0, 0.0, k.csm_phase_t0_deg};

  sim.lem.enabled = true;
  sim.lem.staged = false;
  const Eigen::Vector3d z_mci = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d thrust_x;
  if (c.start == DescentStart::doi) {
    sim.lem.initial = sim::LemInitial::orbit;
    sim.lem.orbit = sim.csm.orbit;
    thrust_x = Eigen::Vector3d(k.doi_thrust_dir.data());
  } else {
    sim.lem.initial = sim::LemInitial::state;
    sim.lem.state.r_mci_m = k.lem_t0.r_m;
    sim.lem.state.v_mci_mps = k.lem_t0.v_mps;
    thrust_x = -Eigen::Vector3d(k.lem_t0.v_mps.data()).normalized();
  }
  // Body +Y along the orbit normal: what P12's CALCGA holds for the DOI (body +Y = minus its
  // plane normal, which the DOI reverses: doi_program.cpp), so steering starts with no slew.
  sim.lem.attitude.q_body_to_mci = wxyz(axes(thrust_x, z_mci));

  sim.lem.site = sim::SurfaceSite{0.0, k.site_longitude_t0_deg, 0.0, 90.0};
  const double ascent_dry = kAscentStageLb - sim.lem.mass.ascent_propellant_lb - sim.lem.mass.rcs_propellant_lb;
  if (!(ascent_dry > 0.0))
    throw std::invalid_argument("sim.lem.mass.ascent_propellant_lb: with rcs_propellant_lb it exceeds R-446's 8,835 lb ascent stage");
  sim.lem.mass.ascent_dry_lb = ascent_dry;
  sim.lem.mass.descent_dry_lb = kStagingWeightLb - kAscentStageLb;
  const double w_start = c.start == DescentStart::doi ? k.lem_weight_separated_lb : pad.w0_lb;
  sim.lem.mass.descent_propellant_lb = w_start - kStagingWeightLb;

  if (c.start == DescentStart::doi) {
    lgc.doi.t_ignition_s = k.t_doi_ignition_s;
    lgc.doi.rdot_d_fps = k.rdot_cutoff_mps / kFtToM;
    lgc.doi.vtheta_d_fps = k.vtheta_cutoff_mps / kFtToM;
    lgc.doi.n_orbit = {0.0, 0.0, 1.0};
    lgc.doi.r_injection_m = k.r_injection_m;
    lgc.doi.ve_nominal_mps = sim.lem.descent.isp_s * sim::units::kG0Mps2;
    // R-446 8.2: from the equal-period orbit an abort before the landing's ignition makes no burn;
    // the LEM falls back to the injection point a period after it, where the CSM is then too.
    if (c.kind == DescentKind::equal_period)
      lgc.abort.free_fall_arrival_s = k.t_doi_ignition_s + 0.5 * k.burn_s + 2.0 * 3.14159265358979323846 / k.n_csm_radps;
  }
  lgc.landing.t_ignition_s = k.t_perilune_s;
  lgc.landing.mass_ignition_lb = pad.w0_lb;
  lgc.landing.zoom_s = pad.zoom_s;
  lgc.landing.braking = pad.braking;
  lgc.landing.approach = pad.approach;

  // RLS: the site, Moon-fixed (= MCI at t = 0).
  const double lon0 = k.site_longitude_t0_deg * kDeg;
  lgc.load.site_fixed_m = {moon.radius_m * std::cos(lon0), moon.radius_m * std::sin(lon0), 0.0};

  // The landing REFSMMAT (header comment): SM X up through the site at the hover, Y = -normal.
  const Eigen::Vector3d up(k.r_site_mci_hover_m.data());
  imu_q_sm_to_mci = wxyz(axes(up, -z_mci));
  lgc.load.q_sm_to_mci = imu_q_sm_to_mci;
}

}  // namespace ground
