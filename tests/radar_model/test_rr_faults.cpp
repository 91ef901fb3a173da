// Configured RR faults: dropout, loss of lock, stuck and noisy channels; read timing.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "rr_test_util.hpp"

using namespace radar;
using namespace rrtest;

namespace {
struct Fixture {
  RrConfig cfg;
  VehicleState own = lem_at();
  VehicleState tgt;
  RrCommand c;
  int seq = 0;
  Fixture() {
    tgt = target_at(own, 0, 0, 20 * kNmToM);
    c.mode = RrMode::kAutoTrack;
  }
  // Requests a reading at t and returns it from the update at t + 0.1 s.
  RrReading read(RendezvousRadar& rr, double t, RrQuantity q) {
    c.read_quantity = q;
    c.read_seq = ++seq;
    rr.command(c, secs(t));
    own.t_ns = tgt.t_ns = secs(t + 0.1);
    const RrOutput o = rr.update(own, tgt);
    EXPECT_TRUE(o.reading.has_value());
    return o.reading.value_or(RrReading{});
  }
};
}  // namespace

TEST(RrReadTiming, WordArrivesAfterTheSamplingTime) {
  Fixture f;
  RendezvousRadar rr(f.cfg, 1);
  rr.set_pointing({0, 0});
  rr.command(f.c, 0);
  run(rr, f.own, f.tgt, 0, 1.0);
  f.c.read_quantity = RrQuantity::kRange;
  f.c.read_seq = 7;
  rr.command(f.c, secs(1.0));
  // 80 ms sampling: nothing at 1.07 s, the word in the frame at 1.08 s.
  f.own.t_ns = f.tgt.t_ns = secs(1.07);
  EXPECT_FALSE(rr.update(f.own, f.tgt).reading.has_value());
  f.own.t_ns = f.tgt.t_ns = secs(1.08);
  const RrOutput o = rr.update(f.own, f.tgt);
  ASSERT_TRUE(o.reading.has_value());
  EXPECT_EQ(o.reading->read_seq, 7);
  EXPECT_EQ(o.reading->t_ns, secs(1.08));
  EXPECT_TRUE(o.reading->data_good);
  // Same read_seq again: no new reading.
  rr.command(f.c, secs(1.1));
  EXPECT_FALSE(run(rr, f.own, f.tgt, 1.1, 0.5).reading.has_value());
}

TEST(RrFaults, DropoutWindowClearsDataGoodOnlyInside) {
  Fixture f;
  f.cfg.faults.push_back({radar::FaultKind::kDropout, radar::FaultChannel::range, 10.0, 20.0, 1.0});
  RendezvousRadar rr(f.cfg, 1);
  rr.set_pointing({0, 0});
  rr.command(f.c, 0);
  run(rr, f.own, f.tgt, 0, 1.0);
  EXPECT_TRUE(f.read(rr, 5.0, RrQuantity::kRange).data_good);
  EXPECT_FALSE(f.read(rr, 15.0, RrQuantity::kRange).data_good);
  EXPECT_TRUE(f.read(rr, 15.5, RrQuantity::kRangeRate).data_good);  // other channel unaffected
  EXPECT_TRUE(f.read(rr, 25.0, RrQuantity::kRange).data_good);
}

TEST(RrFaults, LossOfLockWindowBreaksTrackAndItReacquires) {
  Fixture f;
  f.cfg.faults.push_back({radar::FaultKind::kLossOfLock, radar::FaultChannel::all, 3.0, 4.0, 1.0});
  RendezvousRadar rr(f.cfg, 1);
  rr.set_pointing({0, 0});
  rr.command(f.c, 0);
  EXPECT_TRUE(run(rr, f.own, f.tgt, 0, 2.9).antenna.locked);
  EXPECT_FALSE(run(rr, f.own, f.tgt, 2.91, 1.0).antenna.locked);
  EXPECT_TRUE(run(rr, f.own, f.tgt, 3.92, 1.0).antenna.locked);
}

TEST(RrFaults, StuckChannelRepeatsItsWordWhileTheRangeChanges) {
  Fixture f;
  f.cfg.faults.push_back({radar::FaultKind::kStuck, radar::FaultChannel::range, 10.0, 1e9, 1.0});
  RendezvousRadar rr(f.cfg, 1);
  rr.set_pointing({0, 0});
  rr.command(f.c, 0);
  run(rr, f.own, f.tgt, 0, 1.0);
  const RrReading before = f.read(rr, 5.0, RrQuantity::kRange);
  f.tgt = target_at(f.own, 0, 0, 25 * kNmToM);
  const RrReading stuck = f.read(rr, 12.0, RrQuantity::kRange);
  EXPECT_EQ(stuck.word, before.word);
  EXPECT_TRUE(stuck.data_good);
  EXPECT_NE(f.read(rr, 13.0, RrQuantity::kRangeRate).word, 0);
}

TEST(RrFaults, NoisyChannelScalesTheRandomError) {
  Fixture f;
  f.cfg.errors = RrErrorConfig::from_preset("r446_table5_1");  // range 0.33 %
  f.cfg.faults.push_back({radar::FaultKind::kNoisy, radar::FaultChannel::range, 0.0, 1e9, 5.0});
  RendezvousRadar rr(f.cfg, 11);
  rr.set_pointing({0, 0});
  rr.command(f.c, 0);
  run(rr, f.own, f.tgt, 0, 1.0);
  std::vector<double> e;
  const double range = 20 * kNmToM;
  for (int i = 0; i < 3000; ++i) e.push_back(f.read(rr, 2.0 + 0.2 * i, RrQuantity::kRange).range_m - range);
  double ss = 0;
  for (double x : e) ss += x * x;
  const double s = std::sqrt(ss / e.size()), sigma = 5.0 * 0.0033 * range;
  EXPECT_NEAR(s, sigma, 3.0 * sigma / std::sqrt(2.0 * e.size()));
}

TEST(RrFaults, RandomDropoutProbability) {
  Fixture f;
  f.cfg.dropout_probability = 0.2;
  RendezvousRadar rr(f.cfg, 4);
  rr.set_pointing({0, 0});
  rr.command(f.c, 0);
  run(rr, f.own, f.tgt, 0, 1.0);
  const int n = 5000;
  int bad = 0;
  for (int i = 0; i < n; ++i) bad += f.read(rr, 2.0 + 0.2 * i, RrQuantity::kRangeRate).data_good ? 0 : 1;
  // Binomial: sd sqrt(n p (1 - p)) = 28.3; 3 sd.
  EXPECT_NEAR(bad, 0.2 * n, 3.0 * std::sqrt(n * 0.2 * 0.8));
}
