#pragma once
// The bench's bus facade: every component talks through it, and only through it.
//
// Messages are LCM types encoded in LCM's wire format on named channels. The URL picks the
// transport:
//   memq://          the bench's in-process queue (default for one-process lockstep runs):
//                    FIFO delivery on deliver(), no system calls, no heap allocation once warm.
//                    A fixed-size message is queued as its object and handed to subscribers of
//                    its type as a copy; its LCM bytes are made at delivery only for a subscriber
//                    that reads bytes (publish; docs/bus-and-lockstep.md). liblcm's own memq
//                    costs about 1.3 us a message through a pipe, more than the whole per-frame
//                    budget of the bench.
//   lcm-memq://      liblcm's memq provider (same semantics; kept to cross-check the above).
//   udpm://ADDR:PORT?ttl=N
//                    UDP multicast in LCM's wire format (LC02 datagrams: lcm-spy and liblcm
//                    read them), sent and received by the bench itself (udpm_socket.hpp), for
//                    components in separate processes. Every datagram the bench sends carries
//                    a trailer after the LCM payload (bus_stamp.hpp: run id, process, frame,
//                    publisher, sequence, CRC-32); LCM decoders ignore trailing bytes.
//   file://...       liblcm's log-file provider.
// Channel patterns in subscribe are regular expressions matched against the whole channel
// name, as in LCM. Every bench message starts with `int64_t t_ns` (sim time), so the bus can
// read a message's time without knowing its type (message_time_ns).
//
// Faults (bus_faults.hpp): a message that does not decode, comes from another run, is stale or
// out of range is dropped and counted on its channel (faults()); it is never fatal.
//
// Framed delivery (udpm; sim/core/lockstep.hpp drives it): what a process receives is held in
// groups, one per (frame, publisher), and delivered to the subscribers only when the lockstep
// says, in the order a one-process run would have delivered it.
#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <functional>
#include <map>
#include <memory>
#include <new>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "sim/core/bad_value.hpp"
#include "sim/core/bus_faults.hpp"
#include "sim/core/checked_decode.hpp"

namespace bus {

using RawHandler = std::function<void(const std::string& channel, const std::uint8_t* data, int size)>;

class Error : public std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Who is talking, for a framed (udpm) bus: the run and the process within it.
// The publisher of what is sent outside any component's step (hello, end).
constexpr int kNoPublisher = 0xFFFF;

// The publisher a process outside the run's lockstep stamps on what it sends to a channel the run
// takes from outside (accept_external: the browser DSKY's keys, docs/lgc-dsky.md). No component
// has this index.
constexpr int kExternalPublisher = 0xFFFE;
// At most this many messages from outside are held between two takes; later ones are out of range.
constexpr int kMaxExternalHeld = 64;

struct Identity {
  std::uint64_t run_id = 0;
  std::uint16_t node = 0;
};

class Bus;

// A channel a component publishes on every frame, named once. On memq:// publishing through it
// finds the queue's channel by a compare of the bus's id instead of looking the name up each
// time (the lookup was about a third of a publish). Anywhere else it is its name.
class Channel {
 public:
  Channel() = default;
  explicit Channel(std::string name) : name_(std::move(name)) {}
  const std::string& name() const { return name_; }
  operator const std::string&() const { return name_; }

 private:
  friend class Bus;
  std::string name_;
  // The memq queue's channel of the bus with this id (0: none yet). Filled at the first publish:
  // a Channel made before its bus, or moved to another one, looks its name up again.
  mutable std::uint64_t bus_id_ = 0;
  mutable void* queued_ = nullptr;
};

class Bus {
 public:
  explicit Bus(const std::string& url = "memq://");
  ~Bus();
  Bus(const Bus&) = delete;
  Bus& operator=(const Bus&) = delete;

  const std::string& url() const { return url_; }
  // True for memq:// (the bench's own queue): delivery is synchronous with deliver().
  bool in_process() const { return typed_delivery_; }
  // True for udpm://: the bus stamps what it sends and holds what it receives in frame groups.
  bool framed() const;

  void publish_raw(const std::string& channel, const void* data, int size);

