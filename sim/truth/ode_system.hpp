#pragma once
// The truth's equations of motion as the integrators see them: one vehicle's translational
// state, its derivative and the two impact root functions.
#include <array>

namespace sim {

// State layout: r_mci_m[3], v_mci_mps[3], mass_kg, dv_sensed_mci_mps[3].
inline constexpr int kStateSize = 10;
using StateVector = std::array<double, kStateSize>;

class OdeSystem {
 public:
  virtual ~OdeSystem() = default;
  virtual void rhs(double t_s, const double* y, double* ydot) const = 0;
  // Two root functions, CVODE directions {+1, -1}: g[0] rising through zero arms the impact
  // check after a lift-off; g[1] falling through zero is a surface impact.
  static constexpr int kRoots = 2;
  virtual void root_functions(double t_s, const double* y, double* g) const = 0;
};

}  // namespace sim
