#include "tools/lgc-bench/data_link.hpp"

#include "lgc/uplink/uplink_format.hpp"

namespace bench {

DataLink::DataLink(bus::Bus& b, const DataLinkConfig& cfg)
    : bus_(b), cfg_(cfg), clock_(b, "FRAME_CLOCK"),
      dir_{{LinkDirection::to_lem, "LEM_UPLINK", {}, {}, 0, 0, {}}, {LinkDirection::to_csm, "CSM_UPLINK", {}, {}, 0, 0, {}}} {
  const auto take = [](Direction& d) {
    return [&d](const lgcb::uplink_words_t& m) {
      const int n = m.n_words >= 0 && static_cast<std::size_t>(m.n_words) <= m.word.size() ? m.n_words : 0;
      for (int i = 0; i < n; ++i) {
        d.pending.push_back(static_cast<std::uint16_t>(m.word[static_cast<std::size_t>(i)] & 077777));
        d.pending_t.push_back(m.t_ns);
      }
    };
  };
  b.subscribe<lgcb::uplink_words_t>("CSM_UPLINK_TX", take(dir_[0]));
  b.subscribe<lgcb::uplink_words_t>("LEM_UPLINK_TX", take(dir_[1]));
}

void DataLink::step(std::int64_t frame) {
  for (Direction& d : dir_) relay(d, frame);
}

void DataLink::relay(Direction& d, std::int64_t frame) {
  if (d.pending.empty()) return;
  lgcb::uplink_words_t out{};
  for (std::size_t i = 0; i < d.pending.size(); ++i, ++d.index) {
    ++d.counts.sent;
    std::uint16_t w = d.pending[i];
    bool lost = false, changed = false;
    for (const LinkFault& f : cfg_.faults) {
      if (f.direction != d.which) continue;
      switch (f.kind) {
        case LinkFaultKind::flip_bit:
          if (f.word == d.index) w = static_cast<std::uint16_t>(w ^ (1u << (f.bit - 1))), changed = true;
          break;
        case LinkFaultKind::substitute:
          if (f.word == d.index) w = lgc::uplink::inlink_word(static_cast<std::uint16_t>(f.key)), changed = true;
          break;
        case LinkFaultKind::outage:
          if (d.pending_t[i] >= sim::from_seconds(f.from_s) && d.pending_t[i] < sim::from_seconds(f.to_s)) lost = true;
          break;
      }
    }
    if (lost) {
      ++d.counts.lost;
      continue;
    }
    d.counts.changed += changed ? 1 : 0;
    ++d.counts.delivered;
    out.word.push_back(static_cast<std::int16_t>(w));
  }
  d.pending.clear();
  d.pending_t.clear();
  if (out.word.empty()) return;
  out.t_ns = clock_.msg().t_ns;
  out.frame = frame;
  out.seq = ++d.seq;
  out.n_words = static_cast<std::int16_t>(out.word.size());
  bus_.publish(d.out, out);
}

}  // namespace bench
