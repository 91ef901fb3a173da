#include "sim/core/lockstep.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <thread>
#include <unordered_map>

#include "lgcb/frame_ack_t.hpp"

namespace sim {

namespace {
constexpr const char* kAckChannel = "FRAME_ACK";
using clock = std::chrono::steady_clock;

// Paced mode: each frame's lateness against its wall-clock slot (the worst, the count of late
// frames, the 99th percentile).
class Pacer {
 public:
  explicit Pacer(const LockstepOptions& opt) : opt_(opt) {}
  void start() { t0_ = clock::now(); }
  void frame_done(std::int64_t done_frames, LockstepStats& stats) {
    if (opt_.realtime_factor <= 0.0) return;
    const double due_s = static_cast<double>(done_frames) * to_seconds(opt_.frame_ns) / opt_.realtime_factor;
    const double now_s = std::chrono::duration<double>(clock::now() - t0_).count();
    if (now_s > due_s) {
      ++stats.overruns;
      stats.worst_lag_s = std::max(stats.worst_lag_s, now_s - due_s);
      late_.push_back(static_cast<float>(now_s - due_s));
    } else {
      late_.push_back(0.0f);
      std::this_thread::sleep_until(t0_ + std::chrono::duration_cast<clock::duration>(std::chrono::duration<double>(due_s)));
    }
  }
  void finish(LockstepStats& stats) {
    if (late_.empty()) return;
    const std::size_t k = std::min(late_.size() - 1, static_cast<std::size_t>(0.99 * static_cast<double>(late_.size())));
    std::nth_element(late_.begin(), late_.begin() + static_cast<std::ptrdiff_t>(k), late_.end());
    stats.late_p99_s = late_[k];
  }

