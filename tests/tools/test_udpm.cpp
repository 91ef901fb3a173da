// Multi-process (udpm) runs as issue 12 found them, each reproducer a regression test: the
// three transports give the same summary field for field; bus faults injected from the scenario
// are counted and cost what the interface would; another run's or a stranger's datagrams are
// dropped; a dead node is named with its PID and signal and the record is kept; SIGINT/SIGTERM
// stop at a frame boundary with everything written; the nodes die with their parent.
// These need the loopback multicast route (tools/setup.sh adds it; CI is root): without it
// they fail, they do not skip.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>

#include <lcm/lcm-cpp.hpp>
#include <nlohmann/json.hpp>

#include "sim/core/udpm_socket.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

struct Result {
  int code;
  std::string output;
};

Result bench(const std::string& args) {
  const std::string cmd = std::string(LGCB_BENCH_EXE) + " " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  char buf[4096];
  while (std::size_t n = std::fread(buf, 1, sizeof buf, p)) out.append(buf, n);
  const int status = pclose(p);
  return {WEXITSTATUS(status), out};
}

std::string scen(const std::string& name) { return std::string(LGCB_SOURCE_DIR) + "/scenarios/" + name; }

json read_json(const fs::path& p) {
  std::ifstream in(p);
  return json::parse(in);
}

// Every leaf of a summary by its path ("lem_ascent.miss_at_arrival_ft", "vehicles.LEM.final.r_mci_ft[0]").
void flatten(const json& j, const std::string& path, std::map<std::string, std::string>& out) {
  if (j.is_object()) {
    for (const auto& [k, v] : j.items()) flatten(v, path.empty() ? k : path + "." + k, out);
  } else if (j.is_array()) {
    for (std::size_t i = 0; i < j.size(); ++i) flatten(j[i], path + "[" + std::to_string(i) + "]", out);
  } else {
    out[path] = j.dump();
  }
}

// The fields that differ between two summaries (a key in one only counts as differing).
std::vector<std::string> differing(const json& a, const json& b) {
  std::map<std::string, std::string> fa, fb;
  flatten(a, "", fa);
  flatten(b, "", fb);
  std::vector<std::string> d;
  for (const auto& [k, v] : fa)
    if (!fb.count(k) || fb[k] != v) d.push_back(k + ": " + v + " vs " + (fb.count(k) ? fb[k] : "(none)"));
  for (const auto& [k, v] : fb)
    if (!fa.count(k)) d.push_back(k + ": (none) vs " + v);
  return d;
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (std::size_t i = 0; i < v.size() && i < 20; ++i) s += "  " + v[i] + "\n";
  return s;
}

// Each test on a port of its own (ctest -j2 runs two at once).
std::string url(int port) { return "--set 'bus.udpm_url=udpm://239.255.76.67:" + std::to_string(port) + "?ttl=0'"; }

json run_ok(const std::string& args, const std::string& out) {
  fs::remove_all(out);
  const Result r = bench("run " + args + " --out " + out + " --quiet");
  EXPECT_EQ(r.code, 0) << r.output;
  return read_json(fs::path(out) / "summary.json");
}

void expect_clean_bus(const json& s) {
  EXPECT_EQ(s["bus"]["dropped_total"], 0) << s["bus"].dump();
  EXPECT_TRUE(s["bus"]["steps_without_input"].empty()) << s["bus"].dump();
}

void same_on_three_transports(const std::string& args, const std::string& tag, int port) {
  const json m = run_ok(args, tag + "_memq");
  const json l = run_ok(args + " --transport lcm-memq", tag + "_lcmmemq");
  const json u = run_ok(args + " --transport udpm " + url(port), tag + "_udpm");
  const auto dl = differing(m, l), du = differing(m, u);
  EXPECT_TRUE(dl.empty()) << dl.size() << " fields differ memq vs lcm-memq:\n" << join(dl);
  EXPECT_TRUE(du.empty()) << du.size() << " fields differ memq vs udpm:\n" << join(du);
  expect_clean_bus(u);
}

// Shortened for the suite (a udpm frame costs about a millisecond on a loaded 2-core machine):
// Fig. 6.8 to 200 s (lift-off at 20 s, P12 steering the burn), the chain to 460 s (P12's whole
// ascent to injection at 442 s). tools/bench/bench_udpm runs both whole.
TEST(Transports, Fig6_8SameSummaryOnAllThree) {
  same_on_three_transports(scen("r446/fig6_8.yaml") + " --set duration_s=200", "fig6_8", 7801);
}

