// Lock-on inside the beam only, spiral search, range limit, coverage and masking edges, and the
// CSM-mounted radar.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "rr_test_util.hpp"

using namespace radar;
using namespace rrtest;

namespace {
RrCommand cmd(RrMode m, GimbalAngles g = {}, int antenna_mode = 1) {
  RrCommand c;
  c.mode = m;
  c.designate = g;
  c.antenna_mode = antenna_mode;
  return c;
}
}  // namespace

TEST(RrAcquisition, LocksOnlyWithTheTargetInsideHalfTheBeamWidth) {
  // Target at S = 0, T = 0; antenna held at S = off (trunnion 0): the angle off boresight is
  // exactly `off`. Beam 4 deg: lock within 2 deg.
  for (double off_deg : {1.0, 1.95, 2.05, 3.0}) {
    RendezvousRadar rr(RrConfig{}, 1);
    VehicleState own = lem_at();
    VehicleState tgt = target_at(own, 0, 0, 30 * kNmToM);
    rr.set_pointing({off_deg * kDeg, 0});
    rr.command(cmd(RrMode::kAutoTrack), 0);
    const RrOutput o = run(rr, own, tgt, 0, 10.0);
    EXPECT_EQ(o.antenna.locked, off_deg < 2.0) << off_deg;
    EXPECT_EQ(o.antenna.data_good, off_deg < 2.0) << off_deg;
    if (!o.antenna.locked) {
      EXPECT_NEAR(o.antenna.off_boresight_rad, off_deg * kDeg, 1e-9);
    }
  }
}

TEST(RrAcquisition, LockTakesTheAcquisitionTime) {
  RendezvousRadar rr(RrConfig{}, 1);
  VehicleState own = lem_at();
  VehicleState tgt = target_at(own, 0, 0, 30 * kNmToM);
  rr.set_pointing({0.5 * kDeg, 0});
  rr.command(cmd(RrMode::kAutoTrack), 0);
  // acquisition_time_s = 0.25
  EXPECT_FALSE(run(rr, own, tgt, 0, 0.24).antenna.locked);
  EXPECT_TRUE(run(rr, own, tgt, 0.25, 0.01).antenna.locked);
}

TEST(RrAcquisition, DesignateSlewsAndDoesNotLock) {
  RendezvousRadar rr(RrConfig{}, 1);
  VehicleState own = lem_at();
  VehicleState tgt = target_at(own, 20 * kDeg, 10 * kDeg, 30 * kNmToM);
  rr.command(cmd(RrMode::kDesignate, {20 * kDeg, 10 * kDeg}), 0);
  // 10 deg/s per axis: the shaft needs 2 s.
  const RrOutput half = run(rr, own, tgt, 0, 1.0);
  EXPECT_NEAR(rr.pointing().shaft_rad, 10 * kDeg, 0.11 * kDeg);
  EXPECT_FALSE(half.antenna.locked);
  const RrOutput done = run(rr, own, tgt, 1.01, 3.0);
  EXPECT_NEAR(rr.pointing().shaft_rad, 20 * kDeg, 1e-12);
  EXPECT_FALSE(done.antenna.locked);  // designate keeps the tracker off
  rr.command(cmd(RrMode::kAutoTrack), secs(4.1));
  EXPECT_TRUE(run(rr, own, tgt, 4.1, 1.5).antenna.locked);
}

TEST(RrAcquisition, SpiralSearchAcquiresATargetAFewDegreesOff) {
  for (double off_deg : {3.0, 5.0, 8.0}) {
    RendezvousRadar rr(RrConfig{}, 1);
    VehicleState own = lem_at();
    // The LGC's predicted line of sight is off by off_deg (in trunnion and shaft together).
    const double a = off_deg / std::sqrt(2.0) * kDeg;
    VehicleState tgt = target_at(own, a, a, 60 * kNmToM);
    rr.set_pointing({0, 0});
    // Auto-track alone at the designated direction does not lock ...
    rr.command(cmd(RrMode::kAutoTrack), 0);
    EXPECT_FALSE(run(rr, own, tgt, 0, 5.0).antenna.locked) << off_deg;
    // ... the spiral about it does.
    rr.command(cmd(RrMode::kSearch, {0, 0}), secs(5.0));
    double t_lock = -1;
    for (int i = 0; i < 6000 && t_lock < 0; ++i) {
      own.t_ns = tgt.t_ns = secs(5.0 + 0.01 * i);
      if (rr.update(own, tgt).antenna.locked) t_lock = 0.01 * i;
    }
    ASSERT_GT(t_lock, 0) << off_deg;
    // Spiral arc to radius r: ~ pi r^2 / pitch, at 6 deg/s; plus acquisition and one turn.
    const double bound_s = (rrtest::kPi * (off_deg + 3.0) * (off_deg + 3.0) / 3.0) / 6.0 + 0.25;
    EXPECT_LT(t_lock, bound_s) << off_deg;
    EXPECT_NEAR(rr.pointing().shaft_rad, angles_for(tgt.r_mci_m - own.r_mci_m, 1).shaft_rad, 1e-12);
  }
}

