// The compiled serial kernels (sim/truth/serial_ops.hpp) against SUNDIALS' own: the library's
// N_VLinearSum_Serial, N_VScale_Serial and its generic N_VLinearCombination (N_VScale then one
// N_VLinearSum per column, what CVodeGetDky ran before), on the same inputs, must give the same
// bits, for every special case of the coefficients (+-1, 0, -0, a == b, a == -b) and every way
// the output can alias an input. The library is the independent second method: the truth's
// results stay bit-identical only if every element is rounded as it rounds it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>

#include "sim/truth/ode_system.hpp"
#include "sim/truth/serial_ops.hpp"

namespace {

class SerialOps : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_EQ(SUNContext_Create(nullptr, &ctx_), 0); }
  void TearDown() override {
    for (N_Vector v : made_) N_VDestroy(v);
    SUNContext_Free(&ctx_);
  }
  // A pair of vectors with the same contents: one with the library's ops, one with ours.
  struct Pair {
    N_Vector lib, ours;
  };
  Pair make(sunindextype n) {
    Pair p{N_VNew_Serial(n, ctx_), N_VNew_Serial(n, ctx_)};
    sim::install_serial_ops(p.ours);
    made_.push_back(p.lib);
    made_.push_back(p.ours);
    for (sunindextype i = 0; i < n; ++i) {
      // Mixed magnitudes and signs, with exact zeros of both signs now and then.
      const int k = static_cast<int>(rng_() % 16);
      double v = std::ldexp(uni_(rng_), static_cast<int>(rng_() % 80) - 40);
      if (k == 0) v = 0.0;
      if (k == 1) v = -0.0;
      NV_Ith_S(p.lib, i) = v;
      NV_Ith_S(p.ours, i) = v;
    }
    return p;
  }
  static bool same_bits(const Pair& p) {
    const sunindextype n = NV_LENGTH_S(p.lib);
    return std::memcmp(NV_DATA_S(p.lib), NV_DATA_S(p.ours), static_cast<std::size_t>(n) * sizeof(double)) == 0;
  }
  SUNContext ctx_ = nullptr;
  std::vector<N_Vector> made_;
  std::mt19937_64 rng_{19};
  std::uniform_real_distribution<double> uni_{-1.0, 1.0};
};

// The coefficients nvector_serial treats specially, and ordinary ones.
const std::vector<double> kCoeffs = {1.0, -1.0, 0.0, -0.0, 0.5, -0.5, 3.7, -3.7, 1.0 / 3.0, -2.0e-7, 6.02e23};

TEST_F(SerialOps, LinearSumMatchesTheLibraryInEveryCaseAndAliasing) {
  int cases = 0;
  for (const sunindextype n : {sunindextype{sim::kStateSize}, sunindextype{7}}) {
    for (double a : kCoeffs) {
      for (double b : kCoeffs) {
        // 0: z distinct; 1: z == x; 2: z == y; 3: x == y; 4: x == y == z.
        for (int alias = 0; alias < 5; ++alias) {
          const Pair x = make(n);
          const Pair y = alias >= 3 ? x : make(n);
          const Pair z = alias == 1 || alias == 4 ? x : alias == 2 ? y : make(n);
          N_VLinearSum_Serial(a, x.lib, b, y.lib, z.lib);
          sim::serial_linear_sum(a, x.ours, b, y.ours, z.ours);
          ASSERT_TRUE(same_bits(z)) << "a " << a << " b " << b << " alias " << alias << " n " << n;
          ++cases;
        }
      }
    }
  }
  EXPECT_EQ(cases, 2 * 11 * 11 * 5);
}

TEST_F(SerialOps, ScaleMatchesTheLibraryInPlaceAndNot) {
  for (const sunindextype n : {sunindextype{sim::kStateSize}, sunindextype{3}}) {
    for (double c : kCoeffs) {
      for (bool in_place : {false, true}) {
        const Pair x = make(n);
        const Pair z = in_place ? x : make(n);
        N_VScale_Serial(c, x.lib, z.lib);
        sim::serial_scale(c, x.ours, z.ours);
        ASSERT_TRUE(same_bits(z)) << "c " << c << " in place " << in_place;
      }
    }
  }
}

// What CVodeGetDky and ARKODE's interpolation call: up to 13 columns (Adams order 12), the output
// distinct, equal to the first column, or equal to a later one (the sequential path).
TEST_F(SerialOps, LinearCombinationMatchesTheLibraryFallback) {
  std::uniform_int_distribution<int> pick(0, static_cast<int>(kCoeffs.size()) - 1);
  int cases = 0;
  for (const sunindextype n : {sunindextype{sim::kStateSize}, sunindextype{5}}) {
    for (int nvec = 1; nvec <= 13; ++nvec) {
      // 0: z distinct; 1: z == X0; 2: z == X[nvec-1] (when nvec > 1); 3: X repeats a column.
      for (int alias = 0; alias < 4; ++alias) {
        for (int trial = 0; trial < 20; ++trial) {
          std::vector<Pair> cols;
          for (int i = 0; i < nvec; ++i) cols.push_back(alias == 3 && i % 2 == 1 ? cols[i - 1] : make(n));
          Pair z = make(n);
          if (alias == 1) z = cols[0];
          if (alias == 2 && nvec > 1) z = cols[static_cast<std::size_t>(nvec - 1)];
          std::vector<double> c(static_cast<std::size_t>(nvec));
          for (double& ci : c) ci = trial % 3 == 0 ? uni_(rng_) * 4.0 : kCoeffs[static_cast<std::size_t>(pick(rng_))];
          std::vector<N_Vector> xl, xo;
          for (const Pair& p : cols) {
            xl.push_back(p.lib);
            xo.push_back(p.ours);
          }
          std::vector<double> c_lib = c;  // the callee may not change c, but it gets its own copy
          ASSERT_EQ(N_VLinearCombination(nvec, c_lib.data(), xl.data(), z.lib), 0);
          ASSERT_EQ(N_VLinearCombination(nvec, c.data(), xo.data(), z.ours), 0);
          ASSERT_TRUE(same_bits(z)) << "nvec " << nvec << " alias " << alias << " trial " << trial << " n " << n;
          ++cases;
        }
      }
    }
  }
  EXPECT_EQ(cases, 2 * 13 * 4 * 20);
}

// The installed table is what N_VLinearSum / N_VScale dispatch to, and clones carry it (CVODE's
// Nordsieck columns are clones of the state vector).
TEST_F(SerialOps, ClonesCarryTheInstalledKernels) {
  const Pair p = make(sim::kStateSize);
  N_Vector c = N_VClone(p.ours);
  ASSERT_NE(c, nullptr);
  made_.push_back(c);
  EXPECT_EQ(c->ops->nvlinearsum, &sim::serial_linear_sum);
  EXPECT_EQ(c->ops->nvscale, &sim::serial_scale);
  EXPECT_EQ(c->ops->nvlinearcombination, &sim::serial_linear_combination);
  EXPECT_EQ(p.lib->ops->nvlinearcombination, nullptr);  // the library's default: the fallback
}

}  // namespace
