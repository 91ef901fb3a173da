#include "tools/lgc-bench/voice_pad.hpp"

#include <cmath>
#include <string>

namespace bench {

namespace {

double rounded(double x, double unit) { return std::round(x / unit) * unit; }

}  // namespace

std::optional<lgcb::voice_pad_t> pad_on_downlink(const lgcb::lgc_downlink_t& m) {
  double flag = -1, seq = -1, tig = NAN, tarr = NAN, dvt = NAN, dv[3] = {NAN, NAN, NAN};
  for (int i = 0; i < m.n_values; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const std::string& n = m.names[k];
    const double v = m.values[k];
    if (n == "BGFLAG") flag = v;
    else if (n == "BGSEQ") seq = v;
    else if (n == "BGTIG") tig = v;
    else if (n == "BGTARR") tarr = v;
    else if (n == "BGDVT") dvt = v;
    else if (n == "BGDELV.x") dv[0] = v;
    else if (n == "BGDELV.y") dv[1] = v;
    else if (n == "BGDELV.z") dv[2] = v;
  }
  if (flag < 0 || (static_cast<int>(flag) & 4) == 0 || seq < 1) return std::nullopt;
  lgcb::voice_pad_t p{};
  p.seq = static_cast<std::int32_t>(seq);
  // The digits read: Delta V to 0.1 fps (the DSKY's XXXX.X fps), times to 0.01 s. A value the
  // list lacks stays NaN: the back-up G&N refuses such a pad.
  p.t_ig_s = rounded(tig, 0.01);
  p.t_arrival_s = rounded(tarr, 0.01);
  p.dvt_fps = rounded(dvt, 0.1);
  for (int i = 0; i < 3; ++i) p.dv_mci_fps[i] = rounded(dv[i], 0.1);
  return p;
}

VoicePad::VoicePad(bus::Bus& b, const VoicePadConfig& cfg) : bus_(b), cfg_(cfg), clock_(b, "FRAME_CLOCK") {
  b.subscribe<lgcb::lgc_downlink_t>("CSM_DOWNLINK", [this](const lgcb::lgc_downlink_t& m) {
    if (reading_) return;
    const auto p = pad_on_downlink(m);
    if (!p || p->seq <= voiced_seq_) return;
    reading_ = p;
    reading_->t_ns = m.t_ns;  // when the crew first sees it
  });
}

void VoicePad::step(std::int64_t frame) {
  const lgcb::frame_clock_t& c = clock_.msg();
  if (!reading_ || c.t_ns < reading_->t_ns + sim::from_seconds(cfg_.read_s)) return;
  lgcb::voice_pad_t out = *reading_;
  out.t_ns = c.t_ns;
  out.frame = frame;
  voiced_seq_ = out.seq;
  reading_.reset();
  bus_.publish("LEM_VOICE_PAD", out);
}

}  // namespace bench
