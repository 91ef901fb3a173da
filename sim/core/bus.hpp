#pragma once
// The bench's bus facade: every component talks through it, and only through it.
//
// Messages are LCM types encoded in LCM's wire format on named channels. The URL picks the
// transport:
//   memq://          the bench's in-process queue (default for one-process lockstep runs): LCM
//                    encoding, FIFO delivery on deliver(), no system calls, no heap allocation
//                    once warm. liblcm's own memq costs about 1.3 us a message through a pipe,
//                    more than the whole per-frame budget of the bench.
//   lcm-memq://      liblcm's memq provider (same semantics; kept to cross-check the above).
//   udpm://...       liblcm UDP multicast, for components in separate processes.
//   file://...       liblcm's log-file provider.
// Channel patterns in subscribe are regular expressions matched against the whole channel
// name, as in LCM. Every bench message starts with `int64_t t_ns` (sim time), so the bus can
// read a message's time without knowing its type (message_time_ns).
#include <cstdint>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace bus {

using RawHandler = std::function<void(const std::string& channel, const std::uint8_t* data, int size)>;

class Error : public std::runtime_error {
  using std::runtime_error::runtime_error;
};

class Bus {
 public:
  explicit Bus(const std::string& url = "memq://");
  ~Bus();
  Bus(const Bus&) = delete;
  Bus& operator=(const Bus&) = delete;

  const std::string& url() const { return url_; }
  // True for memq:// (the bench's own queue): delivery is synchronous with deliver().
  bool in_process() const;

  void publish_raw(const std::string& channel, const void* data, int size);

  template <class M>
  void publish(const std::string& channel, const M& msg) {
    const int n = msg.getEncodedSize();
    if (static_cast<int>(scratch_.size()) < n) scratch_.resize(static_cast<std::size_t>(n));
    if (msg.encode(scratch_.data(), 0, n) != n) throw Error("bus: encode failed on " + channel);
    publish_raw(channel, scratch_.data(), n);
  }

  void subscribe_raw(const std::string& channel_pattern, RawHandler handler);

  // Subscribers of one type on one channel pattern share one decoded message: it is decoded
  // once per message, into an object reused across messages, so a fixed-size message costs no
  // allocation. A message that does not decode (wrong type or truncated) is a bus::Error naming
  // the channel: a bad message on a bus is never silently half-read.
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
    subscribe_raw(channel_pattern, [t](const std::string& ch, const std::uint8_t* data, int size) {
      if (t->msg.decode(data, 0, size) < 0)
        throw Error("bus: message on " + ch + " does not decode as " + M::getTypeName());
      for (auto& h : t->handlers) h(t->msg);
    });
  }

  // Delivers every message queued so far (and those published by handlers meanwhile).
  // Returns the number delivered.
  int deliver();
  // Waits up to timeout_ms for at least one message, then delivers what is there.
  int wait_and_deliver(int timeout_ms);

 private:
  struct TypedBase {
    virtual ~TypedBase() = default;
    std::string key;
  };
  template <class M>
  struct Typed final : TypedBase {
    M msg{};
    std::vector<std::function<void(const M&)>> handlers;
  };
  struct Impl;
  std::vector<std::unique_ptr<TypedBase>> typed_;
  std::string url_;
  std::unique_ptr<Impl> impl_;
  std::vector<std::uint8_t> scratch_;
};

// The sim time of a bench message: its first field, after LCM's 8-byte type fingerprint.
inline std::int64_t message_time_ns(const std::uint8_t* data, int size) {
  if (size < 16) return -1;
  std::uint64_t v = 0;
  for (int i = 8; i < 16; ++i) v = (v << 8) | data[i];
  return static_cast<std::int64_t>(v);
}

}  // namespace bus