// An unpaced run bundles by default (BusConfig::url); bundle=0 sends LCM's own format, one LC02
// datagram a message, the one lcm-spy reads. How the bytes travel changes, not what arrives: the
// same run as memq, field for field.
TEST(Transports, Fig6_8UnbundledUdpmIsTheMemqRun) {
  const std::string args = scen("r446/fig6_8.yaml") + " --set duration_s=200";
  const json m = run_ok(args, "fig6_8b_memq");
  const json u = run_ok(args + " --transport udpm --set 'bus.udpm_url=udpm://239.255.76.67:7803?ttl=0&bundle=0'", "fig6_8b_udpm");
  const auto du = differing(m, u);
  EXPECT_TRUE(du.empty()) << du.size() << " fields differ memq vs udpm bundle=0:\n" << join(du);
  expect_clean_bus(u);
}

TEST(Transports, ChainSameSummaryOnAllThree) {
  same_on_three_transports(scen("r446/chain_fig7_34.yaml") + " --set duration_s=460", "chain", 7802);
}

// --- faults injected from the scenario, on channels between processes -------------------
// Fig. 6.8 to 40 s: the LEM lifts off at 20 s, so at frame 3000 (30 s) every PIPA message
// carries thrust pulses.
const std::string kAscent = scen("r446/fig6_8.yaml") + " --set duration_s=40 --transport udpm";

std::string fault(const std::string& channel, const std::string& kind, const std::string& extra = "") {
  return " --set 'bus.faults=[{channel: " + channel + ", kind: " + kind + ", frame: 3000" + extra + "}]'";
}

json counted(const json& s, const std::string& ch) { return s["bus"]["faults"].value(ch, json::object()); }

// The faulted runs are held to the same run without faults, on memq (the transports give the same
// summary, Transports.*). Each test makes its own: ctest runs the Faults tests in parallel
// processes, which must not share an output folder or a udpm port.
class Faults : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    clean_ = run_ok(scen("r446/fig6_8.yaml") + " --set duration_s=40", "faults_clean_" + name);
  }
  json clean_;
};

// A lost PIPA message is lost counts: the LGC's navigation moves off the clean run's. LEM_IMU
// goes from the truth's process (where the sensors run) to two readers, the LGC and the main
// process's logger: each counts what it lost, so every count is 2 for one injected fault.
TEST_F(Faults, DropOnLemImuIsLostCounts) {
  const json s = run_ok(kAscent + " " + url(7812) + fault("LEM_IMU", "drop"), "faults_drop");
  EXPECT_EQ(counted(s, "LEM_IMU").value("lost", 0), 2) << s["bus"].dump();
  EXPECT_EQ(s["bus"]["injected"]["LEM_IMU"]["drop"], 1);
  EXPECT_EQ(s["bus"]["steps_without_input"]["LEM_LGC"], 1);
  EXPECT_EQ(s["end_reason"], "duration");
  EXPECT_NE(s["lem_lgc"].dump(), clean_["lem_lgc"].dump());
  // A corrupted or a delayed message is the same loss: bytes for bytes the same run.
  const json c = run_ok(kAscent + " " + url(7813) + fault("LEM_IMU", "corrupt"), "faults_corrupt");
  EXPECT_EQ(counted(c, "LEM_IMU").value("corrupt", 0), 2) << c["bus"].dump();
  EXPECT_EQ(counted(c, "LEM_IMU").value("lost", 0), 0);
  EXPECT_EQ(c["lem_lgc"].dump(), s["lem_lgc"].dump());
  EXPECT_EQ(c["vehicles"].dump(), s["vehicles"].dump());
  const json d = run_ok(kAscent + " " + url(7814) + fault("LEM_IMU", "delay", ", delay_frames: 3"), "faults_delay");
  EXPECT_EQ(counted(d, "LEM_IMU").value("lost", 0), 2) << d["bus"].dump();
  EXPECT_EQ(counted(d, "LEM_IMU").value("stale", 0), 2) << d["bus"].dump();
  EXPECT_EQ(d["lem_lgc"].dump(), s["lem_lgc"].dump());
  // The runs above are bundled (unpaced): the fault takes one message out of its bundle. Sent
  // one message a datagram (bundle=0), the same loss.
  const json b = run_ok(kAscent + " --set 'bus.udpm_url=udpm://239.255.76.67:7817?ttl=0&bundle=0'" + fault("LEM_IMU", "drop"),
                        "faults_drop_unbundled");
  EXPECT_EQ(counted(b, "LEM_IMU").value("lost", 0), 2) << b["bus"].dump();
  EXPECT_EQ(b["lem_lgc"].dump(), s["lem_lgc"].dump());
  EXPECT_EQ(b["vehicles"].dump(), s["vehicles"].dump());
}

