// lgc-calc aimpoint: the prelaunch aim point and launch window program (R-446 Sec. 5.4, Fig. 5.6;
// lgc/targeting, docs/lgc-aimpoint.md).
//   in:  {"scenario": "scenarios/r446/fig5_7.yaml", "set": ["aimpoint.family=above", ...]}
//    or  {"r_csm_mci_m": [..], "v_csm_mci_mps": [..], "t_ref_s": t, "r_site_mci_m": [..],
//         "moon_radius_m": R, "mu_m3ps2": mu (both optional: from --profile), "aimpoint": {...}}
//    plus optionally "map": {"family": "above"|"below", "theta0_lo_deg", "theta0_hi_deg",
//         "theta0_step_deg", "phi_step_deg"} for the (phi, theta_0) plane of Figs. 5.7/5.8.
//   out: the program's report (keys with units: _deg _s _fps _ft), "mct" in flight; with "map" the
//        map's windows and rows. Exit 1 if a family searched found no acceptable aim point.
#include <string>
#include <vector>

#include "lgc/targeting/aimpoint.hpp"
#include "sim/truth/moon.hpp"
#include "tools/ground/aimpoint_scenario.hpp"
#include "tools/lgc-calc/command.hpp"
#include "tools/lgc-calc/json_input.hpp"

namespace calc {

namespace {

namespace lt = lgc::targeting;

struct JsonSink {
  json& j;
  void num(const char* k, double v) { j[k] = v; }
  void num(const char* k, int v) { j[k] = v; }
  void flag(const char* k, bool v) { j[k] = v; }
  void str(const char* k, const std::string& v) { j[k] = v; }
  void vec(const char* k, const std::array<double, 3>& v) { j[k] = {v[0], v[1], v[2]}; }
  template <class T>
  void child(const char* k, const T& t) {
    JsonSink s{j[k]};
    t.report(s);
  }
};

std::array<double, 3> arr(const Vec3d& v) { return {v[0], v[1], v[2]}; }

lt::AimpointConfig config_from(const json& in) {
  lt::AimpointConfig cfg;
  if (!in.contains("aimpoint")) return cfg;
  try {
    cfg::load(YAML::Load(in["aimpoint"].dump()), "input", cfg);
  } catch (const cfg::Error& e) {
    throw InputError("aimpoint." + e.key_path(), e.reason());
  }
  return cfg;
}

json map_json(const lt::WindowMap& m) {
  json j;
  j["family"] = m.family;
  auto span = [](const lt::WindowSpan& s) {
    return json{{"exists", s.exists}, {"theta0_min_deg", s.theta0_min_deg}, {"theta0_max_deg", s.theta0_max_deg},
                {"window_s", s.window_s}};
  };
  j["optimum_dv_window"] = span(m.optimum_dv);
  j["maximum_window"] = span(m.maximum);
  JsonSink bf{j["best_free"]};
  m.best_free.report(bf);
  JsonSink ba{j["best_acceptable"]};
  m.best_acceptable.report(ba);
  for (const auto& w : m.rows) {
    json r;
    r["theta0_deg"] = w.theta0_deg;
    r["t1_s"] = w.t1_s;
    JsonSink o{r["optimum"]};
    w.optimum.report(o);
    r["any_ok"] = w.any_ok;
    r["phi_ok_min_deg"] = w.phi_ok_min_deg;
    r["phi_ok_max_deg"] = w.phi_ok_max_deg;
    r["limit_phi_low"] = w.limit_phi_low;
    r["limit_phi_high"] = w.limit_phi_high;
    j["rows"].push_back(r);
  }
  return j;
}

int run_aimpoint_cmd(const json& in, const Options& opt, json& out) {
  lt::AimpointInputs inputs;
  lt::AimpointConfig cfg;
  if (in.contains("scenario")) {
    only_keys(in, {"scenario", "set", "map"});
    std::vector<std::string> sets;
    if (in.contains("set")) {
      if (!in["set"].is_array()) throw InputError("set", "expected a list of key.path=value strings");
      for (const auto& s : in["set"]) {
        if (!s.is_string()) throw InputError("set", "expected a list of key.path=value strings");
        sets.push_back(s.get<std::string>());
      }
    }
    ground::AimpointScenario sc;
    try {
      sc = ground::load_aimpoint_scenario(text_or(in, "scenario", ""), sets);
      inputs = ground::prelaunch_load(sc);
    } catch (const cfg::Error& e) {
      throw InputError("scenario", e.what());
    } catch (const std::invalid_argument& e) {
      throw InputError("scenario", e.what());
    }
    cfg = sc.aimpoint;
    out["scenario"] = sc.name;
  } else {
    only_keys(in, {"r_csm_mci_m", "v_csm_mci_mps", "t_ref_s", "r_site_mci_m", "moon_radius_m", "mu_m3ps2",
                   "aimpoint", "map"});
    inputs.r_csm_mci_m = arr(vec3(in, "r_csm_mci_m"));
    inputs.v_csm_mci_mps = arr(vec3(in, "v_csm_mci_mps"));
    inputs.r_site_mci_m = arr(vec3(in, "r_site_mci_m"));
    inputs.t_ref_s = number_or(in, "t_ref_s", 0.0);
    inputs.mu_m3ps2 = mu_m3ps2(in, opt);
    inputs.moon_radius_m = number_or(in, "moon_radius_m", sim::moon_profile(opt.profile).radius_m);
    cfg = config_from(in);
  }
  const lt::Arithmetic arith = opt.flight ? lt::Arithmetic::flight : lt::Arithmetic::reference;
  lgc::mct_t mct = 0;
  lt::AimpointResult r;
  try {
    r = lt::run_aimpoint(inputs, cfg, arith, &mct);
  } catch (const std::invalid_argument& e) {
    throw InputError("input", e.what());
  }
  JsonSink s{out};
  r.report(s);
  if (opt.flight) out["mct"] = mct;
  if (in.contains("map")) {
    const json& m = in["map"];
    if (!m.is_object()) throw InputError("map", "expected an object");
    only_keys(m, {"family", "theta0_lo_deg", "theta0_hi_deg", "theta0_step_deg", "phi_step_deg"});
    const std::string fam = text_or(m, "family", "above");
    if (fam != "above" && fam != "below") throw InputError("map.family", "must be above or below");
    const double lo = number_or(m, "theta0_lo_deg", -6.0), hi = number_or(m, "theta0_hi_deg", 22.0);
    const double step = number_or(m, "theta0_step_deg", 0.25), phi_step = number_or(m, "phi_step_deg", 1.0);
    if (!(hi >= lo) || !(step > 0.0) || !(phi_step > 0.0) || (hi - lo) / step > 2000.0)
      throw InputError("map", "needs theta0_lo_deg <= theta0_hi_deg, positive steps, at most 2000 rows");
    out["map"] = map_json(lt::map_launch_window(inputs, cfg, fam == "above" ? lt::Family::above : lt::Family::below,
                                                lo, hi, step, phi_step, arith));
  }
  bool ok = true;
  if (!r.above.family.empty() && !r.above.found) ok = false;
  if (!r.below.family.empty() && !r.below.found) ok = false;
  return ok ? 0 : 1;
}

}  // namespace

LGC_CALC_COMMAND(aimpoint, "prelaunch aim point and launch window (R-446 5.4): scenario or state vectors",
                 run_aimpoint_cmd);

}  // namespace calc
