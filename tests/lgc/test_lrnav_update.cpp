// R12's landing-radar updates (lgc/programs/lr_update.hpp, r12_program.hpp) against an independent
// double computation: the altitude update moves R by WH (1 - H/LRHMAX) DELTAH along unit(R), the
// velocity update moves V by W DELTAV along the beam; a reading failing reasonableness is rejected
// and counted; a reading without data good gives no update and the next two good ones are
// discarded (STILBAD).
//
// Fixed-point bounds (flight instance vs the double formula), B24 m LSB = 1/16 m, B7 m/cs LSB =
// 4.77e-7 m/cs:
//   altitude: h_measured rounds at B18 (2^-10 m), HCALC = ABVAL (B24, +-1/32 m) - |RLS| (+-1/32 m),
//   DELTAH at B24 (+-1/32 m): |dDELTAH| <= 3/32 m; times the weight (<= WH = 0.35) 0.033 m, plus
//   UNIT's and the product's roundings (< 1e-7 relative), plus the final rescale to B24 (+-1/32 m
//   per component, 0.054 m over three): |dR| <= 0.09 m. Bound: 2 LSB = 0.125 m.
//   velocity: DELTAV at B7 (+-1 LSB from the DOT's rescale, +-1 from the product), the estimate VU
//   from three B7 sums (+-2 LSB), times W <= 0.3, the rescale to B7 (+-0.5 LSB per component):
//   |dV| <= 4 LSB = 1.9e-6 m/cs. Bound: 8 LSB.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "exec_support.hpp"
#include "lgc/lgc_config.hpp"
#include "lgc/programs/lr_beams.hpp"
#include "lgc/programs/lr_update.hpp"
#include "lgc/programs/r12_program.hpp"
#include "lgc/programs/servicer.hpp"
#include "sim/core/config.hpp"

