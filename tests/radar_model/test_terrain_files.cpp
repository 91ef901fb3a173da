// The shipped terrains load in every format to the same mesh and the same ranges; malformed
// files give an error naming the file and the reason.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "lr_test_util.hpp"
#include "radar_model/terrain.hpp"
#include "radar_model/triangle_mesh.hpp"
#include "sim/core/random.hpp"

using namespace radar;
using lrtest::terrain;

namespace {
const char* kFormats[] = {"obj", "ply", "stl", "glb"};
}

TEST(TerrainFiles, EveryFormatLoadsTheSameTerrainToTheSameRanges) {
  for (const char* name : {"flat", "cratered"}) {
    const TriangleMesh ref_mesh = load_mesh(terrain(std::string(name) + ".obj"));
    const Terrain ref(ref_mesh, 1741.6e3);
    for (const char* fmt : kFormats) {
      const std::string file = terrain(std::string(name) + "." + fmt);
      const TriangleMesh m = load_mesh(file);
      // JoinIdenticalVertices makes STL's per-face vertices shared again.
      EXPECT_EQ(m.vertices.size(), ref_mesh.vertices.size()) << file;
      EXPECT_EQ(m.triangles.size(), ref_mesh.triangles.size()) << file;
      const Terrain t(m, 1741.6e3);
      sim::Rng rng(8);
      for (int i = 0; i < 500; ++i) {
        // Within 1.5 km of the centre, at most 2 km up, at most 35 deg off vertical: on the 6 km mesh.
        const Eigen::Vector3d o(rng.uniform(-1500, 1500), rng.uniform(-1500, 1500), rng.uniform(200, 2000));
        const Eigen::Vector3d d =
            Eigen::Vector3d(rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5), -1.0).normalized();
        const TerrainHit a = ref.cast(o, d, 1e5), b = t.cast(o, d, 1e5);
        ASSERT_TRUE(a.hit && a.on_mesh);
        ASSERT_TRUE(b.hit && b.on_mesh) << file;
        EXPECT_NEAR(b.range_m, a.range_m, 1e-6) << file << " ray " << i;
      }
    }
  }
}

TEST(TerrainFiles, ShippedFilesAreSmall) {
  for (const char* name : {"flat", "cratered"})
    for (const char* fmt : kFormats)
      EXPECT_LT(std::filesystem::file_size(terrain(std::string(name) + "." + fmt)), 2u * 1024 * 1024);
}

namespace {
std::string expect_mesh_error(const std::string& path) {
  try {
    load_mesh(path);
  } catch (const MeshError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_FALSE(e.reason().empty());
    EXPECT_EQ(std::string(e.what()).rfind(path + ": ", 0), 0u) << e.what();
    return e.reason();
  }
  ADD_FAILURE() << "no MeshError for " << path;
  return "";
}
}  // namespace

TEST(TerrainFiles, MalformedFilesNameTheFileAndTheReason) {
  const auto dir = std::filesystem::temp_directory_path() / "lgcb_radar_bad_meshes";
  std::filesystem::create_directories(dir);
  // A binary STL whose header promises 1000 triangles but holds one.
  const std::string stl = (dir / "truncated.stl").string();
  {
    std::ofstream f(stl, std::ios::binary);
    char header[80] = "binary stl";
    f.write(header, 80);
    const std::uint32_t n = 1000;
    f.write(reinterpret_cast<const char*>(&n), 4);
    const char tri[50] = {};
    f.write(tri, 50);
  }
  // A PLY header that is not one.
  const std::string ply = (dir / "garbage.ply").string();
  std::ofstream(ply) << "ply\nformat gibberish 9.9\nelement vertex banana\nend_header\n";
  // An OBJ with vertices and no faces.
  const std::string obj = (dir / "nofaces.obj").string();
  std::ofstream(obj) << "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  // A glTF binary with a broken JSON chunk.
  const std::string glb = (dir / "broken.glb").string();
  std::ofstream(glb, std::ios::binary) << "glTF\x02\x00\x00\x00\x20\x00\x00\x00{not json";

  const std::string r_stl = expect_mesh_error(stl);
  const std::string r_ply = expect_mesh_error(ply);
  const std::string r_obj = expect_mesh_error(obj);
  const std::string r_glb = expect_mesh_error(glb);
  EXPECT_EQ(expect_mesh_error((dir / "missing.obj").string()), "no such file");
  std::printf("  reasons: stl '%s'\n           ply '%s'\n           obj '%s'\n           glb '%s'\n", r_stl.c_str(),
              r_ply.c_str(), r_obj.c_str(), r_glb.c_str());
  std::filesystem::remove_all(dir);
}

