#include "sim/core/bus.hpp"

#include <lcm/lcm-cpp.hpp>

#include <algorithm>
#include <array>
#include <atomic>
#include <deque>
#include <cstring>
#include <exception>
#include <map>
#include <optional>
#include <regex>
#include <unordered_map>
#include <utility>

#include "lgcb/frame_ack_t.hpp"
#include "sim/core/bus_stamp.hpp"
#include "sim/core/udpm_socket.hpp"

namespace bus {

namespace {
constexpr std::string_view kInProcess = "memq://";
constexpr std::string_view kLcmMemq = "lcm-memq://";
constexpr std::string_view kUdpm = "udpm://";
constexpr const char* kAckChannel = "FRAME_ACK";
const std::string kUnparsed = "(not LCM)";
}  // namespace

struct Bus::Impl {
  // --- the bench's own queue: memq://, and local delivery on udpm:// ---
  struct Sub {
    std::regex pattern;
    RawHandler handler;
    TypedTarget typed;  // a typed subscription's type and handlers (ops nullptr: a raw one)
  };
  // A channel: its name and the subscriptions that read it, in subscription order. Held where
  // they never move (a deque), so the queue, the name cache and deliver's handlers can point at
  // them while handlers publish on new channels.
  struct Channel {
    std::string name;
    std::vector<const Sub*> routes;
  };
  std::vector<std::uint8_t> encoded;  // a queued object's bytes, made at delivery
  struct Queued {
    Channel* channel;
    const TypeOps* ops;  // nullptr: bytes at offset; else an object of this type, at offset in
    std::size_t offset;  // the bytes (publish) or held by copy (publish_exact)
    const void* held;
    int size;             // the bytes' size
    std::int64_t t_ns;    // an object's t_ns
  };
  bool in_process = false;
  std::vector<std::unique_ptr<Sub>> subs;
  std::deque<Channel> channels;
  std::unordered_map<std::string, Channel*> channel_ids;  // name -> channel
  // The queued messages' bytes and objects, back to back, each at an offset aligned for an
  // object. Appending is a memcpy into storage that only grows (vector::insert's general range
  // path cost more than the copy itself).
  struct Bytes {
    std::vector<std::uint8_t> buf;
    std::size_t used = 0;
    std::size_t capacity = 0;  // buf.size(), kept apart so an append reads no vector
    std::size_t append(const void* p, std::size_t n) {
      const std::size_t off = reserve(n);
      std::memcpy(buf.data() + off, p, n);
      return off;
    }
    // n bytes at the end, aligned for an object, for the caller to fill.
    std::size_t reserve(std::size_t n) {
      const std::size_t off = (used + kObjectAlign - 1) & ~(kObjectAlign - 1);
      if (off + n > capacity) grow(off + n);
      used = off + n;
      return off;
    }
    [[gnu::noinline]] void grow(std::size_t n) {
      buf.resize(std::max(2 * buf.size(), n));
      capacity = buf.size();
    }
    const std::uint8_t* data() const { return buf.data(); }
    void clear() { used = 0; }
    void swap(Bytes& o) {
      buf.swap(o.buf);
      std::swap(used, o.used);
      std::swap(capacity, o.capacity);
    }
  };
  // The queue's entries in storage that only grows: a push is a store and an increment.
  struct Entries {
    std::vector<Queued> items;
    std::size_t n = 0;
    std::size_t capacity = 0;  // items.size()
    Queued& push() {
      if (n == capacity) grow();
      return items[n++];
    }
    [[gnu::noinline]] void grow() {
      items.resize(std::max<std::size_t>(256, 2 * items.size()));
      capacity = items.size();
    }
    void swap(Entries& o) {
      items.swap(o.items);
      std::swap(n, o.n);
      std::swap(capacity, o.capacity);
    }
  };
  Bytes queue_bytes, delivering_bytes;
  Entries queue, delivering;

