// The powered landing's speed (issue 14, Speed): scenarios/r446/landing_hohmann.yaml from 40 s
// before perilune to touchdown (SERVICER and P63-P66 in the LGC on its words, the IMU and CDU
// models, the truth with the throttled descent engine), as simulated seconds per wall second
// against the 2000x target, best of N runs, with the log on (the scenario's setting) and off,
// and with any extra `--set` the caller gives (e.g. the landing radar on a terrain mesh).
// Then the whole descent from separation to touchdown (issue 14's speed case: "2000x real time
// or more with the LR on cratered terrain (1M-triangle mesh)"): descent_hohmann.yaml (the LR on
// the flat 6 km mesh) beside descent_cratered.yaml on a million-triangle cratered strip along the
// track, generated into a temporary directory with the strip's extent (tools/terrain/
// CMakeLists.txt) at --cells 708. The ratios are sim time over the lockstep's wall time, best of
// N, and beside it over the run's CPU time (the whole run_scenario: on a busy shared host the
// fairer figure); loading the mesh (assimp and the BVH, before the run) is printed apart.
// Prints, never asserts (docs/CONVENTIONS.md). Usage: bench_descent [runs] [key=value ...]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "radar_model/terrain.hpp"
#include "tools/lgc-bench/run.hpp"
#include "tools/lgc-bench/scenario.hpp"
#include "tools/bench/scenario_speed.hpp"
#include "tools/terrain/terrain_gen.hpp"

namespace {

using bench_speed::Best;

Best measure(const std::string& file, const std::vector<std::string>& sets, int runs) {
  return bench_speed::measure(file, sets, runs, "lgcb_bench_descent");
}

void print_ratio(const char* name, const Best& b, double target) {
  const double ratio = b.sim_s / b.wall_s;
  std::printf("  %s: %.0f s simulated in %.3f s wall: %.0fx real time, %.2f of the target (CPU %.3f s: %.0fx)\n", name,
              b.sim_s, b.wall_s, ratio, ratio / target, b.cpu_s, b.sim_s / b.cpu_s);
}

// The million-triangle strip: descent_cratered.yaml's terrain (tools/terrain/CMakeLists.txt:
// the same extent, sphere, craters, pad and seed) at --cells 708.
std::string write_million_triangle_strip(const std::filesystem::path& dir) {
  namespace terrain = bench::terrain;
  terrain::GridSpec g;
  g.x_min_m = -150000.0;
  g.x_max_m = 15000.0;
  g.y_min_m = -5000.0;
  g.y_max_m = 5000.0;
  g.sphere_radius_m = 1741600.0;
  g.pad_radius_m = 500.0;
  g.cells = 708;
  const auto t0 = std::chrono::steady_clock::now();
  const terrain::Mesh m = terrain::make_cratered(g, terrain::make_craters(g, 1, 1375));
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "cratered_track_1m.ply").string();
  terrain::write_mesh(m, path);
  const double gen_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const auto t1 = std::chrono::steady_clock::now();
  const auto t = radar::Terrain::load(path, g.sphere_radius_m);
  const double load_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
  std::printf("  the 1M-triangle strip: %zu triangles, generated and written in %.1f s; loaded (assimp) and its BVH "
              "built in %.2f s, outside the ratios\n",
              t->bvh().triangle_count(), gen_s, load_s);
  return path;
}

}  // namespace

int main(int argc, char** argv) {
  const int runs = argc > 1 ? std::max(1, std::atoi(argv[1])) : 3;
  std::vector<std::string> extra;
  for (int i = 2; i < argc; ++i) extra.emplace_back(argv[i]);
  constexpr double kTarget = 2000.0;
  for (const char* file : {"landing_hohmann.yaml", "landing_equal_period.yaml"}) {
    std::printf("%s (TIG - 40 s to touchdown), best of %d, target %.0fx real time\n", file, runs, kTarget);
    for (const auto& [name, sets] : {std::pair<const char*, std::vector<std::string>>{"log on ", {}},
                                     {"log off", {"log.enabled=false"}}}) {
      std::vector<std::string> all = sets;
      all.insert(all.end(), extra.begin(), extra.end());
      print_ratio(name, measure(file, all, runs), kTarget);
    }
  }
  std::printf("the whole descent, separation to touchdown (DOI, coast, P63-P66 with R12 and the LR), best of %d, "
              "target %.0fx real time\n", runs, kTarget);
  const auto dir = std::filesystem::temp_directory_path() / "lgcb_bench_descent_terrain";
  const std::string strip = write_million_triangle_strip(dir);
  for (const auto& [name, sets] : {std::pair<const char*, std::vector<std::string>>{"log on ", {}},
                                   {"log off", {"log.enabled=false"}}}) {
    std::vector<std::string> all = sets;
    all.insert(all.end(), extra.begin(), extra.end());
    print_ratio((std::string("flat 6 km mesh (128 triangles), ") + name).c_str(),
                measure("descent_hohmann.yaml", all, runs), kTarget);
    all.push_back("lem.lr.terrain_file=" + strip);
    print_ratio((std::string("cratered strip, 1M triangles,     ") + name).c_str(),
                measure("descent_cratered.yaml", all, runs), kTarget);
  }
  std::filesystem::remove_all(dir);
  return 0;
}
