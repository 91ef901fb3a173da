// The R-446 registry's loader and the check that every comparison with R-446 goes through
// (r446_registry.hpp; docs/disagreements.md).
#include "tests/acceptance/r446_registry.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

namespace r446 {

namespace {

std::string text(const YAML::Node& entry, const char* key, const std::string& where) {
  const YAML::Node v = entry[key];
  if (!v || !v.IsScalar() || v.as<std::string>().empty())
    throw std::runtime_error(where + "." + key + ": missing (a non-empty text is required)");
  return v.as<std::string>();
}

double number(const YAML::Node& entry, const char* key, const std::string& where) {
  const YAML::Node v = entry[key];
  if (!v || !v.IsScalar()) throw std::runtime_error(where + "." + key + ": missing (a number is required)");
  try {
    return v.as<double>();
  } catch (const YAML::Exception&) {
    throw std::runtime_error(where + "." + key + ": not a number");
  }
}

// Enough digits to paste back into the registry.
std::string g(double x) {
  char b[40];
  std::snprintf(b, sizeof b, "%.10g", x);
  return b;
}

bool same_r446_value(double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(b)); }

// What the check was, for the results file: a tolerance about R-446's value, or our interval.
struct Bound {
  bool interval = false;
  double tolerance = 0, lo = 0, hi = 0;
};

std::string json_string(const std::string& s) {
  std::string o = "\"";
  for (const unsigned char c : s) {
    if (c == '"' || c == '\\') {
      o += '\\';
      o += static_cast<char>(c);
    } else if (c < 0x20) {
      char b[8];
      std::snprintf(b, sizeof b, "\\u%04x", c);
      o += b;
    } else {
      o += static_cast<char>(c);
    }
  }
  return o + "\"";
}

std::string json_number(double x) {
  if (!std::isfinite(x)) return "null";
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", x);
  return b;
}

// With LGCB_R446_RESULTS=FILE in the environment, every check appends one JSON line to FILE (the
// input of tools/lgc-report): the id, ours, R-446's value, the bound, the registry's status and
// whether the registry's expectation held, the test and its binary. One write(2) per line on an
// O_APPEND descriptor, so that tests running in parallel do not interleave their lines.
void record(const std::string& id, const char* status, const std::string& figure, double ours, double r446_value,
            const Bound& bound, bool agrees, bool holds, const Disagreement* d, const std::string& how) {
  const char* path = std::getenv("LGCB_R446_RESULTS");
  if (path == nullptr || *path == '\0') return;
  std::string test, binary;
  if (const auto* info = ::testing::UnitTest::GetInstance()->current_test_info())
    test = std::string(info->test_suite_name()) + "." + info->name();
  std::error_code ec;
  binary = std::filesystem::read_symlink("/proc/self/exe", ec).filename().string();
  std::string line = "{\"id\":" + json_string(id) + ",\"status\":" + json_string(status) +
                     ",\"figure\":" + json_string(figure) + ",\"ours\":" + json_number(ours) +
                     ",\"r446\":" + json_number(r446_value) + ",\"difference\":" + json_number(ours - r446_value);
  if (bound.interval)
    line += ",\"bound\":\"interval\",\"lo\":" + json_number(bound.lo) + ",\"hi\":" + json_number(bound.hi);
  else
    line += ",\"bound\":\"tolerance\",\"tolerance\":" + json_number(bound.tolerance);
  line += std::string(",\"agrees\":") + (agrees ? "true" : "false") + ",\"holds\":" + (holds ? "true" : "false");
  if (d != nullptr)
    line += ",\"measured\":" + json_number(d->measured) + ",\"band\":" + json_number(d->band) +
            ",\"registry_r446\":" + json_number(d->r446_value);
  line += ",\"check\":" + json_string(how) + ",\"test\":" + json_string(test) + ",\"binary\":" + json_string(binary) +
          "}\n";
  const int fd = ::open(path, O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) {
    ADD_FAILURE() << "LGCB_R446_RESULTS=" << path << ": cannot open for appending";
    return;
  }
  const ssize_t n = ::write(fd, line.data(), line.size());
  ::close(fd);
  if (n != static_cast<ssize_t>(line.size())) ADD_FAILURE() << "LGCB_R446_RESULTS=" << path << ": short write";
}

// The one place a comparison is judged: `agrees` is the check's own verdict, `how` says what the
// check was.
void judge(const std::string& id, double ours, double r446_value, bool agrees, const Bound& bound,
           const std::string& how) {
  const Registry& reg = registry();
  const Disagreement* d = reg.find_disagreement(id);
  const Reproduced* p = reg.find_reproduced(id);
  const double diff = ours - r446_value;
  if (d == nullptr && p == nullptr) {
    record(id, "unlisted", "", ours, r446_value, bound, agrees, false, nullptr, how);
    ADD_FAILURE() << "R-446 check " << id << " is not in " << registry_path() << ": ours " << g(ours) << ", R-446 "
                  << g(r446_value) << ", difference " << g(diff) << " (" << how << ", "
                  << (agrees ? "agrees: list it under reproduced" : "disagrees: record it under disagreements")
                  << "; docs/disagreements.md)";
    return;
  }
  if (p != nullptr) {
    record(id, "reproduced", p->figure, ours, r446_value, bound, agrees, agrees, nullptr, how);
    std::printf("R-446 REPRODUCED %s (%s): R-446 %s, ours %s, difference %s (%s)\n", id.c_str(), p->figure.c_str(),
                g(r446_value).c_str(), g(ours).c_str(), g(diff).c_str(), how.c_str());
    EXPECT_TRUE(agrees) << "R-446 check " << id << " (" << p->figure << ") no longer agrees: ours " << g(ours)
                        << ", R-446 " << g(r446_value) << ", difference " << g(diff) << " (" << how
                        << "). Find why; if it is a disagreement to keep, record it in " << registry_path()
                        << " (docs/disagreements.md)";
    return;
  }
  const bool same_value = same_r446_value(d->r446_value, r446_value);
  const bool guarded = std::abs(ours - d->measured) <= d->band;
  record(id, "disagreement", d->figure, ours, r446_value, bound, agrees, same_value && guarded && !agrees, d, how);
  std::printf("R-446 DISAGREEMENT %s (%s): R-446 %s %s, ours %s, difference %s (%s); guarded at %s +/- %s (%s); "
              "cause: %s [%s]\n",
              id.c_str(), d->figure.c_str(), g(r446_value).c_str(), d->units.c_str(), g(ours).c_str(),
              g(diff).c_str(), how.c_str(), g(d->measured).c_str(), g(d->band).c_str(), d->noise.c_str(),
              d->cause.c_str(), d->docs.c_str());
  EXPECT_TRUE(same_value)
      << id << ": the registry's r446_value " << g(d->r446_value) << " is not the test's " << g(r446_value);
  EXPECT_TRUE(guarded)
      << id << " moved: ours " << g(ours) << " is outside the guarded " << g(d->measured) << " +/- " << g(d->band)
      << " (" << d->noise << "). If the change is meant (or an improvement), set measured: " << g(ours) << " in "
      << registry_path() << " and say why in the commit (docs/disagreements.md)";
  EXPECT_FALSE(agrees) << id << " now agrees with R-446 (" << how << "): move it from disagreements to reproduced in "
                       << registry_path();
}

}  // namespace

