#pragma once
// The program registry: one entry per program an LGC can start at power-up (scenario key
// `<vehicle>.lgc.programs`, in order). An entry names the program as the scenario does, the child
// of `<vehicle>.lgc` that configures it, the hardware it needs, the program it runs inside, the
// major mode it shows, and the function that builds and starts it. The table itself is
// program_table.cpp; docs/ARCHITECTURE.md says how to add a program.
//
// LgcComponent starts the listed programs through the table and nothing else; the scenario loader
// refuses, as "FILE: key.path: reason", a list naming an unknown program, a program listed before
// the one it runs in, and a program whose hardware the computer is not wired to (check_wiring) or
// the vehicle does not carry (check_fitted). An empty list is P00: the computer runs its Executive
// and Waitlist, counts its duty and downlinks, and needs no hardware at all.
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace lgc {
class Computer;
struct LgcConfig;
namespace downlink {
class List;
}
namespace io {
struct BusAdapterConfig;
}
}  // namespace lgc

namespace lgc::programs {

// The hardware a program reads or drives besides the computer itself, as bits.
enum class Hw : std::uint32_t {
  none = 0,
  imu = 1u << 0,            // PIPA pulses on <V>_IMU: bus.require_imu; the vehicle's imu
  cdu = 1u << 1,            // the gimbal angle counters on <V>_CDU: bus.require_cdu; the vehicle's cdu
  effectors = 1u << 2,      // engine and jet commands on <V>_EFFECTORS: bus.publish_effectors
  ascent_engine = 1u << 3,  // channel 11's engine-on bit fires the ascent engine: bus.ascent_stage
  rr = 1u << 4,             // the rendezvous radar on <V>_RR_CMD: bus.publish_rr_cmd; the vehicle's rr
  lr = 1u << 5,             // the landing radar on <V>_LR_CMD: bus.publish_lr_cmd; the vehicle's lr
  auto_throttle = 1u << 6,  // the THRUST counter drives the descent engine's throttle: bus.auto_throttle
  descent_engine = 1u << 7,  // channel 11's engine-on bit fires the descent engine: bus.ascent_stage false
  dsky = 1u << 8,           // the DSKY's keys and display on <V>_DSKY_KEYS / <V>_DSKY_DISPLAY: bus.dsky
  uplink = 1u << 9,         // the data link's words into INLINK and UPRUPT on <V>_UPLINK: bus.uplink
  uplink_tx = 1u << 10,     // the uplink transmitter, channel 34 out on <V>_UPLINK_TX: bus.uplink_tx
};
constexpr Hw operator|(Hw a, Hw b) { return static_cast<Hw>(static_cast<std::uint32_t>(a) | static_cast<std::uint32_t>(b)); }
constexpr bool has(Hw set, Hw bit) { return (static_cast<std::uint32_t>(set) & static_cast<std::uint32_t>(bit)) != 0; }

// A started program, held as its own type (find it with StartedPrograms::find<P>()).
class Started {
 public:
  virtual ~Started() = default;
};
template <class P>
class Holder final : public Started {
 public:
  explicit Holder(std::unique_ptr<P> p) : p_(std::move(p)) {}
  P* get() const { return p_.get(); }

 private:
  std::unique_ptr<P> p_;
};
template <class P>
std::unique_ptr<Started> hold(std::unique_ptr<P> p) {
  return std::make_unique<Holder<P>>(std::move(p));
}

// The programs started so far, in the order of the list.
class StartedPrograms {
 public:
  template <class P>
  P* find() const {
    for (const auto& s : list_)
      if (auto* h = dynamic_cast<const Holder<P>*>(s.get())) return h->get();
    return nullptr;
  }
  void add(std::unique_ptr<Started> s) { list_.push_back(std::move(s)); }

 private:
  std::vector<std::unique_ptr<Started>> list_;
};

// What a start function gets: the computer, its whole load, the downlink list to add its words
// to, and the programs listed before it (a program that runs inside SERVICER finds it there).
struct StartContext {
  Computer& computer;
  const LgcConfig& cfg;
  downlink::List& downlink;
  const StartedPrograms& started;
};

// Builds the program on the computer's erasable, starts it, adds its downlink words.
using StartFn = std::unique_ptr<Started> (*)(StartContext&);

struct ProgramEntry {
  std::string_view name;        // as in <vehicle>.lgc.programs
  std::string_view config_key;  // its child of <vehicle>.lgc ("" for none)
  Hw needs;                     // hardware it cannot run without
  std::string_view runs_in;     // a program that must be listed before it ("" for none)
  int major_mode;               // MODREG while it runs, 0 for none; of several, the first in the table
  StartFn start;
};

std::span<const ProgramEntry> program_table();
// The entry named `name`, or null.
const ProgramEntry* find_program(std::string_view name);

// Why this list of programs cannot be started ("" if it can): a name the table does not know,
// a program listed twice, or listed before the program it runs in.
std::string check_program_list(const std::vector<std::string>& programs);
// Why a computer wired as `bus` cannot run the list ("" if it can): a program needs hardware whose
// channel the bus adapter does not carry (`bus.` keys to set).
std::string check_wiring(const std::vector<std::string>& programs, const io::BusAdapterConfig& bus);
// Why a vehicle carrying `fitted` (and whose LGC is wired as `bus`) cannot fly the list ("" if
// it can): a program needs a unit the vehicle does not carry, or the computer waits each frame
// for a unit that is not there. `vehicle_key` ("lem") names the units to enable.
// Why the programs named in lgc.dsky.v37 cannot wait for V37 ("" if they can): each must be in
// the list, have a major mode to be keyed by, and PINBALL must be listed to take the keys.
std::string check_v37(const std::vector<std::string>& programs, const std::vector<std::string>& v37);
std::string check_fitted(const std::vector<std::string>& programs, const io::BusAdapterConfig& bus, Hw fitted,
                         std::string_view vehicle_key);

}  // namespace lgc::programs
