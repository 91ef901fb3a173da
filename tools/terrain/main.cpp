// lgcb-terrain: writes the landing-radar terrains.
//   lgcb-terrain flat|cratered OUT_BASENAME [--size-m 6000] [--cells 96] [--seed 1] [--craters 30]
//                [--extent-m XMIN,XMAX,YMIN,YMAX] [--sphere-radius-m R] [--pad-m P] [--formats obj,ply,stl,glb]
// --extent-m: a rectangle in the site's ENU frame instead of the --size-m square (square cells,
// about 2 cells^2 triangles); --sphere-radius-m: bend the grid onto the reference sphere;
// --pad-m: no craters within P of the site, faded in up to 2 P (terrain_gen.hpp says why).
// writes OUT_BASENAME.<format> for each format. scenarios/terrain/ holds the shipped ones:
//   lgcb-terrain flat scenarios/terrain/flat --cells 8
//   lgcb-terrain cratered scenarios/terrain/cratered
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <sstream>
#include <string>

#include "tools/terrain/terrain_gen.hpp"

using namespace bench::terrain;

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s flat|cratered OUT_BASENAME [--size-m M] [--cells N] [--seed S] "
                         "[--craters K] [--extent-m XMIN,XMAX,YMIN,YMAX] [--sphere-radius-m R] [--pad-m P] [--formats obj,ply,stl,glb]\n", argv[0]);
    return 2;
  }
  const std::string kind = argv[1], base = argv[2];
  GridSpec g;
  std::uint64_t seed = 1;
  int craters = 30;
  std::string formats = "obj,ply,stl,glb";
  for (int i = 3; i + 1 < argc; i += 2) {
    const std::string k = argv[i], v = argv[i + 1];
    if (k == "--size-m") g.size_m = std::atof(v.c_str());
    else if (k == "--cells") g.cells = std::atoi(v.c_str());
    else if (k == "--seed") seed = std::strtoull(v.c_str(), nullptr, 10);
    else if (k == "--craters") craters = std::atoi(v.c_str());
    else if (k == "--formats") formats = v;
    else if (k == "--sphere-radius-m") g.sphere_radius_m = std::atof(v.c_str());
    else if (k == "--pad-m") g.pad_radius_m = std::atof(v.c_str());
    else if (k == "--extent-m") {
      if (std::sscanf(v.c_str(), "%lf,%lf,%lf,%lf", &g.x_min_m, &g.x_max_m, &g.y_min_m, &g.y_max_m) != 4 ||
          !(g.x_max_m > g.x_min_m) || !(g.y_max_m > g.y_min_m)) {
        std::fprintf(stderr, "--extent-m wants XMIN,XMAX,YMIN,YMAX with XMIN < XMAX and YMIN < YMAX, not '%s'\n", v.c_str());
        return 2;
      }
    }
    else {
      std::fprintf(stderr, "unknown option %s\n", k.c_str());
      return 2;
    }
  }
  if (kind != "flat" && kind != "cratered") {
    std::fprintf(stderr, "kind must be flat or cratered, not '%s'\n", kind.c_str());
    return 2;
  }
  if (g.cells < 1 || !(g.size_m > 0) || !(g.sphere_radius_m >= 0) || !(g.pad_radius_m >= 0)) {
    std::fprintf(stderr, "--cells must be >= 1, --size-m positive, --sphere-radius-m and --pad-m not negative\n");
    return 2;
  }
  try {
    const Mesh m = kind == "flat" ? make_flat(g) : make_cratered(g, make_craters(g, seed, craters));
    std::stringstream ss(formats);
    std::string fmt;
    while (std::getline(ss, fmt, ',')) {
      const std::string path = base + "." + fmt;
      write_mesh(m, path);
      std::printf("wrote %s (%zu vertices, %zu triangles)\n", path.c_str(), m.vertices.size(), m.triangles.size());
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "lgcb-terrain: %s\n", e.what());
    return 1;
  }
  return 0;
}