namespace {

namespace fx = lgc::fixed;
using F = fx::FlightArith;
using Rf = fx::RefArith;
using lgc::programs::LrUpdate;
using lgc::programs::LrWeights;
using V3 = Eigen::Vector3d;
constexpr double kFt = 0.3048;
constexpr double kRLand = 1741.6e3;          // the site's radius [m]
constexpr double kLsbR = 1.0 / 16.0;         // B24 m
constexpr double kLsbV = 128.0 / (1 << 28);  // B7 m/cs

template <class A>
LrWeights<A> weights() {
  LrWeights<A> w;
  w.wh = A::template q<0>(0.35);
  w.lrhmax = A::template q<24, fx::dim::M>(35000 * kFt);
  w.delqfix = A::template q<24, fx::dim::M>(50 * kFt);
  w.lrvmax = A::template q<7, fx::dim::MPerCs>(2000 * kFt / 100);
  w.lrvf = A::template q<7, fx::dim::MPerCs>(500 * kFt / 100);
  w.lrwv = A::template q<0>(0.3);
  w.lrwvf = A::template q<0>(0.1);
  w.lrwvff = A::template q<0>(0.3);
  return w;
}
template <class A, int B, class D = fx::dim::None>
typename A::template V<B, D> vec(const V3& x) {
  return A::template v<B, D>(x[0], x[1], x[2]);
}
template <class T>
V3 value(const fx::Vec3<T>& v) {
  if constexpr (std::is_same_v<T, double>) {
    return {v[0], v[1], v[2]};
  } else {
    return {v[0].to_double(), v[1].to_double(), v[2].to_double()};
  }
}

// The scene: up = unit(R) an arbitrary direction; the altimeter beam 20 deg off the downward
// vertical; flat ground at the site radius. The navigated altitude is `err_m` above the truth.
struct Scene {
  V3 up = V3(0.6, 0.48, 0.64).normalized();
  V3 beam;
  double h_true_m = 3000.0;
  double err_m = 120.0;
  Scene() {
    const V3 side = up.cross(V3::UnitZ()).normalized();
    const double a = 20.0 * M_PI / 180;
    beam = (-std::cos(a) * up + std::sin(a) * side).normalized();
  }
  V3 r() const { return (kRLand + h_true_m + err_m) * up; }
  // The true slant range along the beam to flat ground, in counts.
  int word() const { return static_cast<int>(std::lround(h_true_m / -beam.dot(up) / (1.079 * kFt))); }
};

// The independent computation (double, no fixed-point code): POSUPDAT's formula.
// rounded: from the state as the LGC holds it (B24), as the flight instance starts from it.
V3 expected_r(const Scene& sc, bool rounded = true) {
  const V3 r = rounded ? value(vec<F, 24, fx::dim::M>(sc.r())) : sc.r();
  const V3 u = r.normalized();
  const double slant = sc.word() * 1.079 * kFt;
  const double h_meas = -(slant * sc.beam).dot(u);
  const double hcalc = r.norm() - kRLand;
  const double deltah = h_meas - hcalc;
  return r + 0.35 * (1.0 - hcalc / (35000 * kFt)) * deltah * u;
}

TEST(LrnavUpdate, AltitudeUpdateMovesRAlongUnitRByTheWeightedDeltaH) {
  const Scene sc;
  const V3 want = expected_r(sc);
  // The move is about WH (1 - H/LRHMAX) (-err): 0.35 x 0.71 x -120 m = -30 m.
  ASSERT_NEAR((want - sc.r()).norm(), 0.35 * (1 - 3120 / (35000 * kFt)) * 120.0, 0.5);
  const auto flight = LrUpdate<F>::posupdat(vec<F, 24, fx::dim::M>(sc.r()), vec<F, 1>(sc.beam), sc.word(), false,
                                            F::q<24, fx::dim::M>(kRLand), false, true, weights<F>());
  const auto ref = LrUpdate<Rf>::posupdat(vec<Rf, 24>(sc.r()), vec<Rf, 1>(sc.beam), sc.word(), false, kRLand,
                                          false, true, weights<Rf>());
  EXPECT_TRUE(flight.weighted && flight.reasonable);
  EXPECT_LT((value(flight.r) - want).norm(), 2 * kLsbR);
  EXPECT_LT((value(ref.r) - expected_r(sc, false)).norm(), 1e-6);
  // DELTAH: the measured altitude (the word's quantum, 1.079 ft x cos 20 deg) minus HCALC.
  EXPECT_NEAR(flight.deltah.to_double(), -sc.err_m, 1.079 * kFt);
  EXPECT_NEAR(flight.deltah.to_double(), ref.deltah, 3.0 / 32);
  // The move is along unit(R): no component across it beyond the LSB.
  const V3 d = value(flight.r) - sc.r();
  EXPECT_LT((d - d.dot(sc.up) * sc.up).norm(), 2 * kLsbR);
}

TEST(LrnavUpdate, AltitudeUpdateFadesToZeroAtLrhmaxAndTheHighScaleIsFiveTimesTheLow) {
  Scene sc;
  sc.h_true_m = 35000 * kFt + 10;  // above LRHMAX: no update
  auto hi = LrUpdate<F>::posupdat(vec<F, 24, fx::dim::M>(sc.r()), vec<F, 1>(sc.beam), sc.word() / 5, true,
                                  F::q<24, fx::dim::M>(kRLand), false, true, weights<F>());
  EXPECT_FALSE(hi.weighted);
  EXPECT_EQ(value(hi.r), value(vec<F, 24, fx::dim::M>(sc.r())));
  EXPECT_NEAR(hi.deltah.to_double(), -sc.err_m, 5 * 1.079 * kFt);
}

TEST(LrnavUpdate, AnUnreasonableAltitudeIsNotIncorporated) {
  Scene sc;
  // |DELTAH| = err against DELQFIX + HCALC/8 with HCALC = h + err: the limit is err = (DELQFIX + h/8) 8/7.
  const double limit = (50 * kFt + sc.h_true_m / 8) * 8 / 7;
  sc.err_m = limit + 40;
  const auto a = LrUpdate<F>::posupdat(vec<F, 24, fx::dim::M>(sc.r()), vec<F, 1>(sc.beam), sc.word(), false,
                                       F::q<24, fx::dim::M>(kRLand), true, true, weights<F>());
  EXPECT_FALSE(a.reasonable);
  EXPECT_EQ(value(a.r), value(vec<F, 24, fx::dim::M>(sc.r())));
  sc.err_m = limit - 40;  // inside
  const auto b = LrUpdate<F>::posupdat(vec<F, 24, fx::dim::M>(sc.r()), vec<F, 1>(sc.beam), sc.word(), false,
                                       F::q<24, fx::dim::M>(kRLand), true, true, weights<F>());
  EXPECT_TRUE(b.reasonable);
  EXPECT_LT((value(b.r) - expected_r(sc)).norm(), 2 * kLsbR);
}

TEST(LrnavUpdate, VelocityUpdateMovesVAlongTheBeam) {
  // Surface-relative velocity estimate VU (m/cs), the VY axis of position 1 turned into some
  // reference frame, and a word encoding the true velocity along it, 3 ft/s off the estimate.
  const V3 vu(-0.5, 0.9, -0.3);  // |VU| = 1.09 m/cs = 357 fps
  const Eigen::Matrix3d rot = Eigen::AngleAxisd(0.7, V3(1, 2, 3).normalized()).toRotationMatrix();
  const auto& b0 = lgc::programs::kLrBeams[0].vy;
  const V3 beam = rot * V3(b0[0], b0[1], b0[2]);
  const double scal = 1.212 * kFt / 100;  // VYSCAL [m/cs per count]
  const double v_true = vu.dot(beam) + 3 * kFt / 100;
  const int word = 12288 + static_cast<int>(std::lround(v_true / scal));
  const V3 v_new(-0.51, 0.905, -0.31);  // SERVICER's new V: |V| 1.1 m/cs = 362 fps < LRVF
  const double deltav = (word - 12288) * scal - vu.dot(beam);
  const V3 want = v_new + 0.1 * deltav * beam;  // LRWVF below LRVF
  const auto flight = LrUpdate<F>::velupdat(vec<F, 7, fx::dim::MPerCs>(vu), vec<F, 1>(beam), word, 1,
                                            vec<F, 7, fx::dim::MPerCs>(v_new), true, false, weights<F>());
  const auto ref = LrUpdate<Rf>::velupdat({{vu[0], vu[1], vu[2]}}, {{beam[0], beam[1], beam[2]}}, word, 1,
                                          {{v_new[0], v_new[1], v_new[2]}}, true, false, weights<Rf>());
  EXPECT_TRUE(flight.reasonable);
  EXPECT_NEAR(flight.deltav.to_double(), deltav, 2 * kLsbV);
  EXPECT_LT((value(flight.v) - want).norm(), 8 * kLsbV);
  EXPECT_LT((value(ref.v) - want).norm(), 1e-12);
  // Above LRVF the weight is LRWV (1 - |V|/LRVMAX); a 100 fps error is unreasonable at this speed
  // (7.5 fps + |VU|/8 = 52 fps).
  const V3 fast = v_new * 3;  // 1086 fps
  const auto mid = LrUpdate<Rf>::velupdat({{vu[0], vu[1], vu[2]}}, {{beam[0], beam[1], beam[2]}}, word, 1,
                                          {{fast[0], fast[1], fast[2]}}, true, false, weights<Rf>());
  EXPECT_NEAR(mid.weight, 0.3 * (1 - fast.norm() / (2000 * kFt / 100)), 1e-12);
  const int bad = word + static_cast<int>(std::lround(100 * kFt / 100 / scal));
  const auto rej = LrUpdate<F>::velupdat(vec<F, 7, fx::dim::MPerCs>(vu), vec<F, 1>(beam), bad, 1,
                                         vec<F, 7, fx::dim::MPerCs>(v_new), true, false, weights<F>());
  EXPECT_FALSE(rej.reasonable);
  EXPECT_EQ(value(rej.v), value(vec<F, 7, fx::dim::MPerCs>(v_new)));
}

TEST(LrnavUpdate, BeamsTurnFromBodyToReferenceThroughTheCdusAsTheDoubleRotationDoes) {
  const double o = 0.03, i = -0.11, mdl = 0.07;  // rev
  const Eigen::Matrix3d body_to_sm = (Eigen::AngleAxisd(i * 2 * M_PI, V3::UnitY()) *
                                      Eigen::AngleAxisd(mdl * 2 * M_PI, V3::UnitZ()) *
                                      Eigen::AngleAxisd(o * 2 * M_PI, V3::UnitX()))
                                         .toRotationMatrix();
  const Eigen::Matrix3d refsmmat = Eigen::AngleAxisd(0.4, V3(0.3, -1, 0.2).normalized()).toRotationMatrix();
  F::M<1> m;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m.a[r][c] = F::q<1>(refsmmat(r, c));
  const auto& h = lgc::programs::kLrBeams[0].hbeam;
  const V3 want = refsmmat.transpose() * body_to_sm * V3(h[0], h[1], h[2]);
  const auto got = LrUpdate<F>::nb_to_reference(F::v<1>(h[0], h[1], h[2]), F::q<0, fx::dim::Rev>(o),
                                                F::q<0, fx::dim::Rev>(i), F::q<0, fx::dim::Rev>(mdl), m);
  EXPECT_LT((value(got) - want).norm(), 1e-7);
}

// ---- R12 on the computer: the reading, data good, the counters --------------------------------

// R as the LGC holds it (B24 m).
V3 held(const V3& r) { return value(vec<F, 24, fx::dim::M>(r)); }

struct Nav {
  V3 r, v;
};

struct Rig {
  lgc::LgcConfig cfg;
  lgc::Computer c{lgc::test::hand_config()};
  std::unique_ptr<lgc::programs::Servicer> servicer;
  std::unique_ptr<lgc::programs::R12> r12;
  std::int64_t frame = 0;
  Scene sc;
  V3 v_orbit{0, 16.0, 0};
  lgc::mct_t last_pass_mct = 0;  // the MCTs R12's update charged in the last pass  // 1,600 m/s: above 2,000 fps, so no velocity reading is asked for

