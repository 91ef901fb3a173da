#include "tools/terrain/terrain_gen.hpp"

#include <cmath>

#include "sim/core/random.hpp"

namespace bench::terrain {

double crater_height(const Crater& c, double x, double y) {
  const double u = std::hypot(x - c.x_m, y - c.y_m) / c.radius_m;
  if (u < 1.0) return c.depth_m * (u * u - 1.0) + c.rim_m;
  return c.rim_m * std::exp(-4.0 * (u - 1.0));
}

namespace {
template <class H>
Mesh grid(const GridSpec& g, H height) {
  Mesh m;
  const int n = g.cells;
  const double step = g.size_m / n, half = 0.5 * g.size_m;
  m.vertices.reserve(static_cast<std::size_t>(n + 1) * (n + 1));
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i <= n; ++i) {
      const double x = -half + i * step, y = -half + j * step;
      m.vertices.push_back({static_cast<float>(x), static_cast<float>(y), static_cast<float>(height(x, y))});
    }
  }
  m.triangles.reserve(2 * static_cast<std::size_t>(n) * n);
  const auto id = [n](int i, int j) { return static_cast<std::uint32_t>(j * (n + 1) + i); };
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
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
  const double half = 0.5 * g.size_m;
  for (int k = 0; k < n; ++k) {
    Crater c{};
    c.x_m = rng.uniform(-half, half);
    c.y_m = rng.uniform(-half, half);
    c.radius_m = rng.uniform(80.0, 600.0);
    c.depth_m = 0.2 * c.radius_m;
    c.rim_m = 0.04 * c.radius_m;
    out.push_back(c);
  }
  return out;
}

Mesh make_cratered(const GridSpec& g, const std::vector<Crater>& craters) {
  return grid(g, [&](double x, double y) {
    double h = 0.0;
    for (const Crater& c : craters) h += crater_height(c, x, y);
    return h;
  });
}

}  // namespace bench::terrain
