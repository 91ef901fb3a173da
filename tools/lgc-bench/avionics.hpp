#pragma once
// The hardware each vehicle carries in a scenario (keys `lem` and `csm`): its sensors, each its
// model's config plus `enabled`, and its computer. The models live in imu_model/, cdu/ and
// radar_model/, the computer in lgc/; the runner hosts the enabled ones as lockstep components,
// found through VehicleUnits (below), so it has no code of its own for either vehicle.
#include <string>

#include "cdu/cdu_config.hpp"
#include "imu_model/aot.hpp"
#include "imu_model/imu_config.hpp"
#include "lgc/lgc_component.hpp"
#include "radar_model/lr_config.hpp"
#include "radar_model/rr_config.hpp"
#include "sim/backup_gn/backup_gn_config.hpp"

namespace bench {

template <class Config>
struct Unit : Config {
  bool enabled = false;
  template <class A>
  void visit(A& a) {
    a.field("enabled", enabled, "this unit is fitted and powered [-]");
    Config::visit(a);
  }
};

// One vehicle's units as the runner sees them: its bus prefix, and a pointer to each slot the
// vehicle has (null: not fitted to this vehicle yet, e.g. the CSM's IMU and CDUs, issue 16).
// The runner builds an enabled unit's component with the vehicle's prefix; a computer is a
// component of the main process in memq and lcm-memq, its own process (node) in udpm.
struct VehicleUnits {
  const char* prefix;         // channel prefix: LEM, CSM
  const char* target;         // the other vehicle, which its rendezvous radar tracks
  const char* key;            // scenario key: lem, csm
  const char* computer_key;   // the computer's key under it (lgc, cmc) and its udpm node name
  const Unit<imu::ImuConfig>* imu = nullptr;
  const Unit<cdu::CduConfig>* cdu = nullptr;
  const Unit<imu::AotConfig>* aot = nullptr;
  const Unit<radar::RrConfig>* rr = nullptr;
  const Unit<radar::LrConfig>* lr = nullptr;
  const lgc::LgcConfig* computer = nullptr;

