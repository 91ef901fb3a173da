#include "sim/core/udpm_socket.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <sched.h>

#include <cerrno>
#include <chrono>
#include <cstring>

#include "sim/core/bus.hpp"

namespace bus {

namespace {
constexpr std::uint32_t kLc02 = 0x4c433032u;
constexpr std::uint32_t kBundle = 0x4c474231u;  // "LGB1": the bench's bundle of LC02 messages
constexpr int kBatch = 64;
constexpr std::size_t kMaxDatagram = 65536;
// A bundle stays well inside one loopback datagram (MTU 65,536) with its IP and UDP headers.
constexpr std::size_t kMaxBundle = 60000;

bool is_bundle(const std::vector<std::uint8_t>& d) {
  std::uint32_t magic = 0;
  std::memcpy(&magic, d.data(), 4);
  return ntohl(magic) == kBundle;
}

[[noreturn]] void fail(const std::string& what, const std::string& url) {
  throw Error("bus: " + what + " on '" + url + "': " + std::strerror(errno) +
              " (for udpm on a host without network, run tools/setup.sh as root to add the multicast route on loopback)");
}
}  // namespace

UdpmSocket::UdpmSocket(const std::string& url) {
  // udpm://ADDR:PORT?opts
  const std::string prefix = "udpm://";
  if (url.rfind(prefix, 0) != 0) throw Error("bus: not a udpm URL: '" + url + "'");
  std::string rest = url.substr(prefix.size());
  std::string opts;
  if (const auto q = rest.find('?'); q != std::string::npos) {
    opts = rest.substr(q + 1);
    rest = rest.substr(0, q);
  }
  std::string addr = rest, port = "7667";
  if (const auto c = rest.find(':'); c != std::string::npos) {
    addr = rest.substr(0, c);
    port = rest.substr(c + 1);
  }
  in_addr group{};
  if (addr.empty()) addr = "239.255.76.67";
  if (inet_pton(AF_INET, addr.c_str(), &group) != 1 || (ntohl(group.s_addr) >> 28) != 0xE)
    throw Error("bus: '" + url + "': '" + addr + "' is not an IPv4 multicast address");
  char* end = nullptr;
  const long p = std::strtol(port.c_str(), &end, 10);
  if (port.empty() || *end != '\0' || p <= 0 || p > 65535) throw Error("bus: '" + url + "': bad port '" + port + "'");
  int ttl = 0;
  for (std::size_t pos = 0; pos < opts.size();) {
    const std::size_t amp = opts.find('&', pos);
    const std::string kv = opts.substr(pos, amp == std::string::npos ? std::string::npos : amp - pos);
    if (kv.rfind("ttl=", 0) == 0) ttl = std::atoi(kv.c_str() + 4);
    if (kv == "bundle=1") bundle_ = true;
    else if (kv.rfind("bundle=", 0) == 0 && kv != "bundle=0") throw Error("bus: '" + url + "': bundle must be 0 or 1");
    if (kv.rfind("spin_us=", 0) == 0) {
      const long us = std::strtol(kv.c_str() + 8, &end, 10);
      if (*end != '\0' || us < 0 || us > 100'000) throw Error("bus: '" + url + "': spin_us must be 0..100000");
      spin_us_ = static_cast<int>(us);
    }
    if (amp == std::string::npos) break;
    pos = amp + 1;
  }
  group_ = group.s_addr;
  port_ = static_cast<std::uint16_t>(p);

  fd_ = socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd_ < 0) fail("socket", url);
  const int one = 1;
  setsockopt(fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  const int rcvbuf = 4 << 20;
  setsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &rcvbuf, sizeof rcvbuf);
  sockaddr_in sa{};
  sa.sin_family = AF_INET;
  sa.sin_port = htons(port_);
  sa.sin_addr.s_addr = htonl(INADDR_ANY);
  if (bind(fd_, reinterpret_cast<sockaddr*>(&sa), sizeof sa) != 0) {
    close(fd_);
    fail("bind", url);
  }
  ip_mreq mreq{};
  mreq.imr_multiaddr = group;
  mreq.imr_interface.s_addr = htonl(INADDR_ANY);
  if (setsockopt(fd_, IPPROTO_IP, IP_ADD_MEMBERSHIP, &mreq, sizeof mreq) != 0) {
    close(fd_);
    fail("joining the multicast group", url);
  }
  const unsigned char ttl_c = static_cast<unsigned char>(ttl), loop = 1;
  setsockopt(fd_, IPPROTO_IP, IP_MULTICAST_TTL, &ttl_c, sizeof ttl_c);
  setsockopt(fd_, IPPROTO_IP, IP_MULTICAST_LOOP, &loop, sizeof loop);
  // A first datagram tells whether the group is routable here (no route: ENETUNREACH).
  const std::uint8_t probe[1] = {0};
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_port = htons(port_);
  to.sin_addr.s_addr = group_;
  if (sendto(fd_, probe, 0, 0, reinterpret_cast<sockaddr*>(&to), sizeof to) < 0 && errno != EAGAIN) {
    close(fd_);
    fail("sending to the multicast group", url);
  }
  in_.assign(kBatch, std::vector<std::uint8_t>(kMaxDatagram));
}

UdpmSocket::~UdpmSocket() {
  if (fd_ >= 0) close(fd_);
}

void UdpmSocket::queue(const std::string& channel, const std::uint8_t* payload, int size) {
  if (n_out_ == out_.size()) out_.emplace_back();
  auto& d = out_[n_out_++];
  const std::size_t n = 8 + channel.size() + 1 + static_cast<std::size_t>(size);
  if (n > kMaxDatagram - 28) throw Error("bus: message on " + channel + " too large for one udpm datagram");
  d.resize(n);
  const std::uint32_t magic = htonl(kLc02), seq = htonl(seqno_++);
  std::memcpy(d.data(), &magic, 4);
  std::memcpy(d.data() + 4, &seq, 4);
  std::memcpy(d.data() + 8, channel.c_str(), channel.size() + 1);
  std::memcpy(d.data() + 8 + channel.size() + 1, payload, static_cast<std::size_t>(size));
  if (n_out_ >= kBatch) flush();
}

void UdpmSocket::flush() {
  if (!bundle_) {
    send_all(out_, n_out_);
  } else {
    // The queued LC02 messages packed in order, as many to a datagram as fit: [u32 length][bytes].
    std::size_t n_packed = 0;
    for (std::size_t i = 0; i < n_out_; ++i) {
      const auto& m = out_[i];
      if (8 + m.size() > kMaxBundle) {  // too large to share a datagram: sent as it is, in order
        if (n_packed == packed_.size()) packed_.emplace_back();
        packed_[n_packed++] = m;
        continue;
      }
      const bool fits = n_packed > 0 && packed_[n_packed - 1].size() >= 4 && is_bundle(packed_[n_packed - 1]) &&
                        packed_[n_packed - 1].size() + 4 + m.size() <= kMaxBundle;
      if (!fits) {
        if (n_packed == packed_.size()) packed_.emplace_back();
        auto& b = packed_[n_packed++];
        b.resize(4);
        const std::uint32_t magic = htonl(kBundle);
        std::memcpy(b.data(), &magic, 4);
      }
      auto& b = packed_[n_packed - 1];
      const std::size_t at = b.size();
      b.resize(at + 4 + m.size());
      const std::uint32_t len = htonl(static_cast<std::uint32_t>(m.size()));
      std::memcpy(b.data() + at, &len, 4);
      std::memcpy(b.data() + at + 4, m.data(), m.size());
    }
    send_all(packed_, n_packed);
  }
  n_out_ = 0;
}

void UdpmSocket::send_all(std::vector<std::vector<std::uint8_t>>& datagrams, std::size_t count) {
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_port = htons(port_);
  to.sin_addr.s_addr = group_;
  std::size_t sent = 0;
  mmsghdr msgs[kBatch];
  iovec iov[kBatch];
  while (sent < count) {
    const std::size_t n = std::min<std::size_t>(kBatch, count - sent);
    for (std::size_t i = 0; i < n; ++i) {
      iov[i].iov_base = datagrams[sent + i].data();
      iov[i].iov_len = datagrams[sent + i].size();
      std::memset(&msgs[i], 0, sizeof msgs[i]);
      msgs[i].msg_hdr.msg_name = &to;
      msgs[i].msg_hdr.msg_namelen = sizeof to;
      msgs[i].msg_hdr.msg_iov = &iov[i];
      msgs[i].msg_hdr.msg_iovlen = 1;
    }
    const int r = sendmmsg(fd_, msgs, static_cast<unsigned>(n), 0);
    if (r < 0) {
      if (errno == EAGAIN || errno == EINTR || errno == ENOBUFS) {
        pollfd pfd{fd_, POLLOUT, 0};
        poll(&pfd, 1, 10);
        continue;
      }
      n_out_ = 0;
      throw Error(std::string("bus: udpm send failed: ") + std::strerror(errno));
    }
    sent += static_cast<std::size_t>(r);
  }
}

int UdpmSocket::receive(int timeout_ms,
                        const std::function<void(const char*, const std::uint8_t*, int)>& on_message,
                        const std::function<void()>& on_other) {
  if (timeout_ms > 0) {
    // Spin a little before sleeping: in the lockstep the peer usually answers within tens of
    // microseconds, while waking from poll() costs more than that on a busy 2-core machine.
    // sched_yield lets a process that has work on this core run meanwhile.
    const auto until = std::chrono::steady_clock::now() + std::chrono::microseconds(spin_us_);
    while (spin_us_ > 0) {
      if (const int got = read_ready(on_message, on_other); got > 0) return got;
      if (std::chrono::steady_clock::now() >= until) break;
      sched_yield();
    }
    pollfd pfd{fd_, POLLIN, 0};
    const int r = poll(&pfd, 1, timeout_ms);
    if (r <= 0) return 0;
  }
  return read_ready(on_message, on_other);
}

int UdpmSocket::read_ready(const std::function<void(const char*, const std::uint8_t*, int)>& on_message,
                           const std::function<void()>& on_other) {
  int total = 0;
  mmsghdr msgs[kBatch];
  iovec iov[kBatch];
  for (;;) {
    for (int i = 0; i < kBatch; ++i) {
      iov[i].iov_base = in_[static_cast<std::size_t>(i)].data();
      iov[i].iov_len = kMaxDatagram;
      std::memset(&msgs[i], 0, sizeof msgs[i]);
      msgs[i].msg_hdr.msg_iov = &iov[i];
      msgs[i].msg_hdr.msg_iovlen = 1;
    }
    const int r = recvmmsg(fd_, msgs, kBatch, MSG_DONTWAIT, nullptr);
    if (r <= 0) break;
    for (int i = 0; i < r; ++i) {
      const std::uint8_t* d = in_[static_cast<std::size_t>(i)].data();
      const int n = static_cast<int>(msgs[i].msg_len);
      std::uint32_t magic = 0;
      if (n >= 4) std::memcpy(&magic, d, 4);
      if (n == 0) {  // a route probe
        ++total;
      } else if (msgs[i].msg_hdr.msg_flags & MSG_TRUNC) {
        ++total;
        on_other();
      } else if (ntohl(magic) != kBundle) {
        total += read_lc02(d, n, on_message, on_other);
      } else {
        // A bundle: its records in order; a record that overruns the datagram ends it.
        for (int at = 4; at < n;) {
          std::uint32_t len = 0;
          if (n - at >= 4) std::memcpy(&len, d + at, 4);
          len = ntohl(len);
          if (n - at < 4 || len > static_cast<std::uint32_t>(n - at - 4)) {
            ++total;
            on_other();
            break;
          }
          total += read_lc02(d + at + 4, static_cast<int>(len), on_message, on_other);
          at += 4 + static_cast<int>(len);
        }
      }
    }
    if (r < kBatch) break;
  }
  return total;
}

int UdpmSocket::read_lc02(const std::uint8_t* d, int n, const std::function<void(const char*, const std::uint8_t*, int)>& on_message,
                          const std::function<void()>& on_other) {
  std::uint32_t magic = 0;
  if (n >= 8) std::memcpy(&magic, d, 4);
  const void* nul = n > 8 ? std::memchr(d + 8, 0, static_cast<std::size_t>(n - 8)) : nullptr;
  if (n < 9 || ntohl(magic) != kLc02 || nul == nullptr) {
    on_other();
    return 1;
  }
  const auto* ch_end = static_cast<const std::uint8_t*>(nul);
  const char* ch = reinterpret_cast<const char*>(d + 8);
  on_message(ch, ch_end + 1, static_cast<int>(d + n - (ch_end + 1)));
  return 1;
}

}  // namespace bus
