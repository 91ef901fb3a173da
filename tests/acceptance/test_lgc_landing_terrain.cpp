// The landing on cratered terrain (issue 14, done-when: "On cratered terrain, the LR's altitude
// against the truth's height above the local terrain: bias and noise as modelled"), and the
// landing with the landing radar failed.
//
// scenarios/r446/descent_cratered.yaml: the Hohmann descent of descent_hohmann.yaml with the LR
// (noise preset `nominal`) over a cratered strip along the ground track (built with the tree:
// tools/terrain/CMakeLists.txt). Each altimeter reading on LEM_LR_DATA is set beside the truth of
// the frame it was sampled in (LEM_TRUTH): the altimeter beam cast from the truth's position and
// attitude against the mesh gives the truth's slant range to the local terrain, and the truth's
// height above the terrain under the beam is that range times the beam's vertical component.
//
// Truth for the statistics: the radar's configured error model (lem.lr.noise, read from the
// loaded scenario, not from the run): zero bias, sigma = sqrt((frac h)^2 + floor^2) on the slant
// range (radar_model/landing_radar.cpp), plus the word's rounding (uniform over one bit:
// variance q^2 / 12, q = 1.079 ft low scale, 5.395 ft high; radar_model/radar_words.hpp). The
// sigma grows with the range, so the check is on the normalised errors z = e / sigma_i: for N
// independent readings their mean is 0 +/- 1/sqrt(N) and their standard deviation 1 +/-
// 1/sqrt(2 (N - 1)) (normal theory); the bounds are 3 of those (a 0.3 % chance each of failing a
// correct model on a given seed). The beam geometry and the ray cast are tested on their own
// (tests/radar_model: flat mesh h / -d_z, cratered mesh against a brute-force cast).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "lgcb/lr_data_t.hpp"
#include "lgcb/truth_state_t.hpp"
#include "radar_model/landing_radar.hpp"
#include "radar_model/messages.hpp"
#include "radar_model/radar_words.hpp"
#include "tools/lgc-bench/run.hpp"
#include "tools/lgc-bench/scenario.hpp"

