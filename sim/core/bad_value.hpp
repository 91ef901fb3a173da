#pragma once
// A message that decodes but holds a value its reader cannot take (an IMU mode outside 0..3): the
// reader throws BadValue from its subscription handler, and the bus drops the message and counts
// it on its channel as `bad_value` (sim/core/bus_faults.hpp), as a real interface ignores a word
// it cannot act on. Any other exception out of a handler is a bench error and ends the run.
// Header-only, so that a model's message conversions (imu_model/fill.cpp) need not link the bus.
#include <stdexcept>

namespace bus {

struct BadValue : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

}  // namespace bus
