#pragma once
// The terminal phase's words (R-446 7.2.4.2, 7.6) on typed scales, for the flight and reference
// instances alike (docs/lgc-rendezvous.md, "Scales of the terminal phase", says why each one).
//
// The orbit scales (position B27 m, 0.5 m LSB) cannot hold the relative quantities of 5 nm to
// 500 ft, so, as the flown programs did with their relative vectors, the line of sight and the
// relative velocity are formed by subtracting the two vehicles' states at their own scale
// (SERVICER's RN B24 m, VN B7 m/cs) and shifting the difference left into a relative scale (B16 m,
// B1 m/cs): an exact SL whose only failure is overflow, which the program tests (OVFIND).
#include "lgc/fixed/arith.hpp"
#include "lgc/orbit/units.hpp"

namespace lgc::rendezvous::terminal {

namespace fx = lgc::fixed;
namespace fdim = lgc::fixed::dim;
using ThrustDim = fx::Dim<1, -2, 0, 1>;  // kg m/cs^2

template <class A>
struct Words {
  using Time = typename A::template Q<28, fdim::Cs>;     // TIME, T'_A (PIPTIME's B28 cs)
  using Dt = typename A::template Q<17, fdim::Cs>;       // T_GO, T_go, coasts: < 1310 s
  using BurnDt = typename A::template Q<15, fdim::Cs>;   // inside one thrust period: < 327 s
  using Pos = typename A::template V<24, fdim::M>;       // RN's B24 m
  using OrbitPos = typename A::template V<27, fdim::M>;  // lgc/orbit's B27 m
  using Vel = typename A::template V<7, fdim::MPerCs>;   // VN's B7 m/cs
  using Speed = typename A::template Q<7, fdim::MPerCs>;
  using Los = typename A::template V<16, fdim::M>;       // R_CL, the line of sight: < 65 km
  using Range = typename A::template Q<16, fdim::M>;     // LSB 0.24 mm
  using RelVel = typename A::template V<1, fdim::MPerCs>;  // V_CM - V_LEM: < 656 fps
  using Rate = typename A::template Q<1, fdim::MPerCs>;    // Rdot, Rdot_d: LSB 7.5e-9 m/cs
  using Unit = typename A::template V<1>;
  using Cosine = typename A::template Q<2>;               // DOT of two B1 unit vectors
  using Mass = typename A::template Q<16, fdim::Kg>;      // < 65,536 kg
  using Thrust = typename A::template Q<2, ThrustDim>;    // < 40,000 N
  using Ve = typename A::template Q<6, fdim::MPerCs>;     // exhaust velocity < 6400 m/s
  using Accel = typename A::template Q<-9, fdim::MPerCs2>;  // a_T < 19.5 m/s^2
  using Grav = typename A::template Q<-10, fdim::MPerCs2>;  // lunar g < 9.8 m/s^2
  using Tau = typename A::template Q<22, fdim::Cs>;       // v_e / a_T < 41,943 s
  using Ratio = typename A::template Q<0>;                // |V_g| / v_e, T / tau, 1 - e^-x
  using Mu = lgc::orbit::Mu<A>;                           // B30 m^3/cs^2
};

}  // namespace lgc::rendezvous::terminal
