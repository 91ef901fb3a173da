// BVH closest hits against a brute-force reference written independently here (plane hit, then
// inside test by edge cross products).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "radar_model/bvh.hpp"
#include "sim/core/random.hpp"

using namespace radar;

namespace {
double brute_force(const TriangleMesh& m, const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& t : m.triangles) {
    const Eigen::Vector3d a = m.vertices[t[0]], b = m.vertices[t[1]], c = m.vertices[t[2]];
    const Eigen::Vector3d n = (b - a).cross(c - a);
    const double dn = d.dot(n);
    if (dn == 0.0) continue;
    const double s = (a - o).dot(n) / dn;
    if (s <= 1e-9) continue;
    const Eigen::Vector3d p = o + s * d;
    const bool inside = (b - a).cross(p - a).dot(n) >= 0 && (c - b).cross(p - b).dot(n) >= 0 &&
                        (a - c).cross(p - c).dot(n) >= 0;
    if (inside) best = std::min(best, s);
  }
  return best;
}
}  // namespace

TEST(Bvh, MatchesBruteForceOnATriangleSoup) {
  sim::Rng rng(21);
  TriangleMesh m;
  for (int i = 0; i < 3000; ++i) {
    const Eigen::Vector3d c(rng.uniform(-100, 100), rng.uniform(-100, 100), rng.uniform(-100, 100));
    const auto base = static_cast<std::uint32_t>(m.vertices.size());
    // float32-representable vertices: the BVH stores float32, as the mesh files do.
    for (int k = 0; k < 3; ++k)
      m.vertices.push_back((c + Eigen::Vector3d(rng.uniform(-8, 8), rng.uniform(-8, 8), rng.uniform(-8, 8)))
                               .cast<float>()
                               .cast<double>());
    m.triangles.push_back({base, base + 1, base + 2});
  }
  const Bvh bvh(m);
  int hits = 0;
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Vector3d o(rng.uniform(-150, 150), rng.uniform(-150, 150), rng.uniform(-150, 150));
    const Eigen::Vector3d d = Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal()).normalized();
    const double ref = brute_force(m, o, d);
    const RayHit h = bvh.cast(o, d);
    ASSERT_EQ(h.hit, std::isfinite(ref)) << i;
    if (h.hit) {
      ++hits;
      EXPECT_NEAR(h.t, ref, 1e-9 * std::max(1.0, ref)) << i;
    }
  }
  EXPECT_GT(hits, 200);  // the test exercised hits, not only misses
}

TEST(Bvh, AxisAlignedRaysAndEmptyMesh) {
  // A unit square split in two at z = 5; rays along +-z with zero x, y direction components.
  TriangleMesh m;
  m.vertices = {{0, 0, 5}, {1, 0, 5}, {1, 1, 5}, {0, 1, 5}};
  m.triangles = {{0, 1, 2}, {0, 2, 3}};
  const Bvh bvh(m);
  EXPECT_NEAR(bvh.cast({0.3, 0.6, 0}, {0, 0, 1}).t, 5.0, 1e-15);
  EXPECT_NEAR(bvh.cast({0.5, 0.5, 9}, {0, 0, -1}).t, 4.0, 1e-15);
  EXPECT_FALSE(bvh.cast({1.5, 0.5, 0}, {0, 0, 1}).hit);
  EXPECT_FALSE(bvh.cast({0.5, 0.5, 0}, {0, 0, 1}, 4.9).hit);  // beyond t_max
  EXPECT_FALSE(Bvh(TriangleMesh{}).cast({0, 0, 0}, {0, 0, 1}).hit);
}