  bool has_computer() const { return computer != nullptr && computer->enabled; }
  template <class U>
  static bool fitted(const U* u) { return u != nullptr && u->enabled; }
};

struct LemAvionics {
  Unit<imu::ImuConfig> imu;
  Unit<cdu::CduConfig> cdu;
  Unit<imu::AotConfig> aot;
  Unit<radar::RrConfig> rr{radar::RrConfig::lem_default()};
  Unit<radar::LrConfig> lr;
  lgc::LgcConfig lgc = [] {  // the emulated computer; off unless a scenario flies it
    lgc::LgcConfig c = lgc::default_lgc_config();
    c.enabled = false;
    return c;
  }();
  // The back-up G&N flying R-446 9.2.2's Delta V_1 with the primary G&N failed (sim/backup_gn/).
  Unit<sim::backup_gn::BackupGnConfig> backup_gn;
  template <class A>
  void visit(A& a) {
    a.child("imu", imu);
    a.child("cdu", cdu);
    a.check(!cdu.enabled || imu.enabled, "the CDUs read the IMU gimbals: enable lem.imu too");
    a.child("aot", aot);
    a.child("rr", rr);
    a.child("lr", lr);
    a.child("lgc", lgc);
    // The LGC's programs need their units aboard (lgc/programs/program_registry.hpp).
    const std::string unfitted = lgc.enabled ? lgc::programs::check_fitted(lgc.programs, lgc.bus, fitted(), "lem") : "";
    a.check(unfitted.empty(), unfitted);
    a.child("backup_gn", backup_gn);
    // R-446 9.2.2: the primary G&N has failed; the back-up alone commands the LEM.
    a.check(!backup_gn.enabled || !(lgc.enabled && lgc.bus.publish_effectors),
            "the back-up G&N flies with the primary G&N failed: lem.lgc must not command the effectors "
            "(set lem.lgc.enabled or lem.lgc.bus.publish_effectors false)");
  }
  lgc::programs::Hw fitted() const {
    using lgc::programs::Hw;
    Hw h = Hw::effectors | Hw::ascent_engine;  // the LEM's engines and jets
    if (imu.enabled) h = h | Hw::imu;
    if (cdu.enabled) h = h | Hw::cdu;
    if (rr.enabled) h = h | Hw::rr;
    if (lr.enabled) h = h | Hw::lr;
    return h;
  }
  VehicleUnits units() const { return {"LEM", "CSM", "lem", "lgc", &imu, &cdu, &aot, &rr, &lr, &lgc}; }
};

// The CSM's computer (R-446 Ch. 9's CMC): the same emulated computer as the LGC, its own
// erasable, Executive, Waitlist and channels, on the CSM_* channels. Off unless a scenario fits
// it; with no programs it idles in P00 (TIME3 and the Waitlist running, its duty counted, its
// downlink on CSM_DOWNLINK). By default a frame waits for nothing but the clock (the CSM's IMU and
// CDUs are off unless fitted). Its programs so far: the data link's sender and receiver (uplink_send, uplink;
// docs/csm-computer.md), with its load (both state vectors) from the scenario when
// load.from_scenario.
inline lgc::LgcConfig cmc_default_config() {
  lgc::LgcConfig c = lgc::default_lgc_config();
  c.enabled = false;
  c.programs.clear();
  c.bus = lgc::io::BusAdapterConfig{};
  c.bus.vehicle = "CSM";
  c.bus.require_cdu = false;
  c.bus.require_imu = false;
  c.load.from_scenario = false;
  return c;
}

// The programs the CMC can run so far (issue 16 brings the others): the data link's sender and
// receiver, the monitoring navigation of the LEM (lgc/programs/cmc_monitor_program.hpp), the
// back-up G&N's first correction (cmc_backup_targeting) and the retrieval (cmc_retrieval, R-446
// 9.3.2, with SERVICER navigating the CSM: servicer.vehicle csm).
inline bool cmc_program_allowed(const std::string& p) {
  return p == "uplink_send" || p == "uplink" || p == "cmc_monitor" || p == "cmc_backup_targeting" || p == "servicer" ||
         p == "cmc_retrieval";
}

struct CsmAvionics {
  // The CSM's IMU and CDUs (the same models as the LEM's, on CSM_TRUTH), fitted for the CMC's
  // monitoring navigation: its gimbal angles give the RR's line of sight in the reference frame.
  Unit<imu::ImuConfig> imu;
  Unit<cdu::CduConfig> cdu;
  Unit<radar::RrConfig> rr{radar::RrConfig::csm_default()};  // the CSM's tracking of the LEM (R-446 5.3.1, 9.2.3)
  lgc::LgcConfig cmc = cmc_default_config();
  template <class A>
  void visit(A& a) {
    a.child("imu", imu);
    a.child("cdu", cdu);
    a.check(!cdu.enabled || imu.enabled, "the CDUs read the IMU gimbals: enable csm.imu too");
    a.child("rr", rr);
    a.child("cmc", cmc);
    // Checked on csm.cmc (the key just visited).
    if (!cmc.enabled) return;
    bool allowed = true, monitor = false, retrieval = false, servicer = false;
    for (const auto& p : cmc.programs) {
      allowed = allowed && cmc_program_allowed(p);
      monitor = monitor || p == "cmc_monitor";
      retrieval = retrieval || p == "cmc_retrieval";
      servicer = servicer || p == "servicer";
    }
    a.check(allowed, "programs may only be servicer, uplink_send, uplink, cmc_monitor, cmc_backup_targeting and cmc_retrieval (or empty, P00): the CMC's other programs come with the CSM back-up issue (16)");
    a.check(!servicer || cmc.servicer.vehicle == lgc::OwnVehicle::csm,
            "the CMC's SERVICER navigates the CSM: set servicer.vehicle csm");
    a.check(!servicer || retrieval, "the CMC's SERVICER is there for cmc_retrieval's burns: list cmc_retrieval too, or drop servicer");
    if (retrieval) {
      // R-446 9.3.2: the CMC flies the rendezvous on the navigated LEM state and the SPS.
      const auto& L = cmc.load.lem;
      const bool has_lem = L.r_mci_m[0] != 0.0 || L.r_mci_m[1] != 0.0 || L.r_mci_m[2] != 0.0;
      a.check(has_lem, "cmc_retrieval needs the LEM's state as the CMC knows it: set load.lem (r_mci_m, v_mci_mps, epoch_s)");
      a.check(cmc.rendezvous.arithmetic == lgc::programs::Arithmetic::flight,
              "cmc_retrieval flies on the flight words: set rendezvous.arithmetic flight");
      a.check(cmc.rendezvous.terminal.mass_lb > 0.0,
              "cmc_retrieval needs the CSM's mass as the CMC believes it: set rendezvous.terminal.mass_lb");
      // With the CSM's own aim point (R-446 9.3.2 Fig. 9.9) the midcourse target is the search's
      // (the retarget after Delta V1); else the ascent's, kept.
      const auto& tg = cmc.rendezvous.midcourse.target;
      a.check(cmc.retrieval.aim_point.enabled ||
                  (tg.t_arrival_s > tg.t_injection_s && tg.reference == lgc::programs::ReferenceSource::given &&
                   tg.aim_point == lgc::programs::AimPointSource::csm_ephemeris),
              "cmc_retrieval keeps the ascent's time of arrival: set rendezvous.midcourse.target (reference given, aim_point csm_ephemeris, t_arrival_s after t_injection_s)");
      a.check(!cmc.retrieval.aim_point.enabled || cmc.rendezvous.midcourse.enabled,
              "cmc_retrieval's aim point is followed by the midcourse logic: set rendezvous.midcourse.enabled true");
    }
    const std::string unfitted = lgc::programs::check_fitted(cmc.programs, cmc.bus, fitted(), "csm");
    a.check(unfitted.empty(), unfitted);
    a.check(monitor || (!cmc.bus.publish_effectors && !cmc.bus.publish_rr_cmd),
            cmc.programs.empty() ? "a computer in P00 commands nothing: set bus.publish_effectors and bus.publish_rr_cmd false"
                                 : "only cmc_monitor and cmc_retrieval command the CSM (attitude, RR, SPS): set bus.publish_effectors and bus.publish_rr_cmd false");
  }
  lgc::programs::Hw fitted() const {
    using lgc::programs::Hw;
    Hw h = Hw::effectors;  // the CSM's attitude (its RCS in the truth)
    if (imu.enabled) h = h | Hw::imu;
    if (cdu.enabled) h = h | Hw::cdu;
    if (rr.enabled) h = h | Hw::rr;
    return h;
  }
  VehicleUnits units() const { return {"CSM", "LEM", "csm", "cmc", &imu, &cdu, nullptr, &rr, nullptr, &cmc}; }
};

}  // namespace bench
