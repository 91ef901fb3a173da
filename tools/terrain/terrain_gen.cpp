#include "tools/terrain/terrain_gen.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "sim/core/random.hpp"

namespace bench::terrain {

double crater_height(const Crater& c, double x, double y) {
  const double u = std::hypot(x - c.x_m, y - c.y_m) / c.radius_m;
  if (u < 1.0) return c.depth_m * (u * u - 1.0) + c.rim_m;
  return c.rim_m * std::exp(-4.0 * (u - 1.0));
}

namespace {
// The sphere of radius r through the origin about (0, 0, -r), below the tangent plane.
double sphere_z(double r, double x, double y) {
  if (r <= 0.0) return 0.0;
  const double s = r * r - x * x - y * y;
  if (s <= 0.0) throw std::invalid_argument("terrain extent reaches beyond the sphere of radius " + std::to_string(r) + " m");
  return std::sqrt(s) - r;
}

template <class H>
Mesh grid(const GridSpec& g, H height) {
  Mesh m;
  const double w = g.x1() - g.x0(), h = g.y1() - g.y0();
  // The square: cells per side as given (the shipped meshes). A rectangle: square cells of
  // sqrt(w h) / cells, so its triangle count is about the square's.
  const double cell = g.rectangle() ? std::sqrt(w * h) / g.cells : g.size_m / g.cells;
  const int nx = g.rectangle() ? std::max(1, static_cast<int>(std::lround(w / cell))) : g.cells;
  const int ny = g.rectangle() ? std::max(1, static_cast<int>(std::lround(h / cell))) : g.cells;
  const double dx = w / nx, dy = h / ny;
  m.vertices.reserve(static_cast<std::size_t>(nx + 1) * (ny + 1));
  for (int j = 0; j <= ny; ++j) {
    for (int i = 0; i <= nx; ++i) {
      const double x = g.x0() + i * dx, y = g.y0() + j * dy;
      const double z = height(x, y) + sphere_z(g.sphere_radius_m, x, y);
      m.vertices.push_back({static_cast<float>(x), static_cast<float>(y), static_cast<float>(z)});
    }
  }
  m.triangles.reserve(2 * static_cast<std::size_t>(nx) * ny);
  const auto id = [nx](int i, int j) { return static_cast<std::uint32_t>(j * (nx + 1) + i); };
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      m.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      m.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  }
  return m;
}
}  // namespace

Mesh make_flat(const GridSpec& g) {
  return grid(g, [](double, double) { return 0.0; });
}

std::vector<Crater> make_craters(const GridSpec& g, std::uint64_t seed, int n) {
  sim::Rng rng(seed, "terrain.craters");
  std::vector<Crater> out;
  for (int k = 0; k < n; ++k) {
    Crater c{};
    c.x_m = rng.uniform(g.x0(), g.x1());
    c.y_m = rng.uniform(g.y0(), g.y1());
    c.radius_m = rng.uniform(80.0, 600.0);
    c.depth_m = 0.2 * c.radius_m;
    c.rim_m = 0.04 * c.radius_m;
    out.push_back(c);
  }
  return out;
}

Mesh make_cratered(const GridSpec& g, const std::vector<Crater>& craters) {
  return grid(g, [&](double x, double y) {
    double w = 1.0;
    if (g.pad_radius_m > 0.0) {
      const double u = std::clamp(std::hypot(x, y) / g.pad_radius_m - 1.0, 0.0, 1.0);
      w = u * u * (3.0 - 2.0 * u);
      if (w == 0.0) return 0.0;
    }
    double h = 0.0;
    for (const Crater& c : craters) h += crater_height(c, x, y);
    return w * h;
  });
}

}  // namespace bench::terrain
