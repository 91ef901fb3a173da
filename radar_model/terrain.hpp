#pragma once
// The terrain the landing radar sees, in the landing site's ENU frame (metres): a triangle mesh
// (loaded with assimp) with its BVH, and beyond the mesh the reference sphere -- the sphere
// through the site point about the Moon's centre (radius SiteConfig::radius_m). A ray that
// misses the mesh is intersected with that sphere. (Away from the site a flat mesh lies above
// the sphere by d^2 / 2R: 2.6 m at 3 km, so a ray crossing the mesh edge sees that small step.)
#include <memory>
#include <string>

#include "radar_model/bvh.hpp"
#include "radar_model/triangle_mesh.hpp"

namespace radar {

struct TerrainHit {
  bool hit = false;
  bool on_mesh = false;  // false: the reference sphere
  double range_m = 0.0;
};

class Terrain {
 public:
  Terrain(const TriangleMesh& mesh, double sphere_radius_m);
  // Loads the mesh (MeshError on a bad file).
  static std::shared_ptr<const Terrain> load(const std::string& path, double sphere_radius_m);
  // The same, but the last terrain loaded this way is shared with the next caller asking for the
  // same file (canonical path, size, modification time) and radius: the scenario's coverage
  // check and the radar read the mesh once (terrain.cpp says why).
  static std::shared_ptr<const Terrain> load_shared(const std::string& path, double sphere_radius_m);

  // Closest surface along o + t d (d unit), t in (0, max_range_m].
  TerrainHit cast(const Eigen::Vector3d& o_enu, const Eigen::Vector3d& d_enu, double max_range_m) const;
  const Bvh& bvh() const { return bvh_; }
  double sphere_radius_m() const { return radius_m_; }

 private:
  Bvh bvh_;
  double radius_m_;
};

// Ray / sphere about `centre`: smallest t > 0, or a negative value if none.
double ray_sphere(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::Vector3d& centre,
                  double radius);

}  // namespace radar
