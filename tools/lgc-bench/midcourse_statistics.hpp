#pragma once
// R-446 Fig. 7.22's statistics of a Monte Carlo of P20's midcourse corrections, from the runs'
// summary.json `lem_rendezvous` blocks (montecarlo.json `lem_rendezvous_midcourse`):
//  - the number of corrections per run and the modal count;
//  - over the runs with the modal count, per correction: the median decision and ignition times
//    and the rms of the commanded magnitude |Delta-V-hat| (Fig. 7.22's "TIME" and "RMS Delta-V");
//  - their sum, Fig. 7.22's "total Delta-V requirement" (13.8 + 7.7 + 5.5 = 27 on its first
//    row, docs/lgc-rendezvous.md "Readings" 8), with a 95 % bootstrap interval over the runs;
//  - the per-run total (commanded and PIPA-measured): mean with its 95 % interval, quantiles;
//  - the final miss (lem_rendezvous.final_miss_ft) and the navigation at the last mark against
//    the filter's own sigma (rms of error / sigma).
#include <memory>
#include <vector>

#include <nlohmann/json.hpp>

namespace bench {

// Empty (null) when no run flew midcourse corrections.
nlohmann::ordered_json midcourse_statistics(const std::vector<nlohmann::ordered_json>& summaries);

// The same statistics fed one summary at a time, keeping only the few numbers per run that they
// read (the corrections, the final miss, the last mark's errors and sigmas): a campaign's
// aggregation need not hold its summaries.
class MidcourseStatistics {
 public:
  MidcourseStatistics();
  ~MidcourseStatistics();
  void add(const nlohmann::ordered_json& summary);
  nlohmann::ordered_json result() const;  // null when no run flew midcourse corrections

 private:
  struct Runs;
  std::unique_ptr<Runs> runs_;
};

}  // namespace bench
