// Landing radar: slant ranges against the flat mesh (analytic), the cratered mesh (brute force),
// the reference sphere beyond the mesh, Doppler velocities, words, noise and faults.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "lr_test_util.hpp"
#include "radar_model/radar_words.hpp"
#include "sim/core/random.hpp"

using namespace radar;
using namespace lrtest;

namespace {
// Luminary HBEAMNB (position 2, hover) and VXBEAMNB/VYBEAMNB/VZBEAMNB, typed in here.
const Eigen::Vector3d kH2(-0.9374036070, -0.0364014993, -0.3463371311);
const Eigen::Vector3d kVx2(1, 0, 0), kVy2(0, 0.9945218954, -0.1045284632), kVz2(0, 0.1045284632, 0.9945218954);

Eigen::Matrix3d tilted(sim::Rng& rng, double max_deg) {
  const Eigen::Matrix3d r = (Eigen::AngleAxisd(rng.uniform(-max_deg, max_deg) * kDeg, Eigen::Vector3d::UnitX()) *
                             Eigen::AngleAxisd(rng.uniform(-max_deg, max_deg) * kDeg, Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(rng.uniform(-180, 180) * kDeg, Eigen::Vector3d::UnitZ()))
                                .toRotationMatrix();
  return r * upright();
}

double brute_force(const TriangleMesh& m, const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& t : m.triangles) {
    const Eigen::Vector3d a = m.vertices[t[0]], b = m.vertices[t[1]], c = m.vertices[t[2]];
    const Eigen::Vector3d n = (b - a).cross(c - a);
    const double dn = d.dot(n);
    if (dn == 0.0) continue;
    const double s = (a - o).dot(n) / dn;
    if (s <= 0) continue;
    const Eigen::Vector3d p = o + s * d;
    if ((b - a).cross(p - a).dot(n) >= 0 && (c - b).cross(p - b).dot(n) >= 0 && (a - c).cross(p - c).dot(n) >= 0)
      best = std::min(best, s);
  }
  return best;
}
}  // namespace

TEST(LandingRadar, UprightHoverAltimeterSlantRangeIsAnalytic) {
  const Site site;
  LrConfig cfg = site.config("flat.obj");
  LandingRadar lr(cfg, 1);
  LrCommand c;
  c.antenna_position = 2;
  lr.command(c, 0);
  for (double h : {10.0, 500.0, 2000.0}) {
    const VehicleState s = site.lm({120.0, -340.0, h}, upright(), 5000.0);
    const LrBeams b = lr.beams(s);
    ASSERT_TRUE(b.hits[3].hit && b.hits[3].on_mesh);
    // Upright: nav-base x is up, so the altimeter beam's downward cosine is -HBEAMNB.x.
    EXPECT_NEAR(b.hits[3].range_m, h / (-kH2.normalized().x()), 1e-6 * h) << h;
  }
}

TEST(LandingRadar, FlatMeshSlantRangesEqualTheAnalyticValue) {
  const Site site;
  LandingRadar lr(site.config("flat.obj"), 1);
  sim::Rng rng(5);
  for (int i = 0; i < 300; ++i) {
    const double h = rng.uniform(5.0, 3000.0);
    const VehicleState s = site.lm({rng.uniform(-800, 800), rng.uniform(-800, 800), h}, tilted(rng, 25), 100.0 * i);
    const LrBeams b = lr.beams(s);
    for (int k = 0; k < 4; ++k) {
      const Eigen::Vector3d& d = b.beams_enu[k];
      const Eigen::Vector3d hit = b.origin_enu + b.hits[k].range_m * d;
      if (std::abs(hit.x()) > 2999 || std::abs(hit.y()) > 2999) continue;  // off the 6 km mesh
      ASSERT_TRUE(b.hits[k].on_mesh);
      // Plane z = 0 in ENU: range = height / (-d_z).
      EXPECT_NEAR(b.hits[k].range_m, b.origin_enu.z() / -d.z(), 1e-6 * b.hits[k].range_m);
      EXPECT_NEAR(b.origin_enu.z(), h, 1e-6);
    }
  }
}

