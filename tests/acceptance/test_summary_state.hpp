#pragma once
// A vehicle's truth state at the end of a bench run, from summary.json (vehicles.<v>.final, in
// ft and fps), as the midcourse harness's S6 in SI: what the bench tests fly on to the closest
// approach with the harness's own two-body RK4 (test_rndz_mid_support.hpp).
#include <nlohmann/json.hpp>

#include "tests/acceptance/test_rndz_mid_support.hpp"

namespace rndz_mid {

inline S6 final_state(const nlohmann::ordered_json& s, const char* vehicle) {
  const auto& f = s["vehicles"][vehicle]["final"];
  S6 x;
  for (int k = 0; k < 3; ++k) {
    x.r[k] = f["r_mci_ft"][k].get<double>() * kFtToM;
    x.v[k] = f["v_mci_fps"][k].get<double>() * kFtToM;
  }
  return x;
}

}  // namespace rndz_mid
