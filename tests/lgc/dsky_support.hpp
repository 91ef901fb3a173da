#pragma once
// A bare LGC with PINBALL, the test's hands on its keyboard and eyes on its relays: keys go to
// channel 15 one a frame (as the bus adapter delivers them), the relay words written on channel
// 10 are kept per row, as the DSKY's latching relays keep them.
#include <array>
#include <string>

#include "lgc/exec/computer.hpp"
#include "lgc/io/dsky_relay.hpp"
#include "lgc/programs/pinball.hpp"

namespace lgc::test {

inline int key_code(char ch) {
  namespace k = io::dsky::key;
  switch (ch) {
    case 'V': return k::kVerb;
    case 'N': return k::kNoun;
    case 'E': return k::kEntr;
    case 'R': return k::kRset;
    case 'K': return k::kKeyRel;
    case 'C': return k::kClr;
    case '+': return k::kPlus;
    case '-': return k::kMinus;
    case '0': return k::k0;
    default: return ch - '0';
  }
}

struct Dsky {
  Computer c;
  programs::Pinball* pin = nullptr;
  std::unique_ptr<programs::Pinball> owned;
  std::array<std::uint16_t, io::dsky::kRows> relay{};
  std::int64_t frame = 0;
  // Each time a row's relay word changed: when (the sim time of its release) and to what.
  std::vector<io::ChannelEvent> relay_log;

  explicit Dsky(const ComputerConfig& cc = {}, programs::DskyConfig dc = {}) : c(cc) {
    c.registry().allocate("MODREG", 1, 14, "");
    owned = std::make_unique<programs::Pinball>(c, dc);
    pin = owned.get();
    pin->start();
  }
  void step() {
    c.run_frame(frame * sim::kNsPerCentisecond, sim::kNsPerCentisecond);
    ++frame;
    for (const auto& ev : c.channels().events()) {
      if (ev.channel != io::chan::kDskyRelay) continue;
      const int row = io::dsky::select_of(ev.new_value);
      if (row < 1 || row > io::dsky::kRows) continue;
      relay[static_cast<std::size_t>(row - 1)] = ev.new_value;
      relay_log.push_back(ev);
    }
  }
  void run_s(double s) {
    const auto n = static_cast<std::int64_t>(s * 100 + 0.5);
    for (std::int64_t i = 0; i < n; ++i) step();
  }
  void key(int code) {
    c.key_code(static_cast<std::uint16_t>(code));
    step();
  }
  void keys(const std::string& s) {
    for (char ch : s) key(key_code(ch));
  }
  io::dsky::Decoded shown() const { return io::dsky::decode(relay); }
};

}  // namespace lgc::test
