#pragma once
// Unit conversions between R-446's units (ft, fps, lb, lbf, nm, deg) and SI.
// Exact by definition (international foot and pound, standard gravity, international nautical
// mile), so a config written in R-446 units converts without loss of meaning.
namespace sim::units {

inline constexpr double kFtToM = 0.3048;                 // international foot
inline constexpr double kNmToM = 1852.0;                 // international nautical mile
inline constexpr double kFtPerM = 1.0 / kFtToM;          // ft per m
// The LGC's velocity words are in m/cs (centiseconds): m/cs -> ft/s for displays and downlink.
inline constexpr double kFpsPerMPerCs = 100.0 / kFtToM;
inline constexpr double kLbToKg = 0.45359237;            // avoirdupois pound (mass)
inline constexpr double kG0Mps2 = 9.80665;               // standard gravity (defines lbf and Isp)
inline constexpr double kLbfToN = kLbToKg * kG0Mps2;     // 4.4482216152605 N
inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kDegToRad = kPi / 180.0;

inline constexpr double ft_to_m(double ft) { return ft * kFtToM; }
inline constexpr double m_to_ft(double m) { return m / kFtToM; }
inline constexpr double nm_to_m(double nm) { return nm * kNmToM; }
inline constexpr double lb_to_kg(double lb) { return lb * kLbToKg; }
inline constexpr double kg_to_lb(double kg) { return kg / kLbToKg; }
inline constexpr double lbf_to_n(double lbf) { return lbf * kLbfToN; }
inline constexpr double deg_to_rad(double deg) { return deg * kDegToRad; }
inline constexpr double rad_to_deg(double rad) { return rad / kDegToRad; }

}  // namespace sim::units
