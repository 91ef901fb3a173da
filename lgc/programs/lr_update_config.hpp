#pragma once
// R12's pad load (scenario key `lem.lgc.lr_update`; programs `r12`): the landing-radar update's
// weights and limits (docs/descent-guidance.md 11.5: the bench's values, ours; Luminary 099's are
// erasable loads not in the listings). R-446's units (ft, fps), converted to the LGC's scales when
// loaded (r12_program.cpp).
#include "sim/core/config.hpp"

namespace lgc::programs {

struct LrUpdateConfig {
  // false: R12 starts bypassed (LRBYPASS): no reading at all until the landing program calls
  // R12::set_bypass(false). true: it reads from the first pass below read_altitude_ft.
  bool enabled = true;
  // false: read and test, do not incorporate (the crew's LRINH).
  bool incorporate = true;
  double read_altitude_ft = 35000.0;  // MUNRETRN "see if alt < 35000 ft": READLR set below this
  double read_speed_fps = 2000.0;     // VALTCHK 2KFT/SEC: READVEL set below this speed
  double wh = 0.35;                   // LRWH: altitude weight at the surface
  double lrhmax_ft = 35000.0;         // LRHMAX: the altitude weight is 0 from here up
  double lrvmax_fps = 2000.0;         // LRVMAX: the velocity weight is 0 from here up
  double lrvf_fps = 500.0;            // LRVF: below it the weight is LRWVF
  double lrwv = 0.3;                  // LRWV? (all axes): LRWV (1 - |V|/LRVMAX) above LRVF
  double lrwvf = 0.1;                 // LRWVF? (all axes)
  double lrwvff = 0.3;                // LRWVFF: P65, P66, P67
  double delqfix_ft = 50.0;           // DELQFIX: the altitude test |DELTAH| < DELQFIX + HCALC/8

  template <class A>
  void visit(A& a) {
    a.field("enabled", enabled, "R12 reads the LR from the start (else bypassed until the landing enables it) [-]");
    a.field("incorporate", incorporate, "incorporate the readings (false: read and test only, LRINH) [-]");
    a.field("read_altitude_ft", read_altitude_ft, "altitude below which the LR is read [ft]");
    a.check(read_altitude_ft > 0.0 && read_altitude_ft <= 50000.0, "must be within 0..50,000 ft (the LR's range)");
    a.field("read_speed_fps", read_speed_fps, "speed below which the velocity beams are read [fps]");
    a.check(read_speed_fps > 0.0 && read_speed_fps <= 6000.0, "must be within 0..6,000 fps");
    a.field("wh", wh, "LRWH: altitude update weight at the surface [-]");
    a.check(wh >= 0.0 && wh < 1.0, "must be within 0..1 (a fraction, B0)");
    a.field("lrhmax_ft", lrhmax_ft, "LRHMAX: the altitude weight falls to 0 here [ft]");
    a.check(lrhmax_ft > 0.0 && lrhmax_ft <= 100000.0, "must be within 0..100,000 ft");
    a.field("lrvmax_fps", lrvmax_fps, "LRVMAX: the velocity weight falls to 0 here [fps]");
    a.check(lrvmax_fps > 0.0 && lrvmax_fps <= 6000.0, "must be within 0..6,000 fps");
    a.field("lrvf_fps", lrvf_fps, "LRVF: below this speed the weight is LRWVF [fps]");
    a.check(lrvf_fps >= 0.0 && lrvf_fps < lrvmax_fps, "must be within 0..lrvmax_fps");
    a.field("lrwv", lrwv, "LRWV: velocity weight, scaled by 1 - |V|/LRVMAX above LRVF [-]");
    a.check(lrwv >= 0.0 && lrwv < 1.0, "must be within 0..1 (a fraction, B0)");
    a.field("lrwvf", lrwvf, "LRWVF: velocity weight below LRVF [-]");
    a.check(lrwvf >= 0.0 && lrwvf < 1.0, "must be within 0..1 (a fraction, B0)");
    a.field("lrwvff", lrwvff, "LRWVFF: velocity weight in P65-P67 [-]");
    a.check(lrwvff >= 0.0 && lrwvff < 1.0, "must be within 0..1 (a fraction, B0)");
    a.field("delqfix_ft", delqfix_ft, "DELQFIX: the altitude reasonableness test's constant [ft]");
    a.check(delqfix_ft > 0.0 && delqfix_ft <= 10000.0, "must be within 0..10,000 ft");
  }
};

}  // namespace lgc::programs
