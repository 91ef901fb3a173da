// libFuzzer target: every bus message through the decode path of the component that reads it.
//
// Each input is a short run of the rendezvous chain (tools/lgc-bench/run.cpp, memq, every
// sensor on: IMU, CDUs, RR, AOT, LR, the LGC flying P12, the summary) into which the input's
// records are published between frames, as a stray or corrupted packet would arrive:
//   record = [frame u8][channel u8][length u16 little-endian][length bytes]
// `frame` picks the frame after which it is sent (mod the run's frames), `channel` one of the
// channels the run uses (kChannels, mod its size). Seeds (tests/fuzz/corpus/decode) hold real
// messages of every type, so mutations start past LCM's 8-byte type fingerprint.
//
// An undecodable message is dropped and counted on its channel (summary.json bus.faults,
// docs/bus-and-lockstep.md); the run goes on. Any exception out of the run, a crash or a
// sanitizer report is a finding.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "lgcb/aot_mark_request_t.hpp"
#include "lgcb/aot_mark_t.hpp"
#include "lgcb/dsky_keys_t.hpp"
#include "lgcb/effector_cmd_t.hpp"
#include "lgcb/frame_ack_t.hpp"
#include "lgcb/imu_cmd_t.hpp"
#include "lgcb/lgc_downlink_t.hpp"
#include "lgcb/lr_cmd_t.hpp"
#include "lgcb/lr_data_t.hpp"
#include "lgcb/panel_t.hpp"
#include "lgcb/rr_antenna_t.hpp"
#include "lgcb/rr_cmd_t.hpp"
#include "lgcb/rr_data_t.hpp"
#include "lgcb/touchdown_t.hpp"
#include "lgcb/uplink_words_t.hpp"
#include "lgcb/voice_pad_t.hpp"
#include "sim/core/bus.hpp"
#include "tools/lgc-bench/run.hpp"
#include "tools/lgc-bench/scenario.hpp"

namespace {

// Every channel a component subscribes to (radar_components.cpp, cdu_component.cpp,
// bus_adapter.cpp, lgc_component.cpp, imu/aot components, truth_component.cpp, summary.cpp,
// lockstep.cpp), for both vehicles where the name has one.
const std::vector<std::string> kChannels = {
    "FRAME_CLOCK",    "FRAME_ACK",      "LEM_TRUTH",     "CSM_TRUTH",      "LEM_EFFECTORS", "CSM_EFFECTORS",
    "LEM_IMU",        "LEM_IMU_GIMBAL", "LEM_IMU_CMD",   "LEM_CDU",        "LEM_CDU_DRIVE", "LEM_CDU_ACTUATION",
    "LEM_RR_DATA",    "LEM_RR_CMD",     "LEM_RR_ANTENNA", "CSM_RR_DATA",   "CSM_RR_CMD",    "CSM_RR_ANTENNA",
    "LEM_LR_DATA",    "LEM_LR_CMD",     "LEM_AOT_MARK",  "LEM_AOT_REQUEST", "LEM_DOWNLINK",  "LEM_TOUCHDOWN",
    // Appended (a seed's channel byte is an index here: the ones above keep theirs): the crew's
    // and the ground's inputs to the LGC (bus_adapter.cpp), the voice pad and the CSM's downlink
    // (summary.cpp, backup_gn.cpp).
    "LEM_DSKY_KEYS",  "LEM_PANEL",      "LEM_UPLINK",    "LEM_VOICE_PAD",  "CSM_DOWNLINK",
};

// A message of the type each reader decodes, all fields zero: the seed of a channel the seeding
// run does not send (no crew keys, no uplink, no touchdown in its first frames). Mutations then
// start from a valid fingerprint and layout.
template <class T>
std::vector<std::uint8_t> zero_message() {
  T m{};
  std::vector<std::uint8_t> b(static_cast<std::size_t>(m.getEncodedSize()));
  m.encode(b.data(), 0, static_cast<int>(b.size()));
  return b;
}
const std::map<std::string, std::vector<std::uint8_t> (*)()> kReaderType = {
    {"FRAME_ACK", zero_message<lgcb::frame_ack_t>},          {"CSM_EFFECTORS", zero_message<lgcb::effector_cmd_t>},
    {"LEM_IMU_CMD", zero_message<lgcb::imu_cmd_t>},          {"CSM_RR_DATA", zero_message<lgcb::rr_data_t>},
    {"CSM_RR_CMD", zero_message<lgcb::rr_cmd_t>},            {"CSM_RR_ANTENNA", zero_message<lgcb::rr_antenna_t>},
    {"LEM_LR_DATA", zero_message<lgcb::lr_data_t>},          {"LEM_LR_CMD", zero_message<lgcb::lr_cmd_t>},
    {"LEM_AOT_MARK", zero_message<lgcb::aot_mark_t>},        {"LEM_AOT_REQUEST", zero_message<lgcb::aot_mark_request_t>},
    {"LEM_TOUCHDOWN", zero_message<lgcb::touchdown_t>},      {"LEM_DSKY_KEYS", zero_message<lgcb::dsky_keys_t>},
    {"LEM_PANEL", zero_message<lgcb::panel_t>},              {"LEM_UPLINK", zero_message<lgcb::uplink_words_t>},
    {"LEM_VOICE_PAD", zero_message<lgcb::voice_pad_t>},      {"CSM_DOWNLINK", zero_message<lgcb::lgc_downlink_t>},
};

// The chain's ascent case places the LEM on its launch site (sim.lem.site, whatever a --set
// says), and the landing radar's mesh must lie under that site (scenario.cpp,
// check_terrain_covers_site): the radar's site is the case's, read from a first load without it.
bench::Scenario& scenario() {
  static bench::Scenario sc = [] {
    const std::string file = std::string(LGCB_SOURCE_DIR) + "/scenarios/r446/chain_fig7_34.yaml";
    std::vector<std::string> sets = {"duration_s=0.08", "lem.aot.enabled=true", "log.enabled=false"};
    const bench::Scenario first = bench::load_scenario(file, sets);
    for (const char* s : {"lem.lr.enabled=true", "lem.lr.terrain_file=scenarios/terrain/flat.obj"}) sets.push_back(s);
    // Both sites: the loader checks them equal before the case is applied (which then sets
    // sim.lem.site to the same point).
    for (const char* key : {"lem.lr.site", "sim.lem.site"}) {
      char lat[96], lon[96];
      std::snprintf(lat, sizeof lat, "%s.latitude_deg=%.17g", key, first.sim.lem.site.latitude_deg);
      std::snprintf(lon, sizeof lon, "%s.longitude_deg=%.17g", key, first.sim.lem.site.longitude_deg);
      sets.push_back(lat);
      sets.push_back(lon);
    }
    return bench::load_scenario(file, sets);
  }();
  return sc;
}

struct Record {
  int frame;
  const std::string* channel;
  const std::uint8_t* data;
  int size;
};

}  // namespace