namespace {

constexpr double kFtPerM = 1.0 / 0.3048;

bench::Scenario scenario(const std::string& file, const std::vector<std::string>& sets = {}) {
  return bench::load_scenario(std::string(LGCB_SOURCE_DIR) + "/scenarios/r446/" + file, sets);
}

struct AltitudeSample {
  double t_s;
  double slant_truth_ft, slant_lr_ft;  // the beam's range to the terrain: truth, and the LR's word
  double cos_vertical;                 // -beam . up at the LEM: slant -> height
  double sigma_ft;                     // the model's 1 sigma for this reading, with the rounding
  double ground_x_m, ground_y_m;       // where the beam met the terrain, site ENU east, north
  bool on_mesh;
};

struct Flown {
  nlohmann::ordered_json summary;
  std::vector<AltitudeSample> alt;
  std::size_t velocity_readings = 0, velocity_beams_off_mesh = 0;
};

Flown fly_with_lr_log(bench::Scenario& sc) {
  Flown f;
  const radar::LrConfig lr_cfg = sc.lem.lr;
  // A second radar on the same mesh, used only for its beam geometry and ray cast (beams() draws
  // no random numbers): the truth along the beam the flown radar read.
  radar::LandingRadar truth_lr(lr_cfg, radar::Terrain::load_shared(lr_cfg.terrain_file, lr_cfg.site.radius_m), 0,
                               "test.truth");
  const radar::LrNoiseConfig& noise = lr_cfg.noise;  // the model's error, as configured
  std::map<std::int64_t, lgcb::truth_state_t> truth;  // the last few frames
  bench::RunOptions opt;
  opt.on_bus = [&](bus::Bus& b) {
    b.subscribe<lgcb::truth_state_t>("LEM_TRUTH", [&](const lgcb::truth_state_t& m) {
      truth[m.t_ns] = m;
      while (truth.size() > 16) truth.erase(truth.begin());
    });
    b.subscribe<lgcb::lr_data_t>("LEM_LR_DATA", [&](const lgcb::lr_data_t& m) {
      const bool altitude = m.quantity == static_cast<std::int8_t>(radar::LrQuantity::kAltitude);
      if (altitude ? !m.range_data_good : !m.velocity_data_good) return;
      const auto it = truth.find(m.t_sample_ns);
      ASSERT_NE(it, truth.end()) << "no truth at the reading's sample time " << m.t_sample_ns;
      truth_lr.command({true, m.antenna_position, radar::LrQuantity::kNone, 0}, m.t_sample_ns);
      const radar::LrBeams beams = truth_lr.beams(radar::from_truth(it->second));
      if (!altitude) {
        ++f.velocity_readings;
        for (int i = 0; i < 3; ++i) {
          if (beams.hits[i].on_mesh) continue;
          ++f.velocity_beams_off_mesh;
          const Eigen::Vector3d p = beams.origin_enu + beams.hits[i].range_m * beams.beams_enu[i];
          std::printf("velocity beam %d off the mesh at %.2f s: LEM at (%.0f, %.0f, %.0f) m, ground at (%.0f, %.0f) m\n", i,
                      m.t_sample_ns * 1e-9, beams.origin_enu.x(), beams.origin_enu.y(), beams.origin_enu.z(), p.x(), p.y());
        }
        return;
      }
      const radar::TerrainHit& hit = beams.hits[3];
      ASSERT_TRUE(hit.hit) << "the LR said data good where the truth's beam meets no ground";
      const Eigen::Vector3d up = (beams.origin_enu - Eigen::Vector3d(0, 0, -lr_cfg.site.radius_m)).normalized();
      const double q_ft = m.altitude_scale_high ? 5.395 : 1.079;
      AltitudeSample s;
      s.t_s = m.t_sample_ns * 1e-9;
      s.slant_truth_ft = hit.range_m * kFtPerM;
      s.slant_lr_ft = radar::lr_altitude_from_word(m.word, m.altitude_scale_high) * kFtPerM;
      s.cos_vertical = -beams.beams_enu[3].dot(up);
      const double sig = std::hypot(noise.altitude_noise_frac * s.slant_truth_ft, noise.altitude_noise_floor_ft);
      s.sigma_ft = std::sqrt(sig * sig + q_ft * q_ft / 12.0);
      const Eigen::Vector3d ground = beams.origin_enu + hit.range_m * beams.beams_enu[3];
      s.ground_x_m = ground.x();
      s.ground_y_m = ground.y();
      s.on_mesh = hit.on_mesh;
      f.alt.push_back(s);
    });
  };
  f.summary = bench::run_scenario(sc, opt).summary;
  return f;
}

struct Stats {
  std::size_t n = 0;
  double mean = 0, std = 0;
};
Stats stats(const std::vector<double>& x) {
  Stats s;
  s.n = x.size();
  if (s.n < 2) return s;
  for (double v : x) s.mean += v;
  s.mean /= static_cast<double>(s.n);
  for (double v : x) s.std += (v - s.mean) * (v - s.mean);
  s.std = std::sqrt(s.std / static_cast<double>(s.n - 1));
  return s;
}

void print_touchdown(const char* name, const nlohmann::ordered_json& s) {
  const auto& l = s["lem_landing"];
  std::printf("%s: low-gate altitude error %+.1f ft", name, l.value("low_gate_altitude_error_ft", NAN));
  if (l.contains("hover_reached"))
    std::printf(", hover at %.1f s from TIG", l["hover_reached"]["t_from_ignition_s"].get<double>());
  if (s.contains("lem_touchdown")) {
    const auto& td = s["lem_touchdown"];
    std::printf(", touchdown %.1f s from TIG, %.0f ft from the site, vertical %.2f fps, horizontal %.2f fps",
                td["t_s"].get<double>() - l["t_ignition_s"].get<double>(), td["distance_ft"].get<double>(),
                td["vertical_fps"].get<double>(), td["horizontal_fps"].get<double>());
  } else {
    std::printf(", no touchdown (end: %s)", s.value("end_reason", "").c_str());
  }
  std::printf("\n");
}

// The LR's altitude against the truth's height above the local terrain, on cratered terrain.
TEST(LgcLandingTerrain, CrateredLrAltitudeBiasAndNoiseAsModelled) {
  bench::Scenario sc = scenario("descent_cratered.yaml");
  ASSERT_GT(sc.lem.lr.noise.altitude_noise_floor_ft, 0.0) << "descent_cratered.yaml must fly the LR with noise";
  const Flown f = fly_with_lr_log(sc);
  ASSERT_FALSE(f.alt.empty()) << "no data-good altimeter reading";

  // The mesh must lie under every reading: the radar saw the terrain, not the sphere beyond it.
  std::size_t off_mesh = 0;
  for (const auto& a : f.alt) off_mesh += a.on_mesh ? 0 : 1;
  const double x_first = f.alt.front().ground_x_m;
  std::printf("%zu data-good altimeter readings from %.1f s (beam on the ground %.1f km east of the site, slant "
              "%.0f ft) to %.1f s; %zu off the mesh\n",
              f.alt.size(), f.alt.front().t_s, x_first * 1e-3, f.alt.front().slant_truth_ft, f.alt.back().t_s, off_mesh);
  EXPECT_EQ(off_mesh, 0u) << "the scenario's mesh does not cover the track under the LR's range";
  double near_site_m = 0;  // the farthest the altimeter met the ground from the site below 300 ft of slant
  for (const auto& a : f.alt)
    if (a.slant_truth_ft < 300.0) near_site_m = std::max(near_site_m, std::hypot(a.ground_x_m, a.ground_y_m));
  std::printf("below 300 ft of slant range the altimeter met the ground within %.0f m of the site\n", near_site_m);
  std::printf("%zu data-good velocity readings, %zu of their beams off the mesh\n", f.velocity_readings,
              f.velocity_beams_off_mesh);
  EXPECT_GT(f.velocity_readings, 0u);
  EXPECT_EQ(f.velocity_beams_off_mesh, 0u) << "the mesh does not cover the velocity beams' track";

  std::vector<double> z, e_h, e_h_low, sig_low;
  for (const auto& a : f.alt) {
    const double e = a.slant_lr_ft - a.slant_truth_ft;
    z.push_back(e / a.sigma_ft);
    e_h.push_back(e * a.cos_vertical);  // LR altitude - truth's height above the terrain under the beam
    if (a.slant_truth_ft < 1000.0) {
      e_h_low.push_back(e * a.cos_vertical);
      sig_low.push_back(a.sigma_ft * a.cos_vertical);
    }
  }
  const Stats sz = stats(z), sh = stats(e_h), sl = stats(e_h_low);
  double rms_sig_low = 0;
  for (double v : sig_low) rms_sig_low += v * v;
  rms_sig_low = sig_low.empty() ? 0 : std::sqrt(rms_sig_low / static_cast<double>(sig_low.size()));
  const double n = static_cast<double>(sz.n);
  const double bound_mean = 3.0 / std::sqrt(n), bound_std = 3.0 / std::sqrt(2.0 * (n - 1.0));
  std::printf("normalised error z = (LR - truth) / sigma_model over %zu readings: mean %+.4f (model 0 +/- %.4f), std "
              "%.4f (model 1 +/- %.4f)\n",
              sz.n, sz.mean, bound_mean, sz.std, bound_std);
  std::printf("LR altitude - truth's height above the local terrain: all readings mean %+.2f ft, std %.2f ft; slant "
              "below 1,000 ft (%zu readings): mean %+.2f ft, std %.2f ft (model: 0 ft, rms sigma %.2f ft)\n",
              sh.mean, sh.std, sl.n, sl.mean, sl.std, rms_sig_low);
  EXPECT_GE(sz.n, 100u) << "too few readings for the statistics";
  EXPECT_LT(std::abs(sz.mean), bound_mean) << "bias not as modelled (0)";
  EXPECT_LT(std::abs(sz.std - 1.0), bound_std) << "noise not as modelled";

  print_touchdown("cratered", f.summary);
  ASSERT_TRUE(f.summary.contains("lem_touchdown"));
  const auto& td = f.summary["lem_touchdown"];
  // Issue 14's touchdown criteria with the LR on.
  EXPECT_LT(td["distance_ft"].get<double>(), 1000.0);
  EXPECT_GT(td["vertical_fps"].get<double>(), -5.0);
  EXPECT_LT(td["horizontal_fps"].get<double>(), 2.0);
}

// The LR failed (descent_lr_failed.yaml: the radar never locks, every reading data-not-good, so
// R12 incorporates nothing): the LGC's altitude error at the low gate must be larger than with
// the LR (descent_hohmann.yaml, the same descent).
// The readings the LR answered (LEM_LR_DATA) and how many of them were data good.
struct LrCount {
  int readings = 0, good = 0;
};
nlohmann::ordered_json fly_counting(const std::string& file, LrCount& n) {
  bench::Scenario sc = scenario(file);
  bench::RunOptions opt;
  opt.on_bus = [&n](bus::Bus& b) {
    b.subscribe<lgcb::lr_data_t>("LEM_LR_DATA", [&n](const lgcb::lr_data_t& m) {
      ++n.readings;
      n.good += (m.range_data_good || m.velocity_data_good) ? 1 : 0;
    });
  };
  return bench::run_scenario(sc, opt).summary;
}

TEST(LgcLandingTerrain, LowGateAltitudeErrorIsLargerWithTheLrFailed) {
  LrCount n_with, n_failed;
  const auto s_with = fly_counting("descent_hohmann.yaml", n_with);
  const auto s_failed = fly_counting("descent_lr_failed.yaml", n_failed);
  std::printf("LR readings: %d (%d data good) on, %d (%d data good) failed\n", n_with.readings, n_with.good,
              n_failed.readings, n_failed.good);
  // The failed radar is read as often (R12 asks all the same) and never answers data good.
  EXPECT_GT(n_with.good, 0);
  EXPECT_GT(n_failed.readings, 0);
  EXPECT_EQ(n_failed.good, 0);
  print_touchdown("LR on", s_with);
  print_touchdown("LR failed", s_failed);
  const double e_with = s_with["lem_landing"]["low_gate_altitude_error_ft"];
  const double e_failed = s_failed["lem_landing"]["low_gate_altitude_error_ft"];
  EXPECT_GT(std::abs(e_failed), std::abs(e_with));
}

// A square of two triangles, x0..x1 east, y0..y1 north, on the tangent plane (OBJ text).
std::string square_mesh(const std::string& name, double x0, double x1, double y0, double y1) {
  const auto path = std::filesystem::temp_directory_path() / ("lgcb_coverage_" + name + ".obj");
  std::ofstream f(path);
  f << "v " << x0 << ' ' << y0 << " 0\nv " << x1 << ' ' << y0 << " 0\nv " << x1 << ' ' << y1 << " 0\nv " << x0 << ' '
    << y1 << " 0\nf 1 2 3\nf 1 3 4\n";
  return path.string();
}

std::string load_error(const std::string& file, const std::vector<std::string>& sets) {
  try {
    scenario(file, sets);
  } catch (const cfg::Error& e) {
    EXPECT_EQ(e.key_path(), "lem.lr.terrain_file") << e.what();
    return e.what();
  }
  return "";
}

// Bad input (issue 14: "terrain that does not cover the track: a clear error naming the key"):
// the mesh must lie under the landing site and 1 km about it (tools/lgc-bench/scenario.cpp says
// why 1 km), or the scenario is refused before the run, naming lem.lr.terrain_file.
TEST(LgcLandingTerrain, TerrainNotCoveringTheSiteIsRefusedNamingTheKey) {
  // A mesh about another point: 2 to 8 km east of the site.
  const std::string off = load_error("descent_hohmann.yaml", {"lem.lr.terrain_file=" + square_mesh("off", 2000, 8000, -3000, 3000)});
  EXPECT_NE(off.find("lem.lr.terrain_file: the mesh covers x 2000..8000 m, y -3000..3000 m about lem.lr.site"),
            std::string::npos) << off;
  EXPECT_NE(off.find("is at x 0 m, y 0 m in it, and the mesh must lie under it and 1000 m about it"), std::string::npos)
      << off;
  // The site on the mesh but not the margin: 900 m about it is not enough, 1,100 m is.
  const std::string small = load_error("descent_hohmann.yaml", {"lem.lr.terrain_file=" + square_mesh("900", -900, 900, -900, 900)});
  EXPECT_NE(small.find("lem.lr.terrain_file: the mesh covers x -900..900 m"), std::string::npos) << small;
  EXPECT_EQ(load_error("descent_hohmann.yaml", {"lem.lr.terrain_file=" + square_mesh("1100", -1100, 1100, -1100, 1100)}), "");
  // The radar's site left at its default (0, 0) while the LEM lands at 13.82 deg east
  // (landing_hohmann.yaml flies without the LR; the LR switched on without placing it): the mesh
  // lies about the point 0, 0 and the landing site is R sin(13.82 deg) = 416 km east of it.
  const std::string moved = load_error("landing_hohmann.yaml", {"lem.lr.enabled=true"});
  EXPECT_NE(moved.find("the landing site sim.lem.site (0.000000, 13.821600 deg) is at x 416"), std::string::npos) << moved;
  // Placed there, it is accepted.
  EXPECT_EQ(load_error("landing_hohmann.yaml", {"lem.lr.enabled=true", "lem.lr.site.longitude_deg=13.821599834"}), "");
}

}  // namespace
