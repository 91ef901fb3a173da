// The program table (program_registry.hpp): one line per program. A new program adds its start
// function beside its own source, its header's include here and one line in kPrograms.
#include <algorithm>

#include "lgc/io/bus_adapter.hpp"
#include "lgc/programs/abort_program.hpp"
#include "lgc/programs/aimpoint_program.hpp"
#include "lgc/programs/ascent_program.hpp"
#include "lgc/programs/landing_program.hpp"
#include "lgc/programs/pinball.hpp"
#include "lgc/programs/doi_program.hpp"
#include "lgc/programs/program_registry.hpp"
#include "lgc/programs/r12_program.hpp"
#include "lgc/programs/rendezvous_start.hpp"
#include "lgc/programs/servicer.hpp"
#include "lgc/programs/uplink_program.hpp"
#include "lgc/programs/uplink_send_program.hpp"
#include "lgc/programs/cmc_monitor_program.hpp"
#include "lgc/programs/cmc_backup_targeting_program.hpp"
#include "lgc/programs/cmc_retrieval_program.hpp"
#include "lgc/uplink/destinations.hpp"

namespace lgc::programs {
namespace {

// clang-format off
constexpr ProgramEntry kPrograms[] = {
  // name       config child   needs                                   runs in     major mode  start
  {"servicer",  "servicer",    Hw::imu | Hw::cdu,                      "",         0,          &start_servicer},
  {"p12",       "ascent",      Hw::effectors | Hw::ascent_engine,      "servicer", 12,         &start_ascent},
  {"doi",       "doi",         Hw::effectors | Hw::descent_engine,     "servicer", 40,         &start_doi},
  {"p20",       "rendezvous",  Hw::effectors | Hw::rr,                 "servicer", 20,         &start_rendezvous},
  {"aimpoint",  "aimpoint",    Hw::none,                               "servicer", 0,          &start_aimpoint},
  {"p63",       "landing",     Hw::effectors | Hw::auto_throttle,      "servicer", 63,         &start_landing},
  {"r12",       "lr_update",   Hw::lr,                                 "servicer", 0,          &start_r12},
  {"abort",     "abort",       Hw::effectors,                          "servicer", 0,          &start_abort},
  {"pinball",   "dsky",        Hw::dsky,                               "",         0,          &start_pinball},
  {"uplink",    "",            Hw::uplink,                             "",         0,          &start_uplink},
  {"uplink_send", "uplink_send", Hw::uplink_tx,                         "",         0,          &start_uplink_send},
  {"cmc_monitor", "rendezvous", Hw::cdu | Hw::effectors | Hw::rr,         "",         20,         &start_cmc_monitor},
  {"cmc_backup_targeting", "backup_targeting", Hw::none,              "cmc_monitor", 0,        &start_cmc_backup_targeting},
  {"cmc_retrieval", "retrieval", Hw::imu | Hw::cdu | Hw::effectors,    "cmc_monitor", 0,        &start_cmc_retrieval},
};
// clang-format on

// Each bit: what it is, the bus adapter key that wires it, the vehicle unit that provides it.
struct HwName {
  Hw bit;
  const char* what;
  const char* bus_key;  // "" when no bus key carries it
  const char* unit;     // "" when it is the vehicle's own (engines)
};
constexpr HwName kHw[] = {
    {Hw::imu, "the IMU's PIPA pulses", "require_imu", "imu"},
    {Hw::cdu, "the CDU angle counters", "require_cdu", "cdu"},
    {Hw::effectors, "the engine and jet commands", "publish_effectors", ""},
    {Hw::ascent_engine, "the ascent engine", "ascent_stage", ""},
    {Hw::descent_engine, "the descent engine", "ascent_stage false", ""},
    {Hw::rr, "the rendezvous radar", "publish_rr_cmd", "rr"},
    {Hw::lr, "the landing radar", "publish_lr_cmd", "lr"},
    {Hw::auto_throttle, "the descent engine's throttle on the THRUST counter", "auto_throttle", ""},
    {Hw::dsky, "the DSKY (keys and display)", "dsky", ""},
    {Hw::uplink, "the data link's uplink words (INLINK, UPRUPT)", "uplink", ""},
    {Hw::uplink_tx, "the uplink transmitter (channel 34)", "uplink_tx", ""},
};

bool wired(const io::BusAdapterConfig& bus, Hw bit) {
  switch (bit) {
    case Hw::imu: return bus.require_imu;
    case Hw::cdu: return bus.require_cdu;
    case Hw::effectors: return bus.publish_effectors;
    case Hw::ascent_engine: return bus.ascent_stage;
    case Hw::descent_engine: return !bus.ascent_stage;
    case Hw::rr: return bus.publish_rr_cmd;
    case Hw::lr: return bus.publish_lr_cmd;
    case Hw::auto_throttle: return bus.auto_throttle && !bus.ascent_stage;
    case Hw::dsky: return bus.dsky;
    case Hw::uplink: return bus.uplink;
    case Hw::uplink_tx: return bus.uplink_tx;
    default: return true;  // no bus key: the vehicle check decides
  }
}

std::string known_names() {
  std::string s;
  for (const auto& e : kPrograms) s += (s.empty() ? "" : ", ") + std::string(e.name);
  return s;
}

}  // namespace

std::span<const ProgramEntry> program_table() { return kPrograms; }

const ProgramEntry* find_program(std::string_view name) {
  for (const auto& e : kPrograms)
    if (e.name == name) return &e;
  return nullptr;
}

std::string check_program_list(const std::vector<std::string>& programs) {
  for (auto it = programs.begin(); it != programs.end(); ++it) {
    const ProgramEntry* e = find_program(*it);
    if (!e) return "unknown program '" + *it + "' (known: " + known_names() + ")";
    if (std::find(programs.begin(), it, *it) != it) return "program '" + *it + "' is listed twice";
    if (!e->runs_in.empty() && std::find(programs.begin(), it, e->runs_in) == it)
      return *it + " runs in " + std::string(e->runs_in) + ": list " + std::string(e->runs_in) + " before " + *it;
    // The data link's programs find the words their loads carry in the programs that own them.
    if (*it == "uplink" || *it == "uplink_send") {
      const std::string order = uplink::owners_listed_before(programs, *it);
      if (!order.empty()) return order;
    }
    if (*it == "cmc_retrieval" && std::find(programs.begin(), it, "servicer") == it)
      return "cmc_retrieval flies the CSM on its own IMU: list servicer (servicer.vehicle csm) before cmc_retrieval";
    if (*it == "uplink_send" && std::find(programs.begin(), programs.end(), "aimpoint") != programs.end())
      return "uplink_send and aimpoint share restart group 4: list one of them";
  }
  return "";
}

std::string check_wiring(const std::vector<std::string>& programs, const io::BusAdapterConfig& bus) {
  for (const auto& p : programs) {
    const ProgramEntry* e = find_program(p);
    if (!e) continue;  // check_program_list's
    for (const auto& h : kHw)
      if (has(e->needs, h.bit) && !wired(bus, h.bit))
        return p + " needs " + h.what + ": set bus." + h.bus_key;
  }
  return "";
}

std::string check_v37(const std::vector<std::string>& programs, const std::vector<std::string>& v37) {
  if (v37.empty()) return "";
  if (std::find(programs.begin(), programs.end(), "pinball") == programs.end())
    return "dsky.v37: programs started by V37 need pinball in programs (the DSKY's keys)";
  for (const auto& p : v37) {
    if (std::find(programs.begin(), programs.end(), p) == programs.end())
      return "dsky.v37: '" + p + "' is not in programs";
    const ProgramEntry* e = find_program(p);
    if (e == nullptr || e->major_mode == 0) return "dsky.v37: '" + p + "' has no major mode to key (V37 E nn E)";
  }
  return "";
}

std::string check_fitted(const std::vector<std::string>& programs, const io::BusAdapterConfig& bus, Hw fitted,
                         std::string_view vehicle_key) {
  const std::string v(vehicle_key);
  for (const auto& p : programs) {
    const ProgramEntry* e = find_program(p);
    if (!e) continue;
    for (const auto& h : kHw)
      if (*h.unit && has(e->needs, h.bit) && !has(fitted, h.bit))
        return p + " needs " + h.what + ": enable " + v + "." + h.unit;
  }
  // A frame waits for the units the adapter requires: one the vehicle lacks would hold it forever.
  if (bus.require_imu && !has(fitted, Hw::imu))
    return "bus.require_imu waits each frame for the IMU: enable " + v + ".imu or set bus.require_imu false";
  if (bus.require_cdu && !has(fitted, Hw::cdu))
    return "bus.require_cdu waits each frame for the CDU: enable " + v + ".cdu or set bus.require_cdu false";
  return "";
}

}  // namespace lgc::programs