// LGCB_FUZZ_MAKE_CORPUS=DIR: writes one seed per channel, the first message the run sends on it
// (a record for the frame it was sent in) or, for a channel it does not send, kReaderType's zero
// message after frame 1; and lists the channels the run uses that kChannels lacks. This is how
// tests/fuzz/corpus/decode was made.
extern "C" int LLVMFuzzerInitialize(int*, char***) {
  const char* dir = std::getenv("LGCB_FUZZ_MAKE_CORPUS");
  if (!dir) return 0;
  bench::Scenario sc = scenario();
  std::map<std::string, std::vector<std::uint8_t>> first;
  std::int64_t frame = 0;
  bench::RunOptions ro;
  ro.on_bus = [&](bus::Bus& b) {
    b.subscribe_raw(".*", [&](const std::string& ch, const std::uint8_t* d, int n) {
      if (first.count(ch)) return;
      std::vector<std::uint8_t> rec = {static_cast<std::uint8_t>(frame), 0, static_cast<std::uint8_t>(n & 0xff),
                                       static_cast<std::uint8_t>(n >> 8)};
      rec.insert(rec.end(), d, d + n);
      first[ch] = rec;
    });
  };
  ro.on_frame = [&](std::int64_t f) { frame = f + 1; };
  bench::run_scenario(sc, ro);
  for (const auto& [ch, make] : kReaderType) {
    if (first.count(ch)) continue;
    const std::vector<std::uint8_t> m = make();
    std::vector<std::uint8_t> rec = {1, 0, static_cast<std::uint8_t>(m.size() & 0xff), static_cast<std::uint8_t>(m.size() >> 8)};
    rec.insert(rec.end(), m.begin(), m.end());
    first[ch] = rec;
  }
  for (auto& [ch, rec] : first) {
    const auto it = std::find(kChannels.begin(), kChannels.end(), ch);
    if (it == kChannels.end()) {
      std::fprintf(stderr, "fuzz_decode: channel %s is not in kChannels\n", ch.c_str());
      continue;
    }
    rec[1] = static_cast<std::uint8_t>(it - kChannels.begin());
    std::ofstream(std::string(dir) + "/" + ch, std::ios::binary).write(reinterpret_cast<const char*>(rec.data()),
                                                                       static_cast<std::streamsize>(rec.size()));
  }
  std::fprintf(stderr, "fuzz_decode: %zu seeds written to %s\n", first.size(), dir);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  bench::Scenario sc = scenario();
  const std::int64_t frames = sc.frames();
  std::vector<Record> records;
  for (std::size_t i = 0; i + 4 <= size;) {
    const int frame = static_cast<int>(data[i] % frames);
    const std::string* ch = &kChannels[data[i + 1] % kChannels.size()];
    std::size_t n = data[i + 2] | (static_cast<std::size_t>(data[i + 3]) << 8);
    i += 4;
    if (n > size - i) n = size - i;
    records.push_back({frame, ch, data + i, static_cast<int>(n)});
    i += n;
  }
  bus::Bus* bus = nullptr;
  bench::RunOptions ro;
  ro.on_bus = [&bus](bus::Bus& b) { bus = &b; };
  ro.on_frame = [&](std::int64_t f) {
    for (const auto& r : records)
      if (r.frame == f) bus->publish_raw(*r.channel, r.data, r.size);
  };
  bench::run_scenario(sc, ro);
  return 0;
}