  template <class M>
  void publish(const std::string& channel, const M& msg) {
    if constexpr (queued_as_object<M>()) {
      // memq: the message is queued as the object itself, and a subscriber of the same type gets
      // it instead of decoding bytes: decode(encode(m)) is m field for field (LCM carries
      // integers and IEEE doubles bit for bit). The bytes are made from the object, at
      // delivery, only for a subscriber that reads them (the log, any raw subscriber, one of
      // another type): the same bytes, in the same order, as encoding here would give.
      if (typed_delivery_) {
        publish_object(channel, &msg, static_cast<int>(sizeof(M)), msg.t_ns, type_ops<M>());
        return;
      }
    }
    publish_encoded(channel, msg);
  }

  // publish on a named-once channel: the same message, in the same order, as publish by name.
  template <class M>
  void publish(const Channel& channel, const M& msg) {
    if constexpr (queued_as_object<M>()) {
      if (typed_delivery_) {
        if (channel.bus_id_ != id_) {
          channel.queued_ = queue_channel(channel.name_);
          channel.bus_id_ = id_;
        }
        // The copy at the call site, where the compiler knows its size.
        std::memcpy(queue_object(channel.queued_, static_cast<int>(sizeof(M)), msg.t_ns, type_ops<M>()), &msg, sizeof(M));
        return;
      }
    }
    publish_encoded(channel.name_, msg);
  }

  // publish for a message with strings or variable-length arrays whose publisher knows that
  // decoding its bytes gives it back field for field: every variable-length array exactly as
  // long as its count, no string holding a NUL (LCM writes a string up to its first NUL). On
  // memq the bus keeps a copy of it (a reused object: no allocation once warm) and subscribers
  // of its type get that copy instead of decoding bytes; the bytes are made at delivery only
  // for a subscriber that reads them, as for publish's fixed-size objects. Elsewhere: publish.
  template <class M>
  void publish_exact(const std::string& channel, const M& msg) {
    static_assert(!queued_as_object<M>(), "a fixed-size message goes through publish");
    if (typed_delivery_) {
      publish_copy(channel, &msg, msg.t_ns, type_ops<M>());
      return;
    }
    publish_encoded(channel, msg);
  }

  void subscribe_raw(const std::string& channel_pattern, RawHandler handler);

  // Subscribers of one type on one channel pattern share one decoded message: it is decoded
  // once per message, into an object reused across messages, so a fixed-size message costs no
  // allocation. A message that does not decode (wrong type or truncated) reaches no handler
  // and is counted as undecodable on its channel; one a handler refuses (bus::BadValue, a value
  // it cannot take) is dropped by that handler and counted as bad_value. A message queued as an
  // object of the subscribers' type (publish, publish_exact on memq) is handed to them as it
  // is queued, with no decoding and no copy.
  template <class M>
  void subscribe(const std::string& channel_pattern, std::function<void(const M&)> handler) {
    const std::string key = channel_pattern + '\0' + M::getTypeName();
    for (auto& t : typed_) {
      if (t->key == key) {
        static_cast<Typed<M>*>(t.get())->handlers.push_back(std::move(handler));
        return;
      }
    }
    auto typed = std::make_unique<Typed<M>>();
    typed->key = key;
    typed->handlers.push_back(std::move(handler));
    Typed<M>* t = typed.get();
    typed_.push_back(std::move(typed));
    subscribe_tagged(channel_pattern, [this, t](const std::string& ch, const std::uint8_t* data, int size) {
      // Undecodable (checked_decode.hpp: short, wrong type, a count its bytes cannot hold, what
      // lcm-gen's decode throws on): dropped and counted, and the reused message reset so what a
      // bad count allocated is not kept.
      const bool decoded = checked_decode(t->msg, data, size);
      if (!decoded) {
        t->msg = M{};
        count_fault(ch, Fault::undecodable);
        return;
      }
      hand_out(ch, t->handlers, t->msg);
    }, TypedTarget{type_ops<M>(), t, &hand_out_object<M>});
  }

  // Delivers every message queued so far (and those published by handlers meanwhile).
  // Returns the number delivered. On a framed bus: the local publications only.
  int deliver();
  // Waits up to timeout_ms for at least one message, then delivers what is there (not on a
  // framed bus, where the lockstep delivers by group).
  int wait_and_deliver(int timeout_ms);