  // Copies held for publish_exact: every one made (deleted with the bus) and those free for
  // reuse, by type.
  struct HeldCopy {
    const TypeOps* ops;
    void* obj;
  };
  std::vector<HeldCopy> copies, spare_copies;
  ~Impl() {
    for (const HeldCopy& c : copies) c.ops->destroy(c.obj);
  }
  const void* hold_copy(const void* obj, const TypeOps* ops) {
    void* held = nullptr;
    for (auto it = spare_copies.begin(); it != spare_copies.end(); ++it) {
      if (it->ops != ops) continue;
      held = it->obj;
      spare_copies.erase(it);
      break;
    }
    if (held == nullptr) {
      held = ops->make();
      copies.push_back({ops, held});
    }
    ops->copy(held, obj);
    return held;
  }
  // A delivered message's held copy is free again (its handlers have returned).
  void release(const Queued& m) {
    if (m.held) spare_copies.push_back({m.ops, const_cast<void*>(m.held)});
  }

  // Channels by where the caller's name is: publishers name their channel with the same string
  // every frame, so a hit costs a hash of the address, a length compare and a compare of the
  // bytes against the interned name (never trusted on the address alone: a name on the stack,
  // or one that changed, misses and goes to the table). Open addressing over a few slots; when
  // a name's slots are all taken, its first slot is overwritten. Only speed depends on what is
  // cached, never a channel.
  struct Cached {
    const char* where = nullptr;
    std::size_t size = 0;
    Channel* channel = nullptr;
  };
  static constexpr std::size_t kCacheBits = 10, kProbes = 8;
  std::array<Cached, std::size_t{1} << kCacheBits> cache{};
  // The word of type W at byte `at` of a and of b, equal.
  template <class W>
  static bool same_word(const char* a, const char* b, std::size_t at) {
    W x, y;
    std::memcpy(&x, a + at, sizeof(W));
    std::memcpy(&y, b + at, sizeof(W));
    return x == y;
  }
  // Names of n bytes compared as overlapping words, first and last (and the middle one for
  // 17..24 bytes): no call for a usual channel name.
  static bool same_name(const char* a, const char* b, std::size_t n) {
    using W8 = std::uint64_t;
    using W4 = std::uint32_t;
    if (n >= 8 && n <= 16) return same_word<W8>(a, b, 0) && same_word<W8>(a, b, n - 8);
    if (n >= 4 && n < 8) return same_word<W4>(a, b, 0) && same_word<W4>(a, b, n - 4);  // LEM_CDU, LEM_IMU
    if (n > 16 && n <= 24)
      return same_word<W8>(a, b, 0) && same_word<W8>(a, b, 8) && same_word<W8>(a, b, n - 8);
    return std::memcmp(a, b, n) == 0;
  }
  static std::size_t home_slot(const std::string& name) {
    const std::uint64_t h = (reinterpret_cast<std::uintptr_t>(name.data()) ^ name.size()) * 0x9E3779B97F4A7C15ull;
    return static_cast<std::size_t>(h >> (64 - kCacheBits));
  }
  // The usual case inline: the name is cached in its home slot.
  Channel* channel_of(const std::string& name) {
    const Cached& c = cache[home_slot(name)];
    if (c.where == name.data() && c.size == name.size() && same_name(c.channel->name.data(), name.data(), name.size()))
      return c.channel;
    return probe(name);
  }
  [[gnu::noinline]] Channel* probe(const std::string& name) {
    const std::size_t home = home_slot(name);
    constexpr std::size_t mask = (std::size_t{1} << kCacheBits) - 1;
    for (std::size_t k = 0; k < kProbes; ++k) {
      Cached& c = cache[(home + k) & mask];
      if (c.where == name.data() && c.size == name.size()) {
        if (same_name(c.channel->name.data(), name.data(), name.size())) return c.channel;
        return cache_miss(c, name);  // the string there now names another channel
      }
      if (c.where == nullptr) return cache_miss(c, name);
    }
    return cache_miss(cache[home], name);
  }
  // Not cached here (or the string there now names another channel): look it up, remember it.
  Channel* cache_miss(Cached& c, const std::string& name) {
    c = {name.data(), name.size(), lookup_channel(name)};
    return c.channel;
  }
  Channel* lookup_channel(const std::string& name) {
    auto it = channel_ids.find(name);
    if (it != channel_ids.end()) return it->second;
    Channel& ch = channels.emplace_back();
    ch.name = name;
    channel_ids.emplace(name, &ch);
    for (const auto& sub : subs)
      if (std::regex_match(name, sub->pattern)) ch.routes.push_back(sub.get());
    return &ch;
  }
  // Whether a subscriber here reads the channel: a process counts faults only on what it reads.
  bool routed(const std::string& channel) { return !channel_of(channel)->routes.empty(); }
  void enqueue(const std::string& channel, const std::uint8_t* p, int size) {
    Channel* ch = channel_of(channel);
    const std::size_t off = queue_bytes.append(p, static_cast<std::size_t>(size));
    queue.push() = {ch, nullptr, off, nullptr, size, 0};
  }
  void enqueue_object(const std::string& channel, const void* obj, int obj_size, std::int64_t t_ns, const TypeOps* ops) {
    Channel* ch = channel_of(channel);
    const std::size_t off = queue_bytes.append(obj, static_cast<std::size_t>(obj_size));
    queue.push() = {ch, ops, off, nullptr, 0, t_ns};
  }
  void enqueue_copy(const std::string& channel, const void* obj, std::int64_t t_ns, const TypeOps* ops) {
    Channel* ch = channel_of(channel);
    const void* held = hold_copy(obj, ops);
    queue.push() = {ch, ops, 0, held, 0, t_ns};
  }

