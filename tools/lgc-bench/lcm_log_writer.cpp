#include "tools/lgc-bench/lcm_log_writer.hpp"

#include <cstring>

#include "sim/core/bus.hpp"

namespace bench {

namespace {

constexpr std::uint32_t kSync = 0xEDA1DA01u;  // liblcm's eventlog.c MAGIC

void put_be32(std::uint8_t* p, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) p[i] = static_cast<std::uint8_t>(v >> (24 - 8 * i));
}
void put_be64(std::uint8_t* p, std::uint64_t v) {
  for (int i = 0; i < 8; ++i) p[i] = static_cast<std::uint8_t>(v >> (56 - 8 * i));
}

}  // namespace

LcmLogWriter::LcmLogWriter(const std::string& path) : path_(path) {
  f_ = std::fopen(path.c_str(), "wb");
  if (f_ == nullptr) throw bus::Error("cannot open the log file " + path + " for writing");
  // Our buffer is the only one: stdio's would be allocated at the first write, mid-run
  // (tests/tools/test_runner_no_alloc.cpp), and copied through for nothing.
  std::setvbuf(f_, nullptr, _IONBF, 0);
  buf_.reserve(kBuffer);
}

LcmLogWriter::~LcmLogWriter() {
  try {
    close();
  } catch (const bus::Error&) {
    // A destructor runs while an error is already on its way out (run_scenario's unwinding).
  }
}

void LcmLogWriter::flush() {
  if (buf_.empty()) return;
  if (std::fwrite(buf_.data(), 1, buf_.size(), f_) != buf_.size())
    throw bus::Error("writing the log " + path_ + " failed (disk full?)");
  buf_.clear();
}

void LcmLogWriter::write(std::int64_t timestamp_us, const std::string& channel, const std::uint8_t* data, int size) {
  if (f_ == nullptr) throw bus::Error("the log " + path_ + " is closed");
  const std::size_t n = 28 + channel.size() + static_cast<std::size_t>(size);
  if (buf_.size() + n > kBuffer) flush();
  if (n > kBuffer) buf_.reserve(n);
  const std::size_t at = buf_.size();
  buf_.resize(at + n);
  std::uint8_t* p = buf_.data() + at;
  put_be32(p, kSync);
  put_be64(p + 4, static_cast<std::uint64_t>(next_event_));
  put_be64(p + 12, static_cast<std::uint64_t>(timestamp_us));
  put_be32(p + 20, static_cast<std::uint32_t>(channel.size()));
  put_be32(p + 24, static_cast<std::uint32_t>(size));
  std::memcpy(p + 28, channel.data(), channel.size());
  if (size > 0) std::memcpy(p + 28 + channel.size(), data, static_cast<std::size_t>(size));
  if (buf_.size() >= kBuffer) flush();  // an event as large as the buffer goes out at once
  ++next_event_;
}

void LcmLogWriter::close() {
  if (f_ == nullptr) return;
  std::FILE* f = f_;
  try {
    flush();
  } catch (...) {
    f_ = nullptr;
    std::fclose(f);
    throw;
  }
  f_ = nullptr;
  if (std::fclose(f) != 0) throw bus::Error("closing the log " + path_ + " failed (disk full?)");
}

}  // namespace bench
