#include "lgc/lgc_component.hpp"

#include <algorithm>

namespace lgc {

LgcComponent::LgcComponent(bus::Bus& b, const LgcConfig& cfg)
    : bus_(b), cfg_(cfg), computer_(cfg.computer), adapter_(b, computer_, cfg.bus), clock_(b, "FRAME_CLOCK"),
      ch_downlink_(cfg.bus.vehicle + "_DOWNLINK"),
      downlink_period_ns_(static_cast<sim::time_ns>(cfg.downlink.period_cs) * 10'000'000) {
  // MODREG: the major mode the DSKY shows (P00 until a program claims it).
  modreg_ = &computer_.registry().allocate("MODREG", 1, 14, "");
  for (const auto& p : cfg_.programs) {
    if (p == "servicer" && !servicer_) {
      servicer_ = std::make_unique<programs::Servicer>(computer_, cfg_);
      servicer_->start();
      const ErasableRegistry& reg = computer_.registry();
      list_.add(reg, {"PIPTIME", "PIPTIME", 0, true, downlink::kSPerCs, "s"});
      list_.add_vector(reg, "RN", downlink::kFtPerM, "ft");
      list_.add_vector(reg, "VN", downlink::kFpsPerMPerCs, "fps");
      for (int i = 0; i < 3; ++i)
        list_.add(reg, {std::string("DELV.") + "xyz"[i], "DELV", i, false, 0.01 / 0.3048, "fps"});
      for (int i = 0; i < 3; ++i)
        list_.add(reg, {std::string("CDUTEMP.") + "xyz"[i], "CDUTEMP", i, false, downlink::kDegPerRev, "deg"});
      list_.add_vector(reg, "UNITX", 1.0, "-");
      list_.add(reg, {"SURFFLAG", "SURFFLAG", 0, false, 1.0, "-"});
      list_.add_vector(reg, "RCSM", downlink::kFtPerM, "ft");
      list_.add_vector(reg, "VCSM", downlink::kFpsPerMPerCs, "fps");
      list_.add(reg, {"TCSM", "TCSM", 0, true, downlink::kSPerCs, "s"});
    }
    if (p == "p12" && servicer_ && !ascent_) {
      ascent_ = programs::make_ascent_program(computer_, *servicer_, cfg_);
      ascent_->start();
      write_sp(computer_.erasable(), *modreg_, 12.0);
      const ErasableRegistry& reg = computer_.registry();
      list_.add(reg, {"TGO", "TGO", 0, true, downlink::kSPerCs, "s"});
      list_.add(reg, {"TCUTOFF", "TCUTOFF", 0, true, downlink::kSPerCs, "s"});
      list_.add(reg, {"RDOTD", "RDOTD", 0, true, downlink::kFpsPerMPerCs, "fps"});
      list_.add(reg, {"VTHETAD", "VTHETAD", 0, true, downlink::kFpsPerMPerCs, "fps"});
      list_.add(reg, {"VEEST", "VEEST", 0, true, downlink::kFpsPerMPerCs, "fps"});
      list_.add_vector(reg, "UNFC", 1.0, "-");
      for (int i = 0; i < 3; ++i)
        list_.add(reg, {std::string("CDUD.") + "xyz"[i], "CDUD", i, false, downlink::kDegPerRev, "deg"});
      list_.add(reg, {"ASCFLAG", "ASCFLAG", 0, false, 1.0, "-"});
    }
    if (p == "aimpoint" && servicer_ && !aimpoint_) {
      aimpoint_ = std::make_unique<programs::AimpointProgram>(computer_, cfg_);
      aimpoint_->start();
      programs::add_aimpoint_downlink(list_, computer_.registry());
    }
    if (p == "p20" && servicer_ && !rendezvous_) {
      rendezvous_ = programs::make_rendezvous_program(computer_, *servicer_, cfg_);
      rendezvous_->start();
      if (!ascent_) write_sp(computer_.erasable(), *modreg_, 20.0);
      const ErasableRegistry& reg = computer_.registry();
      list_.add(reg, {"MARKCNT", "MARKCNT", 0, false, 1.0, "-"});
      list_.add(reg, {"MARKMISS", "MARKMISS", 0, false, 1.0, "-"});
      list_.add(reg, {"TMARK", "TMARK", 0, true, downlink::kSPerCs, "s"});
      list_.add_vector(reg, "RNMARK", downlink::kFtPerM, "ft");
      list_.add_vector(reg, "VNMARK", downlink::kFpsPerMPerCs, "fps");
      list_.add(reg, {"SIGPOS", "SIGPOS", 0, true, downlink::kFtPerM, "ft"});
      list_.add(reg, {"SIGVEL", "SIGVEL", 0, true, downlink::kFpsPerMPerCs, "fps"});
      list_.add(reg, {"RRFLAG", "RRFLAG", 0, false, 1.0, "-"});
      // RR acquisition (lgc/programs/rr_acquisition.hpp)
      list_.add(reg, {"RRSRCH", "RRSRCH", 0, false, 1.0, "-"});
      list_.add(reg, {"RRLOSS", "RRLOSS", 0, false, 1.0, "-"});
      list_.add(reg, {"RRACQ", "RRACQ", 0, false, 1.0, "-"});
      list_.add(reg, {"TRRSRCH", "TRRSRCH", 0, true, downlink::kSPerCs, "s"});
      list_.add(reg, {"TRRLOSS", "TRRLOSS", 0, true, downlink::kSPerCs, "s"});
      list_.add(reg, {"TRRACQ", "TRRACQ", 0, true, downlink::kSPerCs, "s"});
      // ---- p20mc: midcourse corrections (docs/lgc-rendezvous.md, "P20 in the LGC") ----
      list_.add(reg, {"MCFLAG", "MCFLAG", 0, false, 1.0, "-"});
      list_.add(reg, {"MCCNT", "MCCNT", 0, false, 1.0, "-"});
      list_.add(reg, {"MCSKIP", "MCSKIP", 0, false, 1.0, "-"});
      list_.add(reg, {"MCKIND", "MCKIND", 0, false, 1.0, "-"});
      list_.add(reg, {"MCTIME", "MCTIME", 0, true, downlink::kSPerCs, "s"});
      list_.add(reg, {"MCTDEC", "MCTDEC", 0, true, downlink::kSPerCs, "s"});
      list_.add(reg, {"MCRATIO", "MCRATIO", 0, true, 1.0, "-"});
      list_.add_vector(reg, "DVCMD", downlink::kFpsPerMPerCs, "fps");
      list_.add_vector(reg, "DVMEAS", downlink::kFpsPerMPerCs, "fps");
      // ---- end p20mc ----
      // ---- p20 terminal phase (lgc/programs/terminal_phase.hpp) ----
      if (reg.find("TRMFLAG") != nullptr) {
        list_.add(reg, {"TRMFLAG", "TRMFLAG", 0, false, 1.0, "-"});
        list_.add(reg, {"TRMCNT", "TRMCNT", 0, false, 1.0, "-"});
        list_.add(reg, {"TRMKIND", "TRMKIND", 0, false, 1.0, "-"});
        list_.add(reg, {"TRMTSTRT", "TRMTSTRT", 0, true, downlink::kSPerCs, "s"});
        list_.add(reg, {"TRMTIG", "TRMTIG", 0, true, downlink::kSPerCs, "s"});
        list_.add(reg, {"TRMTCUT", "TRMTCUT", 0, true, downlink::kSPerCs, "s"});
        list_.add(reg, {"TRMDV", "TRMDV", 0, true, downlink::kFpsPerMPerCs, "fps"});
        list_.add(reg, {"TRMMASS", "TRMMASS", 0, true, 1.0 / 0.45359237, "lb"});
      }
      // ---- p20 instruments: fixed point against double (rendezvous_instruments.hpp) ----
      list_.add(reg, {"EIGMIN", "EIGMIN", 0, true, 1.0, "log2"});
      list_.add(reg, {"EIGMINT", "EIGMINT", 0, true, 1.0, "log2"});
      list_.add(reg, {"TWDR", "TWDR", 0, true, downlink::kFtPerM, "ft"});
      list_.add(reg, {"TWDV", "TWDV", 0, true, downlink::kFtPerM, "fps"});
      list_.add(reg, {"TWSIGR", "TWSIGR", 0, true, downlink::kFtPerM, "ft"});
      list_.add(reg, {"TWDW", "TWDW", 0, true, 1.0, "lsb"});
      list_.add(reg, {"TWBNDR", "TWBNDR", 0, true, downlink::kFtPerM, "ft"});
      list_.add(reg, {"TWBNDV", "TWBNDV", 0, true, downlink::kFtPerM, "fps"});
      list_.add_vector(reg, "DELRN", downlink::kFtPerM, "ft");
      list_.add_vector(reg, "DELVN", downlink::kFpsPerMPerCs, "fps");
      // ---- end p20 instruments ----
    }
  }
  list_.add(computer_.registry(), {"MODREG", "MODREG", 0, false, 1.0, "-"});
  msg_.n_values = static_cast<std::int32_t>(list_.entries().size());
  msg_.names.resize(list_.entries().size());
  msg_.values.resize(list_.entries().size());
  msg_.units.resize(list_.entries().size());
  for (std::size_t i = 0; i < list_.entries().size(); ++i) {
    msg_.names[i] = list_.entries()[i].name;
    msg_.units[i] = list_.entries()[i].unit;
  }
}

void LgcComponent::step(std::int64_t frame) {
  // A scheduled GOJAM takes effect at the start of the frame that contains its time.
  if (next_gojam_ < cfg_.gojam_at_s.size() &&
      clock_.msg().t_ns + clock_.msg().frame_ns > sim::from_seconds(cfg_.gojam_at_s[next_gojam_])) {
    computer_.hardware_restart();
    ++next_gojam_;
  }
  adapter_.step(frame);  // pulses in, run the frame, CDU drive and effectors out
  const lgcb::frame_clock_t& clock = clock_.msg();
  // The running average starts at the first frame, whose CDU steals bring the counters up to
  // the gimbal angles (thousands of increments): the maximum counts from one averaging time on.
  if (clock.t_ns >= sim::from_seconds(cfg_.computer.duty_average_s))
    duty_max_ = std::max(duty_max_, computer_.duty().average());
  if (!cfg_.downlink.enabled) return;
  if (clock.t_ns % downlink_period_ns_ == 0) publish_downlink(clock);
}

void LgcComponent::publish_downlink(const lgcb::frame_clock_t& clock) {
  const Telemetry t = computer_.telemetry();
  msg_.t_ns = clock.t_ns;
  msg_.frame = clock.frame;
  msg_.erasable_t_ns = clock.t_ns + clock.frame_ns;
  msg_.program = static_cast<std::int32_t>(read_sp(computer_.erasable(), *modreg_));
  msg_.alarm_count = t.alarm_count;
  msg_.last_alarm_code = t.last_alarm_code;
  msg_.last_alarm_t_ns = t.last_alarm_ns;
  const auto& alarms = computer_.alarms();
  const std::size_t n_new = alarms.size() - alarms_sent_;
  msg_.n_new_alarms = static_cast<std::int32_t>(n_new);
  msg_.new_alarm_codes.resize(n_new);
  msg_.new_alarm_t_ns.resize(n_new);
  for (std::size_t i = 0; i < n_new; ++i) {
    msg_.new_alarm_codes[i] = alarms[alarms_sent_ + i].code;
    msg_.new_alarm_t_ns[i] = alarms[alarms_sent_ + i].t_ns;
  }
  alarms_sent_ = alarms.size();
  msg_.restarts_software = t.restarts_software;
  msg_.restarts_hardware = t.restarts_hardware;
  msg_.duty_last = t.duty_last;
  msg_.duty_average = t.duty_average;
  msg_.duty_mean = t.duty_cumulative;
  msg_.duty_max = duty_max_;
  msg_.stolen_mean = t.stolen_cumulative;
  msg_.core_sets_in_use = t.core_sets_in_use;
  msg_.vac_areas_in_use = t.vac_areas_in_use;
  msg_.waitlist_tasks = t.waitlist_tasks;
  for (std::size_t i = 0; i < list_.entries().size(); ++i) msg_.values[i] = list_.value(computer_.erasable(), i);
  bus_.publish(ch_downlink_, msg_);
}

}  // namespace lgc
