#include "tools/lgc-bench/bus_report.hpp"

namespace bench {

void BusReport::merge(const BusReport& o) {
  faults.merge(o.faults);
  for (const auto& [ch, kinds] : o.injected)
    for (const auto& [k, n] : kinds) injected[ch][k] += n;
  for (const auto& [c, n] : o.steps_without_input) steps_without_input[c] += n;
}

nlohmann::ordered_json BusReport::to_json() const {
  nlohmann::ordered_json j;
  j["dropped_total"] = faults.total() - [this] {
    std::int64_t r = 0;  // reordered messages are put back in order, not dropped
    for (const auto& [ch, row] : faults.rows()) r += row[static_cast<std::size_t>(bus::Fault::reordered)];
    return r;
  }();
  nlohmann::ordered_json f = nlohmann::ordered_json::object();
  for (const auto& [ch, row] : faults.rows()) {
    nlohmann::ordered_json c = nlohmann::ordered_json::object();
    for (int i = 0; i < static_cast<int>(bus::Fault::kCount); ++i)
      if (row[static_cast<std::size_t>(i)] != 0) c[bus::fault_name(static_cast<bus::Fault>(i))] = row[static_cast<std::size_t>(i)];
    if (!c.empty()) f[ch] = c;
  }
  j["faults"] = f;
  nlohmann::ordered_json inj = nlohmann::ordered_json::object();
  for (const auto& [ch, kinds] : injected)
    for (const auto& [k, n] : kinds) inj[ch][k] = n;
  j["injected"] = inj;
  nlohmann::ordered_json s = nlohmann::ordered_json::object();
  for (const auto& [c, n] : steps_without_input) s[c] = n;
  j["steps_without_input"] = s;
  return j;
}

BusReport BusReport::from_json(const nlohmann::json& j) {
  BusReport r;
  if (j.contains("faults"))
    for (const auto& [ch, kinds] : j["faults"].items())
      for (int i = 0; i < static_cast<int>(bus::Fault::kCount); ++i) {
        const char* name = bus::fault_name(static_cast<bus::Fault>(i));
        if (kinds.contains(name)) r.faults.add(ch, static_cast<bus::Fault>(i), kinds[name].get<std::int64_t>());
      }
  if (j.contains("injected"))
    for (const auto& [ch, kinds] : j["injected"].items())
      for (const auto& [k, n] : kinds.items()) r.injected[ch][k] += n.get<std::int64_t>();
  if (j.contains("steps_without_input"))
    for (const auto& [c, n] : j["steps_without_input"].items()) r.steps_without_input[c] += n.get<std::int64_t>();
  return r;
}

}  // namespace bench
