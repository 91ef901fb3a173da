#pragma once
// The AGC's I/O channels: 15-bit registers addressed by (octal) number. Inputs are written by the
// bench (through the bus adapter); outputs are written by programs, and the Computer writes them
// at the emulated time the writing job or task completes. Every output change is logged with its
// sim time so the bus adapter can publish it in the frame it happened.
#include <array>
#include <cstdint>
#include <vector>

#include "lgc/io/channel_bits.hpp"
#include "sim/core/time.hpp"

namespace lgc::io {

struct ChannelEvent {
  sim::time_ns t_ns;
  std::uint8_t channel;
  std::uint16_t old_value;
  std::uint16_t new_value;
};

class Channels {
 public:
  static constexpr int kChannels = 0100;  // 64 channels, 00-77 octal

  Channels() { regs_.fill(0); }

  std::uint16_t read(int ch) const { return regs_[static_cast<std::size_t>(ch) & (kChannels - 1)]; }
  // Logical state of a named bit (active-low bits inverted).
  bool test(ChannelBit b) const { return ((read(b.channel) & b.mask()) != 0) != b.active_low; }

  // Output writes, logged with their time when they change the register.
  void write(int ch, std::uint16_t value, sim::time_ns t);
  void write_masked(int ch, std::uint16_t mask, std::uint16_t value, sim::time_ns t) {
    write(ch, static_cast<std::uint16_t>((read(ch) & ~mask) | (value & mask)), t);
  }
  void set(ChannelBit b, bool on, sim::time_ns t) {
    write_masked(b.channel, b.mask(), (on != b.active_low) ? b.mask() : 0, t);
  }

  // Input writes by the bench: not logged (they are the bench's own data).
  void set_input(int ch, std::uint16_t value) { regs_[static_cast<std::size_t>(ch) & (kChannels - 1)] = value & 0x7FFF; }
  void set_input(ChannelBit b, bool on);

  // Output changes since the last clear_events() (the Computer clears at each frame start).
  const std::vector<ChannelEvent>& events() const { return events_; }
  void clear_events() { events_.clear(); }

 private:
  std::array<std::uint16_t, kChannels> regs_;
  std::vector<ChannelEvent> events_;
};

}  // namespace lgc::io
