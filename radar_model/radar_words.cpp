#include "radar_model/radar_words.hpp"

#include <cmath>

namespace radar {

std::int32_t saturate_word(double counts) {
  if (!(counts > 0.0)) return 0;  // also NaN
  if (counts >= kWordMax) return kWordMax;
  return static_cast<std::int32_t>(std::lround(counts));
}

std::int32_t rr_range_word(double range_m, bool high) {
  return saturate_word(range_m * kFtPerM / (high ? kRrRangeHighFtPerBit : kRrRangeLowFtPerBit));
}
double rr_range_from_word(std::int32_t w, bool high) {
  return w * (high ? kRrRangeHighFtPerBit : kRrRangeLowFtPerBit) * kFtToM;
}
std::int32_t rr_range_rate_word(double rdot_mps) {
  return saturate_word(kRrRateBiasCounts - rdot_mps * kFtPerM / kRrRateFpsPerBit);
}
double rr_range_rate_from_word(std::int32_t w) {
  return (kRrRateBiasCounts - w) * kRrRateFpsPerBit * kFtToM;
}
std::int32_t lr_altitude_word(double slant_m, bool high) {
  return saturate_word(slant_m * kFtPerM / (high ? kLrAltHighFtPerBit : kLrAltLowFtPerBit));
}
double lr_altitude_from_word(std::int32_t w, bool high) {
  return w * (high ? kLrAltHighFtPerBit : kLrAltLowFtPerBit) * kFtToM;
}
std::int32_t lr_velocity_word(double v_mps, int axis) {
  return saturate_word(kLrVelBiasCounts + v_mps * kFtPerM / kLrVelFpsPerBit[axis]);
}
double lr_velocity_from_word(std::int32_t w, int axis) {
  return (w - kLrVelBiasCounts) * kLrVelFpsPerBit[axis] * kFtToM;
}

}  // namespace radar
