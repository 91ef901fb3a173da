#pragma once
// R12's state updates from the landing radar (Luminary 099 SERVICER: POSUPDAT, VELUPDAT;
// docs/descent-guidance.md 11.3-11.4), written once over the arithmetic policy and instantiated
// on the LGC's fixed point (FlightArith: every operation charges its MCTs) and on double
// (RefArith: the reference for the fixed-point error). The program around them (when to read,
// the words, the flags and counters) is r12_program.hpp.
//
// Frames: SERVICER's R, V are in the reference (MCI) axes (servicer.hpp), not in stable-member
// axes as Luminary's R1S, V1S were, so a beam goes NB -> SM through the CDUs (Luminary's
// XNBPIP / *NBSM*) and then SM -> reference through REFSMMAT^T (VXM REFSMMAT).
//
// Scales (Luminary's where it states them, POSUPDAT "DELTA H AT 2(24) M"):
//   R, DELTAH, HCALC, LRHMAX, DELQFIX   B24 m
//   V, DELTAV, LRVMAX, LRVF             B7 m/cs
//   HMEAS count (0..32767)              B15;  HSCAL B1 m/count (so the slant range is B16 m:
//                                        32767 x 5.395 ft = 53.9 km < 65.5 km)
//   VMEAS - 12288 (+-20480 counts)      B15;  V?SCAL B-8 m/cs per count (the largest, VY
//                                        1.212 ft/s = 3.69e-3 m/cs < 2^-8)
//   beams, unit(R), weights (1 - x)     B1;  WH, LRWV, LRWVF, LRWVFF B0; H/LRHMAX, |V|/LRVMAX B0
#include <cstdlib>

#include "lgc/fixed/arith.hpp"
#include "lgc/programs/servicer_avg.hpp"
#include "sim/core/units.hpp"

namespace lgc::programs {

// The LR counts' scales (docs/sensors-radar.md, radar_model/radar_words.hpp: the same numbers the
// radar quantizes with; in the LGC they are rope constants). HSCAL is negative: the altimeter
// beam points down, so the slant vector's component along unit(R) is minus the altitude
// (Luminary folds the sign into its constants the same way).
inline constexpr double kLrHscalLowM = -1.079 * sim::units::kFtToM;        // 1.079 ft/bit
inline constexpr double kLrHscalHighM = -5.0 * 1.079 * sim::units::kFtToM;  // 5.395 ft/bit
inline constexpr int kLrVelBias = 12288;                                     // LVELBIAS [counts]
// VXSCAL, VYSCAL, VZSCAL [m/cs per count], index 0 X, 1 Y, 2 Z.
inline constexpr double kLrVscalMPerCs[3] = {-0.644 * sim::units::kFtToM / 100.0, 1.212 * sim::units::kFtToM / 100.0,
                                             0.8668 * sim::units::kFtToM / 100.0};
// VELUPDAT's reasonableness floor: 7.5 ft/s (Luminary ".02286 B-6", at B7 here).
inline constexpr double kLrDeltaVFloorMPerCs = 7.5 * sim::units::kFtToM / 100.0;

// The pad loads the updates weigh with, in the LGC's scales (lr_update_config.hpp converts).
template <class A>
struct LrWeights {
  typename A::template Q<0> wh;                       // LRWH
  typename A::template Q<24, fx::dim::M> lrhmax;      // LRHMAX
  typename A::template Q<24, fx::dim::M> delqfix;     // DELQFIX
  typename A::template Q<7, fx::dim::MPerCs> lrvmax;  // LRVMAX
  typename A::template Q<7, fx::dim::MPerCs> lrvf;    // LRVF
  typename A::template Q<0> lrwv, lrwvf, lrwvff;      // LRWV?, LRWVF?, LRWVFF (one for all axes)
};

template <class A>
struct LrUpdate {
  using R = typename A::template V<24, dim::M>;
  using Vel = typename A::template V<7, dim::MPerCs>;
  using U = typename A::template V<1>;
  using H = typename A::template Q<24, dim::M>;
  using S = typename A::template Q<7, dim::MPerCs>;
  using W = typename A::template Q<1>;
  using Ang = typename A::template Q<0, dim::Rev>;
  using Dt = typename A::template Q<10, dim::Cs>;
  using Omega = typename A::template Q<-25, DimPerCs>;
  using Refsmmat = typename A::template M<1>;

