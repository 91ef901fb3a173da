#include "tools/lgc-bench/run.hpp"

#include <algorithm>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <stdexcept>

#include "cdu/cdu_component.hpp"
#include "imu_model/aot_component.hpp"
#include "imu_model/imu_component.hpp"
#include "lgc/lgc_component.hpp"
#include "radar_model/radar_components.hpp"
#include "sim/core/random.hpp"
#include "sim/truth/truth_component.hpp"
#include "tools/ground/scenario_load.hpp"
#include "tools/lgc-bench/logger.hpp"
#include "tools/lgc-bench/sequencer.hpp"
#include "tools/lgc-bench/summary.hpp"

namespace fs = std::filesystem;

namespace bench {

namespace {

// Files are written under a .partial name and renamed only when the run has finished, so a
// failed or interrupted run never leaves a directory that looks complete.
class OutputDir {
 public:
  explicit OutputDir(const std::string& dir) : dir_(dir) {
    if (dir_.empty()) return;
    std::error_code ec;
    fs::create_directories(dir_, ec);
    if (ec) throw std::runtime_error("cannot create the output directory " + dir_ + ": " + ec.message());
    for (const char* f : {"summary.json", "run.lcmlog", "scenario.resolved.yaml"}) fs::remove(fs::path(dir_) / f, ec);
  }
  ~OutputDir() {
    if (committed_ || dir_.empty()) return;
    std::error_code ec;
    for (const auto& p : partials_) fs::remove(p, ec);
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
    committed_ = true;
  }
  bool enabled() const { return !dir_.empty(); }