 private:
  const LockstepOptions& opt_;
  clock::time_point t0_ = clock::now();
  std::vector<float> late_;
};

LockstepStats run_framed(bus::Bus& bus, const std::vector<Component*>& components, const LockstepOptions& opt);

}  // namespace

LockstepStats run_lockstep(bus::Bus& bus, std::vector<Component*> components, const LockstepOptions& opt) {
  if (bus.framed()) return run_framed(bus, components, opt);
  LockstepStats stats;
  Pacer pacer(opt);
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
  pacer.start();
  std::int64_t done_frames = 0;  // frames every local component has finished

  const bool in_process = bus.in_process();
  while (done_frames < opt.frames) {
    bool progressed = false;
    std::int64_t min_next = opt.frames;
    for (std::size_t i = 0; i < components.size(); ++i) {
      Component* c = components[i];
      // A component may run at most one frame ahead of the slowest local one (so at most one
      // step a pass: done_frames moves only after the pass), and frame k+1 of anything waits
      // for the peers to finish frame k.
      std::int64_t& k = next[i];
      if (k < opt.frames && k <= done_frames && peers_done(k - 1) && c->ready(k)) {
        // One process, one queue: a message is delivered in the frame it was published in.
        if (in_process) bus.set_frame(k, opt.frame_ns);
        c->step(k);
        ++k;
        bus.deliver();
        progressed = true;
      }
      min_next = std::min(min_next, k);
    }
    while (done_frames < min_next) {
      if (opt.publish_acks) {
        ack.frame = done_frames;
        ack.t_ns = done_frames * opt.frame_ns;
        bus.publish(kAckChannel, ack);
      }
      if (opt.on_frame_done) opt.on_frame_done(done_frames);
      ++done_frames;
      pacer.frame_done(done_frames, stats);
      if (opt.interrupted && opt.interrupted()) stats.interrupted = true;
      if (stats.interrupted || (opt.stop_requested && opt.stop_requested())) {
        stats.frames = done_frames;
        goto finished;
      }
    }
    if (progressed) {
      if (!in_process) last_progress = clock::now();  // only a multi-process run can stall
      continue;
    }
    if (in_process) {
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
  pacer.finish(stats);
  stats.wall_s = std::chrono::duration<double>(clock::now() - t0).count();
  // The last frame starts at the final state: frames-1 frame lengths of sim time were covered.
  stats.sim_s = to_seconds((stats.frames > 0 ? stats.frames - 1 : 0) * opt.frame_ns);
  return stats;
}

namespace {

// The framed lockstep (bus.framed(): udpm). See lockstep.hpp for the rule.
LockstepStats run_framed(bus::Bus& bus, const std::vector<Component*>& components, const LockstepOptions& opt) {
  LockstepStats stats;
  Pacer pacer(opt);
  const int n = static_cast<int>(components.size());
  std::vector<std::string> peers;  // the other processes of the run
  for (const Component* c : components)
    if (c->remote()) {
      const std::string& p = static_cast<const Remote*>(c)->process();
      if (std::find(peers.begin(), peers.end(), p) == peers.end()) peers.push_back(p);
    }
  const bool master = n > 0 && !components[0]->remote();
  std::vector<std::int64_t> unready(static_cast<std::size_t>(n), 0);
  const auto t_start = clock::now();
  auto last_progress = t_start;
  auto last_peer_check = t_start;
  std::string waiting_for;

  // One round of waiting for input: send what is queued, block for a datagram (up to kPollMs),
  // look at the peers now and then, and give up after the stall timeout.
  double t_wait = 0, t_step = 0;
  std::int64_t n_wait = 0;
  auto wait = [&](std::int64_t frame) {
    const auto w0 = clock::now();
    ++n_wait;
    if (bus.receive(kPollMs) > 0) last_progress = clock::now();
    t_wait += std::chrono::duration<double>(clock::now() - w0).count();
    const auto now = clock::now();
    if (opt.check_peers && now - last_peer_check >= std::chrono::milliseconds(kPollMs)) {
      last_peer_check = now;
      opt.check_peers();
    }
    if (now - last_progress > std::chrono::milliseconds(opt.stall_timeout_ms))
      throw bus::Error("lockstep: node '" + opt.node + "' stalled at frame " + std::to_string(frame) + ": " + waiting_for +
                       " sent nothing for " + std::to_string(opt.stall_timeout_ms) + " ms");
  };
  auto interrupted = [&] { return opt.interrupted && opt.interrupted(); };

  // Start: the master waits for every process's hello; the others say hello (repeated: a
  // datagram sent before a peer joined the group is lost) until the master's first group is in.
  bool start = true;
  auto last_hello = t_start - std::chrono::hours(1);
  if (master) {
    for (;;) {
      bool all = true;
      for (const auto& p : peers)
        if (!bus.hello_from(p)) {
          all = false;
          waiting_for = "process '" + p + "' (its hello)";
        }
      if (all) break;
      if (interrupted()) {
        start = false;
        stats.interrupted = true;
        break;
      }
      wait(0);
    }
  } else {
    waiting_for = "the frame master '" + std::string(components.empty() ? "" : components[0]->name()) + "'";
    while (!bus.group_ready(0, 0) && bus.end_frame() < 0) {
      if (interrupted()) {
        start = false;
        stats.interrupted = true;
        break;
      }
      if (clock::now() - last_hello >= std::chrono::milliseconds(kPollMs)) {
        bus.send_control(1, -1, opt.node);
        last_hello = clock::now();
      }
      wait(0);
    }
  }

  pacer.start();
  const auto t0 = clock::now();
  std::int64_t done = 0;
  bool stop = !start;
  for (std::int64_t f = 0; f < opt.frames && !stop; ++f) {
    for (int i = 0; i < n && !stop; ++i) {
      Component* c = components[static_cast<std::size_t>(i)];
      if (c->remote()) {
        // A sink's process is waited for bus::kSinkLagFrames behind (its groups are empty markers).
        const std::int64_t fg = c->sink() ? f - bus::kSinkLagFrames : f;
        if (fg < 0) continue;
        waiting_for = "component '" + std::string(c->name()) + "' of process '" + static_cast<Remote*>(c)->process() + "'";
        while (!bus.group_ready(fg, i)) {
          // Another process ended the run before this frame: stop where it did.
          if (bus.end_frame() >= 0 && bus.end_frame() < f) {
            stop = true;
            break;
          }
          wait(f);
        }
        if (stop) break;
        bus.set_frame(f, opt.frame_ns);
        bus.deliver_group(fg, i);
      } else {
        bus.set_frame(f, opt.frame_ns);
        if (!c->ready(f)) ++unready[static_cast<std::size_t>(i)];
        // Every step is stamped and ends with its marker, a sink's too (empty): the others pace
        // themselves on a sink's markers bus::kSinkLagFrames behind.
        bus.begin_step(f, i);
        const auto s0 = clock::now();
        c->step(f);
        t_step += std::chrono::duration<double>(clock::now() - s0).count();
        bus.end_step();
        bus.begin_step(f, bus::kNoPublisher);
        bus.deliver();
        last_progress = clock::now();
      }
    }
    if (stop) break;
    bus.flush();
    done = f + 1;
    if (opt.on_frame_done) opt.on_frame_done(f);
    pacer.frame_done(done, stats);
    if (interrupted()) stats.interrupted = true;
    const bool ended_here = stats.interrupted || (opt.stop_requested && opt.stop_requested());
    if (ended_here) {
      // The others stop after this frame too (sent twice: a control datagram is idempotent).
      bus.send_control(2, f, opt.node);
      bus.send_control(2, f, opt.node);
      stop = true;
    } else if (bus.end_frame() >= 0 && f >= bus.end_frame()) {
      stop = true;
    }
  }
  bus.flush();
  stats.frames = done;
  for (int i = 0; i < n; ++i)
    if (unready[static_cast<std::size_t>(i)] > 0)
      stats.steps_without_input.emplace_back(std::string(components[static_cast<std::size_t>(i)]->name()), unready[static_cast<std::size_t>(i)]);
  pacer.finish(stats);
  stats.wall_s = std::chrono::duration<double>(clock::now() - t0).count();
  stats.sim_s = to_seconds((stats.frames > 0 ? stats.frames - 1 : 0) * opt.frame_ns);
  if (std::getenv("LGCB_LOCKSTEP_PROFILE"))
    std::fprintf(stderr, "lockstep %s: %lld frames, wall %.3f s, waits %lld (%.3f s), steps %.3f s\n", opt.node.c_str(),
                 static_cast<long long>(stats.frames), stats.wall_s, static_cast<long long>(n_wait), t_wait, t_step);
  return stats;
}

}  // namespace

}  // namespace sim
