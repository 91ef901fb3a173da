#pragma once
// The downlink list: named erasable values that programs choose to expose, and how each is
// decoded from its scaled word(s) to R-446's units (ft, fps, deg, s). A program adds entries at
// setup; the LGC component fills lgc_downlink_t from them each downlink period.
#include <string>
#include <vector>

#include "lgc/erasable/erasable.hpp"
#include "lgc/erasable/registry.hpp"
#include "sim/core/units.hpp"

namespace lgc::downlink {

// Engineering unit -> display unit factors (exact definitions: 1 ft = 0.3048 m).
using sim::units::kFtPerM;
using sim::units::kFpsPerMPerCs;
inline constexpr double kDegPerRev = 360.0;
inline constexpr double kSPerCs = 0.01;

struct Entry {
  std::string name;   // shown name, e.g. "RN.x"
  std::string var;    // erasable variable
  int index = 0;      // element (DP vectors: 0..2; SP arrays: word index)
  bool dp = true;     // DP (else SP)
  double factor = 1;  // display value = erasable value (in the variable's unit) * factor
  std::string unit;   // display unit
};

class List {
 public:
  // Adds one value. Throws std::out_of_range if `var` is not allocated.
  void add(const ErasableRegistry& reg, Entry e);
  // A DP vector's three components as NAME.x, NAME.y, NAME.z.
  void add_vector(const ErasableRegistry& reg, const std::string& var, double factor, const std::string& unit);
  const std::vector<Entry>& entries() const { return entries_; }
  // Decoded value of entry i from erasable.
  double value(const Erasable& e, std::size_t i) const;

 private:
  std::vector<Entry> entries_;
  std::vector<const ErasableVar*> vars_;
};

}  // namespace lgc::downlink
