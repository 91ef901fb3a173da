#include "tools/lgc-bench/touchdown_report.hpp"

#include <cmath>

#include <Eigen/Dense>

#include "sim/core/time.hpp"
#include "sim/core/units.hpp"
#include "sim/truth/initial_state.hpp"

namespace bench {

using Eigen::Vector3d;
using sim::units::kg_to_lb;
using sim::units::m_to_ft;

namespace {

// Below this horizontal speed at contact the track has no direction worth splitting the miss
// along (a vertical descent's last few ft/s leave mm/s of noise).
constexpr double kTrackMin_mps = 0.01;

double deg(double rad) { return rad * 180.0 / 3.14159265358979323846; }

}  // namespace

nlohmann::ordered_json TouchdownReport::json() const {
  const lgcb::touchdown_t& m = *last_;
  const double t_s = sim::to_seconds(m.contact_t_ns);
  // Into the Moon-fixed frame at the contact time: the contact point and the surface-relative
  // velocity, comparable with the site (fixed in the rotating Moon).
  const Eigen::Matrix3d to_fixed = sim::moon_fixed_to_mci(moon_, t_s).transpose();
  const Vector3d r(m.r_mci_m[0], m.r_mci_m[1], m.r_mci_m[2]);
  const Vector3d v(m.v_mci_mps[0], m.v_mci_mps[1], m.v_mci_mps[2]);
  const Vector3d p = to_fixed * r;
  const Vector3d v_rel = to_fixed * (v - Vector3d(0.0, 0.0, moon_.rotation_rate_radps).cross(r));
  const Vector3d s = sim::site_position_fixed_m(site_, moon_);
  // The site's local frame: up, north (along the meridian), east.
  const Vector3d up = s.normalized();
  const Vector3d north = (Vector3d::UnitZ() - up.z() * up).norm() > 1e-12
                             ? Vector3d(Vector3d::UnitZ() - up.z() * up).normalized()
                             : Vector3d(-up.x(), -up.y(), 0.0).normalized();  // at a pole
  const Vector3d east = north.cross(up);
  const Vector3d d = p - s;

  nlohmann::ordered_json j;
  j["t_s"] = t_s;
  j["vertical_fps"] = m_to_ft(m.vertical_mps);
  j["horizontal_fps"] = m_to_ft(m.horizontal_mps);
  j["latitude_deg"] = deg(std::asin(p.z() / p.norm()));
  j["longitude_deg"] = deg(std::atan2(p.y(), p.x()));
  // The miss on the surface: the great-circle arc at the site radius, and the chord's horizontal
  // components in the site's frame (the same to a part in 1e6 over a few miles).
  const double arc_m = s.norm() * std::atan2(p.cross(s).norm(), p.dot(s));
  j["distance_ft"] = m_to_ft(arc_m);
  j["north_ft"] = m_to_ft(d.dot(north));
  j["east_ft"] = m_to_ft(d.dot(east));
  // Along the track at contact (the horizontal velocity relative to the surface): downrange
  // positive beyond the site, crossrange positive to the right of the track.
  const Vector3d up_p = p.normalized();
  const Vector3d h = v_rel - v_rel.dot(up_p) * up_p;
  if (h.norm() > kTrackMin_mps) {
    const Vector3d along = h.normalized();
    j["downrange_ft"] = m_to_ft(d.dot(along));
    j["crossrange_ft"] = m_to_ft(d.dot(along.cross(up_p)));
  }
  j["engine_stop_t_s"] = m.engine_stopped ? nlohmann::ordered_json(sim::to_seconds(m.engine_stop_t_ns))
                                          : nlohmann::ordered_json(nullptr);
  j["descent_propellant_lb"] = kg_to_lb(m.descent_propellant_kg);
  j["mass_lb"] = kg_to_lb(m.mass_kg);
  return j;
}

}  // namespace bench
