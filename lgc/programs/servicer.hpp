#pragma once
// SERVICER: READACCS every period (a Waitlist task, restart group 1) reads and zeroes
// PIPAX/Y/Z, samples the CDUs, and FINDVACs the SERVICER job (priority 20, restart group 2),
// which runs Average-G (servicer_avg.hpp) on the state vector kept in erasable:
//
//   name       words  scale            what
//   PIPTIME    DP     B28 cs           time of RN, VN
//   RN         DP x3  B24 m            SERVICER's position, reference (MCI) axes
//   VN         DP x3  B7 m/cs          SERVICER's velocity
//   GDT/2      DP x3  B7 m/cs          g dt / 2 at RN
//   PIPTIME1   DP     B28 cs           time of the last PIPA reading
//   DELV       SP x3  B14 cm/s         PIPA counts of the last reading (1 pulse = 1 cm/s), SM axes
//   DELVNAV    SP x3  B14 cm/s         the counts the last navigation used (DELV at its start): the
//                                      guidance reads these, since READACCS may overwrite DELV
//                                      before a late guidance step runs
//   CDUTEMP    SP x3  B-1 rev          CDUX, CDUY, CDUZ at PIPTIME1 (2^15 counts per rev)
//   UNITX      DP x3  B1               body +X (thrust axis) at PIPTIME1, reference axes
//   DELVSURF   DP x3  B7 m/cs          last surface reading (support force x dt), reference axes
//   SURFFLAG   SP     B14              1 while the LEM stands on the surface
//   TLIFTOFF   DP     B28 cs           ignition time given to the LGC (negative: none)
//   RLS        DP x3  B24 m            landing site, Moon-fixed
//   LUNROTR    DP     B-27 rev/cs      lunar rotation rate (for the site angle)
//   LUNROT     DP     B-25 rad/cs      lunar rotation rate (for omega x r)
//   MUM        DP     B36 m^3/cs^2     lunar mu (the LGC's own constant)
//   REFSMMAT   DP x9  B1               reference -> stable member (rows), v_sm = REFSMMAT v_ref
//   RLEM,VLEM  DP x3  B27 m, B5 m/cs   the LEM's stored state vector (copied from RN, VN)
//   TLEM       DP     B28 cs
//   RCSM,VCSM  DP x3  B27 m, B5 m/cs   the CSM's state vector (pre-launch load; not advanced here)
//   TCSM       DP     B28 cs
// With servicer.vehicle csm (the CMC, R-446 9.3.2's retrieval) the roles of the two stored
// vectors swap: RN, VN start from the CSM's load and are copied into RCSM, VCSM, TCSM each cycle;
// RLEM, VLEM, TLEM keep the LEM's load (the monitoring's prior).
//
// Surface: while SURFFLAG is set the state is the site vector rotated with the Moon (the sensed
// acceleration is the support force and is not integrated; it is kept in DELVSURF). On the
// cycle whose interval contains TLIFTOFF, the state is taken at TLIFTOFF from the rotating
// site, the support force's share of the reading before ignition is removed, and Average-G
// runs over the rest of the interval; SURFFLAG is cleared.
#include <functional>
#include <optional>
#include <vector>

#include "lgc/exec/computer.hpp"
#include "lgc/lgc_config.hpp"
#include "lgc/programs/program_registry.hpp"
#include "lgc/programs/servicer_avg.hpp"
#include "lgc/programs/servicer_cycle.hpp"

