#pragma once
// A campaign's progress on stderr: runs done, failed, rate and time left. On a terminal one bar
// redrawn in place (at most 5 times a second); elsewhere (a log, CI, a pipe) a plain line at most
// every 10 s and at the end. tools/lgc_mc.py (the Dask driver) prints the same two forms.
#include <chrono>
#include <cstdio>
#include <string>

namespace bench {

class CampaignProgress {
 public:
  enum class Mode { off, bar, lines };
  CampaignProgress(Mode mode, int total, std::FILE* out = stderr);
  // After each finished run (ok or failed).
  void update(int done, int failed);
  // Ends the bar's line; prints the final plain line.
  void finish(int done, int failed);

  // "  montecarlo [######------]  37/200 runs, 1 failed, 1.82 runs/s, 1m31s left" (bar)
  // "montecarlo: 37/200 runs, 1 failed, 1.82 runs/s, 1m31s left, 20s elapsed" (lines)
  static std::string line(Mode mode, int total, int done, int failed, double elapsed_s);

 private:
  void print(int done, int failed, bool force);
  Mode mode_;
  int total_;
  std::FILE* out_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now(), last_{};
  bool printed_ = false;
};

}  // namespace bench
