#pragma once
// The R-446 registry (tests/acceptance/disagreements.yaml; format and procedure in
// docs/disagreements.md). Every comparison of a number with R-446 that goes through r446::check
// names an id. The id is listed in the registry either as reproduced (the check must then hold
// within its tolerance) or as a disagreement. A disagreement is not skipped: the test guards our
// measured value, and fails when the number moves outside the noise band recorded with it (an
// improvement shows up as a changed value to update) or when it comes inside R-446's tolerance
// (the entry is then stale and moves to `reproduced`). Either way the line printed gives R-446's
// value, ours and the difference.
#include <string>
#include <vector>

namespace r446 {

struct Disagreement {
  std::string id, figure, units;
  double r446_value = 0, measured = 0, band = 0;
  std::string noise, band_why, run, arithmetic, cause, docs;
};
struct Reproduced {
  std::string id, figure;
};
struct Registry {
  std::vector<Disagreement> disagreements;
  std::vector<Reproduced> reproduced;
  const Disagreement* find_disagreement(const std::string& id) const;
  const Reproduced* find_reproduced(const std::string& id) const;
};

// The registry file (LGCB_SOURCE_DIR/tests/acceptance/disagreements.yaml), loaded once. A file
// that does not parse, or an entry missing a field, throws std::runtime_error naming the file,
// the entry and the field.
const Registry& registry();
Registry load_registry(const std::string& path);
std::string registry_path();

// ours against R-446's value within +/- tolerance (the check's own, fixed by what the figure
// supports: say why at the call).
void check(const std::string& id, double ours, double r446_value, double tolerance);

// R-446's value inside our interval [lo, hi]: the spread of our ensemble where R-446's number is
// a single simulation, or the confidence interval of our statistic where it is a statistic too.
// `ours` is the number printed and guarded (the ensemble's median, or the statistic).
void check_inside(const std::string& id, double ours, double r446_value, double lo, double hi);

}  // namespace r446
