#include "radar_model/rr_geometry.hpp"

#include <algorithm>
#include <cmath>

namespace radar {

Eigen::Vector3d boresight_navbase(const GimbalAngles& g) {
  const double ss = std::sin(g.shaft_rad), cs = std::cos(g.shaft_rad);
  const double st = std::sin(g.trunnion_rad), ct = std::cos(g.trunnion_rad);
  return {ss * ct, -st, cs * ct};
}

GimbalAngles angles_for(const Eigen::Vector3d& los_nb, int antenna_mode) {
  const Eigen::Vector3d u = los_nb.normalized();
  GimbalAngles g;
  // atan2 form of asin(-u.y): stays accurate near +-90 deg.
  g.trunnion_rad = std::atan2(-u.y(), std::hypot(u.x(), u.z()));
  g.shaft_rad = std::atan2(u.x(), u.z());
  if (antenna_mode == 2) {
    g.shaft_rad = wrap_pi(g.shaft_rad + kPi);
    g.trunnion_rad = wrap_pi(kPi - g.trunnion_rad);
  }
  return g;
}

bool in_coverage(const GimbalAngles& g, const GimbalLimits& lim) {
  const double deg = 180.0 / kPi;
  const double s = g.shaft_rad * deg;
  const double t = std::abs(g.trunnion_rad * deg);
  // A zero lower trunnion limit means none (mode 1 includes T = 0).
  const bool above_min = lim.trunnion_min_abs_deg <= 0.0 || t > lim.trunnion_min_abs_deg;
  // A 180 deg upper limit means none (mode 2 includes T = 180).
  const bool below_max = lim.trunnion_max_abs_deg >= 180.0 || t < lim.trunnion_max_abs_deg;
  return s > lim.shaft_min_deg && s < lim.shaft_max_deg && above_min && below_max;
}

Eigen::Matrix3d body_from_navbase(const std::vector<double>& e) {
  const double d = kPi / 180.0;
  return (Eigen::AngleAxisd(e.at(0) * d, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(e.at(1) * d, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(e.at(2) * d, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

double angle_between(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

bool moon_masks(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, double radius_m) {
  const double r = std::min({radius_m, p0.norm(), p1.norm()});
  const Eigen::Vector3d d = p1 - p0;
  const double dd = d.squaredNorm();
  if (dd == 0.0) return false;
  // Closest approach of the segment to the centre; |p0 + t d|^2 is a parabola in t.
  const double t = -p0.dot(d) / dd;
  if (t <= 0.0 || t >= 1.0) return false;  // the endpoints are outside (or on) the sphere
  return (p0 + t * d).squaredNorm() < r * r * (1.0 - 1e-15);
}

}  // namespace radar
