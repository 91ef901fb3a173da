// No heap allocation in the frame loop: RR updates (with readings and a fault list) and LR
// readings, once warm. Replaces global operator new, so it is its own executable.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "radar_model/landing_radar.hpp"
#include "radar_model/rendezvous_radar.hpp"

namespace {
std::atomic<long> g_allocs{0};
}
void* operator new(std::size_t n) {
  ++g_allocs;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

using namespace radar;

TEST(RadarNoAlloc, FrameLoopsDoNotAllocate) {
  RrConfig rc;
  rc.errors = RrErrorConfig::from_preset("r446_fig7_27");
  rc.faults.push_back({radar::FaultKind::kNoisy, radar::FaultChannel::range_rate, 5.0, 6.0, 3.0});
  rc.faults.push_back({radar::FaultKind::kDropout, radar::FaultChannel::range, 7.0, 8.0, 1.0});
  RendezvousRadar rr(rc, 1);
  VehicleState lem, csm;
  lem.r_mci_m = {1741.6e3 + 50e3, 0, 0};
  csm.r_mci_m = lem.r_mci_m + Eigen::Vector3d(0, 0, 90e3);
  csm.v_mci_mps = {0, 0, 20};
  rr.set_pointing({0, 0});
  RrCommand c;
  c.mode = RrMode::kAutoTrack;
  rr.command(c, 0);

  LrConfig lc;
  lc.terrain_file = std::string(LGCB_SOURCE_DIR) + "/scenarios/terrain/cratered.ply";
  LandingRadar lr(lc, 1);
  const SiteFrame& site = lr.site();
  VehicleState lm;
  LrCommand l;

  auto loop = [&](int k0, int k1) {
    for (int k = k0; k < k1; ++k) {
      const sim::time_ns t = k * sim::kDefaultFrameNs;
      if (k % 50 == 0) {
        c.read_quantity = (k / 50) % 2 ? RrQuantity::kRange : RrQuantity::kRangeRate;
        c.read_seq = k;
        rr.command(c, t);
        l.read_quantity = static_cast<LrQuantity>(1 + (k / 50) % 4);
        l.read_seq = k;
        lr.command(l, t);
      }
      lem.t_ns = csm.t_ns = lm.t_ns = t;
      (void)rr.update(lem, csm);
      lm.r_mci_m = site.point_to_mci(Eigen::Vector3d(0.1 * k, 0, 2000.0 - 0.05 * k), t);
      (void)lr.update(lm);
    }
  };
  loop(0, 200);  // warm
  const long before = g_allocs.load();
  loop(200, 1200);
  EXPECT_EQ(g_allocs.load() - before, 0);
}