 private:
  std::string dir_;
  std::vector<std::string> partials_;
  bool committed_ = false;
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

// Starts `exe node NAME --scenario FILE` and returns its pid.
pid_t spawn_node(const std::string& exe, const std::string& node, const std::string& scenario_file) {
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    execl(exe.c_str(), exe.c_str(), "node", node.c_str(), "--scenario", scenario_file.c_str(), static_cast<char*>(nullptr));
    std::perror("exec lgc-bench node");
    _exit(127);
  }
  return pid;
}

// Every vehicle's sensors, built from the scenario's vehicle list (Scenario::vehicles()), in the
// order their outputs feed each other: all IMUs and rendezvous radars before the CDUs (which read
// the gimbals and the RR antenna in the same frame), then the AOTs and the landing radars.
std::vector<std::unique_ptr<sim::Component>> make_hardware(bus::Bus& b, const Scenario& sc) {
  std::vector<std::unique_ptr<sim::Component>> hw;
  const auto vehicles = sc.vehicles();
  using V = VehicleUnits;
  for (const V& v : vehicles)
    if (V::fitted(v.imu)) hw.push_back(std::make_unique<imu::ImuComponent>(b, *v.imu, sc.seed, v.prefix));
  for (const V& v : vehicles)
    if (V::fitted(v.rr)) hw.push_back(std::make_unique<radar::RrComponent>(b, *v.rr, sc.seed, v.prefix, v.target));
  for (const V& v : vehicles)
    if (V::fitted(v.cdu)) hw.push_back(std::make_unique<cdu::CduComponent>(b, *v.cdu, v.prefix, V::fitted(v.rr), sc.seed));
  for (const V& v : vehicles)
    if (V::fitted(v.aot)) hw.push_back(std::make_unique<imu::AotComponent>(b, *v.aot, sc.seed, v.prefix));
  for (const V& v : vehicles)
    if (V::fitted(v.lr)) hw.push_back(std::make_unique<radar::LrComponent>(b, *v.lr, sc.seed, v.prefix));
  return hw;
}

// The ascent is judged when the LGC flies P12 (summary.json `lem_ascent`).
AscentJudge ascent_judge(const Scenario& sc) {
  AscentJudge j;
  const auto& p = sc.lem.lgc.programs;
  j.enabled = sc.lem.lgc.enabled && std::find(p.begin(), p.end(), "p12") != p.end();
  if (!j.enabled) return j;
  const auto& a = sc.lem.lgc.ascent;
  if (a.targeting == "intercept" && sc.sim.csm.enabled) {
    j.t_arrival_s = a.t_arrival_s;
    j.r_aim_mci_m = a.r_aim_mci_m;
  }
  j.n_plane = a.n_plane;
  return j;
}

// One vehicle's computer on its vehicle's channels, with its pre-launch load filled from the
// scenario when asked (only the LEM's may ask: csm.cmc's check refuses it, and the LEM's check
// makes sure it has an IMU).
std::unique_ptr<lgc::LgcComponent> make_computer(bus::Bus& b, const Scenario& sc, const VehicleUnits& v) {
  lgc::LgcConfig cfg = *v.computer;
  cfg.bus.vehicle = v.prefix;
  if (cfg.load.from_scenario) ground::apply_scenario_load(cfg, sc.sim, v.imu->initial_q_sm_to_mci);
  // pointing_seed 0: the midcourse pointing-error draws follow the scenario seed (a Monte Carlo
  // draws them anew per run), on a stream of their own ("lem.lgc.rendezvous.pointing").
  auto& mc = cfg.rendezvous.midcourse;
  if (mc.pointing_seed == 0) {
    const std::string stream = std::string(v.key) + "." + v.computer_key + ".rendezvous.pointing";
    mc.pointing_seed = static_cast<int>(sim::derive_seed(sc.seed, stream) & 0x7fffffff);
  }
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
  OutputDir out(opt.out_dir);
  const std::string resolved = dump_scenario(sc);
  bus::Bus b(sc.bus.url());
  if (opt.on_bus) opt.on_bus(b);
  const bool multi_process = sc.bus.transport == "udpm";

  RunResult result;
  SummaryRecorder summary(b, sim::moon_profile(sc.sim.profile), sc.sim.lem.enabled, sc.sim.csm.enabled, ascent_judge(sc));
  std::unique_ptr<BusLogger> logger;
  if (out.enabled() && sc.log.enabled) logger = std::make_unique<BusLogger>(b, out.partial("run.lcmlog"), sc.log, sc.frame_ns());

  std::vector<sim::Component*> components;
  std::optional<Sequencer> sequencer;
  if (!sc.sequence.empty()) sequencer.emplace(b, sc.sequence, sc.frame_ns());

  // In a udpm run the truth (and the LGC, if flown) are processes of their own; in one process
  // they are components here, in the same order.
  std::vector<pid_t> children;
  std::string node_file;
  auto stop_children = [&] {
    for (pid_t c : children) kill(c, SIGTERM), waitpid(c, nullptr, 0);
    children.clear();
    if (!node_file.empty()) fs::remove(node_file);
  };
  std::unique_ptr<sim::TruthComponent> truth;
  std::vector<std::unique_ptr<lgc::LgcComponent>> computers;
  if (multi_process) {
    if (opt.self_exe.empty()) throw std::runtime_error("a udpm run needs the lgc-bench executable path");
    node_file = out.enabled() ? (fs::path(opt.out_dir) / "node-scenario.yaml").string()
                              : (fs::temp_directory_path() / ("lgcb-node-" + std::to_string(getpid()) + ".yaml")).string();
    std::ofstream(node_file) << resolved;
    for (const auto& node : sc.node_processes()) children.push_back(spawn_node(opt.self_exe, node, node_file));
  } else {
    truth = std::make_unique<sim::TruthComponent>(b, sc.sim, sc.seed, sc.frame_ns(), sc.frames(), sc.commanded_channels());
    components.push_back(truth.get());
  }
  std::vector<std::unique_ptr<sim::Component>> hardware;
  try {
    hardware = make_hardware(b, sc);
    if (!multi_process) computers = make_computers(b, sc);
  } catch (...) {
    stop_children();
    throw;
  }
  for (auto& h : hardware) components.push_back(h.get());
  for (auto& c : computers) components.push_back(c.get());
  if (sequencer) components.push_back(&*sequencer);
  components.push_back(&summary);

  Progress progress(opt.progress, sc);
  sim::LockstepOptions lo;
  lo.frames = sc.frames();
  lo.frame_ns = sc.frame_ns();
  lo.node = "main";
  lo.publish_acks = multi_process;
  // The main node reports what the other non-master processes (the LGC) sent: it waits for them.
  if (multi_process)
    for (const auto& n : sc.node_processes())
      if (n != "truth") lo.peer_nodes.push_back(n);
  lo.realtime_factor = sc.realtime;
  lo.stop_requested = [&summary] { return summary.impact_seen(); };
  lo.on_frame_done = [&progress, &opt](std::int64_t f) {
    progress.frame_done(f);
    if (opt.on_frame) opt.on_frame(f);
  };
  try {
    result.stats = sim::run_lockstep(b, components, lo);
  } catch (...) {
    stop_children();
    throw;
  }
  bool children_ok = true;
  for (pid_t c : children) {
    int status = 0;
    waitpid(c, &status, 0);
    children_ok = children_ok && WIFEXITED(status) && WEXITSTATUS(status) == 0;
  }
  children.clear();
  if (!node_file.empty()) fs::remove(node_file);
  if (!children_ok) throw std::runtime_error("a node process of the udpm run failed");

  nlohmann::ordered_json j;
  j["scenario"] = sc.name;
  j["seed"] = sc.seed;
  j["frame_ms"] = sc.frame_ms;
  j["frames"] = result.stats.frames;
  j["duration_s"] = result.stats.sim_s;
  const nlohmann::ordered_json truth_summary = summary.summary();
  for (const auto& [k, v] : truth_summary.items()) j[k] = v;
  result.summary = j;
  if (logger) {
    result.log_events = logger->events();
    logger->close();
  }
  if (out.enabled()) {
    out.write("scenario.resolved.yaml", resolved);
    out.write("summary.json", j.dump(2) + "\n");
    out.commit();
  }
  return result;
}

void run_node(const std::string& node, Scenario& sc) {
  bus::Bus b(sc.bus.url());
  sim::LockstepOptions lo;
  lo.frames = sc.frames();
  lo.frame_ns = sc.frame_ns();
  lo.node = node;
  if (node == "truth") {
    sim::TruthComponent truth(b, sc.sim, sc.seed, sc.frame_ns(), sc.frames(), sc.commanded_channels());
    // The frame master waits for every other process to finish each frame.
    lo.peer_nodes = {"main"};
    for (const auto& n : sc.node_processes())
      if (n != "truth") lo.peer_nodes.push_back(n);
    lo.stop_requested = [&truth] { return truth.impact(); };
    sim::run_lockstep(b, {&truth}, lo);
  } else {
    // A vehicle's computer, named by its key (lgc: the LEM's, cmc: the CSM's).
    std::string known = "truth";
    for (const VehicleUnits& v : sc.vehicles()) {
      if (!v.has_computer()) continue;
      known += std::string(", ") + v.computer_key;
      if (node != v.computer_key) continue;
      auto computer = make_computer(b, sc, v);
      lo.publish_acks = true;
      sim::run_lockstep(b, {computer.get()}, lo);
      return;
    }
    throw std::runtime_error("unknown node '" + node + "' (known: " + known + ")");
  }
}

}  // namespace bench
