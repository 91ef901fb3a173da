// Wall cost of the radar models (issue 4, Speed). Prints, never asserts (docs/CONVENTIONS.md).
//   1. one rendezvous-radar update per 10 ms frame (locked, R-446 Fig. 7.27 errors, moving
//      vehicles), and one with a range reading delivered;
//   2. one landing-radar reading's four beam casts against a generated terrain of about a
//      million triangles (written as binary PLY, loaded through assimp, BVH built), target
//      under 5 us.
// Figures are thread CPU time, best of 5 runs.
// Usage: bench_radar [cells]   (default 708: 2 x 708^2 = 1,002,528 triangles)
#include <algorithm>
#include <ctime>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <vector>

#include "radar_model/landing_radar.hpp"
#include "radar_model/rendezvous_radar.hpp"
#include "sim/core/random.hpp"
#include "tools/terrain/terrain_gen.hpp"

namespace {
// Costs are this thread's CPU time (CLOCK_THREAD_CPUTIME_ID), best of kRepeats: on a shared
// host, wall time mostly measures the time the thread waits for a core.
struct clk {
  using time_point = double;
  static double now() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) * 1e9 + static_cast<double>(ts.tv_nsec);
  }
};
constexpr int kRepeats = 5;
double ns_since(double t0) { return clk::now() - t0; }

void bench_rr() {
  radar::RrConfig cfg;
  cfg.errors = radar::RrErrorConfig::from_preset("r446_fig7_27");
  radar::RendezvousRadar rr(cfg, 1);
  radar::VehicleState lem, csm;
  const double r = 1741.6e3 + 20e3, w = 1.0e-3;
  auto place = [&](long k) {
    const double t = 0.01 * static_cast<double>(k);
    lem.t_ns = csm.t_ns = k * sim::kDefaultFrameNs;
    lem.r_mci_m = {r * std::cos(w * t), r * std::sin(w * t), 0};
    lem.v_mci_mps = {-r * w * std::sin(w * t), r * w * std::cos(w * t), 0};
    csm.r_mci_m = {(r + 90e3) * std::cos(w * t + 0.02), (r + 90e3) * std::sin(w * t + 0.02), 0};
    csm.v_mci_mps = {-(r + 90e3) * w * std::sin(w * t), (r + 90e3) * w * std::cos(w * t), 0};
    lem.q_body_to_mci = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), (csm.r_mci_m - lem.r_mci_m).normalized());
  };
  place(0);
  rr.set_pointing(radar::angles_for(lem.q_body_to_mci.conjugate() * (csm.r_mci_m - lem.r_mci_m), 1));
  radar::RrCommand c;
  c.mode = radar::RrMode::kAutoTrack;
  rr.command(c, 0);
  const long frames = 1'000'000;
  double sink = 0;
  long locked = 0, readings = 0;
  // The host is shared: every figure is the best of kRepeats runs.
  double per_frame_total = 1e30, harness = 1e30;
  for (int rep = 0; rep < kRepeats; ++rep) {
    auto t0 = clk::now();
    locked = 0;
    for (long k = 0; k < frames; ++k) {
      place(k + rep * frames);
      const radar::RrOutput o = rr.update(lem, csm);
      sink += o.antenna.angles.shaft_rad;
      locked += o.antenna.locked;
    }
    per_frame_total = std::min(per_frame_total, ns_since(t0) / frames);
    // The harness alone (placing the vehicles), subtracted to give the model's cost.
    t0 = clk::now();
    for (long k = 0; k < frames; ++k) {
      place(k);
      sink += lem.q_body_to_mci.x() + csm.r_mci_m.y();
    }
    harness = std::min(harness, ns_since(t0) / frames);
  }
  const double per_frame = per_frame_total - harness;
  const long base = kRepeats * frames;
  // With a reading every frame (the LGC reads once a minute or so: an upper bound).
  auto t0 = clk::now();
  const long n2 = 500'000;
  for (long k = 0; k < n2; ++k) {
    c.read_quantity = (k & 1) ? radar::RrQuantity::kRange : radar::RrQuantity::kRangeRate;
    c.read_seq = static_cast<std::int32_t>(k + 1);
    rr.command(c, (base + 100 * k) * sim::kDefaultFrameNs);
    place(base + 100 * k + 10);
    const radar::RrOutput o = rr.update(lem, csm);
    readings += o.reading.has_value();
    sink += o.reading ? o.reading->word : 0;
  }
  const double per_read = ns_since(t0) / n2 - harness;
  std::printf("RR update per frame (locked, Fig. 7.27 errors):   %8.1f ns   (%ld/%ld frames locked; harness excluded,\n"
              "                                                              %.1f ns with it)\n",
              per_frame, locked, frames, per_frame_total);
  std::printf("RR update with a reading delivered:               %8.1f ns   (%ld readings; harness excluded)\n", per_read,
              readings);
  std::printf("  share of a 1.5 us all-sensor frame budget:      %8.3f\n", per_frame / 1500.0);
  if (sink == 12345.678) std::printf("%f\n", sink);
}

