#include "tools/lgc-bench/run.hpp"

#include <algorithm>

#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <random>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "cdu/cdu_component.hpp"
#include "imu_model/aot_component.hpp"
#include "imu_model/imu_component.hpp"
#include "lgc/lgc_component.hpp"
#include "radar_model/radar_components.hpp"
#include "sim/backup_gn/backup_gn.hpp"
#include "sim/core/random.hpp"
#include "sim/truth/initial_state.hpp"
#include "sim/truth/truth_component.hpp"
#include "tools/ground/scenario_load.hpp"
#include "tools/lgc-bench/bus_report.hpp"
#include "tools/lgc-bench/logger.hpp"
#include "tools/lgc-bench/nodes.hpp"
#include "tools/lgc-bench/crew.hpp"
#include "tools/lgc-bench/voice_pad.hpp"
#include "tools/lgc-bench/sequencer.hpp"
#include "tools/lgc-bench/summary.hpp"

namespace fs = std::filesystem;

namespace bench {

namespace {

// Files are written under a .partial name and renamed when the run has ended, summary.json
// last, so a directory without summary.json is not a finished run. Nothing recorded is deleted:
// a run that fails before its summary leaves its .partial files for a look.
class OutputDir {
 public:
  explicit OutputDir(const std::string& dir) : dir_(dir) {
    if (dir_.empty()) return;
    std::error_code ec;
    fs::create_directories(dir_, ec);
    if (ec) throw std::runtime_error("cannot create the output directory " + dir_ + ": " + ec.message());
    for (const char* f : {"summary.json", "run.lcmlog", "scenario.resolved.yaml"}) fs::remove(fs::path(dir_) / f, ec);
  }
  std::string partial(const std::string& name) {
    if (dir_.empty()) return {};
    const std::string p = (fs::path(dir_) / (name + ".partial")).string();
    partials_.push_back(p);
    return p;
  }
  void write(const std::string& name, const std::string& text) {
    const std::string p = partial(name);
    std::ofstream out(p);
    out << text;
    if (!out) throw std::runtime_error("cannot write " + p);
  }
  // summary.json goes last: its presence means the run completed.
  void commit() {
    if (dir_.empty()) return;
    std::sort(partials_.begin(), partials_.end(), [](const std::string& a, const std::string& b) {
      return (a.find("summary.json") == std::string::npos) > (b.find("summary.json") == std::string::npos);
    });
    for (const auto& p : partials_) fs::rename(p, p.substr(0, p.size() - std::string(".partial").size()));
    partials_.clear();
  }
  bool enabled() const { return !dir_.empty(); }

 private:
  std::string dir_;
  std::vector<std::string> partials_;
};

class Progress {
 public:
  Progress(bool on, const Scenario& sc) : on_(on), frames_(sc.frames()), frame_ns_(sc.frame_ns()) {}
  void frame_done(std::int64_t frame) {
    if (!on_ || (frame % 500 != 0 && frame + 1 != frames_)) return;
    const auto now = std::chrono::steady_clock::now();
    if (frame + 1 != frames_ && now - last_ < std::chrono::milliseconds(200)) return;
    last_ = now;
    const double sim_s = sim::to_seconds((frame + 1) * frame_ns_);
    const double wall_s = std::chrono::duration<double>(now - start_).count();
    std::fprintf(stderr, "\r  t = %9.2f s of %.2f s  (%3.0f%%)  %8.0fx real time ", sim_s,
                 sim::to_seconds((frames_ - 1) * frame_ns_), 100.0 * static_cast<double>(frame + 1) / static_cast<double>(frames_),
                 wall_s > 0 ? sim_s / wall_s : 0.0);
    if (frame + 1 == frames_) std::fprintf(stderr, "\n");
  }

