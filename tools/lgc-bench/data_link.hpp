#pragma once
// The data link's radio between the two computers (scenario key `data_link`,
// docs/csm-computer.md): each computer's transmitted INLINK words (CSM_UPLINK_TX, LEM_UPLINK_TX)
// delivered to the other (LEM_UPLINK, CSM_UPLINK) in the frame they were sent, with the faults
// the scenario injects on chosen words of a direction's stream or over chosen times:
//   flip_bit    word `word` of the stream (0 = the first sent) with bit `bit` (1..15) flipped:
//               its three copies disagree (the LGC's UPRUPT finds it);
//   substitute  word `word` replaced by the whole character `key` (a DSKY key code), three
//               consistent copies: only the block's checksum (or its form) can find it;
//   outage      every word sent in [from_s, to_s) lost.
// Runs after the computers in the lockstep order (the LGC takes the words a frame later).
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <lgcb/frame_clock_t.hpp>
#include <lgcb/uplink_words_t.hpp>

#include "sim/core/bus.hpp"
#include "sim/core/config.hpp"
#include "sim/core/lockstep.hpp"

namespace bench {

enum class LinkFaultKind : std::int8_t { flip_bit, substitute, outage };
constexpr auto enum_names(LinkFaultKind) { return cfg::names("flip_bit", "substitute", "outage"); }
enum class LinkDirection : std::int8_t { to_lem, to_csm };
constexpr auto enum_names(LinkDirection) { return cfg::names("to_lem", "to_csm"); }

struct LinkFault {
  LinkFaultKind kind = LinkFaultKind::flip_bit;
  LinkDirection direction = LinkDirection::to_lem;
  int word = 0;        // flip_bit, substitute: the word's index in the stream sent
  int bit = 1;         // flip_bit: 1..15
  int key = 0;         // substitute: the DSKY key code sent instead (0..31)
  double from_s = 0.0, to_s = 0.0;  // outage: the words sent in [from_s, to_s) are lost

  template <class A>
  void visit(A& a) {
    a.field("kind", kind, "flip_bit | substitute | outage [-]");
    a.field("direction", direction, "to_lem (the CMC's words) | to_csm (the LGC's) [-]");
    a.field("word", word, "flip_bit, substitute: index of the word in the stream sent, from 0 [-]");
    a.check(word >= 0, "must not be negative");
    a.field("bit", bit, "flip_bit: the bit flipped, 1..15 [-]");
    a.check(bit >= 1 && bit <= 15, "must be within 1..15");
    a.field("key", key, "substitute: the key code sent instead, 0..31 [-]");
    a.check(key >= 0 && key <= 31, "must be within 0..31");
    a.field("from_s", from_s, "outage: start [s]");
    a.field("to_s", to_s, "outage: end [s]");
    a.check(kind != LinkFaultKind::outage || to_s > from_s, "outage: to_s must be after from_s");
  }
};

struct DataLinkConfig {
  std::vector<LinkFault> faults;
  template <class A>
  void visit(A& a) {
    a.list("faults", faults);
  }
};

// What the link carried, for the summary (summary.json `data_link`).
struct DataLinkCounts {
  int sent = 0, delivered = 0, lost = 0, changed = 0;
};

class DataLink final : public sim::Component {
 public:
  DataLink(bus::Bus& b, const DataLinkConfig& cfg);
  std::string_view name() const override { return "DATA_LINK"; }
  bool ready(std::int64_t frame) const override { return clock_.has(frame); }
  void step(std::int64_t frame) override;
  const DataLinkCounts& counts(LinkDirection d) const { return dir_[static_cast<int>(d)].counts; }

 private:
  struct Direction {
    LinkDirection which;
    std::string out;  // the receiver's channel
    std::vector<std::uint16_t> pending;
    std::vector<sim::time_ns> pending_t;
    std::int64_t index = 0;  // stream index of the next word sent
    std::int64_t seq = 0;
    DataLinkCounts counts;
  };
  void relay(Direction& d, std::int64_t frame);

  bus::Bus& bus_;
  DataLinkConfig cfg_;
  sim::Latest<lgcb::frame_clock_t> clock_;
  Direction dir_[2];
};

}  // namespace bench
