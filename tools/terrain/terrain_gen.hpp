#pragma once
// Terrain meshes for the landing radar: a regular grid in the landing site's east-north-up
// frame (metres, x east, y north, z up), flat or with seeded craters: a square centred on the
// site, or a rectangle placed about it (a strip along the descent's ground track, so the landing
// radar sees the mesh from where it first reads), optionally bent onto the reference sphere.
// Vertices are rounded to float32 here, so every file format (all of which store float32)
// holds exactly the same terrain.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace bench::terrain {

struct Mesh {
  std::vector<std::array<double, 3>> vertices;
  std::vector<std::array<std::uint32_t, 3>> triangles;
};

struct Crater {
  double x_m, y_m, radius_m, depth_m, rim_m;
};

// Bowl of depth `depth` below its rim inside the radius, rim `rim` high at the radius, the rim
// falling off outside: x = d / R,
//   x < 1:  depth (x^2 - 1) + rim          x >= 1:  rim exp(-4 (x - 1))
double crater_height(const Crater& c, double x_m, double y_m);

struct GridSpec {
  double size_m = 6000.0;  // square side, centred on the site
  int cells = 96;          // a square's cells per side: 2 cells^2 triangles (a rectangle: about as many)
  // A rectangle instead of the square when x_max_m > x_min_m: east from x_min_m to x_max_m, north
  // from y_min_m to y_max_m, square cells of side sqrt(area) / cells, so `cells` sets the
  // triangle count (about 2 cells^2) whatever the extent.
  double x_min_m = 0.0, x_max_m = 0.0, y_min_m = 0.0, y_max_m = 0.0;
  // > 0: the grid follows the sphere of this radius through the site about (0, 0, -R) (the
  // landing radar's reference sphere), heights added along ENU z. 0: the tangent plane. A plane
  // lies d^2 / 2R above the sphere: 2.6 m at 3 km (the shipped 6 km meshes) but 5 km at 130 km,
  // where a strip along the track starts.
  double sphere_radius_m = 0.0;
  // > 0: a level pad about the site: the craters' heights are faded out inside 2 pad_radius_m
  // (none inside pad_radius_m, smoothstep between), so the terrain where the LEM touches down is
  // the reference surface the truth lands on (docs/sim.md, "Touchdown": the truth's surface is
  // the sphere, not the mesh). 0: craters everywhere.
  double pad_radius_m = 0.0;

  bool rectangle() const { return x_max_m > x_min_m; }
  double x0() const { return rectangle() ? x_min_m : -0.5 * size_m; }
  double x1() const { return rectangle() ? x_max_m : 0.5 * size_m; }
  double y0() const { return rectangle() ? y_min_m : -0.5 * size_m; }
  double y1() const { return rectangle() ? y_max_m : 0.5 * size_m; }
};

Mesh make_flat(const GridSpec& g);
// n_craters with radii from 80 m to 600 m, depth 0.2 R, rim 0.04 R, positions uniform on the
// grid, all drawn from sim::Rng(seed, "terrain.craters").
std::vector<Crater> make_craters(const GridSpec& g, std::uint64_t seed, int n_craters);
Mesh make_cratered(const GridSpec& g, const std::vector<Crater>& craters);

// Writes by extension: .obj, .ply (binary), .stl (binary), .glb (glTF 2.0 binary).
// Throws std::runtime_error naming the file on failure or an unknown extension.
void write_mesh(const Mesh& m, const std::string& path);

}  // namespace bench::terrain
