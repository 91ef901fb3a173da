#include "tools/lgc-bench/nodes.hpp"

#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <thread>

namespace bench {

std::string describe_exit(int status) {
  if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    const char* abbrev = sigabbrev_np(sig);
    return "was killed by signal " + std::to_string(sig) + " (" + (abbrev ? abbrev : "?") + ")";
  }
  if (WIFEXITED(status)) return "exited with status " + std::to_string(WEXITSTATUS(status));
  return "ended (status " + std::to_string(status) + ")";
}

void NodeProcesses::spawn(const std::string& exe, const std::string& name, const std::vector<std::string>& args) {
  std::vector<std::string> argv_s = {exe, "node", name};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t parent = getpid();
  std::fflush(nullptr);
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("fork failed: " + std::string(std::strerror(errno)));
  if (pid == 0) {
    // Dies with the parent, even if the parent is killed outright; the parent may already be
    // gone between fork and prctl.
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (getppid() != parent) _exit(1);
    signal(SIGINT, SIG_IGN);
    signal(SIGTERM, SIG_DFL);
    execv(exe.c_str(), argv.data());
    std::perror("exec lgc-bench node");
    _exit(127);
  }
  nodes_.push_back({name, pid});
  StopSignals::watch_child(pid);
}

void NodeProcesses::reap(Node& n, int status) {
  n.done = true;
  n.status = status;
}

void NodeProcesses::check() {
  for (auto& n : nodes_) {
    if (n.done) continue;
    int status = 0;
    if (waitpid(n.pid, &status, WNOHANG) == n.pid) {
      reap(n, status);
      if (!(WIFEXITED(status) && WEXITSTATUS(status) == 0))
        throw PeerDied("node '" + n.name + "' (pid " + std::to_string(n.pid) + ") " + describe_exit(status), n.name, n.pid);
    }
  }
}

void NodeProcesses::wait_all(int timeout_ms) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
  for (;;) {
    check();
    bool all = true;
    for (const auto& n : nodes_) all = all && n.done;
    if (all) return;
    if (std::chrono::steady_clock::now() > deadline) {
      for (auto& n : nodes_)
        if (!n.done) {
          kill(n.pid, SIGKILL);
          int status = 0;
          waitpid(n.pid, &status, 0);
          reap(n, status);
          throw PeerDied("node '" + n.name + "' (pid " + std::to_string(n.pid) + ") did not finish within " +
                             std::to_string(timeout_ms) + " ms of the run's end (killed)",
                         n.name, n.pid);
        }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
}

void NodeProcesses::kill_all() {
  for (auto& n : nodes_) {
    if (n.done) continue;
    kill(n.pid, SIGKILL);
    int status = 0;
    waitpid(n.pid, &status, 0);
    reap(n, status);
  }
  nodes_.clear();
  StopSignals::forget_children();
}

namespace {
std::atomic<int> g_signals{0};
constexpr int kMaxChildren = 16;
volatile pid_t g_children[kMaxChildren] = {};
struct sigaction g_old_int{}, g_old_term{};

void on_stop_signal(int sig) {
  if (g_signals.fetch_add(1) == 0) return;  // the first: stop at the next frame boundary
  // The second: now. Only async-signal-safe calls here.
  for (int i = 0; i < kMaxChildren; ++i)
    if (g_children[i] > 0) kill(g_children[i], SIGKILL);
  _exit(128 + sig);
}
}  // namespace

StopSignals::StopSignals() {
  g_signals = 0;
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, &g_old_int);
  sigaction(SIGTERM, &sa, &g_old_term);
}

StopSignals::~StopSignals() {
  sigaction(SIGINT, &g_old_int, nullptr);
  sigaction(SIGTERM, &g_old_term, nullptr);
  forget_children();
}

bool StopSignals::requested() { return g_signals.load() > 0; }

void StopSignals::watch_child(pid_t pid) {
  for (int i = 0; i < kMaxChildren; ++i)
    if (g_children[i] <= 0) {
      g_children[i] = pid;
      return;
    }
}

void StopSignals::forget_children() {
  for (int i = 0; i < kMaxChildren; ++i) g_children[i] = 0;
}

}  // namespace bench