 private:
  bool on_;
  std::int64_t frames_;
  sim::time_ns frame_ns_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now(), last_{};
};

// A run's identity on the bus: unique per run (not derived from the seed: two runs of one
// scenario must not take each other's messages). It is never logged nor in the summary.
std::uint64_t new_run_id() {
  std::random_device rd;
  const auto t = static_cast<std::uint64_t>(std::chrono::steady_clock::now().time_since_epoch().count());
  std::uint64_t id = (static_cast<std::uint64_t>(rd()) << 32) ^ rd() ^ (t * 0x9E3779B97F4A7C15ull) ^ static_cast<std::uint64_t>(getpid());
  return id == 0 ? 1 : id;
}

// The lockstep order of a multi-process run, one line per component: name, process, sink.
// Every process rebuilds the same order from it (run_node), its own component in its place.
std::string plan_text(const std::vector<sim::Component*>& components) {
  std::string out;
  for (const sim::Component* c : components) {
    const std::string proc = c->remote() ? static_cast<const sim::Remote*>(c)->process() : "main";
    out += std::string(c->name()) + "\t" + proc + "\t" + (c->sink() ? "1" : "0") + "\n";
  }
  return out;
}

// The processes of a plan in order of first appearance: a process's node id is its index.
std::vector<std::string> plan_processes(const std::string& plan) {
  std::vector<std::string> procs;
  std::istringstream in(plan);
  for (std::string line; std::getline(in, line);) {
    const auto a = line.find('\t'), b = line.find('\t', a + 1);
    const std::string p = line.substr(a + 1, b - a - 1);
    if (std::find(procs.begin(), procs.end(), p) == procs.end()) procs.push_back(p);
  }
  return procs;
}

std::uint16_t node_id(const std::string& plan, const std::string& process) {
  const auto procs = plan_processes(plan);
  return static_cast<std::uint16_t>(std::find(procs.begin(), procs.end(), process) - procs.begin());
}

// A live run on the URL: its stamped datagrams arrive within a few frames' time.
void refuse_live_url(bus::Bus& b, const std::string& url) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(60);
  while (std::chrono::steady_clock::now() < until) b.receive(10);
  if (b.foreign_runs_seen() > 0)
    throw std::runtime_error("another bench run is live on " + url + " (" + std::to_string(b.foreign_runs_seen()) +
                             " of its messages in 60 ms): set bus.udpm_url to another port");
}

// Every vehicle's sensors, from the scenario's vehicle list (Scenario::vehicles()), in the order
// their outputs feed each other: all IMUs and rendezvous radars before the CDUs (which read the
// gimbals and the RR antenna in the same frame), then the AOTs and the landing radars. Each unit
// is its component's name and how to build it, so that a udpm run's main process can hold its
// place in the order without building it (the truth's process does).
struct HardwareUnit {
  std::string name;
  std::function<std::unique_ptr<sim::Component>(bus::Bus&)> make;
};
std::vector<HardwareUnit> hardware_units(const Scenario& sc) {
  std::vector<HardwareUnit> hw;
  using V = VehicleUnits;
  const std::uint64_t seed = sc.seed;
  const auto vehicles = sc.vehicles();
  for (const V& v : vehicles)
    if (V::fitted(v.imu))
      hw.push_back({std::string(v.prefix) + "_IMU", [v, seed](bus::Bus& b) -> std::unique_ptr<sim::Component> {
                      return std::make_unique<imu::ImuComponent>(b, *v.imu, seed, v.prefix);
                    }});
  for (const V& v : vehicles)
    if (V::fitted(v.rr))
      hw.push_back({std::string(v.prefix) + "_RR", [v, seed](bus::Bus& b) -> std::unique_ptr<sim::Component> {
                      return std::make_unique<radar::RrComponent>(b, *v.rr, seed, v.prefix, v.target);
                    }});
  for (const V& v : vehicles)
    if (V::fitted(v.cdu))
      hw.push_back({std::string(v.prefix) + "_CDU", [v, seed](bus::Bus& b) -> std::unique_ptr<sim::Component> {
                      return std::make_unique<cdu::CduComponent>(b, *v.cdu, v.prefix, V::fitted(v.rr), seed);
                    }});
  for (const V& v : vehicles)
    if (V::fitted(v.aot))
      hw.push_back({std::string(v.prefix) + "_AOT", [v, seed](bus::Bus& b) -> std::unique_ptr<sim::Component> {
                      return std::make_unique<imu::AotComponent>(b, *v.aot, seed, v.prefix);
                    }});
  for (const V& v : vehicles)
    if (V::fitted(v.lr))
      hw.push_back({std::string(v.prefix) + "_LR", [v, seed](bus::Bus& b) -> std::unique_ptr<sim::Component> {
                      return std::make_unique<radar::LrComponent>(b, *v.lr, seed, v.prefix);
                    }});
  return hw;
}

std::vector<std::unique_ptr<sim::Component>> make_hardware(bus::Bus& b, const Scenario& sc) {
  std::vector<std::unique_ptr<sim::Component>> hw;
  for (const HardwareUnit& u : hardware_units(sc)) {
    hw.push_back(u.make(b));
    if (hw.back()->name() != u.name)
      throw std::logic_error("hardware unit '" + u.name + "' builds a component named '" + std::string(hw.back()->name()) + "'");
  }
  return hw;
}

// The ascent is judged when the LGC flies P12 (summary.json `lem_ascent`).
AscentJudge ascent_judge(const Scenario& sc) {
  AscentJudge j;
  const auto& p = sc.lem.lgc.programs;
  j.enabled = sc.lem.lgc.enabled && std::find(p.begin(), p.end(), "p12") != p.end();
  if (!j.enabled) return j;
  const auto& a = sc.lem.lgc.ascent;
  if (a.targeting == lgc::programs::AscentTargeting::intercept && sc.sim.csm.enabled) {
    j.t_arrival_s = a.t_arrival_s;
    j.r_aim_mci_m = a.r_aim_mci_m;
  }
  j.n_plane = a.n_plane;
  return j;
}

// The landing is judged when the LGC flies P63 (summary.json `lem_landing`).
LandingJudge landing_judge(const Scenario& sc) {
  LandingJudge j;
  const auto& p = sc.lem.lgc.programs;
  j.enabled = sc.lem.lgc.enabled && std::find(p.begin(), p.end(), "p63") != p.end();
  if (!j.enabled) return j;
  j.t_ignition_s = sc.lem.lgc.landing.t_ignition_s;
  j.hover_speed_fps = sc.lem.lgc.landing.hover_speed_fps;
  const Eigen::Vector3d site = sim::site_position_fixed_m(sc.sim.lem.site, sim::moon_profile(sc.sim.profile));
  j.site_fixed_m = {site.x(), site.y(), site.z()};
  return j;
}

// One vehicle's computer on its vehicle's channels, with its pre-launch load filled from the
// scenario when asked (what the ground knew of both vehicles' initial states).
std::unique_ptr<lgc::LgcComponent> make_computer(bus::Bus& b, const Scenario& sc, const VehicleUnits& v) {
  lgc::LgcConfig cfg = *v.computer;
  cfg.bus.vehicle = v.prefix;
  // A computer without an IMU (the CMC) has no stable member: its REFSMMAT is the identity.
  if (cfg.load.from_scenario)
    ground::apply_scenario_load(cfg, sc.sim, v.imu != nullptr ? v.imu->initial_q_sm_to_mci : std::array<double, 4>{1.0, 0.0, 0.0, 0.0});
  return std::make_unique<lgc::LgcComponent>(b, cfg);
}

// The computers of every vehicle that has one fitted, LEM first.
std::vector<std::unique_ptr<lgc::LgcComponent>> make_computers(bus::Bus& b, const Scenario& sc) {
  std::vector<std::unique_ptr<lgc::LgcComponent>> out;
  for (const VehicleUnits& v : sc.vehicles())
    if (v.has_computer()) out.push_back(make_computer(b, sc, v));
  return out;
}

}  // namespace

