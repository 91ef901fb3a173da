// libFuzzer target: `--set key.path=value` overrides (cfg::apply_set, then the loader) on the
// default scenario. Each line of the input is one --set. Bad input must end as a cfg::Error.
#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tools/lgc-bench/scenario.hpp"

namespace {
const std::string& default_scenario() {
  static const std::string text = [] {
    std::ifstream in(std::string(LGCB_SOURCE_DIR) + "/scenarios/default.yaml");
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  }();
  return text;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> sets;
  std::stringstream in(std::string(reinterpret_cast<const char*>(data), size));
  for (std::string line; std::getline(in, line);) sets.push_back(line);
  try {
    bench::Scenario sc = bench::parse_scenario(default_scenario(), "default.yaml", sets);
    (void)bench::dump_scenario(sc);
  } catch (const cfg::Error&) {
  }
  return 0;
}
