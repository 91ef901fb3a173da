// Validation of a SimConfig built in code or loaded from YAML: the same visit() checks the
// YAML loader runs, then the cross-field checks that need the lunar constants profile.
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/truth/moon.hpp"
#include "sim/truth/sim_config.hpp"
#include "sim/core/units.hpp"

namespace sim {
namespace {

// A visitor that only runs the checks, naming the dotted path of the field that failed.
class Checker {
 public:
  explicit Checker(std::string path) : path_(std::move(path)) {}
  template <class T> void field(const char* key, T&, const char*) { last_ = join(key); }
  template <class S> void child(const char* key, S& sub) {
    last_ = join(key);
    Checker inner(last_);
    sub.visit(inner);
  }
  template <class S> void list(const char* key, std::vector<S>& items) {
    last_ = join(key);
    for (std::size_t i = 0; i < items.size(); ++i) {
      Checker inner(last_ + "[" + std::to_string(i) + "]");
      items[i].visit(inner);
    }
  }
  void check(bool ok, const std::string& reason) {
    if (!ok) throw std::invalid_argument((last_.empty() ? path_ : last_) + ": " + reason);
  }
  void check_struct(bool ok, const std::string& reason) {
    if (!ok) throw std::invalid_argument(path_ + ": " + reason);
  }

 private:
  std::string join(const char* key) const { return path_.empty() ? key : path_ + "." + key; }
  std::string path_, last_;
};

[[noreturn]] void fail(const std::string& path, const std::string& reason) {
  throw std::invalid_argument(path + ": " + reason);
}

double norm(const std::array<double, 3>& x) {
  return std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
}

// Perilune radius of the two-body orbit through (r, v); the radius itself if it is falling in.
double perilune_radius_m(const std::array<double, 3>& r, const std::array<double, 3>& v,
                         double mu) {
  const double rn = norm(r);
  const double v2 = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
  const std::array<double, 3> h{r[1] * v[2] - r[2] * v[1], r[2] * v[0] - r[0] * v[2],
                                r[0] * v[1] - r[1] * v[0]};
  const double energy = 0.5 * v2 - mu / rn;
  const double p = (h[0] * h[0] + h[1] * h[1] + h[2] * h[2]) / mu;
  const double e = std::sqrt(std::max(0.0, 1.0 + 2.0 * energy * p / mu));
  return p / (1.0 + e);
}

void check_orbit(const OrbitInit& o, const MoonProfile& moon, const std::string& path) {
  if (!(units::nm_to_m(o.altitude_nm) > 0.0))
    fail(path + ".altitude_nm", "orbit at or below the lunar surface (altitude must be > 0 nm "
                                "above the " + moon.name + " reference radius)");
}

}  // namespace

void validate(const SimConfig& config, const std::string& prefix) {
  SimConfig copy = config;
  Checker checker(prefix);
  copy.visit(checker);

  const MoonProfile moon = moon_profile(config.profile);
  const std::string p = prefix.empty() ? "" : prefix + ".";
  if (!config.lem.enabled && !config.csm.enabled)
    fail(prefix, "the scenario has neither a LEM nor a CSM (lem.enabled and csm.enabled false)");

  if (config.lem.enabled) {
    const LemConfig& lem = config.lem;
    const double site_radius = moon.radius_m + units::ft_to_m(lem.site.altitude_ft);
    if (!(site_radius > 0.5 * moon.radius_m))
      fail(p + "lem.site.altitude_ft", "site below half the lunar radius");
    if (lem.initial == LemInitial::orbit) check_orbit(lem.orbit, moon, p + "lem.orbit");
    if (lem.initial == LemInitial::state && !(norm(lem.state.r_mci_m) > site_radius))
      fail(p + "lem.state.r_mci_m", "position at or below the lunar surface (|r| must exceed "
                                    "the reference radius plus lem.site.altitude_ft)");
    // An injection's orbit may cut the surface (R-446 9.2.2); its point must be above the site.
    if (lem.initial == LemInitial::injection &&
        !(moon.radius_m + units::ft_to_m(lem.injection.altitude_ft) > site_radius))
      fail(p + "lem.injection.altitude_ft", "injection at or below the lunar surface (the altitude must exceed "
                                            "lem.site.altitude_ft)");
    if (lem.initial != LemInitial::state && lem.state.dispersion.enabled())
      fail(p + "lem.state.dispersion", "applies to initial: state only (initial is " + std::string(cfg::name_of(lem.initial)) + ")");
    if (lem.initial != LemInitial::on_surface) {
      const auto& q = lem.attitude.q_body_to_mci;
      if (!(std::fabs(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3] - 1.0) < 1e-6))
        fail(p + "lem.attitude.q_body_to_mci", "must be a unit quaternion");
    }
  }
  if (config.csm.enabled) {
    const CsmConfig& csm = config.csm;
    if (csm.initial == CsmInitial::orbit) check_orbit(csm.orbit, moon, p + "csm.orbit");
    if (csm.initial != CsmInitial::state && csm.state.dispersion.enabled())
      fail(p + "csm.state.dispersion", "applies to initial: state only (initial is " + std::string(cfg::name_of(csm.initial)) + ")");
    if (csm.initial == CsmInitial::state) {
      if (!(norm(csm.state.r_mci_m) > moon.radius_m))
        fail(p + "csm.state.r_mci_m", "position at or below the lunar surface");
      if (!(perilune_radius_m(csm.state.r_mci_m, csm.state.v_mci_mps, moon.mu_m3ps2) >
            moon.radius_m))
        fail(p + "csm.state.v_mci_mps", "orbit perilune below the lunar surface");
    }
    const auto& q = csm.attitude.q_body_to_mci;
    if (!(std::fabs(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3] - 1.0) < 1e-6))
      fail(p + "csm.attitude.q_body_to_mci", "must be a unit quaternion");
  }
}

}  // namespace sim