TEST(RrAcquisition, SpiralCoversItsCentreAgainAfterARestartAndFromAFarAntenna) {
  // The target 0.5 deg from the search centre, where a good designation puts it. (a) The tracker
  // cannot lock (a loss_of_lock fault) through the first pattern and into the second: the
  // pattern restarts at its centre past 12 deg while the antenna is at the edge. (b) The search
  // starts with the antenna 15 deg away. Either way the antenna must reach the centre before the
  // pattern runs on (before this was fixed it came back ~3 deg out and never locked).
  // Arc of the whole pattern: s(phi) = (p / 2 pi) (phi sqrt(1 + phi^2) + asinh phi) / 2 to
  // phi = 2 pi 12 / 3: 151.8 deg, 25.3 s at 6 deg/s.
  const double p = 3.0, phi = 2 * rrtest::kPi * 12.0 / p;
  const double period_s = p / (2 * rrtest::kPi) * 0.5 * (phi * std::sqrt(1 + phi * phi) + std::asinh(phi)) / 6.0;
  for (int c = 0; c < 2; ++c) {
    RrConfig cfg;
    const double fault_end_s = c == 0 ? 1.5 * period_s : 0.0;
    if (c == 0) {
      FaultWindow w;
      w.kind = radar::FaultKind::kLossOfLock;
      w.start_s = 0.0;
      w.end_s = fault_end_s;
      cfg.faults.push_back(w);
    }
    RendezvousRadar rr(cfg, 1);
    VehicleState own = lem_at();
    VehicleState tgt = target_at(own, 0.5 * kDeg, 0, 60 * kNmToM);
    rr.set_pointing(c == 0 ? GimbalAngles{0, 0} : GimbalAngles{15 * kDeg, 0});
    rr.command(cmd(RrMode::kSearch, {0, 0}), 0);
    double t_lock = -1;
    for (int i = 0; i < 20000 && t_lock < 0; ++i) {
      own.t_ns = tgt.t_ns = secs(0.01 * i);
      if (rr.update(own, tgt).antenna.locked) t_lock = 0.01 * i;
    }
    ASSERT_GT(t_lock, 0) << c;
    // (a) by the end of the second pattern: two periods, each with its slew back from the 12 deg
    // edge at 10 deg/s, then the arc out to 2 deg (pi r^2 / p at 6 deg/s) and the 0.25 s dwell.
    // (b) the slew in from 15 deg, the same arc and dwell.
    const double arc_s = rrtest::kPi * 2.0 * 2.0 / p / 6.0 + 0.25;
    const double bound_s = c == 0 ? 2 * (period_s + 12.0 / 10.0) + arc_s : 15.0 / 10.0 + arc_s;
    std::printf("case %c: lock at %.2f s (bound %.2f s)\n", c == 0 ? 'a' : 'b', t_lock, bound_s);
    EXPECT_LT(t_lock, bound_s) << c;
    EXPECT_GT(t_lock, fault_end_s) << c;
  }
}

TEST(RrAcquisition, MaximumRange400Nm) {
  for (double range_nm : {399.0, 401.0}) {
    RendezvousRadar rr(RrConfig{}, 1);
    VehicleState own = lem_at();
    VehicleState tgt = target_at(own, 0, 0, range_nm * kNmToM);
    rr.set_pointing({0, 0});
    rr.command(cmd(RrMode::kAutoTrack), 0);
    EXPECT_EQ(run(rr, own, tgt, 0, 2.0).antenna.locked, range_nm < 400) << range_nm;
  }
}

TEST(RrAcquisition, LeavingCoverageBreaksLock) {
  // Locked at T = 65 deg; the vehicle pitches so the line of sight walks to T = 71 deg.
  RendezvousRadar rr(RrConfig{}, 1);
  VehicleState own = lem_at();
  rr.set_pointing({0, 65 * kDeg});
  rr.command(cmd(RrMode::kAutoTrack), 0);
  VehicleState tgt = target_at(own, 0, 65 * kDeg, 30 * kNmToM);
  ASSERT_TRUE(run(rr, own, tgt, 0, 2.0).antenna.locked);
  bool lost = false;
  double t_at_loss = 0;
  for (int i = 0; i <= 600 && !lost; ++i) {
    const double trunnion_deg = 65.0 + 0.01 * i;
    tgt = target_at(own, 0, trunnion_deg * kDeg, 30 * kNmToM);
    own.t_ns = tgt.t_ns = secs(2.0 + 0.01 * i);
    const RrOutput o = rr.update(own, tgt);
    if (!o.antenna.locked) {
      lost = true;
      t_at_loss = trunnion_deg;
    }
  }
  ASSERT_TRUE(lost);
  EXPECT_NEAR(t_at_loss, 70.0, 0.011);
}

