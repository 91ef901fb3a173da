#include "lgc/programs/rendezvous_start.hpp"

#include <stdexcept>
#include <string>

#include "lgc/downlink/downlink_list.hpp"
#include "lgc/programs/rendezvous_program.hpp"
#include "lgc/programs/servicer.hpp"
#include "sim/core/units.hpp"

namespace lgc::programs {

std::unique_ptr<Started> start_rendezvous(StartContext& ctx) {
  Servicer* servicer = ctx.started.find<Servicer>();
  if (!servicer) throw std::invalid_argument("p20 runs in servicer: list servicer before p20");
  std::unique_ptr<RendezvousProgram> p = make_rendezvous_program(ctx.computer, *servicer, ctx.cfg);
  p->start();
  const ErasableRegistry& reg = ctx.computer.registry();
  downlink::List& list = ctx.downlink;
  list.add(reg, {"MARKCNT", "MARKCNT", 0, false, 1.0, "-"});
  list.add(reg, {"MARKMISS", "MARKMISS", 0, false, 1.0, "-"});
  list.add(reg, {"TMARK", "TMARK", 0, true, downlink::kSPerCs, "s"});
  list.add_vector(reg, "RNMARK", downlink::kFtPerM, "ft");
  list.add_vector(reg, "VNMARK", downlink::kFpsPerMPerCs, "fps");
  list.add(reg, {"SIGPOS", "SIGPOS", 0, true, downlink::kFtPerM, "ft"});
  list.add(reg, {"SIGVEL", "SIGVEL", 0, true, downlink::kFpsPerMPerCs, "fps"});
  list.add(reg, {"RRFLAG", "RRFLAG", 0, false, 1.0, "-"});
  // RR acquisition (lgc/programs/rr_acquisition.hpp)
  list.add(reg, {"RRSRCH", "RRSRCH", 0, false, 1.0, "-"});
  list.add(reg, {"RRLOSS", "RRLOSS", 0, false, 1.0, "-"});
  list.add(reg, {"RRACQ", "RRACQ", 0, false, 1.0, "-"});
  list.add(reg, {"TRRSRCH", "TRRSRCH", 0, true, downlink::kSPerCs, "s"});
  list.add(reg, {"TRRLOSS", "TRRLOSS", 0, true, downlink::kSPerCs, "s"});
  list.add(reg, {"TRRACQ", "TRRACQ", 0, true, downlink::kSPerCs, "s"});
  // Midcourse corrections (docs/lgc-rendezvous.md, "P20 in the LGC")
  list.add(reg, {"MCFLAG", "MCFLAG", 0, false, 1.0, "-"});
  list.add(reg, {"MCCNT", "MCCNT", 0, false, 1.0, "-"});
  list.add(reg, {"MCSKIP", "MCSKIP", 0, false, 1.0, "-"});
  list.add(reg, {"MCKIND", "MCKIND", 0, false, 1.0, "-"});
  list.add(reg, {"MCTIME", "MCTIME", 0, true, downlink::kSPerCs, "s"});
  list.add(reg, {"MCTDEC", "MCTDEC", 0, true, downlink::kSPerCs, "s"});
  list.add(reg, {"MCRATIO", "MCRATIO", 0, true, 1.0, "-"});
  list.add(reg, {"MCDCNT", "MCDCNT", 0, false, 1.0, "-"});
  list.add(reg, {"MCDLATE", "MCDLATE", 0, false, 1.0, "-"});
  list.add(reg, {"MCDTIME", "MCDTIME", 0, true, downlink::kSPerCs, "s"});
  list.add(reg, {"TWRATIO", "TWRATIO", 0, true, 1.0, "-"});
  list.add(reg, {"TWAPPLY", "TWAPPLY", 0, false, 1.0, "-"});
  list.add(reg, {"TWCSREL", "TWCSREL", 0, true, 1.0, "-"});
  list.add(reg, {"TWXREL", "TWXREL", 0, true, 1.0, "-"});
  list.add(reg, {"TWDVMC", "TWDVMC", 0, true, downlink::kFpsPerMPerCs, "fps"});
  list.add(reg, {"MCACCEL", "MCACCEL", 0, true, downlink::kFpsPerMPerCs * 100.0, "fps^2"});
  list.add_vector(reg, "DVCMD", downlink::kFpsPerMPerCs, "fps");
  list.add_vector(reg, "DVMEAS", downlink::kFpsPerMPerCs, "fps");
  // Terminal phase (lgc/programs/terminal_phase.hpp), when configured
  if (reg.find("TRMFLAG") != nullptr) {
    list.add(reg, {"TRMFLAG", "TRMFLAG", 0, false, 1.0, "-"});
    list.add(reg, {"TRMCNT", "TRMCNT", 0, false, 1.0, "-"});
    list.add(reg, {"TRMKIND", "TRMKIND", 0, false, 1.0, "-"});
    list.add(reg, {"TRMTSTRT", "TRMTSTRT", 0, true, downlink::kSPerCs, "s"});
    list.add(reg, {"TRMTCALL", "TRMTCALL", 0, true, downlink::kSPerCs, "s"});
    list.add(reg, {"TRMTIG", "TRMTIG", 0, true, downlink::kSPerCs, "s"});
    list.add(reg, {"TRMTCUT", "TRMTCUT", 0, true, downlink::kSPerCs, "s"});
    list.add(reg, {"TRMDV", "TRMDV", 0, true, downlink::kFpsPerMPerCs, "fps"});
    list.add(reg, {"TRMMASS", "TRMMASS", 0, true, 1.0 / sim::units::kLbToKg, "lb"});
    list.add(reg, {"TRMMCT", "TRMMCT", 0, true, 1.0, "MCT"});
    if (reg.find("TWTCYC") != nullptr) {  // the terminal phase's double twin (terminal_twin.hpp)
      for (const char* n : {"TWTCYC", "TWTMIS", "TWTSTR"}) list.add(reg, {n, n, 0, false, 1.0, "-"});
      list.add(reg, {"TWTMIST", "TWTMIST", 0, true, downlink::kSPerCs, "s"});
      list.add(reg, {"TWTSTOP", "TWTSTOP", 0, true, downlink::kSPerCs, "s"});
      list.add(reg, {"TWTCUT", "TWTCUT", 0, true, downlink::kSPerCs, "s"});
      list.add(reg, {"TWTCUTA", "TWTCUTA", 0, true, 1.0, "-"});
    }
  }
  // Instruments: fixed point against double (rendezvous_instruments.hpp)
  list.add(reg, {"EIGMIN", "EIGMIN", 0, true, 1.0, "log2"});
  list.add(reg, {"EIGMINT", "EIGMINT", 0, true, 1.0, "log2"});
  list.add(reg, {"TWDR", "TWDR", 0, true, downlink::kFtPerM, "ft"});
  list.add(reg, {"TWDV", "TWDV", 0, true, downlink::kFtPerM, "fps"});
  list.add(reg, {"TWSIGR", "TWSIGR", 0, true, downlink::kFtPerM, "ft"});
  list.add(reg, {"TWDW", "TWDW", 0, true, 1.0, "lsb"});
  list.add(reg, {"TWBNDR", "TWBNDR", 0, true, downlink::kFtPerM, "ft"});
  list.add(reg, {"TWBNDV", "TWBNDV", 0, true, downlink::kFtPerM, "fps"});
  list.add_vector(reg, "DELRN", downlink::kFtPerM, "ft");
  list.add_vector(reg, "DELVN", downlink::kFpsPerMPerCs, "fps");
  return hold(std::move(p));
}

}  // namespace lgc::programs
