#pragma once
// P63-P66, the powered landing (docs/descent-guidance.md sections 6-7): the braking phase (P63) to
// the high gate, the approach (P64) to the low gate at the hover point, P65's velocity nulling to
// the hover, R-446 Ch. 8's 60 s hover, and P66's rate of descent to touchdown. The law is
// Luminary 099's quadratic guidance (lgc/guidance/landing_guidance.hpp, eqs. D1-D6) on the LGC's
// words; it runs as SERVICER's guidance (Luminary's LUNLAND after Average-G) every 2 s pass:
// TTFINCR, the site turned with the Moon, RGVGCALC, TTF/8CL, QUADGUID, AFCCALC, CGCALC, EXTLOGIC,
// then THROTTLE (THRUST counter pulses to the DECA) and the attitude (CALCGA, CDU error counters).
//
// Sequence: at TIG - 30 s the program takes SERVICER's guidance and turns the thrust axis
// retrograde (windows up); at TIG the descent engine lights at the manual minimum; at
// TIG + ZOOMTIME the first guidance pass commands the throttle (Luminary P63ZOOM).
//
// Erasable (besides SERVICER's):
//   name       words  scale         what
//   TIG        DP     B28 cs        ignition time
//   WCHPHASE   SP     B14           LandingPhase below
//   TTF/8      DP     B14 cs        minus the time to go, over 8 (Luminary's form: counts up to 0)
//   LAND       DP x3  B24 m         the site at PIPTIME, reference axes (RLS turned with the Moon)
//   CG         DP x9  B1            the guidance frame, rows x (up at the site), y (cross), z (downrange)
//   RGU        DP x3  B24 m         the LEM's position from the site in the guidance frame (eq. D2)
//   VGU        DP x3  B10 m/cs      its velocity relative to the surface in the guidance frame
//   MASS       DP     B16 kg        the LGC's LEM mass, decremented from the PIPA counts
//   /AFC/      DP     B-4 m/cs^2    the thrust acceleration commanded (after the D6 limit)
//   FC         DP     B3 kg m/cs^2  the thrust commanded (1 kg m/cs^2 = 10^4 N)
//   FCOLD      DP     B3 kg m/cs^2  the thrust the DECA has been commanded to (FC quantised to pulses)
//   UNFC       DP x3  B1            commanded thrust direction, reference axes (shared with P12)
//   THOVER     DP     B28 cs        the time the hover was reached
//   LANDFLAG   SP     B14           1 ignited, 2 steering engaged, 4 guidance taken, 8 ended (abort)
// The pass's working state (the frame, T, the phase) is also held in the program object at the
// same scales and committed at the pass's completion, so a restart re-enters from the last
// completed pass without applying TTFINCR twice (Luminary: FASTCHNG before each commit).
#include <memory>

#include "lgc/exec/computer.hpp"
#include "lgc/lgc_config.hpp"
#include "lgc/programs/servicer.hpp"

namespace lgc::programs {

enum class LandingPhase : int {
  idle = 0,       // before TIG - 30 s
  pre_ignition,   // attitude to retrograde, engine off
  zoom,           // DPS at the manual minimum (ZOOMTIME)
  braking,        // P63, to the high gate
  approach,       // P64, to the low gate
  vertical,       // P65, nulling the velocity to the hover
  hover,          // R-446 Ch. 8's hover
  descent,        // P66, rate of descent to touchdown
};
inline constexpr int kLandingPhases = 8;
const char* landing_phase_name(LandingPhase p);

// What the program did, decoded (for tests and the run summary).
struct LandingReadout {
  LandingPhase phase = LandingPhase::idle;
  double t_go_s = 0.0;
  double mass_lb = 0.0;
  double thrust_cmd_lbf = 0.0;
  double afc_mps2 = 0.0;
  double rg_m[3] = {0, 0, 0};     // RGU: x height above the site radius, z minus the range to go
  double vg_mps[3] = {0, 0, 0};   // VGU
  double phase_start_s[kLandingPhases] = {};  // sim time each phase began, -1 if not reached
  int passes = 0;
  int tgo_failures = 0;   // alarm 1406: no root of the T_go cubic, no steering that pass
  int overflows = 0;      // alarm 1410: overflow in the pass, no throttle or attitude command
  double command_latency_s = 0.0;  // mean time from PIPTIME to the release of a pass's commands
};

class LandingProgram {
 public:
  virtual ~LandingProgram() = default;
  virtual void start() = 0;
  virtual LandingReadout readout() const = 0;
  // An abort (P70/P71) ends the landing: from this step on P63's tasks, its SERVICER pass and its
  // restart group do nothing more (LANDFLAG bit 8; Luminary's abort cleared -PHASE4 for the same).
  virtual void end(Context& ctx) = 0;
};

// Allocates the erasable and loads the pad load cfg.landing. Throws std::invalid_argument when it
// cannot be flown (no TIG, TIG before SERVICER starts, no site).
// `r12`: the landing radar's program, told of the high gate and of P65 (may be null).
class R12;
std::unique_ptr<LandingProgram> make_landing_program(Computer& c, Servicer& servicer, const LgcConfig& cfg,
                                                     R12* r12 = nullptr);

// The registry's start (program_table.cpp): inside the SERVICER listed before it; its words on
// the downlink.
std::unique_ptr<Started> start_landing(StartContext& ctx);

}  // namespace lgc::programs