TEST(LandingRadar, CrateredMeshEqualsBruteForce) {
  const Site site;
  LandingRadar lr(site.config("cratered.obj"), 1);
  const TriangleMesh mesh = load_mesh(terrain("cratered.obj"));
  sim::Rng rng(6);
  int on_mesh = 0;
  for (int i = 0; i < 150; ++i) {
    const VehicleState s =
        site.lm({rng.uniform(-2000, 2000), rng.uniform(-2000, 2000), rng.uniform(30.0, 2500.0)}, tilted(rng, 30), 10.0 * i);
    const LrBeams b = lr.beams(s);
    for (int k = 0; k < 4; ++k) {
      const double ref = brute_force(mesh, b.origin_enu, b.beams_enu[k]);
      if (!std::isfinite(ref)) continue;
      ++on_mesh;
      ASSERT_TRUE(b.hits[k].on_mesh);
      EXPECT_NEAR(b.hits[k].range_m, ref, 1e-6);
    }
  }
  EXPECT_GT(on_mesh, 400);
}

TEST(LandingRadar, BeyondTheMeshEdgeTheReferenceSphere) {
  // 40 km east of the site, 3 km above the sphere, upright (x along the local vertical there),
  // antenna in the hover position.
  const Site site;
  LandingRadar lr(site.config("flat.obj"), 1);
  LrCommand c;
  c.antenna_position = 2;
  lr.command(c, 0);
  const double ang = 40e3 / site.radius, h = 3000.0;
  // Position: on the great circle through the site toward east, radius R + h.
  const Eigen::Vector3d up_there = std::cos(ang) * site.up() + std::sin(ang) * site.east();
  const Eigen::Vector3d p_enu =
      site.fixed_from_enu().transpose() * ((site.radius + h) * up_there) - Eigen::Vector3d(0, 0, site.radius);
  const Eigen::Vector3d up_enu = site.fixed_from_enu().transpose() * up_there;
  Eigen::Matrix3d body;
  body.col(0) = up_enu;
  body.col(2) = up_enu.cross(Eigen::Vector3d(1, 0, 0)).normalized();
  body.col(1) = body.col(2).cross(body.col(0));
  const LrBeams b = lr.beams(site.lm(p_enu, body, 0.0));
  ASSERT_TRUE(b.hits[3].hit);
  EXPECT_FALSE(b.hits[3].on_mesh);
  // Ray from radius R + h at angle alpha off the local vertical to the sphere of radius R:
  // range = (R+h) cos(alpha) - sqrt(R^2 - (R+h)^2 sin^2(alpha)).
  const double ca = -kH2.normalized().x(), sa = std::sqrt(1 - ca * ca), r0 = site.radius + h;
  const double expect = r0 * ca - std::sqrt(site.radius * site.radius - r0 * r0 * sa * sa);
  EXPECT_NEAR(b.hits[3].range_m, expect, 1e-6);
}

TEST(LandingRadar, VelocityWordsAreTheSurfaceRelativeVelocityAlongTheLrAxes) {
  const Site site;
  LandingRadar lr(site.config("flat.obj"), 1);
  LrCommand c;
  c.antenna_position = 2;
  const Eigen::Vector3d v_rel(12.0, -30.0, -8.0);  // ENU m/s
  const Eigen::Matrix3d body = upright();
  const Eigen::Vector3d axes[3] = {kVx2, kVy2, kVz2};
  int seq = 0;
  for (int axis = 0; axis < 3; ++axis) {
    c.read_quantity = static_cast<LrQuantity>(2 + axis);
    c.read_seq = ++seq;
    lr.command(c, sim::from_seconds(1.0 * axis));
    const VehicleState s = site.lm({0, 0, 800.0}, body, 1.0 * axis + 0.1, v_rel);
    const LrOutput o = lr.update(s);
    ASSERT_TRUE(o.reading.has_value());
    ASSERT_TRUE(o.reading->velocity_data_good);
    // Expected: the relative velocity expressed in body (= nav-base) axes, dotted with the axis.
    const double expect = (body.transpose() * v_rel).dot(axes[axis].normalized());
    EXPECT_NEAR(o.reading->value, expect, 1e-9);
    const double scale_fps[3] = {-0.644, 1.212, 0.8668};
    EXPECT_LE(std::abs((o.reading->word - 12288) * scale_fps[axis] * 0.3048 - expect),
              0.5 * std::abs(scale_fps[axis]) * 0.3048 + 1e-9);
  }
}

