// The R-446 registry's count, for ctest's own output (tests/acceptance/CMakeLists.txt names the
// test "R-446 checks: N reproduced, M disagreements (guarded)" from its configure-time count).
// Reads tests/acceptance/disagreements.yaml, checks each entry (its docs pointer names a file of
// the tree; its measured value is not R-446's), prints every disagreement with R-446's value, ours
// and the difference, and fails if the counts are not those of the test's name (argv).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "tests/acceptance/r446_registry.hpp"

int main(int argc, char** argv) {
  try {
    const r446::Registry reg = r446::load_registry(r446::registry_path());
    int bad = 0;
    std::printf("%-44s %12s %14s %12s  %s\n", "disagreement", "R-446", "ours", "difference", "R-446 figure");
    for (const auto& d : reg.disagreements) {
      std::printf("%-44s %12.6g %14.8g %12.4g  %s [%s]\n", d.id.c_str(), d.r446_value, d.measured,
                  d.measured - d.r446_value, d.figure.c_str(), d.units.c_str());
      const std::string file = d.docs.substr(0, d.docs.find('#'));
      if (!std::filesystem::exists(std::filesystem::path(LGCB_SOURCE_DIR) / file)) {
        std::printf("  %s: docs: %s is not a file of the tree\n", d.id.c_str(), file.c_str());
        ++bad;
      }
      if (d.measured == d.r446_value) {
        std::printf("  %s: measured equals R-446's value: not a disagreement\n", d.id.c_str());
        ++bad;
      }
    }
    std::printf("R-446 checks: %zu reproduced, %zu disagreements (guarded)\n", reg.reproduced.size(),
                reg.disagreements.size());
    if (argc == 3 && (std::atoi(argv[1]) != static_cast<int>(reg.reproduced.size()) ||
                      std::atoi(argv[2]) != static_cast<int>(reg.disagreements.size()))) {
      std::printf("the test's name says %s reproduced, %s disagreements: reconfigure (cmake) after editing the registry\n",
                  argv[1], argv[2]);
      ++bad;
    }
    return bad == 0 ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
}