  Rig() {
    cfg.load.site_fixed_m = {kRLand, 0, 0};  // |RLS|; REFSMMAT identity, CDUs 0: body = SM = reference
    servicer = std::make_unique<lgc::programs::Servicer>(c, cfg);
    r12 = std::make_unique<lgc::programs::R12>(c, cfg);
    r12->start(*servicer);
    set_position(1);
    beam_of(1);
  }
  // Up is +X (the body's thrust axis with the CDUs at 0): the scene's geometry in those axes.
  void beam_of(int position) {
    sc.up = V3::UnitX();
    const auto& h = lgc::programs::kLrBeams[position - 1].hbeam;
    sc.beam = V3(h[0], h[1], h[2]);
  }
  void set_position(int p) {
    c.channels().set_input(lgc::io::chan::kLrPosition1, p == 1);
    c.channels().set_input(lgc::io::chan::kLrPosition2, p == 2);
  }
  void frames(int n) {
    for (int k = 0; k < n; ++k, ++frame) c.run_frame(frame * lgc::test::kFrame, lgc::test::kFrame);
  }
  void job(std::function<void(lgc::Context&)> fn) {
    c.start_job(lgc::JobSpec{"T", 20, false, [fn](lgc::Context& ctx) {
                               fn(ctx);
                               return lgc::Step::done();
                             },
                             0});
  }
  // One SERVICER pass now (t1 = this tick): R12's update on the state (r, v).
  Nav pass(const V3& r) {
    Nav out;
    job([this, r, &out](lgc::Context& ctx) {
      lgc::programs::CycleInputs<F> in;
      in.s.r = vec<F, 24, fx::dim::M>(r);
      in.s.v = vec<F, 7, fx::dim::MPerCs>(v_orbit);
      const double t1 = static_cast<double>(ctx.time3_tick());
      in.t0 = F::q<28, fx::dim::Cs>(t1 - 200);
      in.t1 = F::q<28, fx::dim::Cs>(t1);
      in.nominal_dt = F::q<10, fx::dim::Cs>(200);
      in.mu = F::q<36, lgc::programs::DimMu>(4.904e8);
      for (int i = 0; i < 3; ++i) in.refsmmat.a[i][i] = F::q<1>(1.0);
      lgc::programs::NavState<F> s = in.s;
      const lgc::mct_t before = lgc::mct::current->used();
      r12->update(ctx, in, s);
      last_pass_mct = lgc::mct::current->used() - before;
      out.r = value(s.r);
      out.v = value(s.v);
    });
    frames(20);  // the job's writes are released when its MCTs end (a pass with an update: 9,500 MCT)
    return out;
  }
  // A 2 s cycle: the pass, LRHTASK's request 190 cs later, the word (or none), up to the next pass.
  Nav cycle(const V3& r, int word, bool good, bool answer = true) {
    const Nav n = pass(r);
    frames(171);  // through LRHTASK's tick, t1 + 190 cs
    if (answer) {
      c.channels().set_input(lgc::io::chan::kLrRangeDataGood, good);
      c.channels().set_input(lgc::io::chan::kLrRangeLowScale, true);
      c.radar_word(static_cast<std::uint16_t>(good ? word : 0));
    }
    frames(9);  // the next pass at t1 + 200 cs
    return n;
  }
  bool requested() { return c.channels().test(lgc::io::chan::kRadarActivity); }
};

TEST(LrnavR12, NoUpdateWithoutDataGoodAndTheFirstTwoGoodReadingsAreDiscarded) {
  Rig g;
  const V3 r = g.sc.r();
  // Pass 1: below 35,000 ft: READLR set, the reading asked for from the next interval.
  Nav n = g.pass(r);
  EXPECT_EQ(n.r, held(r));
  EXPECT_TRUE(g.r12->counts().lrstat & lgc::programs::R12::kReadLr);
  g.frames(171);
  EXPECT_TRUE(g.requested());
  const int sel = g.c.channels().read(lgc::io::chan::kChan13) & lgc::io::chan::kRadarSelectMask;
  EXPECT_EQ(sel, lgc::io::chan::kRadarSelectLrAltitude);
  g.c.channels().set_input(lgc::io::chan::kLrRangeDataGood, false);
  g.c.radar_word(0);
  g.frames(9);
  EXPECT_FALSE(g.requested());  // RADARUPT dropped the activity bit
  auto k = g.r12->counts();
  EXPECT_EQ(k.h_bad, 1);
  EXPECT_EQ(k.h_read, 0);
  // Data good returns: two readings (4 s) are not used, the third is.
  n = g.cycle(r, g.sc.word(), true);
  EXPECT_EQ(n.r, held(r));  // no reading came in the last interval
  n = g.cycle(r, g.sc.word(), true);
  EXPECT_EQ(n.r, held(r));
  n = g.cycle(r, g.sc.word(), true);
  EXPECT_EQ(n.r, held(r));
  k = g.r12->counts();
  EXPECT_EQ(k.h_read, 1);
  EXPECT_EQ(k.h_accepted, 0);
  n = g.pass(r);
  std::printf("R12's pass with an altitude update: %lld MCT (%.1f ms)\n", static_cast<long long>(g.last_pass_mct),
              g.last_pass_mct * lgc::kMctSeconds * 1e3);
  k = g.r12->counts();
  EXPECT_EQ(k.h_accepted, 1);
  EXPECT_LT((n.r - expected_r(g.sc)).norm(), 2 * kLsbR);
  EXPECT_NEAR(k.deltah_m, -g.sc.err_m, 1.079 * kFt);
  EXPECT_NEAR(k.hcalc_m, g.sc.h_true_m + g.sc.err_m, kLsbR);
  EXPECT_EQ(g.c.telemetry().alarm_count, 0);
}

TEST(LrnavR12, AfterHighGateTheBeamsArePositionTwosAndAnUnreasonableReadingIsRejectedAndCounted) {
  Rig g;
  const V3 r = g.sc.r();
  g.cycle(r, 0, false);  // READLR, one bad reading
  g.cycle(r, g.sc.word(), true);
  g.cycle(r, g.sc.word(), true);  // STILBADH back to 0
  g.job([&](lgc::Context& ctx) { g.r12->high_gate(ctx); });
  g.frames(3);
  EXPECT_TRUE(g.r12->high_gate_reached());
  EXPECT_TRUE(g.c.channels().test(lgc::io::chan::kLrPosition2Command));
  // Repositioning: no reading, no update, no alarm.
  g.set_position(0);
  Nav n = g.cycle(r, 0, false, false);
  EXPECT_EQ(n.r, held(r));
  EXPECT_EQ(g.c.telemetry().alarm_count, 0);
  EXPECT_EQ(g.r12->beam_position(), 1);
  // Position 2 reported: SETPOS2; reading resumes.
  g.set_position(2);
  g.beam_of(2);
  g.sc.err_m = 50 * kFt + 3000.0 / 8 + 100;  // beyond DELQFIX + HCALC/8
  const V3 r_bad = g.sc.r();
  g.cycle(r_bad, 0, false, false);
  EXPECT_EQ(g.r12->beam_position(), 2);
  g.cycle(r_bad, g.sc.word(), true);
  n = g.pass(r_bad);
  auto k = g.r12->counts();
  EXPECT_EQ(k.h_rejected, 1);
  EXPECT_EQ(k.h_accepted, 0);
  EXPECT_EQ(n.r, held(r_bad));
  EXPECT_NEAR(k.deltah_m, -g.sc.err_m, 1.079 * kFt);
  // A reasonable one with the position-2 beam is incorporated.
  g.sc.err_m = 30;
  const V3 r_ok = g.sc.r();
  g.frames(171);
  g.c.channels().set_input(lgc::io::chan::kLrRangeDataGood, true);
  g.c.radar_word(static_cast<std::uint16_t>(g.sc.word()));
  g.frames(9);
  n = g.pass(r_ok);
  k = g.r12->counts();
  EXPECT_EQ(k.h_accepted, 1);
  EXPECT_LT((n.r - expected_r(g.sc)).norm(), 2 * kLsbR);
  EXPECT_EQ(g.c.telemetry().alarm_count, 0);
}

TEST(LrnavR12, AnAntennaNotWhereItShouldBeIsAlarm511AndNoUpdate) {
  Rig g;
  const V3 r = g.sc.r();
  g.cycle(r, 0, false);
  g.cycle(r, g.sc.word(), true);
  g.cycle(r, g.sc.word(), true);
  g.cycle(r, g.sc.word(), true);  // a usable reading in
  g.set_position(2);              // but the antenna reports position 2 before high gate
  const Nav n = g.pass(r);
  EXPECT_EQ(n.r, held(r));
  EXPECT_EQ(g.c.telemetry().last_alarm_code, 511);
}

TEST(LrnavR12, TheKeysAreCheckedByName) {
  lgc::programs::LrUpdateConfig c;
  const auto err = [&](const std::string& yaml) -> std::string {
    c = {};
    try {
      cfg::Loader l(YAML::Load(yaml), "scenario.yaml", "lem.lgc.lr_update");
      c.visit(l);
      l.finish();
    } catch (const cfg::Error& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(err("wh: 1.2\n").find("wh"), std::string::npos);
  const std::string e2 = err("lrvf_fps: 2500\n");
  EXPECT_NE(e2.find("lrvf_fps"), std::string::npos) << e2;
  EXPECT_EQ(err("wh: 0.2\nlrhmax_ft: 30000\n"), "");
  EXPECT_DOUBLE_EQ(c.wh, 0.2);
}

}  // namespace

namespace {
TEST(LrnavUpdate, CostOfTheFlightInstance) {
  const Scene sc;
  lgc::CycleMeter m;
  lgc::mct::Scope scope(m);
  const auto& h = lgc::programs::kLrBeams[0].hbeam;
  F::M<1> id;
  for (int i = 0; i < 3; ++i) id.a[i][i] = F::q<1>(1.0);
  LrUpdate<F>::nb_to_reference(F::v<1>(h[0], h[1], h[2]), F::q<0, fx::dim::Rev>(0.01), F::q<0, fx::dim::Rev>(0.02),
                               F::q<0, fx::dim::Rev>(0.03), id);
  const lgc::mct_t beam = m.used();
  LrUpdate<F>::posupdat(vec<F, 24, fx::dim::M>(sc.r()), vec<F, 1>(sc.beam), sc.word(), false,
                        F::q<24, fx::dim::M>(kRLand), true, true, weights<F>());
  std::printf("NB->reference %lld MCT, POSUPDAT %lld MCT\n", static_cast<long long>(beam),
              static_cast<long long>(m.used() - beam));
}
}  // namespace
