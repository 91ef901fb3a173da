#pragma once
// UDP multicast in LCM's wire format, done by the bench itself (no receive thread, no pipe):
// one non-blocking socket per process, joined to the URL's group, datagrams sent in batches
// (sendmmsg) and read in batches (recvmmsg). Each datagram is one LCM "short" message:
//   u32 magic "LC02", u32 sequence number, channel NUL, payload
// (LCM's fragmented LC03 messages are never sent; a received one is not a bench message).
// With the URL option bundle=1 what one flush sends is packed into as few datagrams as fit
// (60,000 bytes each; a message too large to share one goes alone, as LC02): u32 magic "LGB1",
// then per message u32 length and its LC02 bytes. On this machine a udpm frame is bound by the
// kernel's work per datagram (each is delivered to every process's socket), not by waiting: the
// chain's 17 datagrams a frame become 3. lcm-spy and liblcm read only LC02 datagrams: the bench
// asks for bundles on unpaced runs only (BusConfig::url in tools/lgc-bench/scenario.hpp); the
// socket's own default is bundle=0.
// liblcm's udpm provider costs two thread hand-offs and a pipe write per message; in a lockstep
// where every frame is two or three process-to-process hops, that was most of a udpm run's time.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace bus {

class UdpmSocket {
 public:
  // url: udpm://ADDR:PORT?ttl=N[&spin_us=N][&bundle=0|1] (LCM's syntax; other options are
  // ignored). bundle: above. spin_us:
  // how long receive() polls without sleeping (sched_yield between tries) before it blocks in
  // poll(); default 0. On this 2-core machine with three processes it helps the chain (59x ->
  // 79x real time) but ruins Fig. 6.8 (46x -> 3x: a spinner holds the core a woken peer was
  // queued on for its whole slice), so it is off unless a URL asks (bench_udpm measures it).
  // Throws bus::Error.
  explicit UdpmSocket(const std::string& url);
  ~UdpmSocket();
  UdpmSocket(const UdpmSocket&) = delete;
  UdpmSocket& operator=(const UdpmSocket&) = delete;

  // Queues one datagram (sent by flush()).
  void queue(const std::string& channel, const std::uint8_t* payload, int size);
  void flush();
  // Waits up to timeout_ms (0: not at all) for a datagram, then reads all that are there.
  // on_message(channel, payload, size) for each LC02 datagram; on_other() for anything else.
  // Returns the number of messages read (a bundle's each) and other datagrams.
  int receive(int timeout_ms, const std::function<void(const char* channel, const std::uint8_t* payload, int size)>& on_message,
              const std::function<void()>& on_other);

 private:
  // Reads every datagram waiting, without blocking.
  int read_ready(const std::function<void(const char*, const std::uint8_t*, int)>& on_message,
                 const std::function<void()>& on_other);

  // One LC02 message (a datagram, or a bundle's record): on_message or on_other. Returns 1.
  static int read_lc02(const std::uint8_t* d, int n, const std::function<void(const char*, const std::uint8_t*, int)>& on_message,
                       const std::function<void()>& on_other);
  void send_all(std::vector<std::vector<std::uint8_t>>& datagrams, std::size_t count);

  int fd_ = -1;
  int spin_us_ = 0;
  bool bundle_ = false;
  std::vector<std::vector<std::uint8_t>> packed_;  // bundle=1: the datagrams a flush sends
  std::uint32_t seqno_ = 0;
  std::vector<std::vector<std::uint8_t>> out_;  // queued datagrams
  std::size_t n_out_ = 0;
  std::vector<std::vector<std::uint8_t>> in_;   // receive buffers
  std::uint32_t group_ = 0;
  std::uint16_t port_ = 0;
};

}  // namespace bus
