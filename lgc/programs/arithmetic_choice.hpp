#pragma once
// Which arithmetic a program's source is instantiated on (a program's `arithmetic` key):
// flight, the LGC's fixed point with every operation charging MCTs (lgc/fixed/arith.hpp FlightArith);
// reference, the double instance of the same source with no cycle cost, for the
// fixed-versus-double comparison (RefArith).
#include <cstdint>

#include "sim/core/config.hpp"

namespace lgc::programs {

enum class Arithmetic : std::int8_t { flight, reference };
constexpr auto enum_names(Arithmetic) { return cfg::names("flight", "reference"); }

}  // namespace lgc::programs