// fuzz_terrain (tools/fuzz.sh campaign, 2026-12-22): a malformed binary PLY made Debian's
// assimp abort() the process in its triangulation ("ai_assert failure in TriangulateProcess.cpp").
// The loader cuts polygons itself now: the file loads or is refused, the process lives.
TEST(TerrainFiles, FuzzFoundPlyNoLongerAbortsTheProcess) {
  std::ifstream in(std::string(LGCB_SOURCE_DIR) + "/tests/fuzz/corpus/terrain/regress-ply-triangulate-abort", std::ios::binary);
  ASSERT_TRUE(in);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto path = std::filesystem::temp_directory_path() / "lgcb_fuzz_regress.ply";
  std::ofstream(path, std::ios::binary) << bytes.substr(1);  // the fuzz input's first byte picks the format
  try {
    const radar::TriangleMesh m = radar::load_mesh(path.string());
    EXPECT_FALSE(m.triangles.empty());
  } catch (const radar::MeshError& e) {
    std::printf("  refused: %s\n", e.what());
  }
  std::filesystem::remove(path);
}

// fuzz_terrain (tools/fuzz.sh, 2026-12-24): Debian's assimp 5.2 reads a PLY header that has no
// end_header line past the end of its buffer. Cut in the middle of a line before binary data
// (corpus regress-ply-cut-header-segv) it was a SEGV inside assimp; cut after a whole line
// (regress-ply-no-end-header-hang) it never returned. The loader checks the header first.
TEST(TerrainFiles, FuzzFoundPlyWithoutEndHeaderIsRefusedNotReadPastItsEnd) {
  const auto dir = std::filesystem::temp_directory_path() / "lgcb_radar_ply_no_end_header";
  std::filesystem::create_directories(dir);
  for (const char* name : {"regress-ply-cut-header-segv", "regress-ply-no-end-header-hang"}) {
    SCOPED_TRACE(name);
    std::ifstream in(std::string(LGCB_SOURCE_DIR) + "/tests/fuzz/corpus/terrain/" + name, std::ios::binary);
    ASSERT_TRUE(in);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::string path = (dir / (std::string(name) + ".ply")).string();
    std::ofstream(path, std::ios::binary) << bytes.substr(1);  // the fuzz input's first byte picks the format
    EXPECT_EQ(expect_mesh_error(path), "PLY header has no end_header line in its first 64 KB: a truncated or corrupt PLY file");
  }
  // The same header with its end_header line loads (a PLY of no faces is refused for that).
  const std::string whole = (dir / "whole.ply").string();
  std::ofstream(whole) << "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                          "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  EXPECT_EQ(radar::load_mesh(whole).triangles.size(), 1u);
  // A NUL in the header before end_header: a header cut and spliced onto binary data.
  const std::string spliced = (dir / "spliced.ply").string();
  std::ofstream(spliced, std::ios::binary) << std::string("ply\nformat binary_little_endian 1.0\nelement vertex 3\nproper\0\x17\0\0\nend_header\n", 75);
  EXPECT_EQ(expect_mesh_error(spliced).rfind("PLY header holds a control byte (0) at byte 59", 0), 0u) << expect_mesh_error(spliced);
  std::filesystem::remove_all(dir);
}

// Polygons are cut into fans from their first corner: a quad is two triangles, a pentagon three.
TEST(TerrainFiles, PolygonsAreCutIntoFans) {
  const auto path = std::filesystem::temp_directory_path() / "lgcb_polygons.obj";
  std::ofstream(path) << "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\nv 3 0 0\nv 3 1 0\nv 2.5 2 0\nv 2 1 0\n"
                         "f 1 2 3 4\nf 5 6 7 8 9\n";
  const radar::TriangleMesh m = radar::load_mesh(path.string());
  ASSERT_EQ(m.triangles.size(), 5u);
  std::filesystem::remove(path);
}
