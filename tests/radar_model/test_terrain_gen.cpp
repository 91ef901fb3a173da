// The terrain generator's strip options (tools/terrain: --extent-m, --sphere-radius-m, --pad-m)
// and the coverage check the scenario loader makes with them (radar_model/terrain_coverage.hpp).
// Truths: the shipped files (the square's defaults must still write them byte for byte), the
// sphere's own equation, and the extents given.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "radar_model/terrain.hpp"
#include "radar_model/terrain_coverage.hpp"
#include "tools/terrain/terrain_gen.hpp"

namespace fs = std::filesystem;
using namespace bench::terrain;

namespace {

std::string bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

radar::TriangleMesh to_radar(const Mesh& m) {
  radar::TriangleMesh r;
  for (const auto& v : m.vertices) r.vertices.emplace_back(v[0], v[1], v[2]);
  for (const auto& t : m.triangles) r.triangles.push_back({t[0], t[1], t[2]});
  return r;
}

// The square's defaults are what wrote scenarios/terrain/: the strip options changed nothing there.
TEST(TerrainGen, SquareDefaultsStillWriteTheShippedMeshes) {
  const fs::path dir = fs::temp_directory_path() / "lgcb_terrain_gen_test";
  fs::create_directories(dir);
  GridSpec flat;
  flat.cells = 8;
  write_mesh(make_flat(flat), (dir / "flat.ply").string());
  const GridSpec g;
  write_mesh(make_cratered(g, make_craters(g, 1, 30)), (dir / "cratered.ply").string());
  for (const char* name : {"flat.ply", "cratered.ply"})
    EXPECT_EQ(bytes(dir / name), bytes(fs::path(LGCB_SOURCE_DIR) / "scenarios/terrain" / name)) << name;
  fs::remove_all(dir);
}

// A rectangle spans exactly its extent with square cells, about 2 cells^2 triangles; on the
// sphere every vertex of a flat strip is on z = sqrt(R^2 - x^2 - y^2) - R (to float32).
TEST(TerrainGen, StripOnTheSphere) {
  GridSpec g;
  g.x_min_m = -150000.0;
  g.x_max_m = 15000.0;
  g.y_min_m = -5000.0;
  g.y_max_m = 5000.0;
  g.sphere_radius_m = 1741600.0;
  g.cells = 100;
  const Mesh m = make_flat(g);
  double x0 = 1e30, x1 = -1e30, y0 = 1e30, y1 = -1e30, worst = 0;
  for (const auto& v : m.vertices) {
    x0 = std::min(x0, v[0]), x1 = std::max(x1, v[0]), y0 = std::min(y0, v[1]), y1 = std::max(y1, v[1]);
    const double r = g.sphere_radius_m;
    const double z = std::sqrt(r * r - v[0] * v[0] - v[1] * v[1]) - r;
    worst = std::max(worst, std::abs(v[2] - z));
  }
  EXPECT_EQ(x0, -150000.0);
  EXPECT_EQ(x1, 15000.0);
  EXPECT_EQ(y0, -5000.0);
  EXPECT_EQ(y1, 5000.0);
  // float32 rounding: of z (half an ulp, 0.24 mm at 6.5 km) and of x (7.8 mm at 150 km) times the
  // slope x / R (0.086): 1 mm.
  EXPECT_LT(worst, 1e-3);
  // 165 km x 10 km with cells of sqrt(1650 km^2) / 100 = 406 m: 406 x 25 cells.
  EXPECT_EQ(m.triangles.size(), 2u * 406u * 25u);
  // The corner 150 km out is below the tangent plane by d^2 / 2R + d^4 / 8R^3 (6,466.8 + 12.0 m;
  // the next term, d^6 / 16R^5, is 0.05 m).
  const double d2 = 150000.0 * 150000.0 + 5000.0 * 5000.0, r = g.sphere_radius_m;
  EXPECT_NEAR(m.vertices.front()[2], -(d2 / (2 * r) + d2 * d2 / (8 * r * r * r)), 0.1);
}

// The pad: no crater height within pad_radius_m of the site, the full craters beyond twice it.
TEST(TerrainGen, PadIsLevelAboutTheSite) {
  GridSpec g;
  g.cells = 96;
  const auto craters = make_craters(g, 1, 30);
  GridSpec padded = g;
  padded.pad_radius_m = 500.0;
  const Mesh a = make_cratered(g, craters), b = make_cratered(padded, craters);
  ASSERT_EQ(a.vertices.size(), b.vertices.size());
  int inside = 0, outside = 0;
  for (std::size_t i = 0; i < a.vertices.size(); ++i) {
    const double d = std::hypot(a.vertices[i][0], a.vertices[i][1]);
    if (d <= 500.0) {
      ++inside;
      EXPECT_EQ(b.vertices[i][2], 0.0);
    } else if (d >= 1000.0) {
      ++outside;
      EXPECT_EQ(b.vertices[i][2], a.vertices[i][2]);
    }
  }
  EXPECT_GT(inside, 100);
  EXPECT_GT(outside, 1000);
}

// The coverage check: a disc inside the mesh is covered; one reaching past an edge names a point
// off the mesh, on the side that is missing.
TEST(TerrainCoverage, FindsThePointOffTheMesh) {
  GridSpec g;
  g.x_min_m = -3000.0;
  g.x_max_m = 2000.0;
  g.y_min_m = -3000.0;
  g.y_max_m = 3000.0;
  g.cells = 20;
  const radar::Terrain t(to_radar(make_flat(g)), 1741600.0);
  EXPECT_FALSE(radar::first_uncovered(t, Eigen::Vector2d(0, 0), 1000.0).has_value());
  EXPECT_FALSE(radar::first_uncovered(t, Eigen::Vector2d(0, 0), 1990.0).has_value());
  const auto miss = radar::first_uncovered(t, Eigen::Vector2d(0, 0), 2010.0);
  ASSERT_TRUE(miss.has_value());
  EXPECT_GT(miss->x(), 2000.0);  // the east edge is the nearest
  const auto away = radar::first_uncovered(t, Eigen::Vector2d(10000, 0), 100.0);
  ASSERT_TRUE(away.has_value());
  EXPECT_EQ(*away, Eigen::Vector2d(10000, 0));  // the centre itself
  EXPECT_EQ(radar::extent_text(t), "x -3000..2000 m, y -3000..3000 m");
}

}  // namespace
