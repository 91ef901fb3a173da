#pragma once
// summary.json `bus`: what the run's buses dropped and counted, per channel and fault
// (sim/core/bus_faults.hpp), what the scenario injected, and the steps a component took
// without its inputs; merged over the run's processes (a node process hands its part over in
// a report file).
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/core/bus_faults.hpp"

namespace bench {

struct BusReport {
  bus::FaultCounts faults;
  std::map<std::string, std::map<std::string, std::int64_t>> injected;  // channel -> kind -> n
  std::map<std::string, std::int64_t> steps_without_input;              // component -> n

  void add_steps(const std::vector<std::pair<std::string, std::int64_t>>& s) {
    for (const auto& [c, n] : s) steps_without_input[c] += n;
  }
  void merge(const BusReport& o);
  nlohmann::ordered_json to_json() const;
  static BusReport from_json(const nlohmann::json& j);
};

}  // namespace bench