  // --- the frame, for range checks (set by the lockstep before each step) ---
  // A message delivered while the bus is in frame k must carry a t_ns in [0, (k+1) frame_ns):
  // one from a later frame is out of range. -1: no check (a bus outside a lockstep).
  void set_frame(std::int64_t frame, std::int64_t frame_ns) {
    frame_ = frame;
    frame_ns_ = frame_ns;
    frame_end_ns_ = frame < 0 ? -1 : (frame + 1) * frame_ns;
  }
  std::int64_t frame() const { return frame_; }

  // --- faults ---
  void count_fault(const std::string& channel, Fault f) { faults_.add(channel, f); }
  const FaultCounts& faults() const { return faults_; }
  // Faults injected into what this bus sends (a framed bus only).
  void set_injections(std::vector<FaultInjection> inj);
  const std::map<std::string, std::map<std::string, std::int64_t>>& injected() const;  // channel -> kind -> n

  // --- framed delivery (udpm), driven by the lockstep ---
  void set_identity(Identity id, int publishers, std::int64_t frames);
  const Identity& identity() const;
  // What is published between begin_step and end_step belongs to (frame, publisher); end_step
  // sends the group's marker (its message count and channels).
  void begin_step(std::int64_t frame, int publisher);
  void end_step();
  // A control message (hello, end): frame_ack_t with kind 1 or 2, from this process.
  void send_control(std::int8_t kind, std::int64_t frame, const std::string& node);
  // Sends what is queued for the network (one sendmmsg).
  void flush();
  // Reads what has arrived; waits up to timeout_ms (0: poll) for a first datagram. Returns the
  // number of datagrams read.
  int receive(int timeout_ms);
  // True once the group's marker is in.
  bool group_ready(std::int64_t frame, int publisher) const;
  // Delivers the group's messages in publication order to the local subscribers; a missing one
  // is counted lost on its channel. Later copies of the group's messages are stale.
  void deliver_group(std::int64_t frame, int publisher);
  // Control messages seen: hellos by process name, and the end frame (-1: none).
  bool hello_from(const std::string& node) const;
  std::int64_t end_frame() const;
  // Bench messages of another run seen on this URL (a live run there).
  std::int64_t foreign_runs_seen() const;

  // --- messages from outside the lockstep (udpm) ---
  // Datagrams on `channel` stamped with this run's id and publisher kExternalPublisher (CRC good)
  // are held for take_external: they belong to no frame until a component takes them and
  // publishes them as its own. A process that does not accept the channel ignores them (they are
  // for another process of the run).
  void accept_external(const std::string& channel);
  // The payloads held for the channel, oldest first; the hold is emptied.
  std::vector<std::vector<std::uint8_t>> take_external(const std::string& channel);

 private:
  struct TypedBase {
    virtual ~TypedBase() = default;
    std::string key;
  };
  template <class M>
  struct Typed final : TypedBase {
    M msg{};  // the reused decoding of bytes
    std::vector<std::function<void(const M&)>> handlers;
  };
  // The message to each handler of its type. A handler that throws BadValue has refused it
  // (sim/core/bad_value.hpp): the others still get it, and the message counts once.
  template <class M>
  void hand_out(const std::string& ch, const std::vector<std::function<void(const M&)>>& handlers, const M& msg) {
    bool refused = false;
    for (auto& h : handlers) {
      try {
        h(msg);
      } catch (const BadValue&) {
        refused = true;
      }
    }
    if (refused) count_fault(ch, Fault::bad_value);
  }
  // A message type the memq queue can hold as its object (Bus::publish): copyable as bytes, and
  // starting with its int64 t_ns (the field message_time_ns reads from the encoded bytes).
  template <class M>
  static constexpr bool queued_as_object() {
    if constexpr (std::is_trivially_copyable_v<M> && std::is_standard_layout_v<M> &&
                  requires { M::t_ns; }) {
      if constexpr (std::is_same_v<decltype(M::t_ns), std::int64_t>) return offsetof(M, t_ns) == 0;
    }
    return false;
  }
  // Where a queued object's bytes start in the queue: every bench type's alignment is at most this.
  static constexpr std::size_t kObjectAlign = 8;

