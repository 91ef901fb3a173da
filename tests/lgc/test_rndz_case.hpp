#pragma once
// The rendezvous test case shared by the Monte Carlo and flight-vs-reference tests: an
// ascent-like LEM/CSM coast with R-446 Fig. 7.27's initial covariances (truth helpers in
// test_rndz_truth.hpp).
#include "lgc/rendezvous/nav_types.hpp"
#include "test_rndz_truth.hpp"

namespace rndz_case {

namespace rv = lgc::rendezvous;
using R = lgc::fixed::RefArith;
using rndz_truth::kFtToM;
using rndz_truth::S6;

constexpr double kMr = 1e-3;
constexpr double kRevPerMr = kMr / rndz_truth::kRadPerRev;
constexpr double kMark = 60.0;  // s, Fig. 7.27
constexpr int kMarks = 20;

struct Geometry {
  S6 lem0, csm0;
  rv::MeasFrame<R> frame;
  rndz_truth::Axes axes;  // the same axes for the truth radar
};

// LEM at 15.4 km perilune on an ellipse to the CSM's 148 km circular orbit (Fig. 7.26: 50,600 ft
// injection, 80 nm CSM), CSM 8.5 deg ahead, 0.5 deg out of plane. The measurement frame has i
// along the line of sight at the middle of the tracking arc (so R-446's asin angles stay on their
// branch), j along the CSM orbit normal.
inline Geometry make_geometry() {
  Geometry g;
  const double rp = rndz_truth::kRMoon + 15.4e3, rc = rndz_truth::kRMoon + 148.2e3;
  const double a = (rp + rc) / 2, vp = std::sqrt(rndz_truth::kMu * (2 / rp - 1 / a));
  const double inc = 0.5 * std::numbers::pi / 180, ph = 8.5 * std::numbers::pi / 180;
  const double vc = std::sqrt(rndz_truth::kMu / rc);
  g.lem0 = {rp, 0, 0, 0, vp * std::cos(inc), vp * std::sin(inc)};
  g.csm0 = {rc * std::cos(ph), rc * std::sin(ph), 0, -vc * std::sin(ph), vc * std::cos(ph), 0};
  const double tm = kMark * kMarks / 2;
  const S6 l = rndz_truth::propagate(g.lem0, tm, rndz_truth::kMu, 600);
  const S6 c = rndz_truth::propagate(g.csm0, tm, rndz_truth::kMu, 600);
  rv::Vec<R> i{{c[0] - l[0], c[1] - l[1], c[2] - l[2]}};
  i = i * (1.0 / lgc::fixed::abval(i));
  rv::Vec<R> n{{0, 0, 1}};  // CSM orbit normal
  rv::Vec<R> j = n - i * lgc::fixed::dot(n, i);
  j = j * (1.0 / lgc::fixed::abval(j));
  g.frame.i = i;
  g.frame.j = j;
  g.frame.k = lgc::fixed::cross(i, j);
  for (int c = 0; c < 3; ++c) {
    g.axes[0][c] = g.frame.i[c];
    g.axes[1][c] = g.frame.j[c];
    g.axes[2][c] = g.frame.k[c];
  }
  return g;
}

// Fig. 7.27 (E_LEM)_0 in SI: ft^2, ft fps, fps^2, symmetric (the printed y-ydot term appears
// once), applied on the inertial axes.
inline rv::M6<R> fig727_e_lem0() {
  rv::M6<R> e;
  const double pp[3] = {6.66e6, 3.28e6, 7.43e6}, pv[3] = {2010, 5938, 6451}, vv[3] = {12.25, 42.25, 43.56};
  for (int a = 0; a < 3; ++a) {
    e(a, a) = pp[a] * kFtToM * kFtToM;
    e(3 + a, 3 + a) = vv[a] * kFtToM * kFtToM;
    e(a, 3 + a) = e(3 + a, a) = pv[a] * kFtToM * kFtToM;
  }
  return e;
}
// Fig. 7.27 (E_BIAS)_0 = diag(0, 100, 100) mr^2: range-rate bias not estimated, 10 mr angles.
inline rv::M3<R> fig727_e_bias0() {
  rv::M3<R> e;
  e(1, 1) = e(2, 2) = 100 * kRevPerMr * kRevPerMr;
  return e;
}

}  // namespace rndz_case