namespace lgc::programs {

// The double-precision instance's state, advanced from the same PIPA readings (no MCTs).
struct ReferenceNav {
  NavState<fx::RefArith> s;
  double piptime_cs = 0;
  bool on_surface = false;
  fx::Vec3<double> delv_surface{};
};

// The LGC's navigated state, decoded (for tests and reports).
struct NavReadout {
  double t_s = 0;
  double r_mci_m[3] = {0, 0, 0};
  double v_mci_mps[3] = {0, 0, 0};
  bool on_surface = false;
};

// The guidance that follows navigation in the SERVICER job (Luminary's AVEGEXIT: the program's
// guidance equations run in the same job, after Average-G). `step` counts from 0 within the
// guidance; return Step::done() to end the SERVICER job, Step::next(k) / Step::delay(k, cs) to
// continue with guidance step k.
using GuidanceFn = std::function<Step(Context& ctx, int step)>;

// An update of the navigated state from a sensor, run in the SERVICER job between the navigation
// and the guidance (Luminary's MUNRETRN -> POSUPDAT / VELUPDAT, R12's landing-radar update): it
// sees the cycle's inputs (the state navigation started from, at t0, and the interval t0..t1) and
// may change the new state `s` (at t1) before it is stored in RN, VN, GDT/2. In the flight
// arithmetic, its cost charged to the same job step.
using UpdateFn = std::function<void(Context& ctx, const CycleInputs<fx::FlightArith>& in, NavState<fx::FlightArith>& s)>;

class Servicer {
 public:
  // Allocates the erasable above and loads it from the configuration (the pre-launch load).
  Servicer(Computer& c, const LgcConfig& cfg);
  // Schedules the first READACCS and registers the restart points.
  void start();

  // Installs (or, with an empty function, removes) the guidance run after each navigation.
  // Restart group 2 phase 2 re-enters it at its step 0 after a restart.
  void set_guidance(GuidanceFn fn) { guidance_ = std::move(fn); }
  // Installs (or, with an empty function, removes) the update run after each navigation, before
  // the guidance. Not run on the surface. The double instance (reference_shadow) is not updated.
  void set_update(UpdateFn fn) { update_ = std::move(fn); }
  // Adds work to READACCS's task, every cycle (Luminary's R10/R11 abort check rode on SERVICER's
  // passes the same way): re-established with READACCS by a restart, with no group of its own.
  void add_cycle_task(TaskFn fn) { cycle_tasks_.push_back(std::move(fn)); }

  NavReadout state() const;                       // from erasable (RN, VN, PIPTIME)
  std::optional<NavReadout> reference() const;    // the double instance, if enabled
  int cycles() const { return cycles_; }

 private:
  void readaccs(Context& ctx);
  Step servicer_job(Context& ctx);
  Step navigation(Context& ctx);
  Step guidance_step(Context& ctx);
  void load(const LgcConfig& cfg);

  Computer& c_;
  int period_cs_;
  double start_s_;
  bool shadow_on_;
  ReferenceNav shadow_;
  // The double instance's constants: the configured values, unrounded.
  fx::Mat3<double> refsmmat_double_{};
  double mu_double_ = 0;
  fx::Vec3<double> site_double_{};
  double omega_rad_double_ = 0;
  int cycles_ = 0;
  GuidanceFn guidance_;
  UpdateFn update_;
  std::vector<TaskFn> cycle_tasks_;
  // Erasable variables (registry references stay valid).
  const ErasableVar *piptime_, *rn_, *vn_, *gdt2_, *piptime1_, *delv_, *delvnav_, *cdutemp_, *unitx_, *delvsurf_, *surfflag_,
      *tliftoff_, *rls_, *lunrotr_, *lunrot_, *mum_, *refsmmat_, *rlem_, *vlem_, *tlem_, *rcsm_, *vcsm_, *tcsm_;
  // Where each cycle's state is stored at the permanent scales: RLEM, VLEM, TLEM (the LGC) or
  // RCSM, VCSM, TCSM (ServicerConfig::vehicle csm, the CMC).
  const ErasableVar *stored_r_ = nullptr, *stored_v_ = nullptr, *stored_t_ = nullptr;
};

// The registry's start (program_table.cpp): SERVICER built on the load, started, its words (PIPTIME,
// RN, VN, DELV, CDUTEMP, UNITX, SURFFLAG, RCSM, VCSM, TCSM) on the downlink.
std::unique_ptr<Started> start_servicer(StartContext& ctx);

}  // namespace lgc::programs
