#include "sim/core/lockstep.hpp"

#include <chrono>
#include <thread>
#include <unordered_map>

#include "lgcb/frame_ack_t.hpp"

namespace sim {

namespace {
constexpr const char* kAckChannel = "FRAME_ACK";
}

LockstepStats run_lockstep(bus::Bus& bus, std::vector<Component*> components, const LockstepOptions& opt) {
  using clock = std::chrono::steady_clock;
  LockstepStats stats;
  std::vector<std::int64_t> next(components.size(), 0);

  // Frame k of any local component waits for every peer node's FRAME_ACK of frame k-1: on the
  // truth's node that is what holds the frame master to the slowest process.
  std::unordered_map<std::string, std::int64_t> acked;
  for (const auto& p : opt.peer_nodes) acked[p] = -2;  // -1 is a peer's hello before frame 0
  if (!opt.peer_nodes.empty()) {
    bus.subscribe<lgcb::frame_ack_t>(kAckChannel, [&acked](const lgcb::frame_ack_t& a) {
      auto it = acked.find(a.node);
      if (it != acked.end() && a.frame > it->second) it->second = a.frame;
    });
  }
  auto peers_done = [&](std::int64_t frame) {
    for (const auto& [_, f] : acked)
      if (f < frame) return false;
    return true;
  };

  lgcb::frame_ack_t ack{};
  ack.node = opt.node;
  const auto t0 = clock::now();
  auto last_progress = t0;
  std::int64_t done_frames = 0;  // frames every local component has finished

  while (done_frames < opt.frames) {
    bool progressed = false;
    for (std::size_t i = 0; i < components.size(); ++i) {
      Component* c = components[i];
      // A component may run at most one frame ahead of the slowest local one, and frame k+1 of
      // anything waits for the peers to finish frame k.
      while (next[i] < opt.frames && next[i] <= done_frames && peers_done(next[i] - 1) &&
             c->ready(next[i])) {
        c->step(next[i]);
        ++next[i];
        bus.deliver();
        progressed = true;
      }
    }
    std::int64_t min_next = opt.frames;
    for (auto n : next) min_next = std::min(min_next, n);
    while (done_frames < min_next) {
      if (opt.publish_acks) {
        ack.frame = done_frames;
        ack.t_ns = done_frames * opt.frame_ns;
        bus.publish(kAckChannel, ack);
      }
      if (opt.on_frame_done) opt.on_frame_done(done_frames);
      ++done_frames;
      if (opt.realtime_factor > 0.0) {
        const double due_s = static_cast<double>(done_frames) * to_seconds(opt.frame_ns) / opt.realtime_factor;
        const double now_s = std::chrono::duration<double>(clock::now() - t0).count();
        if (now_s > due_s) {
          ++stats.overruns;
          stats.worst_lag_s = std::max(stats.worst_lag_s, now_s - due_s);
        } else {
          std::this_thread::sleep_until(t0 + std::chrono::duration_cast<clock::duration>(std::chrono::duration<double>(due_s)));
        }
      }
      if (opt.stop_requested && opt.stop_requested()) {
        stats.frames = done_frames;
        goto finished;
      }
    }
    if (progressed) {
      if (!bus.in_process()) last_progress = clock::now();  // only a multi-process run can stall
      continue;
    }
    if (bus.in_process()) {
      if (bus.deliver() > 0) continue;
      throw bus::Error("lockstep: no component can advance at frame " + std::to_string(done_frames) +
                       " (a component waits for an input nobody publishes)");
    }
    // Before frame 0 a non-master node says hello (an ack of frame -1) until the master starts:
    // a udpm message sent before a peer subscribed is lost, so it is repeated.
    if (done_frames == 0 && opt.publish_acks) {
      ack.frame = -1;
      ack.t_ns = 0;
      bus.publish(kAckChannel, ack);
    }
    if (bus.wait_and_deliver(50) == 0 &&
        clock::now() - last_progress > std::chrono::milliseconds(opt.stall_timeout_ms))
      throw bus::Error("lockstep: node '" + opt.node + "' stalled at frame " + std::to_string(done_frames) +
                       ": no input for " + std::to_string(opt.stall_timeout_ms) + " ms");
  }
  stats.frames = done_frames;
  // Everything a peer published in the last frame is in before this node reports the run.
  while (!peers_done(opt.frames - 1)) {
    if (bus.wait_and_deliver(50) == 0 && clock::now() - last_progress > std::chrono::milliseconds(opt.stall_timeout_ms))
      throw bus::Error("lockstep: node '" + opt.node + "' stalled waiting for the peers' last frame");
  }
finished:
  stats.wall_s = std::chrono::duration<double>(clock::now() - t0).count();
  // The last frame starts at the final state: frames-1 frame lengths of sim time were covered.
  stats.sim_s = to_seconds((stats.frames > 0 ? stats.frames - 1 : 0) * opt.frame_ns);
  return stats;
}

}  // namespace sim