TEST(LandingRadar, AltitudeWordScaleAndRangeLimit) {
  const Site site;
  LandingRadar lr(site.config("flat.obj"), 1);
  LrCommand c;
  c.antenna_position = 2;
  c.read_quantity = LrQuantity::kAltitude;
  struct Case { double h_ft; bool good, high; };
  int seq = 0;
  for (Case k : {Case{2000, true, false}, Case{25000, true, true}, Case{48000, false, true}}) {
    c.read_seq = ++seq;
    lr.command(c, sim::from_seconds(seq));
    const VehicleState s = site.lm({0, 0, k.h_ft * 0.3048}, upright(), seq + 0.08);
    const LrOutput o = lr.update(s);
    ASSERT_TRUE(o.reading.has_value());
    // Slant along the altimeter beam: 25000 ft / 0.9374 = 26670 ft (high scale, still on the
    // 6 km mesh); 48000 ft / 0.9374 > the 50000 ft beam limit.
    EXPECT_EQ(o.reading->range_data_good, k.good) << k.h_ft;
    const double slant_ft = k.h_ft / -kH2.normalized().x();
    if (k.good) {
      EXPECT_EQ(o.reading->altitude_scale_high, k.high) << k.h_ft;
      const double lsb = k.high ? 5 * 1.079 : 1.079;
      EXPECT_LE(std::abs(o.reading->word * lsb - slant_ft), lsb / 2 + 1e-6) << k.h_ft;
    }
  }
}

TEST(LandingRadar, AltimeterNoiseMatchesTheNominalPreset) {
  const Site site;
  LrConfig cfg = site.config("flat.obj");
  cfg.noise.apply_preset("nominal");
  LandingRadar lr(cfg, 77);
  LrCommand c;
  c.antenna_position = 2;
  c.read_quantity = LrQuantity::kAltitude;
  const double h = 3000.0;
  const double slant_ft = h / 0.3048 / -kH2.normalized().x();
  std::vector<double> e;
  for (int i = 1; i <= 4000; ++i) {
    c.read_seq = i;
    lr.command(c, sim::from_seconds(0.1 * i));
    const LrOutput o = lr.update(site.lm({0, 0, h}, upright(), 0.1 * i + 0.09));
    e.push_back(o.reading->value / 0.3048 - slant_ft);
  }
  double m = 0, ss = 0;
  for (double x : e) m += x;
  m /= e.size();
  for (double x : e) ss += (x - m) * (x - m);
  const double s = std::sqrt(ss / (e.size() - 1));
  const double sigma = std::sqrt(std::pow(0.005 * slant_ft, 2) + 4.0);  // 0.5 % and 2 ft
  EXPECT_NEAR(m, 0.0, 3 * sigma / std::sqrt(4000.0));
  EXPECT_NEAR(s, sigma, 3 * sigma / std::sqrt(2 * 3999.0));
}

TEST(LandingRadar, DropoutAndStuckFaults) {
  const Site site;
  LrConfig cfg = site.config("flat.obj");
  cfg.faults.push_back({radar::FaultKind::kDropout, radar::FaultChannel::velocity, 10.0, 20.0, 1.0});
  cfg.faults.push_back({radar::FaultKind::kStuck, radar::FaultChannel::altitude, 30.0, 1e9, 1.0});
  LandingRadar lr(cfg, 1);
  LrCommand c;
  int seq = 0;
  auto read = [&](LrQuantity q, double t, double h) {
    c.read_quantity = q;
    c.read_seq = ++seq;
    lr.command(c, sim::from_seconds(t));
    return *lr.update(site.lm({0, 0, h}, upright(), t + 0.1)).reading;
  };
  EXPECT_TRUE(read(LrQuantity::kVx, 5, 1000).velocity_data_good);
  EXPECT_FALSE(read(LrQuantity::kVy, 15, 1000).velocity_data_good);
  EXPECT_TRUE(read(LrQuantity::kAltitude, 15, 1000).range_data_good);
  const int before = read(LrQuantity::kAltitude, 25, 1000).word;
  EXPECT_EQ(read(LrQuantity::kAltitude, 35, 500).word, before);
}