RunResult run_scenario(Scenario& sc, const RunOptions& opt) {
  const bool multi_process = sc.bus.transport == Transport::udpm;
  if (!sc.bus.faults.empty() && !multi_process)
    throw cfg::Error(sc.name, "bus.faults", "faults are injected on the network between processes: needs bus.transport udpm");
  OutputDir out(opt.out_dir);
  const std::string resolved = dump_scenario(sc);
  bus::Bus b(sc.bus.url(sc.realtime));
  if (opt.on_bus) opt.on_bus(b);
  StopSignals stop_signals;

  RunResult result;
  SummaryRecorder summary(b, sim::moon_profile(sc.sim.profile), sc.sim.lem.enabled, sc.sim.csm.enabled, ascent_judge(sc), sc.sim.lem.site);
  summary.judge_landing(landing_judge(sc));
  {
    const auto& p = sc.lem.lgc.programs;
    AbortJudge aj;
    aj.enabled = sc.lem.lgc.enabled && std::find(p.begin(), p.end(), "abort") != p.end();
    aj.t_ignition_s = sc.lem.lgc.landing.t_ignition_s;
    summary.judge_abort(aj);
  }
  const bool voice_pad = sc.lem.backup_gn.enabled && sc.lem.backup_gn.guidance == sim::backup_gn::Guidance::voice_pad;
  summary.judge_emergency_launch({sc.lem.backup_gn.enabled && !voice_pad, sc.lem.backup_gn.t_dv1_s});
  summary.judge_backup_abort({voice_pad, sc.lem.backup_gn.pad});
  std::unique_ptr<BusLogger> logger;
  if (out.enabled() && sc.log.enabled) logger = std::make_unique<BusLogger>(b, out.partial("run.lcmlog"), sc.log, sc.frame_ns());

  std::vector<sim::Component*> components;
  std::optional<Sequencer> sequencer;
  if (!sc.sequence.empty()) sequencer.emplace(b, sc.sequence, sc.frame_ns());

  // In a udpm run the truth (and the LGC, if flown) are processes of their own; here they hold
  // their place in the lockstep order (sim::Remote), which is the one-process order.
  std::unique_ptr<sim::TruthComponent> truth;
  std::vector<std::unique_ptr<lgc::LgcComponent>> computers;
  std::vector<std::unique_ptr<sim::Remote>> remotes;
  if (multi_process) {
    if (opt.self_exe.empty()) throw std::runtime_error("a udpm run needs the lgc-bench executable path");
    remotes.push_back(std::make_unique<sim::Remote>("truth", "truth"));
    components.push_back(remotes.back().get());
  } else {
    truth = std::make_unique<sim::TruthComponent>(b, sc.sim, sc.seed, sc.frame_ns(), sc.frames(), sc.commanded_channels());
    components.push_back(truth.get());
  }
  // The sensors run with the truth: in a udpm run they are the truth's process's (a frame is then
  // two process-to-process hops, truth and sensors -> computer -> truth, not three).
  std::vector<std::unique_ptr<sim::Component>> hardware;
  if (multi_process) {
    for (const HardwareUnit& u : hardware_units(sc)) {
      remotes.push_back(std::make_unique<sim::Remote>(u.name, "truth"));
      components.push_back(remotes.back().get());
    }
  } else {
    hardware = make_hardware(b, sc);
    computers = make_computers(b, sc);
  }
  for (auto& h : hardware) components.push_back(h.get());
  for (auto& c : computers) components.push_back(c.get());
  // A udpm run's computers are processes of their own, named by their scenario keys (lgc, cmc),
  // in the one-process order (LEM first).
  if (multi_process)
    for (const VehicleUnits& v : sc.vehicles()) {
      if (!v.has_computer()) continue;
      remotes.push_back(std::make_unique<sim::Remote>(std::string(v.prefix) + "_LGC", v.computer_key));
      components.push_back(remotes.back().get());
    }
  // The data link's radio, when a computer sends (it runs in the main process).
  std::optional<DataLink> link;
  if ((sc.csm.cmc.enabled && sc.csm.cmc.bus.uplink_tx) || (sc.lem.lgc.enabled && sc.lem.lgc.bus.uplink_tx)) {
    link.emplace(b, sc.data_link);
    components.push_back(&*link);
  }
  // The voice link from the CSM's crew to the LEM's (R-446 9.2.3), after the computers and before
  // the back-up G&N that takes its pad.
  std::optional<VoicePad> voice;
  if (voice_pad) {
    voice.emplace(b, sc.voice_pad);
    components.push_back(&*voice);
  }
  // The LEM's back-up G&N (R-446 9.2.2), after the computers (in a udpm run, in the main process).
  std::optional<sim::backup_gn::BackupGnComponent> backup_gn;
  if (sc.lem.backup_gn.enabled) {
    backup_gn.emplace(b, sc.lem.backup_gn, sc.seed, sc.frame_ns());
    components.push_back(&*backup_gn);
  }
  if (sequencer) components.push_back(&*sequencer);
  // The crew keys the scenario's DSKY actions, and in a paced udpm run also a person's keys from
  // outside (the browser DSKY, docs/lgc-dsky.md), all in one seq numbering on LEM_DSKY_KEYS.
  std::optional<Crew> crew;
  const bool external_keys = multi_process && sc.realtime > 0;
  if (!sc.crew.empty() || external_keys) {
    const sim::MoonProfile moon = sim::moon_profile(sc.sim.profile);
    crew.emplace(b, sc.crew, moon, sim::site_position_fixed_m(sc.sim.lem.site, moon).norm(),
                 sc.lem.lgc.landing.t_ignition_s, external_keys);
    components.push_back(&*crew);
  }
  components.push_back(&summary);

  // The node processes: the run's identity, the lockstep order, and a report file each for
  // what their buses counted. Scratch files live in a directory of their own, removed after.
  NodeProcesses procs;
  fs::path scratch;
  std::vector<std::string> report_files;
  if (multi_process) {
    const std::string plan = plan_text(components);
    const std::uint64_t run_id = new_run_id();
    b.set_identity({run_id, node_id(plan, "main")}, static_cast<int>(components.size()), sc.frames());
    b.set_injections(sc.bus.faults);
    refuse_live_url(b, sc.bus.udpm_url);
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(run_id));
    scratch = fs::temp_directory_path() / ("lgcb-run-" + std::string(hex));
    fs::create_directories(scratch);
    std::ofstream(scratch / "scenario.yaml") << resolved;
    std::ofstream(scratch / "plan.txt") << plan;
    for (const auto& p : plan_processes(plan)) {
      if (p == "main") continue;
      const std::string report = (scratch / (p + ".report.json")).string();
      report_files.push_back(report);
      procs.spawn(opt.self_exe, p, {"--scenario", (scratch / "scenario.yaml").string(), "--run-id", hex, "--plan",
                                    (scratch / "plan.txt").string(), "--report", report});
    }
  }
  struct ScratchGone {
    fs::path p;
    ~ScratchGone() {
      std::error_code ec;
      if (!p.empty()) fs::remove_all(p, ec);
    }
  } scratch_gone{scratch};

  Progress progress(opt.progress, sc);
  sim::LockstepOptions lo;
  lo.frames = sc.frames();
  lo.frame_ns = sc.frame_ns();
  lo.node = "main";
  lo.realtime_factor = sc.realtime;
  lo.stall_timeout_ms = sc.bus.stall_timeout_ms;
  lo.stop_requested = [&summary] { return summary.impact_seen() || summary.backup_abort_done(); };
  lo.interrupted = [] { return StopSignals::requested(); };
  if (multi_process) lo.check_peers = [&procs] { procs.check(); };
  std::int64_t frames_done = 0;
  lo.on_frame_done = [&progress, &opt, &frames_done](std::int64_t f) {
    frames_done = f + 1;
    progress.frame_done(f);
    if (opt.on_frame) opt.on_frame(f);
  };
  // A failure during the run (a dead peer, a stall) still ends with what was recorded: the log
  // closed, the resolved scenario, and a summary saying why the run ended.
  std::string end_reason, error;
  try {
    result.stats = sim::run_lockstep(b, components, lo);
    if (multi_process) procs.wait_all(sc.bus.stall_timeout_ms);
  } catch (const PeerDied& e) {
    end_reason = "peer_died";
    error = e.what();
  } catch (const bus::Error& e) {
    end_reason = "stalled";
    error = e.what();
  }
  if (!error.empty()) {
    procs.kill_all();
    result.stats.frames = frames_done;
    result.stats.sim_s = sim::to_seconds((frames_done > 0 ? frames_done - 1 : 0) * sc.frame_ns());
  }
  if (result.stats.interrupted) end_reason = "interrupted";

  BusReport report;
  report.faults = b.faults();
  report.injected = b.injected();
  report.add_steps(result.stats.steps_without_input);
  for (const auto& f : report_files) {
    std::ifstream in(f);
    if (!in) continue;
    try {
      report.merge(BusReport::from_json(nlohmann::json::parse(in)));
    } catch (const std::exception&) {
    }
  }

  nlohmann::ordered_json j;
  j["scenario"] = sc.name;
  j["seed"] = sc.seed;
  j["frame_ms"] = sc.frame_ms;
  j["frames"] = result.stats.frames;
  j["duration_s"] = result.stats.sim_s;
  const nlohmann::ordered_json truth_summary = summary.summary();
  for (const auto& [k, v] : truth_summary.items()) j[k] = v;
  if (!end_reason.empty()) j["end_reason"] = end_reason;
  if (!error.empty()) j["error"] = error;
  j["bus"] = report.to_json();
  if (sc.realtime > 0) {
    nlohmann::ordered_json p;
    p["realtime"] = sc.realtime;
    p["overruns"] = result.stats.overruns;
    p["late_p99_ms"] = result.stats.late_p99_s * 1e3;
    p["late_max_ms"] = result.stats.worst_lag_s * 1e3;
    j["pacing"] = p;
  }
  result.summary = j;
  result.end_reason = j.contains("end_reason") ? j["end_reason"].get<std::string>() : "";
  if (logger) {
    result.log_events = logger->events();
    logger->close();
  }
  if (out.enabled()) {
    out.write("scenario.resolved.yaml", resolved);
    out.write("summary.json", j.dump(2) + "\n");
    out.commit();
  }
  if (!error.empty()) throw std::runtime_error(error + (out.enabled() ? " (the run's log, resolved scenario and summary are in " + opt.out_dir + ")" : ""));
  return result;
}

