#pragma once
// LEM reaction control system geometry: 16 jets in four quads.
//
// Body axes: +X up along the thrust axis, +Z forward (out of the front hatch), +Y completes the
// right-handed set. The quads sit on the diagonals of the Y-Z plane, at 45 deg between the body
// axes (quad q at azimuth 45 + 90 q deg from +Y toward +Z). Each quad carries four jets:
//   jet 4q+0  fires down (exhaust -X): thrust +X  ("up" translation)
//   jet 4q+1  fires up   (exhaust +X): thrust -X
//   jet 4q+2  lateral, exhaust outward along the body Y axis on the quad's side: thrust -sign(y) Y
//   jet 4q+3  lateral, exhaust outward along the body Z axis on the quad's side: thrust -sign(z) Z
// So four jets push +X, four -X, and two each +Y, -Y, +Z, -Z (R-446 Sec. 7.6 uses "the four -X
// axis RCS jets" and "the two Z axis RCS jets"). Bit i of effector_cmd_t.rcs_jets is jet i.
// Attitude is kinematic in this simulation, so only the jets' forces matter, not their torques.
#include <array>

namespace sim {

inline constexpr int kRcsJets = 16;

// Unit thrust direction (force on the vehicle) of jet i in body axes.
const std::array<std::array<double, 3>, kRcsJets>& rcs_jet_directions();

}  // namespace sim
