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
};

// Keeps the last message seen on a channel and the frame it belongs to.
template <class M>
class Latest {
 public:
  Latest(bus::Bus& b, const std::string& channel) {
    b.subscribe<M>(channel, [this](const M& m) {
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
};

// Runs the node's components to the end of the run. Throws bus::Error on a stall.
LockstepStats run_lockstep(bus::Bus& bus, std::vector<Component*> components, const LockstepOptions& opt);

}  // namespace sim
