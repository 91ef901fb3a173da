#include "sim/truth/rcs.hpp"

#include <cmath>

namespace sim {
namespace {

std::array<std::array<double, 3>, kRcsJets> build() {
  std::array<std::array<double, 3>, kRcsJets> d{};
  for (int q = 0; q < 4; ++q) {
    // Quad q at 45 + 90 q deg from +Y toward +Z: the signs of its Y and Z coordinates.
    const double az = (45.0 + 90.0 * q) * 3.14159265358979323846 / 180.0;
    const double sy = std::cos(az) > 0 ? 1.0 : -1.0;
    const double sz = std::sin(az) > 0 ? 1.0 : -1.0;
    d[4 * q + 0] = {1.0, 0.0, 0.0};
    d[4 * q + 1] = {-1.0, 0.0, 0.0};
    d[4 * q + 2] = {0.0, -sy, 0.0};
    d[4 * q + 3] = {0.0, 0.0, -sz};
  }
  return d;
}

}  // namespace

const std::array<std::array<double, 3>, kRcsJets>& rcs_jet_directions() {
  static const auto table = build();
  return table;
}

}  // namespace sim
