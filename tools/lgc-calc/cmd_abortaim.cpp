// lgc-calc abortaim: the abort aim point of R-446 Sec. 8.2 (lgc/targeting/abort_aimpoint.hpp;
// docs/lgc-abort-targeting.md): the single near-minimum-Delta V_T aim point on the CSM orbit for an
// impulsive abort burn at r1, t1.
//   in:  {"fig8_2": {"phi1_deg": 28.9, "csm_altitude_nm": 80, "perilune_altitude_ft": 50000}}
//        (the Fig. 8.2 geometry, tools/ground/abort_case.hpp; lunar constants from --profile)
//    or  {"r_lem_mci_m": [..], "v_lem_mci_mps": [..], "t1_s": t1, "r_csm_mci_m": [..],
//         "v_csm_mci_mps": [..], "t_csm_s": t, "moon_radius_m": R, "mu_m3ps2": mu (both optional)}
//    plus optionally "abort": {"perilune_min_ft", "dv_limit_fps", "phi_start_deg", "phi_stop_deg",
//         "phi_step_deg", "t_a_tolerance_s"} (AbortAimConfig).
//   out: the result (keys with units), "mct" in flight; with fig8_2 the case ("case": t_b_s,
//        theta0_fig8_2_deg, ...). Exit 1 if no acceptable aim point was found.
#include <string>

#include "lgc/targeting/abort_aimpoint.hpp"
#include "sim/truth/moon.hpp"
#include "tools/ground/abort_case.hpp"
#include "tools/lgc-calc/command.hpp"
#include "tools/lgc-calc/json_input.hpp"
#include "tools/lgc-calc/orbit_io.hpp"

namespace calc {

namespace {

namespace lt = lgc::targeting;

struct Sink {
  json& j;
  void num(const char* k, double v) { j[k] = v; }
  void num(const char* k, int v) { j[k] = v; }
  void flag(const char* k, bool v) { j[k] = v; }
  void str(const char* k, const std::string& v) { j[k] = v; }
  void vec(const char* k, const std::array<double, 3>& v) { j[k] = {v[0], v[1], v[2]}; }
};

std::array<double, 3> arr(const Vec3d& v) { return {v[0], v[1], v[2]}; }

lt::AbortAimConfig config_from(const json& in) {
  lt::AbortAimConfig cfg;
  if (!in.contains("abort")) return cfg;
  try {
    cfg::load(YAML::Load(in["abort"].dump()), "input", cfg);
  } catch (const cfg::Error& e) {
    throw InputError("abort." + e.key_path(), e.reason());
  }
  return cfg;
}

int run_abortaim(const json& in, const Options& opt, json& out) {
  lt::AbortAimInputs inputs;
  const sim::MoonProfile moon = sim::moon_profile(opt.profile);
  if (in.contains("fig8_2")) {
    only_keys(in, {"fig8_2", "abort"});
    const json& f = in["fig8_2"];
    if (!f.is_object()) throw InputError("fig8_2", "expected an object");
    only_keys(f, {"phi1_deg", "csm_altitude_nm", "perilune_altitude_ft"});
    ground::AbortFig8_2Spec spec;
    spec.phi1_deg = number(f, "phi1_deg");
    spec.csm_altitude_nm = number_or(f, "csm_altitude_nm", spec.csm_altitude_nm);
    spec.perilune_altitude_ft = number_or(f, "perilune_altitude_ft", spec.perilune_altitude_ft);
    spec.moon_radius_m = moon.radius_m;
    spec.mu_m3ps2 = moon.mu_m3ps2;
    ground::AbortFig8_2Case c;
    try {
      c = ground::make_abort_fig8_2_case(spec);
    } catch (const std::invalid_argument& e) {
      throw InputError("fig8_2", e.what());
    }
    inputs = ground::abort_inputs(c, spec);
    json& cj = out["case"];
    cj["phi1_deg"] = c.phi1_deg;
    cj["t_b_s"] = c.t_b_s;
    cj["theta0_fig8_2_deg"] = c.theta0_fig8_2_deg;
    cj["lem_altitude_b_nm"] = c.lem_altitude_b_nm;
    cj["coast_a_to_p_s"] = c.descent.coast_s;
    cj["csm_behind_at_perilune_deg"] = c.descent.csm_behind_at_perilune_deg;
    cj["r_lem_b_mci_m"] = to_json(c.lem_b.r_m);
    cj["v_lem_b_mci_mps"] = to_json(c.lem_b.v_mps);
  } else {
    only_keys(in, {"r_lem_mci_m", "v_lem_mci_mps", "t1_s", "r_csm_mci_m", "v_csm_mci_mps", "t_csm_s",
                   "moon_radius_m", "mu_m3ps2", "abort"});
    inputs.r_lem_mci_m = arr(vec3(in, "r_lem_mci_m"));
    inputs.v_lem_mci_mps = arr(vec3(in, "v_lem_mci_mps"));
    inputs.t1_s = number(in, "t1_s");
    inputs.r_csm_mci_m = arr(vec3(in, "r_csm_mci_m"));
    inputs.v_csm_mci_mps = arr(vec3(in, "v_csm_mci_mps"));
    inputs.t_csm_s = number_or(in, "t_csm_s", 0.0);
    inputs.mu_m3ps2 = mu_m3ps2(in, opt);
    inputs.moon_radius_m = number_or(in, "moon_radius_m", moon.radius_m);
    if (opt.flight) {
      check_flight_range("r_lem_mci_m", vec3(in, "r_lem_mci_m"), kFlightPosLimit_m, "B27 m");
      check_flight_range("r_csm_mci_m", vec3(in, "r_csm_mci_m"), kFlightPosLimit_m, "B27 m");
      check_flight_range("v_lem_mci_mps", vec3(in, "v_lem_mci_mps"), kFlightVelLimit_mps, "B7 m/cs");
      check_flight_range("v_csm_mci_mps", vec3(in, "v_csm_mci_mps"), kFlightVelLimit_mps, "B7 m/cs");
      check_flight_range("t1_s - t_csm_s", inputs.t1_s - inputs.t_csm_s, kFlightTimeLimit_s, "B28 cs");
      check_flight_range("mu_m3ps2", inputs.mu_m3ps2, kFlightMuLimit_m3ps2, "B30 m^3/cs^2");
    }
  }
  const lt::AbortAimConfig cfg = config_from(in);
  const lt::Arithmetic arith = opt.flight ? lt::Arithmetic::flight : lt::Arithmetic::reference;
  lgc::mct_t mct = 0;
  lt::AbortAimResult r;
  try {
    r = lt::abort_aimpoint(inputs, cfg, arith, &mct);
  } catch (const std::invalid_argument& e) {
    throw InputError("input", e.what());
  }
  Sink s{out};
  r.report(s);
  if (opt.flight) out["mct"] = mct;
  return r.found ? 0 : 1;
}

}  // namespace

LGC_CALC_COMMAND(abortaim, "abort aim point during the descent coast (R-446 8.2): Fig. 8.2 case or state vectors",
                 run_abortaim);

}  // namespace calc