void run_node(const NodeArgs& args, Scenario& sc) {
  std::ifstream plan_in(args.plan_file);
  if (!plan_in) throw std::runtime_error("node " + args.node + ": cannot read the plan " + args.plan_file);
  std::stringstream ss;
  ss << plan_in.rdbuf();
  const std::string plan = ss.str();
  bus::Bus b(sc.bus.url(sc.realtime));
  std::unique_ptr<sim::TruthComponent> truth;
  std::unique_ptr<lgc::LgcComponent> computer;
  std::vector<std::unique_ptr<sim::Component>> hardware;
  std::vector<sim::Component*> mine;  // this process's components, in their order
  if (args.node == "truth") {
    // The truth and every sensor (run_scenario puts them in this process).
    truth = std::make_unique<sim::TruthComponent>(b, sc.sim, sc.seed, sc.frame_ns(), sc.frames(), sc.commanded_channels());
    mine.push_back(truth.get());
    hardware = make_hardware(b, sc);
    for (auto& h : hardware) mine.push_back(h.get());
  } else {
    // A vehicle's computer, named by its key (lgc: the LEM's, cmc: the CSM's).
    std::string known = "truth";
    for (const VehicleUnits& v : sc.vehicles()) {
      if (!v.has_computer()) continue;
      known += std::string(", ") + v.computer_key;
      if (args.node == v.computer_key) computer = make_computer(b, sc, v);
    }
    if (!computer) throw std::runtime_error("unknown node '" + args.node + "' (known: " + known + ")");
    mine.push_back(computer.get());
  }
  // The run's lockstep order, this process's components in their places.
  std::size_t next_mine = 0;
  std::vector<std::unique_ptr<sim::Remote>> remotes;
  std::vector<sim::Component*> components;
  std::istringstream in(plan);
  for (std::string line; std::getline(in, line);) {
    const auto a = line.find('\t'), c = line.find('\t', a + 1);
    if (a == std::string::npos || c == std::string::npos) throw std::runtime_error("node " + args.node + ": bad plan line '" + line + "'");
    const std::string name = line.substr(0, a), proc = line.substr(a + 1, c - a - 1);
    if (proc == args.node) {
      if (next_mine >= mine.size() || name != mine[next_mine]->name())
        throw std::runtime_error("node " + args.node + ": the plan names '" + name + "', this process hosts '" +
                                 (next_mine < mine.size() ? std::string(mine[next_mine]->name()) : std::string("nothing more")) + "'");
      components.push_back(mine[next_mine++]);
    } else {
      remotes.push_back(std::make_unique<sim::Remote>(name, proc, line.substr(c + 1) == "1"));
      components.push_back(remotes.back().get());
    }
  }
  if (next_mine != mine.size())
    throw std::runtime_error("node " + args.node + ": the plan leaves out '" + std::string(mine[next_mine]->name()) + "'");
  b.set_identity({args.run_id, node_id(plan, args.node)}, static_cast<int>(components.size()), sc.frames());
  b.set_injections(sc.bus.faults);
  sim::LockstepOptions lo;
  lo.frames = sc.frames();
  lo.frame_ns = sc.frame_ns();
  lo.node = args.node;
  lo.stall_timeout_ms = sc.bus.stall_timeout_ms;
  if (truth) lo.stop_requested = [&truth] { return truth->impact(); };
  const sim::LockstepStats stats = sim::run_lockstep(b, components, lo);
  if (!args.report_file.empty()) {
    BusReport r;
    r.faults = b.faults();
    r.injected = b.injected();
    r.add_steps(stats.steps_without_input);
    std::ofstream(args.report_file + ".partial") << r.to_json().dump() << "\n";
    fs::rename(args.report_file + ".partial", args.report_file);
  }
}

}  // namespace bench
