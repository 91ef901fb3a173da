#include "radar_model/terrain.hpp"

#include <cmath>
#include <filesystem>
#include <mutex>
#include <system_error>

namespace radar {

Terrain::Terrain(const TriangleMesh& mesh, double sphere_radius_m) : bvh_(mesh), radius_m_(sphere_radius_m) {}

std::shared_ptr<const Terrain> Terrain::load(const std::string& path, double sphere_radius_m) {
  return std::make_shared<const Terrain>(load_mesh(path), sphere_radius_m);
}

// The last terrain loaded here is kept, keyed by the file's canonical path, size and modification
// time and the sphere radius: the scenario loader reads the mesh to check that it covers the site
// (tools/lgc-bench/scenario.cpp) and the radar then reads the same file again; a Monte Carlo
// campaign reads it once per run. A million-triangle mesh costs about 2 s to load and build
// (docs/sensors-radar.md), as long as the descent itself takes at 2000x real time. One entry only:
// a mesh of that size holds some 100 MB.
std::shared_ptr<const Terrain> Terrain::load_shared(const std::string& path, double sphere_radius_m) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path canon = fs::canonical(path, ec);
  if (ec) return load(path, sphere_radius_m);  // load_mesh names the error
  const auto size = fs::file_size(canon, ec);
  const auto mtime = fs::last_write_time(canon, ec);
  if (ec) return load(path, sphere_radius_m);
  struct Entry {
    fs::path path;
    std::uintmax_t size = 0;
    fs::file_time_type mtime;
    double radius_m = 0.0;
    std::shared_ptr<const Terrain> terrain;
  };
  static std::mutex mutex;
  static Entry last;
  {
    const std::lock_guard<std::mutex> lock(mutex);
    if (last.terrain && last.path == canon && last.size == size && last.mtime == mtime && last.radius_m == sphere_radius_m)
      return last.terrain;
  }
  auto t = load(path, sphere_radius_m);
  const std::lock_guard<std::mutex> lock(mutex);
  last = Entry{canon, size, mtime, sphere_radius_m, t};
  return t;
}

double ray_sphere(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::Vector3d& c, double r) {
  const Eigen::Vector3d oc = o - c;
  const double b = oc.dot(d);
  const double cc = oc.squaredNorm() - r * r;
  const double disc = b * b - cc;
  if (disc < 0.0) return -1.0;
  const double sq = std::sqrt(disc);
  // Numerically stable roots of t^2 + 2 b t + cc = 0.
  const double q = b > 0.0 ? -b - sq : -b + sq;
  double t0 = q, t1 = (q != 0.0) ? cc / q : 0.0;
  if (t0 > t1) std::swap(t0, t1);
  if (t0 > 0.0) return t0;
  if (t1 > 0.0) return t1;
  return -1.0;
}

TerrainHit Terrain::cast(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double max_range_m) const {
  TerrainHit h;
  const RayHit m = bvh_.cast(o, d, max_range_m);
  if (m.hit) {
    h.hit = h.on_mesh = true;
    h.range_m = m.t;
    return h;
  }
  const double t = ray_sphere(o, d, Eigen::Vector3d(0.0, 0.0, -radius_m_), radius_m_);
  if (t > 0.0 && t <= max_range_m) {
    h.hit = true;
    h.range_m = t;
  }
  return h;
}

}  // namespace radar
