#include "tools/lgc-calc/json_input.hpp"

#include <cmath>
#include <sstream>

#include "sim/truth/moon.hpp"

namespace calc {

namespace {
const json& field(const json& in, const std::string& key) {
  if (!in.is_object()) throw InputError("(top level)", "the input must be a JSON object");
  const auto it = in.find(key);
  if (it == in.end()) throw InputError(key, "missing");
  return *it;
}
double as_number(const json& j, const std::string& key) {
  if (!j.is_number()) throw InputError(key, "expected a number, got " + j.dump());
  const double v = j.get<double>();
  if (!std::isfinite(v)) throw InputError(key, "not finite");
  return v;
}
}  // namespace

double number(const json& in, const std::string& key) { return as_number(field(in, key), key); }

double number_or(const json& in, const std::string& key, double fallback) {
  return in.contains(key) ? number(in, key) : fallback;
}

Vec3d vec3(const json& in, const std::string& key) {
  const json& j = field(in, key);
  if (!j.is_array() || j.size() != 3)
    throw InputError(key, "expected an array of 3 numbers, got " + j.dump());
  Vec3d v{};
  for (int i = 0; i < 3; ++i) v[i] = as_number(j[i], key + "[" + std::to_string(i) + "]");
  return v;
}

std::string text_or(const json& in, const std::string& key, const std::string& fallback) {
  if (!in.contains(key)) return fallback;
  const json& j = in.at(key);
  if (!j.is_string()) throw InputError(key, "expected a string, got " + j.dump());
  return j.get<std::string>();
}

int integer_or(const json& in, const std::string& key, int fallback) {
  if (!in.contains(key)) return fallback;
  const json& j = in.at(key);
  if (!j.is_number_integer()) throw InputError(key, "expected an integer, got " + j.dump());
  return j.get<int>();
}

void only_keys(const json& in, std::initializer_list<const char*> known) {
  if (!in.is_object()) throw InputError("(top level)", "the input must be a JSON object");
  for (const auto& [k, v] : in.items()) {
    bool ok = false;
    for (const char* n : known) ok = ok || k == n;
    if (!ok) {
      std::ostringstream s;
      s << "unknown key (known:";
      for (const char* n : known) s << ' ' << n;
      s << ')';
      throw InputError(k, s.str());
    }
  }
}

double mu_m3ps2(const json& in, const Options& opt) {
  if (in.contains("mu_m3ps2")) {
    const double mu = number(in, "mu_m3ps2");
    if (!(mu > 0)) throw InputError("mu_m3ps2", "must be positive");
    return mu;
  }
  try {
    return sim::moon_profile(opt.profile).mu_m3ps2;
  } catch (const std::exception& e) {
    throw InputError("--profile", e.what());
  }
}

void check_flight_range(const std::string& key, double value, double limit, const char* scale) {
  if (!(std::fabs(value) < limit)) {
    std::ostringstream s;
    s << value << " does not fit the flight scale " << scale << " (|value| < " << limit
      << "); use --arith reference or a lunar-sized case";
    throw InputError(key, s.str());
  }
}
void check_flight_range(const std::string& key, const Vec3d& v, double limit, const char* scale) {
  for (int i = 0; i < 3; ++i) check_flight_range(key + "[" + std::to_string(i) + "]", v[i], limit, scale);
}

json to_json(const Vec3d& v) { return json::array({v[0], v[1], v[2]}); }

}  // namespace calc
