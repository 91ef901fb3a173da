// Radar word quantization against the LGC's scale factors (field notes, Luminary constants),
// computed here from the literal scales.
#include <gtest/gtest.h>

#include <cmath>

#include "radar_model/radar_words.hpp"
#include "rr_test_util.hpp"

using namespace radar;
using rrtest::kFtToM;

TEST(RadarWords, RrRangeLowAndHighScale) {
  sim::Rng rng(2);
  for (int i = 0; i < 10000; ++i) {
    const double r_ft = rng.uniform(0.0, 300000.0);
    const int w = rr_range_word(r_ft * kFtToM, false);
    EXPECT_EQ(w, static_cast<int>(std::floor(r_ft / 9.38 + 0.5)));
    EXPECT_LE(std::abs(rr_range_from_word(w, false) / kFtToM - r_ft), 9.38 / 2 + 1e-9);
    const double rh_ft = rng.uniform(0.0, 2.4e6);
    const int wh = rr_range_word(rh_ft * kFtToM, true);
    EXPECT_LE(std::abs(wh * 75.04 - rh_ft), 75.04 / 2 + 1e-6);
  }
  EXPECT_EQ(rr_range_word(1e9, false), 32767);  // saturates
  EXPECT_EQ(rr_range_word(-5.0, false), 0);
}

TEST(RadarWords, RrRangeRate) {
  // word = 17000 - rdot / 0.6278 fps (Luminary RDOTBIAS, RDOTCONV); rdot > 0 opening.
  EXPECT_EQ(rr_range_rate_word(0.0), 17000);
  EXPECT_EQ(rr_range_rate_word(-100 * 0.6278 * kFtToM), 17100);
  EXPECT_EQ(rr_range_rate_word(100 * 0.6278 * kFtToM), 16900);
  sim::Rng rng(3);
  for (int i = 0; i < 10000; ++i) {
    const double v_fps = rng.uniform(-9000.0, 9000.0);
    const int w = rr_range_rate_word(v_fps * kFtToM);
    EXPECT_LE(std::abs(rr_range_rate_from_word(w) / kFtToM - v_fps), 0.6278 / 2 + 1e-9);
  }
}

TEST(RadarWords, LrAltitudeAndVelocity) {
  sim::Rng rng(4);
  for (int i = 0; i < 10000; ++i) {
    const double h_ft = rng.uniform(0.0, 35000.0);
    EXPECT_LE(std::abs(lr_altitude_word(h_ft * kFtToM, false) * 1.079 - h_ft), 1.079 / 2 + 1e-9);
    const double v_fps = rng.uniform(-2000.0, 2000.0);
    const double scales[3] = {-0.644, 1.212, 0.8668};
    for (int a = 0; a < 3; ++a) {
      const int w = lr_velocity_word(v_fps * kFtToM, a);
      EXPECT_LE(std::abs((w - 12288) * scales[a] - v_fps), std::abs(scales[a]) / 2 + 1e-9);
    }
  }
}