  // --- liblcm (lcm-memq://, file://) ---
  std::unique_ptr<lcm::LCM> lcm;
  // liblcm is C: an exception must not unwind through it, so a handler's exception is held
  // here and rethrown once liblcm has returned.
  std::exception_ptr pending;
  struct LcmHandler {
    Impl* impl;
    RawHandler handler;
  };
  std::vector<std::unique_ptr<LcmHandler>> lcm_subs;
  static void on_lcm(const lcm::ReceiveBuffer* rbuf, const std::string& channel, LcmHandler* h) {
    if (h->impl->pending) return;
    try {
      h->handler(channel, static_cast<const std::uint8_t*>(rbuf->data), static_cast<int>(rbuf->data_size));
    } catch (...) {
      h->impl->pending = std::current_exception();
    }
  }
  void rethrow_pending() {
    if (pending) std::rethrow_exception(std::exchange(pending, nullptr));
  }

  // --- udpm:// (framed) ---
  std::unique_ptr<UdpmSocket> udpm;
  Identity id;
  bool identified = false;
  std::int64_t frames = 0;
  // What a step publishes: its frame, its publisher, the channels so far (for the marker).
  std::int64_t step_frame = -1;
  int step_publisher = kControl;
  std::vector<std::string> step_channels;
  struct Held {
    std::string channel;
    std::vector<std::uint8_t> bytes;  // payload + stamp
    std::int64_t release_frame;       // delay: sent at the end of this frame's step
  };
  std::vector<Held> delayed;
  std::optional<Held> reorder_held;
  std::vector<FaultInjection> injections;
  std::map<std::string, std::map<std::string, std::int64_t>> injected;  // channel -> kind -> n
  std::vector<std::uint8_t> out;  // payload + stamp being sent

