// The udpm socket's bundles (sim/core/udpm_socket.hpp, URL option bundle=1): what one flush
// queued arrives as the same LC02 messages in the same order, whether bundled or not; a bundle
// whose record overruns its datagram is counted as something other than a bench message, and
// what came before it in the bundle is kept.
#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstring>
#include <string>
#include <vector>

#include "sim/core/udpm_socket.hpp"

namespace {

const int kPort = 7950 + getpid() % 40;
std::string url(const char* opts) { return "udpm://239.255.76.67:" + std::to_string(kPort) + "?ttl=0" + opts; }

struct Received {
  std::vector<std::string> messages;  // "CHANNEL:payload"
  int others = 0;
};

Received read_all(bus::UdpmSocket& s) {
  Received r;
  const auto on_message = [&](const char* ch, const std::uint8_t* p, int n) {
    r.messages.push_back(std::string(ch) + ":" + std::string(reinterpret_cast<const char*>(p), static_cast<std::size_t>(n)));
  };
  const auto on_other = [&] { ++r.others; };
  // Until a 20 ms wait brings nothing more (what was sent is on loopback already).
  for (int waits = 0; waits < 50; ++waits)
    if (s.receive(20, on_message, on_other) == 0 && (!r.messages.empty() || r.others > 0)) break;
  return r;
}

// Two of the 30,000-byte messages do not fit one bundle (a second datagram); the 62,000-byte one
// fits none and goes as a plain LC02 datagram between them, in order.
void send_messages(bus::UdpmSocket& s) {
  const std::string big(30000, 'x'), huge(62000, 'y');
  for (const auto& [ch, body] :
       std::vector<std::pair<std::string, std::string>>{{"A", "one"}, {"B", big}, {"C", big}, {"H", huge}, {"D", "four"}})
    s.queue(ch, reinterpret_cast<const std::uint8_t*>(body.data()), static_cast<int>(body.size()));
  s.flush();
}

TEST(UdpmBundle, BundledAndPlainDeliverTheSameMessagesInOrder) {
  for (const char* opts : {"", "&bundle=1"}) {
    SCOPED_TRACE(opts);
    bus::UdpmSocket rx(url(""));
    bus::UdpmSocket tx(url(opts));
    send_messages(tx);
    const Received r = read_all(rx);
    ASSERT_EQ(r.messages.size(), 5u);
    EXPECT_EQ(r.messages[0], "A:one");
    EXPECT_EQ(r.messages[1], "B:" + std::string(30000, 'x'));
    EXPECT_EQ(r.messages[2], "C:" + std::string(30000, 'x'));
    EXPECT_EQ(r.messages[3], "H:" + std::string(62000, 'y'));
    EXPECT_EQ(r.messages[4], "D:four");
    EXPECT_EQ(r.others, 0);
  }
}

TEST(UdpmBundle, BadOptionRefused) {
  EXPECT_THROW(bus::UdpmSocket(url("&bundle=2")), std::exception);
}

// A hand-made bundle: one good record, then a length past the datagram's end.
TEST(UdpmBundle, OverrunningRecordIsCountedAndTheRecordsBeforeItKept) {
  bus::UdpmSocket rx(url(""));
  std::vector<std::uint8_t> d = {'L', 'G', 'B', '1'};
  const std::string lc02 = std::string("LC02") + std::string(4, '\0') + "CH" + std::string(1, '\0') + "payload";
  const std::uint32_t len = htonl(static_cast<std::uint32_t>(lc02.size()));
  d.insert(d.end(), reinterpret_cast<const std::uint8_t*>(&len), reinterpret_cast<const std::uint8_t*>(&len) + 4);
  d.insert(d.end(), lc02.begin(), lc02.end());
  const std::uint32_t bad = htonl(1000);
  d.insert(d.end(), reinterpret_cast<const std::uint8_t*>(&bad), reinterpret_cast<const std::uint8_t*>(&bad) + 4);
  d.push_back('z');
  const int fd = socket(AF_INET, SOCK_DGRAM, 0);
  ASSERT_GE(fd, 0);
  const unsigned char ttl = 0;
  setsockopt(fd, IPPROTO_IP, IP_MULTICAST_TTL, &ttl, sizeof ttl);
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_port = htons(static_cast<std::uint16_t>(kPort));
  inet_pton(AF_INET, "239.255.76.67", &to.sin_addr);
  ASSERT_EQ(sendto(fd, d.data(), d.size(), 0, reinterpret_cast<sockaddr*>(&to), sizeof to), static_cast<ssize_t>(d.size()));
  close(fd);
  const Received r = read_all(rx);
  ASSERT_EQ(r.messages.size(), 1u);
  EXPECT_EQ(r.messages[0], "CH:payload");
  EXPECT_EQ(r.others, 1);
}

}  // namespace