// A duplicate is recognised by its (frame, publisher, sequence) and a reordered pair put back:
// the run is the clean one. LEM_EFFECTORS (from the LGC) is read by the truth and by the main
// process's logger: each counts the duplicates; so is LEM_IMU (from the truth's process, where
// the sensors run) by the LGC and the logger.
TEST_F(Faults, DuplicateAndReorderCostNothing) {
  const json u = run_ok(kAscent + " " + url(7815) + fault("LEM_EFFECTORS", "duplicate", ", count: 100"), "faults_dup");
  EXPECT_EQ(counted(u, "LEM_EFFECTORS").value("duplicate", 0), 200) << u["bus"].dump();
  const json r = run_ok(kAscent + " " + url(7816) + fault("LEM_IMU", "reorder", ", count: 50, every: 7"), "faults_reorder");
  EXPECT_EQ(counted(r, "LEM_IMU").value("reordered", 0), 100) << r["bus"].dump();
  EXPECT_EQ(u["bus"]["dropped_total"], 200);  // the second copies
  EXPECT_EQ(r["bus"]["dropped_total"], 0);    // put back in order, nothing dropped
  for (const json* s : {&u, &r}) {
    EXPECT_EQ((*s)["lem_lgc"].dump(), clean_["lem_lgc"].dump());
    EXPECT_EQ((*s)["vehicles"].dump(), clean_["vehicles"].dump());
  }
}

// Fault injection is a property of the network: a one-process run refuses it (exit 2, named key).
TEST(FaultConfig, NeedsUdpm) {
  const Result r = bench("run " + scen("r446/fig6_8.yaml") + " --set duration_s=1 --quiet" + fault("LEM_IMU", "drop"));
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("bus.faults"), std::string::npos) << r.output;
  const Result k = bench("run " + scen("r446/fig6_8.yaml") + " --set duration_s=1 --quiet --transport udpm" +
                         " --set 'bus.faults=[{channel: LEM_IMU, kind: explode}]'");
  EXPECT_EQ(k.code, 2) << k.output;
  EXPECT_NE(k.output.find("bus.faults[0].kind"), std::string::npos) << k.output;
}

// --- isolation ---------------------------------------------------------------------------