  template <class T>
  static T abs(T x) {
    const T zero{};
    return x < zero ? -x : x;
  }

  // NB -> SM through the CDU angles (rev, B0): C_body_to_sm = Ry(inner) Rz(middle) Rx(outer)
  // (docs/sensors-imu-cdu.md; servicer_avg.hpp's body_x is its first column). Three plane
  // rotations, each product B2 rounded back to B1.
  static U nb_to_sm(U b, Ang outer, Ang inner, Ang middle) {
    rotate(b[1], b[2], outer);   // Rx: (y, z)
    rotate(b[0], b[1], middle);  // Rz: (x, y)
    rotate(b[2], b[0], inner);   // Ry: (z, x)
    return b;
  }
  // A body-axis beam in the reference frame at the attitude the CDUs read.
  static U nb_to_reference(const U& b_nb, Ang cdux, Ang cduy, Ang cduz, const Refsmmat& refsmmat) {
    return fx::rescale<1>(fx::vxm(nb_to_sm(b_nb, cdux, cduy, cduz), refsmmat));  // B2 -> B1
  }

  struct Altitude {
    H deltah{}, hcalc{};      // DELTAH = h_measured - HCALC; HCALC = |R| - |RLS|
    bool reasonable = true;   // |DELTAH| < DELQFIX + HCALC/8, or not tested (before high gate)
    bool weighted = false;    // 0 <= HCALC < LRHMAX: the weight WH (1 - H/LRHMAX) applies
    R r{};                    // R after the update (R itself if not incorporated)
  };

  // POSUPDAT. r: SERVICER's new R; hbeam: the altimeter beam in the reference frame at the
  // reading; hmeas: its count, on the high scale or the low; rland: |RLS|. test: apply the
  // reasonableness test (after high gate only); incorporate: move R (not LRINH).
  // The listing adds a Doppler correction to the count (the beam's closing speed times RADSKAL);
  // the bench's altimeter measures the geometric slant range (docs/sensors-radar.md), so there
  // is none to remove.
  static Altitude posupdat(const R& r, const U& hbeam, int hmeas, bool high_scale, H rland, bool test,
                           bool incorporate, const LrWeights<A>& w) {
    Altitude out;
    out.r = r;
    const auto count = A::template q<15>(static_cast<double>(hmeas));
    const auto hscal = A::template q<1, dim::M>(high_scale ? kLrHscalHighM : kLrHscalLowM);
    const auto slant = count * hscal;           // B16 m (negative: see HSCAL)
    const auto u = fx::unit(r);                 // UNIT/R/, B1
    const auto h_meas = fx::dot(hbeam * slant, u);  // B17 m . B1 -> B18 m
    out.hcalc = fx::abval(r) - rland;           // B24 m
    out.deltah = fx::rescale<24>(h_meas) - out.hcalc;
    if (test) out.reasonable = abs(out.deltah) < w.delqfix + out.hcalc * A::template q<0>(0.125);
    const H zero{};
    out.weighted = out.hcalc < w.lrhmax;
    if (!out.reasonable || !out.weighted || !incorporate) return out;
    // WH (1 - H/LRHMAX) < 1, held at B0; below the site's radius (H < 0) the weight is WH.
    const auto ratio = out.hcalc < zero ? A::template q<0>(0.0) : out.hcalc / w.lrhmax;              // B0
    const auto weight = fx::rescale<0>(w.wh * (A::template q<1>(1.0) - fx::rescale<1>(ratio)));  // B1 -> B0
    // The product at B17 (Luminary's SL1 before VXSC does the same): with HCALC < LRHMAX (<=
    // 30.5 km) and the slant range < 65.5 km, |DELTAH| < 2^17 m, and B17 x B1 keeps the move to
    // 2^-10 m before the one rounding into R's B24.
    const auto dh = fx::rescale<17>(out.deltah) * weight;  // B17 m
    out.r = r + fx::rescale<24>(u * dh);                    // B18 m -> B24 m
    return out;
  }

