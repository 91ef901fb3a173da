#pragma once
// SERVICER's state as the downlink reports it (PIPTIME, RN, VN by name: the list is fixed at
// setup and the names travel with each message), in SI: what the reports compare with the truth.
#include <array>
#include <string>

#include "lgcb/lgc_downlink_t.hpp"
#include "sim/core/units.hpp"

namespace bench {

struct DownlinkNav {
  bool complete = false;  // PIPTIME and all six components were on the list
  double piptime_s = -1;
  std::array<double, 3> rn_m{}, vn_mps{};
};

inline DownlinkNav downlink_nav(const lgcb::lgc_downlink_t& d) {
  DownlinkNav out;
  int found = 0;
  for (int i = 0; i < d.n_values; ++i) {
    const std::string& n = d.names[static_cast<std::size_t>(i)];
    const double x = d.values[static_cast<std::size_t>(i)];
    if (n == "PIPTIME") out.piptime_s = x, ++found;
    for (int k = 0; k < 3; ++k) {
      if (n == std::string("RN.") + "xyz"[k]) out.rn_m[static_cast<std::size_t>(k)] = x * sim::units::kFtToM, ++found;
      if (n == std::string("VN.") + "xyz"[k]) out.vn_mps[static_cast<std::size_t>(k)] = x * sim::units::kFtToM, ++found;
    }
  }
  out.complete = found == 7;
  return out;
}

}  // namespace bench
