#include "sim/truth/moon.hpp"

#include <stdexcept>

#include "sim/core/units.hpp"

namespace sim {

MoonProfile moon_profile(LunarProfile p) {
  const double omega = 2.0 * units::kPi / kLunarSiderealDay_s;
  const std::string name(cfg::name_of(p));
  switch (p) {
    case LunarProfile::r446: return MoonProfile{name, 1741.6e3, 4.904e12, omega};
    case LunarProfile::modern: return MoonProfile{name, 1737.4e3, 4.9028e12, omega};
  }
  throw std::invalid_argument("profile: unknown lunar constants profile");
}

MoonProfile moon_profile(const std::string& name) {
  LunarProfile p{};
  if (!cfg::parse_enum(name, p))
    throw std::invalid_argument("profile: unknown lunar constants profile '" + name + "' (expected r446 or modern)");
  return moon_profile(p);
}

}  // namespace sim
