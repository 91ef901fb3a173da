#pragma once
// Writes an LCM event log (the format lcm-logplayer, lcm-spy and lcm::LogFile read) through one
// buffer of our own: liblcm's lcm_eventlog_write_event makes seven fwrite calls an event, which
// cost the chain with its log on about a tenth of its instructions (docs/montecarlo.md). The bytes
// are liblcm's, event for event (tests/tools/test_lcm_log_writer.cpp holds them to liblcm's writer
// and reader):
//
//   uint32 0xEDA1DA01   sync word                     all fields big-endian
//   int64  eventnum     0, 1, 2, ... in the order written
//   int64  timestamp    us (the bench's: sim time)
//   int32  channel length, int32 data length, the channel's bytes (no NUL), the data
//
// The buffer goes to the file when it holds kBuffer bytes and at close(); a run killed by SIGKILL
// loses what is in it (at most kBuffer bytes), as it lost stdio's buffer before.
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace bench {

class LcmLogWriter {
 public:
  static constexpr std::size_t kBuffer = 1 << 16;

  explicit LcmLogWriter(const std::string& path);  // throws bus::Error if it cannot be created
  ~LcmLogWriter();                                 // closes; an error there is not thrown
  LcmLogWriter(const LcmLogWriter&) = delete;
  LcmLogWriter& operator=(const LcmLogWriter&) = delete;

  // Throws bus::Error when the file cannot take it (disk full).
  void write(std::int64_t timestamp_us, const std::string& channel, const std::uint8_t* data, int size);
  void close();  // flushes and closes; throws bus::Error if the last bytes cannot be written
  std::int64_t events() const { return next_event_; }

 private:
  void flush();

  std::FILE* f_ = nullptr;
  std::string path_;
  std::vector<std::uint8_t> buf_;
  std::int64_t next_event_ = 0;
};

}  // namespace bench