  // Received groups, by (frame, publisher).
  struct Msg {
    std::string channel;
    std::vector<std::uint8_t> payload;  // without the stamp
    bool present = false;
    bool corrupt = false;
  };
  struct Group {
    std::vector<Msg> msgs;  // by seq
    std::uint32_t max_seq_seen = 0;
    bool any = false;
    bool marker = false;
    std::vector<std::string> marker_channels;
  };
  std::unordered_map<std::uint64_t, Group> groups;
  std::vector<std::int64_t> delivered;  // per publisher: last frame delivered (-1: none)
  std::vector<std::string> hellos;
  std::int64_t end_frame = -1;
  std::int64_t foreign_runs = 0;
  std::map<std::string, std::vector<std::vector<std::uint8_t>>> external;  // accepted channel -> held payloads
  static std::uint64_t key(std::int64_t frame, int publisher) {
    return (static_cast<std::uint64_t>(frame) << 16) | static_cast<std::uint64_t>(publisher);
  }
};

namespace {
std::atomic<std::uint64_t> next_bus_id{1};
}

Bus::Bus(const std::string& url) : id_(next_bus_id++), url_(url), impl_(std::make_unique<Impl>()) {
  if (url == kInProcess || url.rfind(kUdpm, 0) == 0) {
    impl_->in_process = url == kInProcess;
    typed_delivery_ = impl_->in_process;
    impl_->queue.grow();
    impl_->delivering.grow();
    impl_->queue_bytes.grow(1 << 16);
    impl_->delivering_bytes.grow(1 << 16);
    if (!impl_->in_process) impl_->udpm = std::make_unique<UdpmSocket>(url);
    return;
  }
  const std::string lcm_url = url.rfind(kLcmMemq, 0) == 0 ? std::string("memq://") : url;
  impl_->lcm = std::make_unique<lcm::LCM>(lcm_url);
  if (!impl_->lcm->good())
    throw Error("bus: cannot open LCM URL '" + url +
                "' (for udpm on a host without network, run tools/setup.sh as root to add the "
                "multicast route on loopback)");
}

Bus::~Bus() = default;

void Bus::publish_object(const std::string& channel, const void* obj, int obj_size, std::int64_t t_ns,
                         const TypeOps* ops) {
  impl_->enqueue_object(channel, obj, obj_size, t_ns, ops);
}

void* Bus::queue_channel(const std::string& channel) { return impl_->channel_of(channel); }

void* Bus::queue_object(void* queue_channel, int obj_size, std::int64_t t_ns, const TypeOps* ops) {
  auto& q = *impl_;
  const auto n = static_cast<std::size_t>(obj_size);
  // No call on the usual path, so it saves no registers: the storage grows in another function.
  if (q.queue_bytes.used + kObjectAlign + n > q.queue_bytes.capacity || q.queue.n == q.queue.capacity)
    return queue_object_after_growing(queue_channel, obj_size, t_ns, ops);
  const std::size_t off = (q.queue_bytes.used + kObjectAlign - 1) & ~(kObjectAlign - 1);
  q.queue_bytes.used = off + n;
  q.queue.items[q.queue.n++] = {static_cast<Impl::Channel*>(queue_channel), ops, off, nullptr, 0, t_ns};
  return q.queue_bytes.buf.data() + off;
}

void* Bus::queue_object_after_growing(void* queue_channel, int obj_size, std::int64_t t_ns, const TypeOps* ops) {
  auto& q = *impl_;
  q.queue_bytes.grow(q.queue_bytes.used + kObjectAlign + static_cast<std::size_t>(obj_size));
  if (q.queue.n == q.queue.capacity) q.queue.grow();
  return queue_object(queue_channel, obj_size, t_ns, ops);
}

void Bus::publish_copy(const std::string& channel, const void* obj, std::int64_t t_ns, const TypeOps* ops) {
  impl_->enqueue_copy(channel, obj, t_ns, ops);
}
bool Bus::framed() const { return impl_->udpm != nullptr; }

void Bus::publish_raw(const std::string& channel, const void* data, int size) {
  auto& q = *impl_;
  const auto* p = static_cast<const std::uint8_t*>(data);
  if (q.lcm) {
    if (q.lcm->publish(channel, data, static_cast<unsigned>(size)) != 0)
      throw Error("bus: publish failed on " + channel + " (" + url_ + ")");
    return;
  }
  q.enqueue(channel, p, size);
  if (!q.udpm || !q.identified) return;
  // To the network: the payload and its stamp, through the injected faults.
  const std::int64_t frame = q.step_frame;
  Stamp s;
  s.run_id = q.id.run_id;
  s.frame = frame;
  s.node = q.id.node;
  s.publisher = static_cast<std::uint16_t>(q.step_publisher);
  s.seq = static_cast<std::uint32_t>(q.step_channels.size());
  s.crc = crc32(p, static_cast<std::size_t>(size));
  if (q.step_publisher != kControl) q.step_channels.push_back(channel);
  q.out.resize(static_cast<std::size_t>(size) + kStampSize);
  std::copy(p, p + size, q.out.begin());
  write_stamp(q.out.data() + size, s);
  const FaultInjection* inj = nullptr;
  if (q.step_publisher != kControl)
    for (const auto& f : q.injections)
      if (f.applies(channel, frame)) inj = &f;
  // A message held by a reorder goes out after this one: the two arrive swapped.
  std::optional<Impl::Held> held = std::move(q.reorder_held);
  q.reorder_held.reset();
  const int n = static_cast<int>(q.out.size());
  if (!inj) {
    q.udpm->queue(channel, q.out.data(), n);
  } else {
    const InjectedFault k = inj->kind;
    ++q.injected[channel][std::string(cfg::name_of(k))];
    if (k == InjectedFault::duplicate) {
      q.udpm->queue(channel, q.out.data(), n);
      q.udpm->queue(channel, q.out.data(), n);
    } else if (k == InjectedFault::delay) {
      q.delayed.push_back({channel, q.out, frame + inj->delay_frames});
    } else if (k == InjectedFault::corrupt) {
      const std::size_t b = inj->byte >= 0 ? static_cast<std::size_t>(inj->byte) : static_cast<std::size_t>(size / 2);
      if (b < static_cast<std::size_t>(size)) q.out[b] ^= 0x5A;
      q.udpm->queue(channel, q.out.data(), n);
    } else if (k == InjectedFault::reorder) {
      q.reorder_held = Impl::Held{channel, q.out, frame};
    }  // drop: never sent
  }
  if (held) q.udpm->queue(held->channel, held->bytes.data(), static_cast<int>(held->bytes.size()));
}

void Bus::subscribe_raw(const std::string& channel_pattern, RawHandler handler) {
  subscribe_tagged(channel_pattern, std::move(handler), TypedTarget{});
}

void Bus::subscribe_tagged(const std::string& channel_pattern, RawHandler handler, TypedTarget typed) {
  if (impl_->lcm) {
    impl_->lcm_subs.push_back(std::make_unique<Impl::LcmHandler>(Impl::LcmHandler{impl_.get(), std::move(handler)}));
    impl_->lcm->subscribeFunction(channel_pattern, &Impl::on_lcm, impl_->lcm_subs.back().get());
    return;
  }
  auto& q = *impl_;
  std::regex re;
  try {
    re = std::regex(channel_pattern, std::regex::ECMAScript | std::regex::optimize);
  } catch (const std::regex_error& e) {
    throw Error("bus: bad channel pattern '" + channel_pattern + "': " + e.what());
  }
  q.subs.push_back(std::make_unique<Impl::Sub>(Impl::Sub{std::move(re), std::move(handler), typed}));
  const Impl::Sub* sub = q.subs.back().get();
  for (Impl::Channel& ch : q.channels)
    if (std::regex_match(ch.name, sub->pattern)) ch.routes.push_back(sub);
}

int Bus::deliver() {
  auto& q = *impl_;
  if (q.lcm) {
    int n = 0;
    while (q.lcm->handleTimeout(0) > 0) {
      ++n;
      q.rethrow_pending();
    }
    return n;
  }
  int delivered = 0;
  // Handlers may publish while we deliver: they append to the (swapped-out) queue, which the
  // next pass delivers, so order stays first-published, first-delivered.
  while (q.queue.n != 0) {
    q.delivering.swap(q.queue);
    q.delivering_bytes.swap(q.queue_bytes);
    q.queue.n = 0;
    q.queue_bytes.clear();
    for (std::size_t i = 0; i < q.delivering.n; ++i) {
      const Impl::Queued& m = q.delivering.items[i];
      const std::string& ch = m.channel->name;
      const void* obj = !m.ops ? nullptr : m.held ? m.held : q.delivering_bytes.data() + m.offset;
      const std::uint8_t* data = m.ops ? nullptr : q.delivering_bytes.data() + m.offset;
      int size = m.size;
      ++delivered;
      if (frame_end_ns_ >= 0) {
        // Within a lockstep frame: nothing from the future (a t_ns past the frame's end). An
        // object's t_ns is what its bytes would carry at offset 8 (queued_as_object).
        const std::int64_t t = m.ops ? m.t_ns : message_time_ns(data, m.size);
        if ((m.ops || m.size >= 16) && (t < 0 || t >= frame_end_ns_)) {
          count_fault(ch, Fault::out_of_range);
          q.release(m);
          continue;
        }
      }
      for (const Impl::Sub* sub : m.channel->routes) {
        if (obj && sub->typed.ops == m.ops) {  // a subscriber of the object's type: the object
          sub->typed.hand_out(*this, *sub->typed.handlers, ch, obj);
          continue;
        }
        if (obj && !data) {  // this subscriber reads bytes: make them once
          if (!m.ops->encode(obj, q.encoded)) throw Error("bus: encode failed on " + ch);
          data = q.encoded.data();
          size = static_cast<int>(q.encoded.size());
        }
        sub->handler(ch, data, size);
      }
      q.release(m);
    }
  }
  return delivered;
}

int Bus::wait_and_deliver(int timeout_ms) {
  auto& q = *impl_;
  if (q.in_process) return deliver();
  if (q.udpm) {
    receive(timeout_ms);
    return deliver();
  }
  int n = 0;
  if (q.lcm->handleTimeout(timeout_ms) > 0) ++n;
  q.rethrow_pending();
  return n + deliver();
}

// --- framed delivery ---

void Bus::set_injections(std::vector<FaultInjection> inj) { impl_->injections = std::move(inj); }
const std::map<std::string, std::map<std::string, std::int64_t>>& Bus::injected() const { return impl_->injected; }

void Bus::set_identity(Identity id, int publishers, std::int64_t frames) {
  if (!impl_->udpm) return;
  impl_->id = id;
  impl_->identified = true;
  impl_->frames = frames;
  impl_->delivered.assign(static_cast<std::size_t>(publishers), -1);
}
const Identity& Bus::identity() const { return impl_->id; }

void Bus::begin_step(std::int64_t frame, int publisher) {
  auto& q = *impl_;
  q.step_frame = frame;
  q.step_publisher = publisher;
  q.step_channels.clear();
}

void Bus::end_step() {
  auto& q = *impl_;
  if (!q.udpm || !q.identified) return;
  if (q.reorder_held) {  // nothing came after it in the step: it goes out in order
    q.udpm->queue(q.reorder_held->channel, q.reorder_held->bytes.data(), static_cast<int>(q.reorder_held->bytes.size()));
    q.reorder_held.reset();
  }
  lgcb::frame_ack_t m{};
  m.t_ns = q.step_frame * frame_ns_;
  m.frame = q.step_frame;
  m.kind = 0;
  m.n_messages = static_cast<std::int32_t>(q.step_channels.size());
  m.channels = q.step_channels;
  const int n = m.getEncodedSize();
  std::vector<std::uint8_t> buf(static_cast<std::size_t>(n) + kStampSize);
  m.encode(buf.data(), 0, n);
  Stamp s;
  s.run_id = q.id.run_id;
  s.frame = q.step_frame;
  s.node = q.id.node;
  s.publisher = static_cast<std::uint16_t>(q.step_publisher);
  s.seq = static_cast<std::uint32_t>(m.n_messages);
  s.crc = crc32(buf.data(), static_cast<std::size_t>(n));
  write_stamp(buf.data() + n, s);
  q.udpm->queue(kAckChannel, buf.data(), static_cast<int>(buf.size()));
  // Delayed messages due now go after the marker: they arrive after their group closed.
  for (auto it = q.delayed.begin(); it != q.delayed.end();) {
    if (it->release_frame <= q.step_frame) {
      q.udpm->queue(it->channel, it->bytes.data(), static_cast<int>(it->bytes.size()));
      it = q.delayed.erase(it);
    } else {
      ++it;
    }
  }
  q.step_publisher = kControl;
  q.step_channels.clear();
}

void Bus::send_control(std::int8_t kind, std::int64_t frame, const std::string& node) {
  auto& q = *impl_;
  if (!q.udpm || !q.identified) return;
  lgcb::frame_ack_t m{};
  m.frame = frame;
  m.node = node;
  m.kind = kind;
  const int n = m.getEncodedSize();
  std::vector<std::uint8_t> buf(static_cast<std::size_t>(n) + kStampSize);
  m.encode(buf.data(), 0, n);
  Stamp s;
  s.run_id = q.id.run_id;
  s.frame = frame;
  s.node = q.id.node;
  s.publisher = kControl;
  s.crc = crc32(buf.data(), static_cast<std::size_t>(n));
  write_stamp(buf.data() + n, s);
  q.udpm->queue(kAckChannel, buf.data(), static_cast<int>(buf.size()));
  q.udpm->flush();
}

void Bus::flush() {
  if (impl_->udpm) impl_->udpm->flush();
}

int Bus::receive(int timeout_ms) {
  auto& q = *impl_;
  if (!q.udpm) return 0;
  flush();
  const int n = q.udpm->receive(
      timeout_ms,
      [this, &q](const char* channel_c, const std::uint8_t* d, int size) {
        const std::string channel(channel_c);
        auto count_here = [&](const std::string& ch, Fault f) {
          if (ch == kAckChannel || q.routed(ch)) count_fault(ch, f);
        };
        Stamp s;
        if (!read_stamp(d, size, s)) {
          count_here(channel, Fault::foreign);
          return;
        }
        if (s.run_id != q.id.run_id) {
          ++q.foreign_runs;
          count_here(channel, Fault::foreign);
          return;
        }
        if (s.node == q.id.node) return;  // our own datagram, looped back
        const int payload = size - kStampSize;
        const bool crc_ok = crc32(d, static_cast<std::size_t>(payload)) == s.crc;
        if (s.publisher == kExternalPublisher) {
          const auto ext = q.external.find(channel);
          if (ext == q.external.end()) return;  // for the process of the run that takes it
          if (!crc_ok) {
            count_here(channel, Fault::corrupt);
            return;
          }
          if (ext->second.size() >= static_cast<std::size_t>(kMaxExternalHeld)) {
            count_here(channel, Fault::out_of_range);
            return;
          }
          ext->second.emplace_back(d, d + payload);
          return;
        }
        if (s.publisher == kControl) {
          if (channel != kAckChannel) {  // published outside any step: no frame it belongs to
            count_here(channel, Fault::out_of_range);
            return;
          }
          lgcb::frame_ack_t m;
          if (!crc_ok || !checked_decode(m, d, payload)) {
            count_here(channel, crc_ok ? Fault::undecodable : Fault::corrupt);
            return;
          }
          if (m.kind == 1 && std::find(q.hellos.begin(), q.hellos.end(), m.node) == q.hellos.end()) q.hellos.push_back(m.node);
          if (m.kind == 2 && (q.end_frame < 0 || m.frame < q.end_frame)) q.end_frame = m.frame;
          return;
        }
        // A group message or marker: its frame must be the next few of its publisher's.
        if (s.publisher >= q.delivered.size() || s.frame < 0 || s.frame >= q.frames) {
          count_here(channel, Fault::out_of_range);
          return;
        }
        const std::int64_t cursor = q.delivered[s.publisher];
        if (s.frame <= cursor) {
          count_here(channel, Fault::stale);
          return;
        }
        if (s.frame > cursor + kMaxFramesAhead) {
          count_here(channel, Fault::out_of_range);
          return;
        }
        Impl::Group& g = q.groups[Impl::key(s.frame, s.publisher)];
        const bool is_marker = channel == kAckChannel;
        if (is_marker) {
          lgcb::frame_ack_t m;
          if (!crc_ok) {
            count_here(channel, Fault::corrupt);
            return;
          }
          if (!checked_decode(m, d, payload) || m.n_messages < 0 || static_cast<std::uint32_t>(m.n_messages) != s.seq) {
            count_here(channel, Fault::undecodable);
            return;
          }
          if (g.marker) {
            count_here(channel, Fault::duplicate);
            return;
          }
          g.marker = true;
          g.marker_channels = std::move(m.channels);
          if (g.msgs.size() < g.marker_channels.size()) g.msgs.resize(g.marker_channels.size());
          return;
        }
        if (s.seq > 100000) {
          count_here(channel, Fault::out_of_range);
          return;
        }
        if (g.msgs.size() <= s.seq) g.msgs.resize(s.seq + 1);
        Impl::Msg& msg = g.msgs[s.seq];
        if (msg.present || msg.corrupt) {
          count_here(channel, Fault::duplicate);
          return;
        }
        if (g.any && s.seq < g.max_seq_seen) count_here(channel, Fault::reordered);
        g.any = true;
        g.max_seq_seen = std::max(g.max_seq_seen, s.seq);
        msg.channel = channel;
        if (!crc_ok) {
          msg.corrupt = true;
          count_here(channel, Fault::corrupt);
          return;
        }
        msg.present = true;
        msg.payload.assign(d, d + payload);
      },
      [this] { count_fault(kUnparsed, Fault::foreign); });
  return n;
}

bool Bus::group_ready(std::int64_t frame, int publisher) const {
  const auto it = impl_->groups.find(Impl::key(frame, publisher));
  return it != impl_->groups.end() && it->second.marker;
}

void Bus::deliver_group(std::int64_t frame, int publisher) {
  auto& q = *impl_;
  const auto it = q.groups.find(Impl::key(frame, publisher));
  if (it != q.groups.end()) {
    Impl::Group& g = it->second;
    for (std::size_t i = 0; i < g.msgs.size(); ++i) {
      Impl::Msg& m = g.msgs[i];
      if (i >= g.marker_channels.size()) {
        // Beyond what the marker announced: not part of the step.
        if (m.present) count_fault(m.channel, Fault::out_of_range);
        continue;
      }
      if (!m.present) {
        if (!m.corrupt && q.routed(g.marker_channels[i])) count_fault(g.marker_channels[i], Fault::lost);
        continue;
      }
      q.enqueue(m.channel, m.payload.data(), static_cast<int>(m.payload.size()));
    }
    q.groups.erase(it);
  }
  if (static_cast<std::size_t>(publisher) < q.delivered.size()) q.delivered[static_cast<std::size_t>(publisher)] = frame;
  deliver();
}

bool Bus::hello_from(const std::string& node) const {
  return std::find(impl_->hellos.begin(), impl_->hellos.end(), node) != impl_->hellos.end();
}
std::int64_t Bus::end_frame() const { return impl_->end_frame; }
std::int64_t Bus::foreign_runs_seen() const { return impl_->foreign_runs; }

void Bus::accept_external(const std::string& channel) { impl_->external[channel]; }

std::vector<std::vector<std::uint8_t>> Bus::take_external(const std::string& channel) {
  std::vector<std::vector<std::uint8_t>> out;
  const auto it = impl_->external.find(channel);
  if (it != impl_->external.end()) out.swap(it->second);
  return out;
}

}  // namespace bus