pid_t spawn_bench(const std::string& args, const std::string& log) {
  const pid_t pid = fork();
  if (pid == 0) {
    const std::string cmd = "exec " + std::string(LGCB_BENCH_EXE) + " " + args + " > " + log + " 2>&1";
    execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  return pid;
}

std::vector<pid_t> children_of(pid_t parent) {
  std::vector<pid_t> out;
  for (const auto& e : fs::directory_iterator("/proc")) {
    const std::string name = e.path().filename();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream st(e.path() / "stat");
    std::string s;
    std::getline(st, s);
    const auto rp = s.rfind(')');
    if (rp == std::string::npos) continue;
    std::istringstream rest(s.substr(rp + 2));
    char state;
    pid_t ppid;
    rest >> state >> ppid;
    if (ppid == parent && state != 'Z') out.push_back(std::stoi(name));
  }
  return out;
}

std::string cmdline(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/cmdline");
  std::string s((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (auto& c : s)
    if (c == '\0') c = ' ';
  return s;
}

// Alive: exists and is not a zombie (a killed orphan waits for init to reap it).
bool alive(pid_t pid) {
  std::ifstream st("/proc/" + std::to_string(pid) + "/stat");
  std::string s;
  if (!std::getline(st, s)) return false;
  const auto rp = s.rfind(')');
  return rp != std::string::npos && rp + 2 < s.size() && s[rp + 2] != 'Z';
}

// Waits (up to 20 s) for the run's node process named `node` and returns its pid.
pid_t wait_for_node(pid_t run, const std::string& node) {
  for (int i = 0; i < 2000; ++i) {
    for (pid_t c : children_of(run))
      if (cmdline(c).find(" node " + node + " ") != std::string::npos) return c;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return -1;
}

// Waits up to timeout_s for pid; returns its status, or -1 (then kills it).
int wait_exit(pid_t pid, double timeout_s) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < until) {
    int status = 0;
    if (waitpid(pid, &status, WNOHANG) == pid) return status;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  kill(pid, SIGKILL);
  waitpid(pid, nullptr, 0);
  return -1;
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Two runs on one URL: the second refuses to start while the first is live, the first is
// undisturbed; garbage datagrams on the channels a run reads are dropped and counted.
TEST(Isolation, LiveUrlRefusedAndStrangersDropped) {
  const std::string u = url(7821);
  fs::remove_all("iso_a");
  // Paced at 10x (4 s of wall time), so that it is still live when the second run starts and the
  // strangers' datagrams come: unpaced, its 40 s take a third of a second.
  const pid_t a = spawn_bench("run " + kAscent + " " + u + " --realtime 10 --out iso_a --quiet", "iso_a.txt");
  ASSERT_GT(wait_for_node(a, "lgc"), 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const Result b = bench("run " + kAscent + " " + u + " --out iso_b --quiet");
  EXPECT_EQ(b.code, 1) << b.output;
  EXPECT_NE(b.output.find("another bench run is live"), std::string::npos) << b.output;
  {
    bus::UdpmSocket s("udpm://239.255.76.67:7821?ttl=0");
    const std::uint8_t junk[40] = {9, 9, 9, 9, 9, 9, 9, 9, 1, 2, 3};
    for (const char* ch : {"LEM_IMU", "FRAME_CLOCK", "LEM_RR_DATA", "CSM_TRUTH"}) s.queue(ch, junk, sizeof junk);
    s.flush();
  }
  const int st = wait_exit(a, 120);
  ASSERT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) == 0) << read_text("iso_a.txt");
  const json s = read_json("iso_a/summary.json");
  for (const char* ch : {"LEM_IMU", "FRAME_CLOCK", "LEM_RR_DATA", "CSM_TRUTH"})
    EXPECT_GE(counted(s, ch).value("foreign", 0), 1) << ch << " " << s["bus"].dump();
  EXPECT_TRUE(s["bus"]["steps_without_input"].empty());
  const json clean = run_ok(scen("r446/fig6_8.yaml") + " --set duration_s=40", "iso_memq");
  EXPECT_EQ(s["lem_lgc"].dump(), clean["lem_lgc"].dump());
  EXPECT_EQ(s["vehicles"].dump(), clean["vehicles"].dump());
}

// --- dead peers, stop signals --------------------------------------------------------------

void kill_node_is_named(const std::string& node, int port) {
  const std::string out = "dead_" + node;
  fs::remove_all(out);
  const pid_t run = spawn_bench("run " + scen("r446/fig6_8.yaml") + " --transport udpm " + url(port) + " --out " + out, out + ".txt");
  const pid_t victim = wait_for_node(run, node);
  ASSERT_GT(victim, 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  kill(victim, SIGKILL);
  const auto t0 = std::chrono::steady_clock::now();
  const int st = wait_exit(run, 15);
  const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::string text = read_text(out + ".txt");
  ASSERT_NE(st, -1) << "the run did not end: " << text;
  EXPECT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) == 1) << text;
  EXPECT_NE(text.find("node '" + node + "' (pid " + std::to_string(victim) + ") was killed by signal 9 (KILL)"), std::string::npos) << text;
  EXPECT_LT(took, 10.0) << "named after " << took << " s (the stall timeout is 10 s)";
  const json s = read_json(fs::path(out) / "summary.json");
  EXPECT_EQ(s["end_reason"], "peer_died");
  EXPECT_GT(s["frames"].get<int>(), 0);
  EXPECT_TRUE(fs::exists(fs::path(out) / "scenario.resolved.yaml"));
  EXPECT_GT(fs::file_size(fs::path(out) / "run.lcmlog"), 0u);
  EXPECT_TRUE(children_of(run).empty());
}

TEST(Peers, KilledTruthIsNamed) { kill_node_is_named("truth", 7831); }
TEST(Peers, KilledLgcIsNamed) { kill_node_is_named("lgc", 7832); }

TEST(Peers, NodesDieWithTheirParent) {
  const pid_t run = spawn_bench("run " + scen("r446/fig6_8.yaml") + " --transport udpm " + url(7833) + " --quiet", "orphans.txt");
  const pid_t truth = wait_for_node(run, "truth"), lgc = wait_for_node(run, "lgc");
  ASSERT_GT(truth, 0);
  ASSERT_GT(lgc, 0);
  kill(run, SIGKILL);
  waitpid(run, nullptr, 0);
  bool gone = false;
  for (int i = 0; i < 200 && !gone; ++i) {
    gone = !alive(truth) && !alive(lgc);
    if (!gone) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_TRUE(gone) << "node processes outlived their parent by 2 s";
}

// The log of an interrupted run reads to its end: every event whole, the last one in the
// summary's last frame's time or before.
std::int64_t log_events(const fs::path& p, std::int64_t& last_us) {
  lcm::LogFile log(p.string(), "r");
  if (!log.good()) return -1;
  std::int64_t n = 0;
  while (const lcm::LogEvent* e = log.readNextEvent()) {
    ++n;
    last_us = e->timestamp;
  }
  return n;
}

void interrupt_stops_at_boundary(const std::string& transport, int sig, int port) {
  const std::string out = "stop_" + transport + "_" + std::to_string(sig);
  fs::remove_all(out);
  const pid_t run = spawn_bench("run " + scen("r446/fig6_8.yaml") + " --transport " + transport + " " + url(port) +
                                    " --set log.periodic_every_n_frames=1 --realtime 20 --out " + out,
                                out + ".txt");
  if (transport == "udpm") {
    ASSERT_GT(wait_for_node(run, "lgc"), 0);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  kill(run, sig);
  const int st = wait_exit(run, 10);
  const std::string text = read_text(out + ".txt");
  ASSERT_NE(st, -1) << text;
  EXPECT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) == 130) << text;
  const json s = read_json(fs::path(out) / "summary.json");
  EXPECT_EQ(s["end_reason"], "interrupted");
  const std::int64_t frames = s["frames"].get<std::int64_t>();
  EXPECT_GT(frames, 10);
  EXPECT_LT(frames, 341001);
  EXPECT_TRUE(s.contains("vehicles"));
  EXPECT_TRUE(fs::exists(fs::path(out) / "scenario.resolved.yaml"));
  std::int64_t last_us = -1;
  EXPECT_GT(log_events(fs::path(out) / "run.lcmlog", last_us), frames);
  EXPECT_EQ(last_us, (frames - 1) * 10'000) << "the log ends at the summary's last frame";
  EXPECT_TRUE(children_of(run).empty());
}

TEST(Stop, SigintEndsAtAFrameBoundaryMemq) { interrupt_stops_at_boundary("memq", SIGINT, 7841); }
TEST(Stop, SigtermEndsAtAFrameBoundaryUdpm) { interrupt_stops_at_boundary("udpm", SIGTERM, 7842); }

// The second signal is for a stop that cannot come: the truth node is stopped (SIGSTOP), so the
// main process waits at a frame no boundary follows; the first SIGINT is noted, the second
// aborts at once, kills the nodes and keeps the partial log.
TEST(Stop, SecondSignalAbortsAtOnce) {
  fs::remove_all("stop_twice");
  const pid_t run = spawn_bench("run " + scen("r446/fig6_8.yaml") + " --transport udpm " + url(7843) + " --out stop_twice",
                                "stop_twice.txt");
  const pid_t truth = wait_for_node(run, "truth"), lgc = wait_for_node(run, "lgc");
  ASSERT_GT(truth, 0);
  ASSERT_GT(lgc, 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  kill(truth, SIGSTOP);
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  kill(run, SIGINT);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  EXPECT_EQ(waitpid(run, nullptr, WNOHANG), 0) << "the first signal waits for a frame boundary";
  kill(run, SIGINT);
  const int st = wait_exit(run, 2);
  ASSERT_NE(st, -1) << read_text("stop_twice.txt");
  EXPECT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) == 128 + SIGINT) << st;
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  EXPECT_FALSE(alive(lgc)) << "the LGC node outlived the abort";
  EXPECT_FALSE(alive(truth)) << "the truth node outlived the abort";
  EXPECT_TRUE(fs::exists("stop_twice/run.lcmlog.partial"));  // kept, never deleted
}

// Monte Carlo over udpm: two runs at once, each on its own port, each the memq run of its seed.
TEST(MonteCarlo, UdpmRunsAreTheMemqRuns) {
  const std::string args = scen("r446/fig6_8.yaml") + " --runs 2 --jobs 2 --set duration_s=30";
  fs::remove_all("mc_memq");
  fs::remove_all("mc_udpm");
  const Result m = bench("montecarlo " + args + " --out mc_memq");
  ASSERT_EQ(m.code, 0) << m.output;
  const Result u = bench("montecarlo " + args + " --set bus.transport=udpm " + url(7850) + " --out mc_udpm");
  ASSERT_EQ(u.code, 0) << u.output;
  for (const char* r : {"run_0000", "run_0001"}) {
    const auto d = differing(read_json(fs::path("mc_memq") / r / "summary.json"), read_json(fs::path("mc_udpm") / r / "summary.json"));
    EXPECT_TRUE(d.empty()) << r << ":\n" << join(d);
  }
}

}  // namespace
