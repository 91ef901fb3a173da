#include "radar_model/terrain_coverage.hpp"

#include <cmath>
#include <cstdio>

namespace radar {

std::optional<Eigen::Vector2d> first_uncovered(const Terrain& terrain, const Eigen::Vector2d& c, double radius_m) {
  const Eigen::AlignedBox3d box = terrain.bvh().bounds();
  const double top = box.max().z() + 1.0, depth = box.max().z() - box.min().z() + 2.0;
  const auto on_mesh = [&](const Eigen::Vector2d& p) {
    return terrain.bvh().cast(Eigen::Vector3d(p.x(), p.y(), top), Eigen::Vector3d(0.0, 0.0, -1.0), depth).hit;
  };
  if (!on_mesh(c)) return c;
  constexpr int kAzimuths = 32;
  for (const double r : {0.5 * radius_m, radius_m}) {
    for (int k = 0; k < kAzimuths; ++k) {
      const double a = 2.0 * 3.14159265358979323846 * k / kAzimuths;
      const Eigen::Vector2d p = c + r * Eigen::Vector2d(std::cos(a), std::sin(a));
      if (!on_mesh(p)) return p;
    }
  }
  return std::nullopt;
}

std::string extent_text(const Terrain& terrain) {
  const Eigen::AlignedBox3d b = terrain.bvh().bounds();
  char s[160];
  std::snprintf(s, sizeof s, "x %.0f..%.0f m, y %.0f..%.0f m", b.min().x(), b.max().x(), b.min().y(), b.max().y());
  return s;
}

}  // namespace radar