 public:
  // What the queue needs to know of a queued object's type: its identity (the address of its
  // TypeOps), how to encode it, and, for a copy held by publish_exact, how to make, copy and
  // delete one.
  struct TypeOps {
    bool (*encode)(const void* obj, std::vector<std::uint8_t>& out);
    void* (*make)();
    void (*copy)(void* to, const void* from);
    void (*destroy)(void* obj);
  };

 private:
  template <class M>
  static bool encode_object(const void* obj, std::vector<std::uint8_t>& out) {
    const M& m = *static_cast<const M*>(obj);
    const int n = m.getEncodedSize();
    out.resize(static_cast<std::size_t>(n));
    return m.encode(out.data(), 0, n) == n;
  }
  template <class M>
  static const TypeOps* type_ops() {
    static const TypeOps ops{&encode_object<M>, [] { return static_cast<void*>(new M{}); },
                             [](void* to, const void* from) { *static_cast<M*>(to) = *static_cast<const M*>(from); },
                             [](void* obj) { delete static_cast<M*>(obj); }};
    return &ops;
  }
  // A queued object of the subscribers' type to their handlers. A fixed-size one lies in the
  // queue's bytes, put there by memcpy (which begins its lifetime, C++20 [intro.object]), at an
  // offset aligned for it.
  template <class M>
  static void hand_out_object(Bus& bus, TypedBase& typed, const std::string& ch, const void* obj) {
    static_assert(alignof(M) <= kObjectAlign);
    bus.hand_out(ch, static_cast<Typed<M>&>(typed).handlers, *std::launder(static_cast<const M*>(obj)));
  }
  template <class M>
  void publish_encoded(const std::string& channel, const M& msg) {
    const int n = msg.getEncodedSize();
    if (static_cast<int>(scratch_.size()) < n) scratch_.resize(static_cast<std::size_t>(n));
    if (msg.encode(scratch_.data(), 0, n) != n) throw Error("bus: encode failed on " + channel);
    publish_raw(channel, scratch_.data(), n);
  }
  void publish_object(const std::string& channel, const void* obj, int obj_size, std::int64_t t_ns, const TypeOps* ops);
  // The memq queue's channel of this name (Channel's cache), and where an object of obj_size
  // bytes queued on it goes: the caller copies it there before anything else is published.
  void* queue_channel(const std::string& channel);
  void* queue_object(void* queue_channel, int obj_size, std::int64_t t_ns, const TypeOps* ops);
  [[gnu::noinline]] void* queue_object_after_growing(void* queue_channel, int obj_size, std::int64_t t_ns, const TypeOps* ops);
  void publish_copy(const std::string& channel, const void* obj, std::int64_t t_ns, const TypeOps* ops);
  // A typed subscription as the queue sees it: its type, its handlers, and how to hand them an
  // object of that type.
  struct TypedTarget {
    const TypeOps* ops = nullptr;
    TypedBase* handlers = nullptr;
    void (*hand_out)(Bus& bus, TypedBase& handlers, const std::string& ch, const void* obj) = nullptr;
  };
  // subscribe_raw for a typed subscription: handler reads bytes, typed takes objects of its type.
  void subscribe_tagged(const std::string& channel_pattern, RawHandler handler, TypedTarget typed);
  struct Impl;
  std::vector<std::unique_ptr<TypedBase>> typed_;
  bool typed_delivery_ = false;  // memq://
  std::uint64_t id_;             // unique among the buses of the process (Channel's cache)
  std::string url_;
  std::unique_ptr<Impl> impl_;
  std::vector<std::uint8_t> scratch_;
  std::int64_t frame_ = -1, frame_ns_ = 0, frame_end_ns_ = -1;
  FaultCounts faults_;

};

// The sim time of a bench message: its first field, after LCM's 8-byte type fingerprint.
inline std::int64_t message_time_ns(const std::uint8_t* data, int size) {
  if (size < 16) return -1;
  std::uint64_t v;
  std::memcpy(&v, data + 8, 8);  // big-endian on the wire (LCM)
  if constexpr (std::endian::native == std::endian::little) v = __builtin_bswap64(v);
  return static_cast<std::int64_t>(v);
}

}  // namespace bus
