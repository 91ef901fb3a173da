#pragma once
// Lunar constants profiles: the point-mass gravity and rotation the truth simulation uses.
//
// `r446`: R-446 Vol. II states no numerical lunar radius or mu. The values are the project's
//   two-body fit of R-446 Table 9.1 (DESIGN.md "Units and constants"): R = 1741.6 km and
//   mu = 4.904e12 m^3/s^2. They reproduce R-446's tables; they are not a physical measurement.
// `modern`: IAU WGCCRE mean lunar radius R = 1737.4 km, and the GRAIL-era lunar GM
//   4902.800 km^3/s^2 (GRGM1200A / JPL DE430).
// Both profiles rotate the Moon about the MCI +z axis with the sidereal period 27.321661 d
// (IAU), so the Moon-fixed frame is the MCI frame turned by omega * t (identical at t = 0).
#include <cstdint>
#include <string>

#include "sim/core/config.hpp"

namespace sim {

// The profiles by name (SimConfig::profile).
enum class LunarProfile : std::int8_t { r446, modern };
constexpr auto enum_names(LunarProfile) { return cfg::names("r446", "modern"); }

struct MoonProfile {
  std::string name;
  double radius_m = 0.0;             // reference radius: surface altitudes are above this
  double mu_m3ps2 = 0.0;             // gravitational parameter
  double rotation_rate_radps = 0.0;  // sidereal rotation rate about MCI +z
};

inline constexpr double kLunarSiderealDay_s = 27.321661 * 86400.0;

// Throws std::invalid_argument for an unknown profile name.
MoonProfile moon_profile(const std::string& name);
MoonProfile moon_profile(LunarProfile p);

}  // namespace sim