const Disagreement* Registry::find_disagreement(const std::string& id) const {
  for (const auto& d : disagreements)
    if (d.id == id) return &d;
  return nullptr;
}
const Reproduced* Registry::find_reproduced(const std::string& id) const {
  for (const auto& r : reproduced)
    if (r.id == id) return &r;
  return nullptr;
}

std::string registry_path() {
#ifdef LGCB_SOURCE_DIR
  return std::string(LGCB_SOURCE_DIR) + "/tests/acceptance/disagreements.yaml";
#else
  return "tests/acceptance/disagreements.yaml";
#endif
}

Registry load_registry(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
  Registry reg;
  const YAML::Node ds = root["disagreements"], rs = root["reproduced"];
  if (!ds || !ds.IsSequence()) throw std::runtime_error(path + ": disagreements: missing (a list is required)");
  if (!rs || !rs.IsSequence()) throw std::runtime_error(path + ": reproduced: missing (a list is required)");
  for (std::size_t i = 0; i < ds.size(); ++i) {
    const std::string where = path + ": disagreements[" + std::to_string(i) + "]";
    Disagreement d;
    d.id = text(ds[i], "id", where);
    const std::string w = path + ": " + d.id;
    d.figure = text(ds[i], "r446", w);
    d.units = text(ds[i], "units", w);
    d.r446_value = number(ds[i], "r446_value", w);
    d.measured = number(ds[i], "measured", w);
    d.band = number(ds[i], "band", w);
    d.noise = text(ds[i], "noise", w);
    d.band_why = text(ds[i], "band_why", w);
    d.run = text(ds[i], "run", w);
    d.arithmetic = text(ds[i], "arithmetic", w);
    d.cause = text(ds[i], "cause", w);
    d.docs = text(ds[i], "docs", w);
    if (!(d.band >= 0)) throw std::runtime_error(w + ".band: must be >= 0");
    if (d.noise != "deterministic" && d.noise != "monte carlo")
      throw std::runtime_error(w + ".noise: must be 'deterministic' or 'monte carlo'");
    if (reg.find_disagreement(d.id)) throw std::runtime_error(w + ": listed twice");
    reg.disagreements.push_back(d);
  }
  for (std::size_t i = 0; i < rs.size(); ++i) {
    const std::string where = path + ": reproduced[" + std::to_string(i) + "]";
    Reproduced r;
    r.id = text(rs[i], "id", where);
    r.figure = text(rs[i], "r446", path + ": " + r.id);
    if (reg.find_reproduced(r.id) || reg.find_disagreement(r.id))
      throw std::runtime_error(path + ": " + r.id + ": listed twice");
    reg.reproduced.push_back(r);
  }
  return reg;
}

const Registry& registry() {
  static const Registry reg = load_registry(registry_path());
  return reg;
}

void check(const std::string& id, double ours, double r446_value, double tolerance) {
  Bound b;
  b.tolerance = tolerance;
  judge(id, ours, r446_value, std::abs(ours - r446_value) <= tolerance, b, "check |ours - R-446| <= " + g(tolerance));
}

void check_inside(const std::string& id, double ours, double r446_value, double lo, double hi) {
  Bound b;
  b.interval = true;
  b.lo = lo;
  b.hi = hi;
  judge(id, ours, r446_value, lo <= r446_value && r446_value <= hi, b,
        "check R-446 inside our interval " + g(lo) + " .. " + g(hi));
}

}  // namespace r446
