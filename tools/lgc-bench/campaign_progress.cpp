#include "tools/lgc-bench/campaign_progress.hpp"

#include <cmath>

namespace bench {

namespace {

std::string duration(double s) {
  if (!std::isfinite(s) || s < 0) return "--";
  const long t = std::lround(s);
  char b[32];
  if (t >= 3600)
    std::snprintf(b, sizeof b, "%ldh%02ldm", t / 3600, t / 60 % 60);
  else if (t >= 60)
    std::snprintf(b, sizeof b, "%ldm%02lds", t / 60, t % 60);
  else
    std::snprintf(b, sizeof b, "%lds", t);
  return b;
}

}  // namespace

CampaignProgress::CampaignProgress(Mode mode, int total, std::FILE* out) : mode_(mode), total_(total), out_(out) {}

std::string CampaignProgress::line(Mode mode, int total, int done, int failed, double elapsed_s) {
  const double rate = elapsed_s > 0 ? done / elapsed_s : 0.0;
  char rate_s[32];
  if (done > 0 && rate > 0)
    std::snprintf(rate_s, sizeof rate_s, "%.2f runs/s", rate);
  else
    std::snprintf(rate_s, sizeof rate_s, "-- runs/s");
  const std::string left = done >= total ? "0s" : (done > 0 && rate > 0 ? duration((total - done) / rate) : "--");
  char b[256];
  if (mode == Mode::bar) {
    constexpr int kWidth = 24;
    const int fill = total > 0 ? done * kWidth / total : kWidth;
    std::string bar(static_cast<std::size_t>(fill), '#');
    bar.resize(kWidth, '-');
    std::snprintf(b, sizeof b, "  montecarlo [%s] %d/%d runs, %d failed, %s, %s left", bar.c_str(), done, total, failed, rate_s,
                  left.c_str());
  } else {
    std::snprintf(b, sizeof b, "montecarlo: %d/%d runs, %d failed, %s, %s left, %s elapsed", done, total, failed, rate_s,
                  left.c_str(), duration(elapsed_s).c_str());
  }
  return b;
}

void CampaignProgress::print(int done, int failed, bool force) {
  if (mode_ == Mode::off) return;
  const auto now = std::chrono::steady_clock::now();
  const auto min_gap = mode_ == Mode::bar ? std::chrono::milliseconds(200) : std::chrono::milliseconds(10000);
  if (!force && printed_ && now - last_ < min_gap) return;
  last_ = now;
  printed_ = true;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const std::string s = line(mode_, total_, done, failed, elapsed);
  if (mode_ == Mode::bar)
    std::fprintf(out_, "\r%s\033[K", s.c_str());
  else
    std::fprintf(out_, "%s\n", s.c_str());
  std::fflush(out_);
}

void CampaignProgress::update(int done, int failed) { print(done, failed, false); }

void CampaignProgress::finish(int done, int failed) {
  if (mode_ == Mode::off) return;
  print(done, failed, true);
  if (mode_ == Mode::bar) std::fprintf(out_, "\n");
  std::fflush(out_);
}

}  // namespace bench
