#pragma once
// The LEM alignment optical telescope (AOT), on the navigation base beside the IMU.
//
// Detents (body axes: X up along the thrust axis, Y right, Z forward out of the front window):
// the line of sight of detent k is
//   los = sin(E) X + cos(E) (cos(A_k) Z + sin(A_k) Y),
// elevation E = 45 deg above the Y-Z plane, azimuth A = -60 deg (1, left), 0 (2, forward),
// +60 deg (3, right) - the LM AOT's three usable detents (approximate public values; the
// rear detents are not modelled). Field of view 60 deg (30 deg half angle). Star directions are
// the catalog's J2000 directions rotated into MCI by q_j2000_to_mci.
// Reticle frame per detent: z = los, x = cos(A) Y - sin(A) Z (horizontal, perpendicular to X),
// y = z cross x. A mark measures the star's direction as two angles,
//   reticle_x = atan2(s_x, s_z),  reticle_y = atan2(s_y, s_z)   (s in the reticle frame),
// each with independent N(0, sigma^2) noise. Stars are at infinity (no parallax) and the Moon
// does not occult them here.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "sim/core/config.hpp"
#include "sim/core/random.hpp"
#include "sim/core/time.hpp"

namespace imu {

// The AOT's mark-noise preset (AotConfig::preset); r446_fig6_17 is an alias of r446_fig7_32.
enum class AotPreset : std::int8_t { perfect, r446_fig7_32, r446_fig6_17 };
constexpr auto enum_names(AotPreset) { return cfg::names("perfect", "r446_fig7_32", "r446_fig6_17"); }

struct AotConfig {
  // perfect: no noise. r446_fig7_32 (alias r446_fig6_17): 1 mr per axis, the LEM optics angle
  // tracking accuracy of R-446 Vol. II Fig. 7.32 Case 13 (Fig. 6.17 itself names no AOT error:
  // its 1 mr alignment is what AOT sightings achieve).
  AotPreset preset = AotPreset::perfect;
  double reticle_noise_mrad = 0.0;  // 1-sigma per reticle axis
  std::array<double, 3> detent_azimuth_deg{-60.0, 0.0, 60.0};
  double detent_elevation_deg = 45.0;
  double field_of_view_deg = 60.0;
  // Rotation from J2000 equatorial axes (the star catalog's) to the simulation's MCI axes,
  // (w, x, y, z). The truth sim's MCI has +z on the lunar spin axis (docs/sim.md), so a scenario
  // that wants the real sky sets this; identity keeps the catalog's axes as MCI. The LGC's star
  // table must use the same rotation.
  std::array<double, 4> q_j2000_to_mci{1.0, 0.0, 0.0, 0.0};

  void apply_preset() { reticle_noise_mrad = (preset == AotPreset::perfect) ? 0.0 : 1.0; }

  template <class A>
  void visit(A& a) {
    const AotPreset before = preset;
    a.field("preset", preset, "perfect | r446_fig7_32 | r446_fig6_17 (1 mr), before overrides");
    if constexpr (A::loading) {
      if (preset != before) apply_preset();
    }
    a.field("reticle_noise_mrad", reticle_noise_mrad, "mark noise, 1-sigma per reticle axis [mrad]");
    a.check(reticle_noise_mrad >= 0.0, "must be >= 0");
    a.field("detent_azimuth_deg", detent_azimuth_deg, "azimuth of detents left, forward, right [deg]");
    a.field("detent_elevation_deg", detent_elevation_deg, "elevation of the detents [deg]");
    a.field("field_of_view_deg", field_of_view_deg, "full field of view [deg]");
    a.check(field_of_view_deg > 0.0 && field_of_view_deg < 180.0, "must be in (0, 180)");
    a.field("q_j2000_to_mci", q_j2000_to_mci, "rotation J2000 equatorial -> MCI (w, x, y, z)");
    a.check(q_j2000_to_mci[0] * q_j2000_to_mci[0] + q_j2000_to_mci[1] * q_j2000_to_mci[1] +
                    q_j2000_to_mci[2] * q_j2000_to_mci[2] + q_j2000_to_mci[3] * q_j2000_to_mci[3] >
                1e-12,
            "must be a non-zero quaternion");
  }
};

enum class Detent : int { left = 1, forward = 2, right = 3 };

struct AotMark {
  sim::time_ns t_ns = 0;
  int star_id = 0;
  Detent detent = Detent::forward;
  double reticle_x_rad = 0.0;
  double reticle_y_rad = 0.0;
};

class Aot {
 public:
  Aot(const AotConfig& cfg, std::uint64_t scenario_seed, std::string_view name = "lem.aot");

  // Rotation body -> reticle frame of a detent (rows: reticle x, y, z in body axes).
  const Eigen::Matrix3d& body_to_reticle(Detent d) const;
  // Unit vector toward star `id` in MCI (the catalog direction rotated by q_j2000_to_mci).
  Eigen::Vector3d star_mci(int star_id) const;
  // Line of sight of a detent, body axes.
  Eigen::Vector3d line_of_sight_body(Detent d) const;
  // Noise-free reticle angles of `star_id` at attitude q_body_to_mci, if the star is in the field.
  std::optional<std::array<double, 2>> true_reticle_angles(int star_id, Detent d,
                                                           const Eigen::Quaterniond& q_body_to_mci) const;
  // A crew mark on `star_id` through detent `d` at time `t`: nothing if the star is out of view.
  std::optional<AotMark> mark(int star_id, Detent d, const Eigen::Quaterniond& q_body_to_mci, sim::time_ns t);

  const AotConfig& config() const { return cfg_; }

 private:
  AotConfig cfg_;
  sim::Rng rng_;
  std::array<Eigen::Matrix3d, 3> body_to_reticle_;
  double cos_half_fov_ = 0.0;
  Eigen::Quaterniond q_j2000_to_mci_ = Eigen::Quaterniond::Identity();
};

}  // namespace imu
