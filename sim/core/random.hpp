#pragma once
// Seeded randomness for every model. Each model derives its own stream from the scenario seed
// and its name, so adding a model never shifts another model's draws, and the same scenario and
// seed give the same bytes on every machine. Normal deviates are computed here (Box-Muller)
// because std::normal_distribution's output is library-specific.
#include <cmath>
#include <cstdint>
#include <random>
#include <string_view>

namespace sim {

// FNV-1a of the name, mixed with the seed by splitmix64.
constexpr std::uint64_t derive_seed(std::uint64_t scenario_seed, std::string_view model_name) {
  std::uint64_t h = 1469598103934665603ull;
  for (char c : model_name) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ull;
  }
  std::uint64_t z = scenario_seed + 0x9E3779B97F4A7C15ull * (h | 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

class Rng {
 public:
  explicit Rng(std::uint64_t seed = 0) : engine_(seed) {}
  Rng(std::uint64_t scenario_seed, std::string_view model_name)
      : engine_(derive_seed(scenario_seed, model_name)) {}

  // Uniform on [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

  // Standard normal deviate (Box-Muller, both values used).
  double normal() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    double u1 = uniform();
    while (u1 <= 0.0) u1 = uniform();
    const double u2 = uniform();
    const double r = std::sqrt(-2.0 * std::log(u1));
    const double a = 6.283185307179586 * u2;
    spare_ = r * std::sin(a);
    has_spare_ = true;
    return r * std::cos(a);
  }
  double normal(double mean, double sigma) { return mean + sigma * normal(); }

 private:
  std::mt19937_64 engine_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace sim
