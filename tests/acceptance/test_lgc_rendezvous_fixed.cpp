// P20's navigation filter in the LGC's fixed point against the same filter in double, over a whole
// standard ascent rendezvous (scenarios/r446/p20_fig7_22.yaml, injection errors drawn per seed,
// three midcourse corrections): the flight ScaledNavigator<FlightArith> beside its double twin
// ScaledNavigator<RefArith> fed the same pre-mark state and the same marks at every mark cycle
// (lem.lgc.rendezvous.twin, lgc/programs/rendezvous_instruments.hpp).
//
// Truths, both independent of the flight words:
//  - the double twin (the second method): its post-mark estimate minus the flight's must lie
//    within what the flight words' scales allow per cycle (TWBNDR/TWBNDV: W_s z rounded to B4
//    before the NORM shift, so the weighting vector is good to 8u/s with u = 2^-28; the B4
//    quotient and product; a mark's difference seen by the next mark; rendezvous_instruments.hpp
//    derives it). Held over the midcourse phase, the marks up to the 25 nm correction: the angle
//    scales hold there (range > 42 km, scaled_navigator.hpp); after it the range falls below
//    42 km, |b_s| leaves B0 and the flight filter departs from the twin by design (printed).
//  - positive definiteness: the smallest eigenvalue of the flight E's correlation matrix
//    (EIGMIN, over the eight states with a prior variance) at every mark cycle above 2^-40 =
//    1e-12, far above the 2^-53 of a double eigen-solve of a singular matrix.
// The same seed flown with `arithmetic: reference` is printed beside: its mark times differ (the
// flight jobs' cycle cost moves the time of lock and reading), so it sees other RR noise and
// flies other corrections, and its difference from the flight run is that of two draws.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "tools/lgc-bench/run.hpp"
#include "tools/lgc-bench/scenario.hpp"

namespace {

const std::string kScenario = std::string(LGCB_SOURCE_DIR) + "/scenarios/r446/p20_fig7_22.yaml";

nlohmann::ordered_json fly(std::uint64_t seed, const std::string& arithmetic) {
  bench::Scenario sc = bench::load_scenario(
      kScenario, {"log.enabled=false", "lem.lgc.rendezvous.twin=true", "lem.lgc.rendezvous.arithmetic=" + arithmetic});
  sc.seed = seed;
  return bench::run_scenario(sc, bench::RunOptions{}).summary;
}

TEST(LgcRendezvousFixed, FlightFilterAgainstItsDoubleTwinOverAWholeRendezvous) {
  for (std::uint64_t seed : {1u, 2u, 3u, 4u}) {
    const auto s = fly(seed, "flight");
    const auto& r = s["lem_rendezvous"];
    const auto& cs = r["corrections"];
    ASSERT_EQ(cs.size(), 3u) << seed;
    const double t_final = cs[2][0].get<double>();  // the 25 nm correction's decision
    const auto& tw = r["twin"];
    ASSERT_GE(tw.size(), 30u) << seed;
    std::printf("seed %llu: t_s  |twin-flight| ft (allowed)  fps (allowed)  dW lsb  sigma ft flight/twin  log2 eig_min flight/twin\n",
                static_cast<unsigned long long>(seed));
    double worst_r = 0, worst_v = 0;
    for (const auto& m : tw) {
      const double t = m[0], dr = m[1], dv = m[2], br = m[10], bv = m[11];
      const bool midcourse = t <= t_final;
      std::printf("  %7.1f %9.4f (%8.4f) %9.2e (%8.2e) %7.0f  %7.1f/%7.1f  %7.3f/%7.3f%s\n", t, dr, br, dv, bv, m[9].get<double>(),
                  m[3].get<double>(), m[4].get<double>(), m[5].get<double>(), m[6].get<double>(),
                  midcourse ? "" : "  (after the 25 nm correction: not held)");
      EXPECT_GT(m[5].get<double>(), -40.0) << "flight E not positive definite at " << t << " s, seed " << seed;
      if (!midcourse) continue;
      EXPECT_LE(dr, br) << "position at " << t << " s, seed " << seed;
      EXPECT_LE(dv, bv) << "velocity at " << t << " s, seed " << seed;
      worst_r = std::max(worst_r, dr / br);
      worst_v = std::max(worst_v, dv / bv);
    }
    std::printf("  worst |twin-flight| / allowed over the midcourse phase: %.2f (position), %.2f (velocity)\n", worst_r, worst_v);

    // The second run, same seed, W in double: another draw of the marks.
    const auto ref = fly(seed, "reference");
    const auto& rr = ref["lem_rendezvous"];
    std::printf("  last mark, flight run: %.0f ft / %.2f fps error (sigma %.0f ft); reference run: %.0f ft / %.2f fps "
                "(sigma %.0f ft); Delta-V %.2f / %.2f fps\n",
                r["position_error_ft"].get<double>(), r["velocity_error_fps"].get<double>(),
                r["sigma_position_ft"].get<double>(), rr["position_error_ft"].get<double>(),
                rr["velocity_error_fps"].get<double>(), rr["sigma_position_ft"].get<double>(),
                r["midcourse_total_dv_fps"].get<double>(), rr["midcourse_total_dv_fps"].get<double>());
  }
}

}  // namespace
