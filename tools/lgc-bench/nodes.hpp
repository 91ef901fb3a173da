#pragma once
// The processes of a multi-process (udpm) run, seen from the main process: started with the
// run's identity, dying with their parent (PR_SET_PDEATHSIG), named with their PID and signal
// when they die; and the run's stop signals (SIGINT, SIGTERM: stop at the next frame boundary;
// a second one: kill the children and exit at once).
#include <sys/types.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace bench {

// A node process ended before the run did: "node 'truth' (pid 1234) was killed by signal 9 (KILL)".
class PeerDied : public std::runtime_error {
 public:
  PeerDied(const std::string& what, std::string node, pid_t pid) : std::runtime_error(what), node(std::move(node)), pid(pid) {}
  std::string node;
  pid_t pid;
};

// "exited with status 1", "was killed by signal 9 (KILL)".
std::string describe_exit(int status);

class NodeProcesses {
 public:
  NodeProcesses() = default;
  NodeProcesses(const NodeProcesses&) = delete;
  NodeProcesses& operator=(const NodeProcesses&) = delete;
  ~NodeProcesses() { kill_all(); }

  // Starts `exe node NAME args...`: it dies if this process dies, and ignores SIGINT (a Ctrl-C
  // reaches the whole process group; this process stops the run).
  void spawn(const std::string& exe, const std::string& name, const std::vector<std::string>& args);
  // Throws PeerDied if a node has died (a signal or a non-zero exit); a node that exited 0 has
  // finished its part of the run.
  void check();
  // Waits up to timeout_ms for every node to exit; throws PeerDied for the first that failed or
  // did not exit in time (it is killed).
  void wait_all(int timeout_ms);
  // Kills (SIGKILL) and reaps every node still running.
  void kill_all();

 private:
  struct Node {
    std::string name;
    pid_t pid;
    bool done = false;
    int status = 0;
  };
  void reap(Node& n, int status);
  std::vector<Node> nodes_;
};

// Installs the run's SIGINT/SIGTERM handlers for its lifetime (the previous ones are restored).
class StopSignals {
 public:
  StopSignals();
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;
  static bool requested();
  // The second signal kills these (async-signal-safe: a fixed table).
  static void watch_child(pid_t pid);
  static void forget_children();
};

}  // namespace bench