TEST(RrAcquisition, SurfaceLemLosesTheCsmBelowItsHorizon) {
  // LEM upright on the surface at (R, 0, 0): body x radial (up), z forward along MCI y.
  VehicleState own;
  own.r_mci_m = {kMoonR, 0, 0};
  own.phase = 0;
  // body -> MCI: body x -> MCI x, body z -> MCI y, body y -> -MCI z.
  own.q_body_to_mci = Eigen::Quaterniond(Eigen::AngleAxisd(-rrtest::kPi / 2, Eigen::Vector3d::UnitX()));
  for (double e_deg : {0.05, -0.05}) {
    RendezvousRadar rr(RrConfig{}, 1);
    const double e = e_deg * kDeg;
    VehicleState tgt = own;
    tgt.r_mci_m = own.r_mci_m + 200 * kNmToM * Eigen::Vector3d(std::sin(e), std::cos(e), 0);
    // The line of sight is S = e, T = 0 in mode 1.
    rr.set_pointing({e, 0});
    rr.command(cmd(RrMode::kAutoTrack), 0);
    const RrOutput o = run(rr, own, tgt, 0, 2.0);
    EXPECT_NEAR(o.antenna.true_los.shaft_rad, e, 1e-9);
    EXPECT_EQ(o.antenna.masked, e_deg < 0);
    EXPECT_EQ(o.antenna.locked, e_deg > 0);
  }
}

TEST(RrAcquisition, LockBreaksWhenTheCsmSetsBehindTheMoon) {
  // Both in orbit at 10 nm (the tangent chord, 275 nm, is inside the 400 nm range); the CSM's
  // central angle grows through the tangent limit.
  const double r = kMoonR + 10 * kNmToM, limit = 2 * std::acos(kMoonR / r);
  VehicleState own;
  own.r_mci_m = {r, 0, 0};
  // LEM body z (forward) along the chord direction at the limit angle.
  const Eigen::Vector3d chord =
      (Eigen::Vector3d(r * std::cos(limit), r * std::sin(limit), 0) - own.r_mci_m).normalized();
  own.q_body_to_mci = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), chord);
  RendezvousRadar rr(RrConfig{}, 1);
  auto at = [&](double a) {
    VehicleState t = own;
    t.r_mci_m = {r * std::cos(a), r * std::sin(a), 0};
    return t;
  };
  VehicleState tgt = at(limit - 1e-3);
  rr.set_pointing(angles_for(own.q_body_to_mci.conjugate() * (tgt.r_mci_m - own.r_mci_m), 1));
  rr.command(cmd(RrMode::kAutoTrack), 0);
  ASSERT_TRUE(run(rr, own, tgt, 0, 2.0).antenna.locked);
  tgt = at(limit - 1e-6);
  EXPECT_TRUE(run(rr, own, tgt, 2.01, 0.0).antenna.locked);
  tgt = at(limit + 1e-6);
  const RrOutput o = run(rr, own, tgt, 2.02, 0.0);
  EXPECT_TRUE(o.antenna.masked);
  EXPECT_FALSE(o.antenna.locked);
  EXPECT_FALSE(o.antenna.data_good);
}

TEST(RrAcquisition, CsmMountedRadarTracksTheLem) {
  // R-446 5.3.1 / 9.2.3: the same model on the CSM. CSM body +x toward the LEM: S = T = 0.
  RendezvousRadar rr(RrConfig::csm_default(), 1, "csm.rr");
  VehicleState csm;
  csm.r_mci_m = {kMoonR + 80 * kNmToM, 0, 0};
  VehicleState lem = csm;
  lem.r_mci_m = csm.r_mci_m + Eigen::Vector3d(50 * kNmToM, 0, 0);
  rr.set_pointing({0, 0});
  rr.command(cmd(RrMode::kAutoTrack), 0);
  const RrOutput o = run(rr, csm, lem, 0, 2.0);
  EXPECT_TRUE(o.antenna.locked);
  EXPECT_NEAR(o.antenna.true_los.shaft_rad, 0, 1e-12);
  EXPECT_NEAR(o.antenna.true_los.trunnion_rad, 0, 1e-12);
  // CSM body +y toward the LEM: the boresight formula gives -y <-> T = 90 before the mount, and
  // with nav-base z = body x, nav-base y = body y: T = -90 deg -> out of mode-1 coverage.
  lem.r_mci_m = csm.r_mci_m + Eigen::Vector3d(0, 50 * kNmToM, 0);
  const RrOutput o2 = run(rr, csm, lem, 2.01, 0.5);
  EXPECT_NEAR(o2.antenna.true_los.trunnion_rad, -90 * kDeg, 1e-9);
  EXPECT_FALSE(o2.antenna.locked);
}