void bench_lr(int cells) {
  bench::terrain::GridSpec g;
  g.size_m = 20000.0;
  g.cells = cells;
  const auto craters = bench::terrain::make_craters(g, 3, 400);
  const auto mesh = bench::terrain::make_cratered(g, craters);
  const std::string path = (std::filesystem::temp_directory_path() / "lgcb_bench_terrain_1m.ply").string();
  auto t0 = clk::now();
  bench::terrain::write_mesh(mesh, path);
  const double write_s = ns_since(t0) * 1e-9;
  t0 = clk::now();
  const radar::TriangleMesh loaded = radar::load_mesh(path);
  const double load_s = ns_since(t0) * 1e-9;
  t0 = clk::now();
  auto terrain = std::make_shared<const radar::Terrain>(loaded, 1741.6e3);
  const double build_s = ns_since(t0) * 1e-9;
  std::filesystem::remove(path);

  radar::LrConfig cfg;
  radar::LandingRadar lr(cfg, terrain, 1);
  // States above the terrain: 200 m to 12 km up, tilted up to 30 deg, anywhere over the inner
  // 12 km; positions built in ENU and taken to MCI through the model's own site frame.
  sim::Rng rng(9);
  std::vector<radar::VehicleState> states(4096);
  for (auto& s : states) {
    const Eigen::Vector3d p(rng.uniform(-6000, 6000), rng.uniform(-6000, 6000), rng.uniform(200, 12000));
    s.t_ns = 0;
    s.r_mci_m = lr.site().point_to_mci(p, 0);
    const Eigen::Matrix3d enu_from_body =
        (Eigen::AngleAxisd(rng.uniform(-0.5, 0.5), Eigen::Vector3d::UnitX()) *
         Eigen::AngleAxisd(rng.uniform(-0.5, 0.5), Eigen::Vector3d::UnitY()) *
         Eigen::AngleAxisd(rng.uniform(-3.1, 3.1), Eigen::Vector3d::UnitZ()))
            .toRotationMatrix() *
        (Eigen::Matrix3d() << 0, 1, 0, 0, 0, 1, 1, 0, 0).finished();  // body x up, y east, z north
    s.q_body_to_mci = Eigen::Quaterniond(lr.site().enu_from_mci(0).transpose() * enu_from_body);
  }
  const long n = 200'000;
  long on_mesh = 0;
  double sink = 0;
  double per_set = 1e30;
  for (int rep = 0; rep < kRepeats; ++rep) {
    on_mesh = 0;
    t0 = clk::now();
    for (long k = 0; k < n; ++k) {
      const radar::LrBeams b = lr.beams(states[static_cast<std::size_t>(k) & 4095]);
      for (const auto& h : b.hits) {
        on_mesh += h.on_mesh;
        sink += h.range_m;
      }
    }
    per_set = std::min(per_set, ns_since(t0) / n);
  }
  // Along a descent: one reading per 10 ms frame from 3 km to 100 m over 150 s, drifting and
  // slowly turning (successive rays close together, as in flight).
  std::vector<radar::VehicleState> descent(15000);
  for (std::size_t k = 0; k < descent.size(); ++k) {
    const double f = static_cast<double>(k) / static_cast<double>(descent.size());
    const Eigen::Vector3d p(-4000.0 + 4000.0 * f, 1500.0 * f, 3000.0 - 2900.0 * f);
    descent[k].r_mci_m = lr.site().point_to_mci(p, 0);
    const Eigen::Matrix3d enu_from_body =
        (Eigen::AngleAxisd(0.4 * (1.0 - f), Eigen::Vector3d::UnitY()) * Eigen::AngleAxisd(0.3 * f, Eigen::Vector3d::UnitZ()))
            .toRotationMatrix() *
        (Eigen::Matrix3d() << 0, 1, 0, 0, 0, 1, 1, 0, 0).finished();
    descent[k].q_body_to_mci = Eigen::Quaterniond(lr.site().enu_from_mci(0).transpose() * enu_from_body);
  }
  double per_path = 1e30;
  for (int rep = 0; rep < kRepeats; ++rep) {
    t0 = clk::now();
    for (const auto& s : descent) sink += lr.beams(s).hits[3].range_m;
    per_path = std::min(per_path, ns_since(t0) / static_cast<double>(descent.size()));
  }
  std::printf("LR terrain: %zu triangles, %zu vertices (write %.2f s, assimp load %.2f s, BVH %.2f s, %zu nodes, depth %d)\n",
              loaded.triangles.size(), loaded.vertices.size(), write_s, load_s, build_s, terrain->bvh().node_count(),
              terrain->bvh().depth());
  std::printf("LR four beams, random states (cache-cold):       %8.1f ns   (%.1f %% of beams on the mesh)\n", per_set,
              100.0 * on_mesh / (4.0 * n));
  std::printf("  ratio to the 5 us target:                       %8.3f\n", per_set / 5000.0);
  std::printf("LR four beams, successive frames of a descent:    %8.1f ns\n", per_path);
  std::printf("  ratio to the 5 us target:                       %8.3f\n", per_path / 5000.0);
  if (sink == 12345.678) std::printf("%f\n", sink);
}
}  // namespace

int main(int argc, char** argv) {
  const int cells = argc > 1 ? std::atoi(argv[1]) : 708;
  bench_rr();
  bench_lr(cells);
  return 0;
}
