#pragma once
// Lockstep: components advance frame by frame, each only when its inputs for that frame have
// arrived, so a run is bit-reproducible and the same over every transport.
//
// One process hosts a Node: an ordered list of components (sensors before the computer before
// the effectors, as Trick orders its job classes). The frame master (the truth simulation)
// publishes FRAME_CLOCK and the truth at the start of frame k; the other components step on
// their inputs; the master steps frame k+1 once the effector commands of frame k and the
// FRAME_ACK of every other node have arrived.
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "sim/core/bus.hpp"
#include "sim/core/time.hpp"

namespace sim {

class Component {
 public:
  virtual ~Component() = default;
  virtual std::string_view name() const = 0;
  // True once everything this component needs to compute `frame` has arrived.
  virtual bool ready(std::int64_t frame) const = 0;
  // Computes frame `frame` and publishes its outputs.
  virtual void step(std::int64_t frame) = 0;
  // A component of another process of the run, holding its place in the lockstep order
  // (sim::Remote): its messages arrive over the bus as groups, one per frame.
  virtual bool remote() const { return false; }
  // Publishes nothing ever (a recorder): other processes wait for its steps only
  // bus::kSinkLagFrames behind their own, so it works beside them, off the frame's critical path.
  virtual bool sink() const { return false; }
};

// The place of a component hosted by another process (`process`) of a multi-process run.
class Remote final : public Component {
 public:
  Remote(std::string name, std::string process, bool sink = false)
      : name_(std::move(name)), process_(std::move(process)), sink_(sink) {}
  std::string_view name() const override { return name_; }
  bool ready(std::int64_t) const override { return false; }
  void step(std::int64_t) override {}
  bool remote() const override { return true; }
  bool sink() const override { return sink_; }
  const std::string& process() const { return process_; }

 private:
  std::string name_, process_;
  bool sink_;
};

// Keeps the last message seen on a channel and the frame it belongs to. Within a lockstep a
// per-frame message is delivered in the frame it was published for: one whose own frame field
// is older than the bus's frame is stale, one that is later is out of range; both are dropped
// and counted on the channel (a lost or late message leaves the previous one in place).
template <class M>
class Latest {
 public:
  Latest(bus::Bus& b, const std::string& channel) {
    b.subscribe<M>(channel, [this, &b, channel](const M& m) {
      const std::int64_t now = b.frame();
      if (now >= 0 && m.frame != now) {
        b.count_fault(channel, m.frame < now ? bus::Fault::stale : bus::Fault::out_of_range);
        return;
      }
      msg_ = m;
      frame_ = m.frame;
    });
  }
  bool has(std::int64_t frame) const { return frame_ >= frame; }
  std::int64_t frame() const { return frame_; }
  const M& msg() const { return msg_; }

 private:
  M msg_{};
  std::int64_t frame_ = -1;
};

struct LockstepStats {
  std::int64_t frames = 0;
  double wall_s = 0.0;
  double sim_s = 0.0;
  std::int64_t overruns = 0;   // paced mode: frames that finished after their wall-clock slot
  double worst_lag_s = 0.0;    // paced mode: largest lateness of a frame
  double late_p99_s = 0.0;     // paced mode: 99th percentile of the frames' lateness (0 if on time)
  bool interrupted = false;    // ended early by LockstepOptions::interrupted
  // Multi-process: steps a component took without its inputs (a lost message), by component.
  std::vector<std::pair<std::string, std::int64_t>> steps_without_input;
};

struct LockstepOptions {
  std::int64_t frames = 0;                 // frames to run: 0 .. frames-1
  time_ns frame_ns = kDefaultFrameNs;
  std::string node = "main";
  std::vector<std::string> peer_nodes;     // the other nodes whose FRAME_ACK the master waits for
  bool publish_acks = false;               // this node's FRAME_ACK is awaited by another process
  double realtime_factor = 0.0;            // 0: as fast as possible; 1.0: wall-clock real time
  int stall_timeout_ms = 10'000;           // a multi-process run with no progress for this long fails
  std::function<bool()> stop_requested;    // e.g. the truth reported a surface impact
  std::function<void(std::int64_t frame)> on_frame_done;  // progress display, after each frame
  // Checked at every frame boundary: true ends the run there (a signal asked for a stop).
  std::function<bool()> interrupted;
  // Called while a multi-process node waits for input (every kPollMs): throws if a peer process
  // died (the runner names it).
  std::function<void()> check_peers;
};

// How often a waiting multi-process node looks at its peers and its stall clock.
constexpr int kPollMs = 20;

// Runs the node's components to the end of the run. Throws bus::Error on a stall.
//
// On a framed bus (udpm) the components are the whole run's lockstep order, those of other
// processes as sim::Remote. The rule: frame k of component i is computed after, and only from,
// every message published by components before i at frame k and by every component at frames
// before k, delivered in that order: exactly what a one-process run delivers. A remote
// component's messages of frame k are held until its marker is in (it lists them) and then
// delivered at its place; a component whose ready() is false there (an input was lost) steps
// anyway, as hardware would, and is counted. The frame master (the process hosting the first
// component) starts once every other process has said hello. A process that stops (end of
// run, stop condition, interrupt) after frame k tells the others, which stop there too.
LockstepStats run_lockstep(bus::Bus& bus, std::vector<Component*> components, const LockstepOptions& opt);

}  // namespace sim
