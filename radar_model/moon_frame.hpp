#pragma once
// The Moon-fixed frame and the landing-site east-north-up frame.
//
// The Moon rotates about MCI z: the Moon-fixed frame is MCI turned by
//   theta(t) = angle_at_epoch + rate * (t - epoch),
// so a Moon-fixed vector x_f = Rz(-theta) x_mci. The default rate is the sidereal month
// (27.321661 d), the rotation R-446 5.4 describes as "approximately 13 degrees per day".
// The landing site sits at latitude / longitude (Moon-fixed, east positive) on a sphere of radius
// radius_m; its ENU frame has x east, y north, z up, origin at the site point.
#include <Eigen/Dense>

#include "sim/core/time.hpp"

namespace radar {

inline constexpr double kSiderealMonthS = 27.321661 * 86400.0;
inline constexpr double kPi = 3.14159265358979323846;
// R-446 profile lunar radius (DESIGN.md "Units and constants": ~1741.6 km fits Table 9.1).
inline constexpr double kR446MoonRadiusM = 1741.6e3;

struct MoonRotationConfig {
  double rate_radps = 2.0 * kPi / kSiderealMonthS;
  double angle_at_epoch_rad = 0.0;
  double epoch_s = 0.0;

  template <class A>
  void visit(A& a) {
    a.field("rate_radps", rate_radps, "Moon rotation rate about MCI z [rad/s] (sidereal month)");
    a.field("angle_at_epoch_rad", angle_at_epoch_rad,
            "angle from MCI x to Moon-fixed x (prime meridian) at the epoch [rad]");
    a.field("epoch_s", epoch_s, "sim time of that angle [s]");
  }

  double angle_rad(sim::time_ns t) const {
    return angle_at_epoch_rad + rate_radps * (sim::to_seconds(t) - epoch_s);
  }
  Eigen::Matrix3d fixed_from_mci(sim::time_ns t) const {
    return Eigen::AngleAxisd(-angle_rad(t), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  }
  Eigen::Vector3d omega_mci() const { return {0.0, 0.0, rate_radps}; }
};

struct SiteConfig {
  double latitude_deg = 0.0;
  double longitude_deg = 0.0;
  double radius_m = kR446MoonRadiusM;

  template <class A>
  void visit(A& a) {
    a.field("latitude_deg", latitude_deg, "landing-site latitude, Moon-fixed [deg]");
    a.check(latitude_deg >= -90.0 && latitude_deg <= 90.0, "must be within [-90, 90]");
    a.field("longitude_deg", longitude_deg, "landing-site longitude, east positive [deg]");
    a.field("radius_m", radius_m, "landing-site radius from the Moon's centre [m]");
    a.check(radius_m > 0.0, "must be positive");
  }
};

// Transforms between MCI and the site's ENU frame at a given sim time.
class SiteFrame {
 public:
  SiteFrame(const SiteConfig& site, const MoonRotationConfig& moon);

  const Eigen::Matrix3d& enu_from_fixed() const { return enu_from_fixed_; }
  const Eigen::Vector3d& origin_fixed_m() const { return origin_fixed_m_; }
  Eigen::Matrix3d enu_from_mci(sim::time_ns t) const { return enu_from_fixed_ * moon_.fixed_from_mci(t); }

  Eigen::Vector3d point_to_enu(const Eigen::Vector3d& r_mci_m, sim::time_ns t) const;
  Eigen::Vector3d point_to_mci(const Eigen::Vector3d& r_enu_m, sim::time_ns t) const;
  // Velocity relative to the rotating Moon, in ENU axes.
  Eigen::Vector3d surface_relative_velocity_enu(const Eigen::Vector3d& r_mci_m,
                                                const Eigen::Vector3d& v_mci_mps,
                                                sim::time_ns t) const;
  // The Moon's centre in ENU coordinates: (0, 0, -radius).
  Eigen::Vector3d moon_centre_enu() const { return {0.0, 0.0, -site_.radius_m}; }
  const MoonRotationConfig& moon() const { return moon_; }
  const SiteConfig& site() const { return site_; }

 private:
  SiteConfig site_;
  MoonRotationConfig moon_;
  Eigen::Matrix3d enu_from_fixed_;
  Eigen::Vector3d origin_fixed_m_;
};

}  // namespace radar
