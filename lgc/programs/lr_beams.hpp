#pragma once
// The landing radar's beam vectors in navigation-base (body) axes, as the LGC holds them: rope
// constants, not read from the radar model at run time. Luminary's HBEAMNB (the altimeter, beam
// 4) and VXBEAMNB, VYBEAMNB, VZBEAMNB (the orthonormal axes the LR reports velocity along), for
// antenna position 1 (descent, tilted) and 2 (hover, after high gate). Luminary computed them in
// SETPOS1/SETPOS2 from LRALPHA, LRBETA (the antenna's rotation about X and Y); the bench keeps
// the resulting vectors, the same numbers radar_model/lr_geometry.cpp uses for its beams
// (docs/sensors-radar.md: the LGC and the radar agree on the geometry because both were built
// from the same drawings, not because one reads the other).
//
// Body axes on the LM: x up along the thrust axis, y right, z forward. Each vector is unit
// length to the 10 digits given (the model normalizes them; the LGC stores them at B1).
#include <array>

namespace lgc::programs {

struct LrBeamSet {
  std::array<double, 3> hbeam;   // HBEAMNB: altimeter beam (points down and forward)
  std::array<double, 3> vx, vy, vz;  // VXBEAMNB, VYBEAMNB, VZBEAMNB
};

// Index 0 position 1, index 1 position 2.
inline constexpr LrBeamSet kLrBeams[2] = {
    {{-0.7147168647, -0.0731086602, -0.6955824372},
     {0.9135454576, 0.0425155563, 0.4045084971},
     {0.0, 0.9945218954, -0.1045284632},
     {-0.4067366430, 0.0954915028, 0.9085409600}},
    {{-0.9374036070, -0.0364014993, -0.3463371311},
     {1.0, 0.0, 0.0},
     {0.0, 0.9945218954, -0.1045284632},
     {0.0, 0.1045284632, 0.9945218954}},
};

}  // namespace lgc::programs
