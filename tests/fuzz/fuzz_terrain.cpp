// libFuzzer target: a terrain mesh file through the landing radar's loader (radar_model/
// terrain.cpp: assimp, then the BVH). The first byte picks the file type, the rest is the file.
// A file that cannot be used must end as a radar::MeshError naming it.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>

#include "radar_model/terrain.hpp"
#include "radar_model/triangle_mesh.hpp"

#include <Eigen/Dense>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  static const char* kTypes[] = {".obj", ".stl", ".ply", ".glb", ".gltf"};
  const std::string path = "/tmp/lgcb-fuzz-terrain-" + std::to_string(getpid()) + kTypes[data[0] % 5];
  {
    std::ofstream out(path, std::ios::binary);
    out.write(reinterpret_cast<const char*>(data + 1), static_cast<std::streamsize>(size - 1));
  }
  try {
    // The Moon's radius as the reference sphere; rays down and slanted, as the radar's beams.
    const auto terrain = radar::Terrain::load(path, 1737400.0);
    for (const Eigen::Vector3d& d : {Eigen::Vector3d(0, 0, -1), Eigen::Vector3d(0.6, 0, -0.8), Eigen::Vector3d(0, -0.6, -0.8)})
      (void)terrain->cast(Eigen::Vector3d(0, 0, 3000.0), d, 50000.0);
  } catch (const radar::MeshError&) {
  }
  std::remove(path.c_str());
  return 0;
}
