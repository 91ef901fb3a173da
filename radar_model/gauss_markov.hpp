#pragma once
// First-order Gauss-Markov process with stationary standard deviation sigma and correlation
// time tau: x <- phi x + sigma sqrt(1 - phi^2) w, phi = exp(-dt / tau). tau = 0 gives white
// noise (a fresh N(0, sigma^2) draw per step). The first step draws from the stationary law.
#include <cmath>

#include "sim/core/random.hpp"

namespace radar {

class GaussMarkov {
 public:
  double step(sim::Rng& rng, double sigma, double tau_s, double dt_s) {
    const double w = rng.normal();
    if (!started_ || tau_s <= 0.0) {
      started_ = true;
      x_ = sigma * w;
      return x_;
    }
    if (dt_s != last_dt_s_ || tau_s != last_tau_s_) {  // a fixed frame pays for exp once
      last_dt_s_ = dt_s;
      last_tau_s_ = tau_s;
      phi_ = std::exp(-dt_s / tau_s);
      gain_ = std::sqrt(1.0 - phi_ * phi_);
    }
    x_ = phi_ * x_ + sigma * gain_ * w;
    return x_;
  }
  double value() const { return x_; }

 private:
  double x_ = 0.0;
  bool started_ = false;
  double last_dt_s_ = -1.0, last_tau_s_ = -1.0, phi_ = 0.0, gain_ = 0.0;
};

}  // namespace radar
