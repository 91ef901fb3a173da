// libFuzzer target: a scenario file through the loader (tools/lgc-bench/scenario.cpp).
// Bad input must end as a cfg::Error ("FILE: key.path: reason"); anything else that escapes,
// a crash or a sanitizer report is a finding. A scenario that loads must print back (the
// resolved scenario) to text that loads again to the same scenario: a run is rerun from it.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "tools/lgc-bench/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  bench::Scenario sc;
  try {
    sc = bench::parse_scenario(text, "fuzz.yaml");
  } catch (const cfg::Error&) {
    return 0;
  }
  const std::string dumped = bench::dump_scenario(sc);
  try {
    bench::Scenario again = bench::parse_scenario(dumped, "resolved.yaml");
    if (bench::dump_scenario(again) != dumped) {
      std::fprintf(stderr, "the resolved scenario does not print back the same:\n%s\n", dumped.c_str());
      std::abort();
    }
  } catch (const cfg::Error& e) {
    std::fprintf(stderr, "the resolved scenario does not load: %s\n%s\n", e.what(), dumped.c_str());
    std::abort();
  }
  return 0;
}