  struct Velocity {
    S deltav{};               // DELTAV = VMEAS V?SCAL - VU . beam
    bool reasonable = true;   // |DELTAV| < 7.5 ft/s + |VU|/8
    W weight{};               // the weight used (0 when |V| >= LRVMAX)
    Vel v{};                  // V after the update (V itself if not incorporated)
  };

  // The estimate at the reading time tu (VELUPDAT's VU): the velocity navigation started from,
  // plus the PIPAs' increment to tu, plus gravity over tu - t0, minus the Moon's rotation
  // (WM x R): the velocity relative to the surface, which the LR's Doppler measures.
  // dtu = tu - t0 and dt = t1 - t0 (B10 cs), 0 <= dtu < dt.
  static Vel velocity_at_reading(const Vel& v0, const Vel& gdt2_0, const Vel& dv_to_tu, Dt dtu, Dt dt, const R& r,
                                 Omega omega) {
    const auto frac = dtu / dt;                        // B0
    const Vel vu = v0 + dv_to_tu + (gdt2_0 + gdt2_0) * frac;  // g dt/2 x 2 (tu - t0)/dt
    Vel wxr;                                           // WM x R, WM along +z
    wxr[0] = fx::rescale<7>(-(r[1] * omega));          // B24 m x B-25 /cs = B-1 m/cs -> B7
    wxr[1] = fx::rescale<7>(r[0] * omega);
    wxr[2] = A::template q<7, dim::MPerCs>(0.0);
    return vu - wxr;
  }

  // VELUPDAT. vu: velocity_at_reading; beam: the axis (VXBEAMNB ...) in the reference frame at
  // the reading; vmeas: the word; axis 0 X, 1 Y, 2 Z; v: SERVICER's new V (its |V| picks the
  // weight, Luminary's ABVEL); final_phases: P65-P67, the constant LRWVFF.
  static Velocity velupdat(const Vel& vu, const U& beam, int vmeas, int axis, const Vel& v, bool incorporate,
                           bool final_phases, const LrWeights<A>& w) {
    Velocity out;
    out.v = v;
    const auto counts = A::template q<15>(static_cast<double>(vmeas - kLrVelBias));
    const auto vscal = A::template q<-8, dim::MPerCs>(kLrVscalMPerCs[axis]);
    const S measured = counts * vscal;                          // B7 m/cs
    out.deltav = measured - fx::rescale<7>(fx::dot(vu, beam));  // B8 -> B7
    out.reasonable = abs(out.deltav) < A::template q<7, dim::MPerCs>(kLrDeltaVFloorMPerCs) +
                                           fx::abval(vu) * A::template q<0>(0.125);
    if (!out.reasonable || !incorporate) return out;
    const S speed = fx::abval(v);
    if (final_phases) {
      out.weight = fx::rescale<1>(w.lrwvff);
    } else if (speed <= w.lrvf) {
      out.weight = fx::rescale<1>(w.lrwvf);
    } else if (speed >= w.lrvmax) {
      out.weight = A::template q<1>(0.0);
    } else {
      out.weight = w.lrwv * (A::template q<1>(1.0) - fx::rescale<1>(speed / w.lrvmax));  // LRWV (1 - |V|/LRVMAX)
    }
    out.v = v + fx::rescale<7>(beam * (out.deltav * out.weight));  // B1 x B8 -> B9 -> B7
    return out;
  }

 private:
  using Q1 = typename A::template Q<1>;
  // (a, b) <- (c a - s b, s a + c b): a plane rotation by the angle.
  static void rotate(Q1& a, Q1& b, Ang angle) {
    const Q1 c = fx::cos(angle), s = fx::sin(angle);
    const Q1 a2 = fx::rescale<1>(c * a - s * b);
    const Q1 b2 = fx::rescale<1>(s * a + c * b);
    a = a2;
    b = b2;
  }
};

}  // namespace lgc::programs
