#pragma once
// Radar words in the LGC's scaling: 15-bit unsigned counts shifted into RNRAD.
//   RR range:       9.38 ft/bit (low scale) or 75.04 ft/bit (high scale, 8x: Luminary SCALADJ
//                   shifts a high-scale reading left three places)
//   RR range rate:  word = 17000 - rdot / 0.6278 ft/s  (Luminary RDOTBIAS = 17000 counts,
//                   RDOTCONV = -0.6278 ft/s per count); rdot > 0 opening
//   LR altitude:    1.079 ft/bit (low scale) or 5.395 ft/bit (high scale, 5x; Luminary LRRATIO
//                   ~ 5), slant range along the altimeter beam
//   LR velocity:    word = 12288 + v / scale (Luminary LVELBIAS = -12288 counts, the 153.6 kc
//                   bias); scale VX -0.644, VY 1.212, VZ 0.8668 ft/s per bit (Luminary V*SCAL)
// Counts are rounded to nearest and saturate at 0 and 32767.
#include <cstdint>
#include "sim/core/units.hpp"

namespace radar {

using sim::units::kFtPerM;
using sim::units::kFtToM;
using sim::units::kNmToM;
inline constexpr std::int32_t kWordMax = 32767;

inline constexpr double kRrRangeLowFtPerBit = 9.38;
inline constexpr double kRrRangeHighFtPerBit = 75.04;
inline constexpr double kRrRateFpsPerBit = 0.6278;
inline constexpr std::int32_t kRrRateBiasCounts = 17000;
inline constexpr double kLrAltLowFtPerBit = 1.079;
inline constexpr double kLrAltHighFtPerBit = 5.0 * 1.079;
inline constexpr std::int32_t kLrVelBiasCounts = 12288;
inline constexpr double kLrVelFpsPerBit[3] = {-0.644, 1.212, 0.8668};  // VX, VY, VZ

std::int32_t saturate_word(double counts);
std::int32_t rr_range_word(double range_m, bool high_scale);
double rr_range_from_word(std::int32_t word, bool high_scale);  // [m]
std::int32_t rr_range_rate_word(double range_rate_mps);
double rr_range_rate_from_word(std::int32_t word);  // [m/s]
std::int32_t lr_altitude_word(double slant_range_m, bool high_scale);
double lr_altitude_from_word(std::int32_t word, bool high_scale);  // [m]
std::int32_t lr_velocity_word(double v_mps, int axis);               // axis 0 VX, 1 VY, 2 VZ
double lr_velocity_from_word(std::int32_t word, int axis);           // [m/s]

}  // namespace radar
