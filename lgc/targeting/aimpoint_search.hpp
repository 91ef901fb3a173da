#pragma once
// The two one-dimensional searches the sequencer and the window map share, over t_A (or any
// scaled parameter): golden section for the least Delta V_T, and bisection for the edge of the
// acceptable zone. `trial(x)` returns a Candidate<A>; the searches keep the best trial seen.
#include "lgc/targeting/aimpoint_candidate.hpp"

namespace lgc::targeting {

template <class A, class X>
X abs_scaled(X x) {
  return x < X{} ? -x : x;
}

// Golden-section search of Delta V_T over [a, b]. A trial that failed Lambert loses to one that
// solved; when `need_ok`, only trials passing both checks may replace `best`.
// A trial that is retried a tolerance either side when its conic routines fail, so that one
// failure does not steer a search that only compares Delta V_T.
template <class A, class X, class Trial>
Candidate<A> trial_with_retry(Trial& trial, X x, X tol) {
  Candidate<A> c = trial(x);
  if (!c.solved) c = trial(x + tol);
  if (!c.solved) c = trial(x - tol);
  return c;
}

template <class A, class X, class Trial>
Candidate<A> golden_section(Trial&& trial_once, X a, X b, X tol, Candidate<A> best, bool need_ok) {
  auto trial = [&](X x) { return trial_with_retry<A>(trial_once, x, tol); };
  const auto g = A::template q<0>(0.3819660112501051);  // 2 - golden ratio
  auto better = [](const Candidate<A>& x, const Candidate<A>& y) {
    if (x.solved != y.solved) return x.solved;
    return x.dvt < y.dvt;
  };
  X x1 = a + (b - a) * g, x2 = b - (b - a) * g;
  Candidate<A> c1 = trial(x1), c2 = trial(x2);
  for (int i = 0; i < 60 && !(abs_scaled<A>(b - a) < tol); ++i) {
    if (better(c1, c2)) {
      b = x2; x2 = x1; c2 = c1;
      x1 = a + (b - a) * g;
      c1 = trial(x1);
    } else {
      a = x1; x1 = x2; c1 = c2;
      x2 = b - (b - a) * g;
      c2 = trial(x2);
    }
  }
  for (const Candidate<A>* c : {&c1, &c2}) {
    if (need_ok ? (c->ok() && (!best.ok() || c->dvt < best.dvt)) : better(*c, best)) best = *c;
  }
  return best;
}

// Bisection between x_good (acceptable) and x_bad (rejected): returns the last acceptable x and
// sets good/bad to the trials on either side of the edge. A trial whose conic routines failed
// counts as rejected, but `bad` keeps the last solved rejection so that it names the limit.
template <class A, class X, class Trial>
X bisect_edge(Trial&& trial, X x_good, X x_bad, X tol, Candidate<A>& good, Candidate<A>& bad) {
  // Bisection, except that a trial whose conic routines failed is retried a quarter of the way
  // either side before it is taken as a rejection (a failure says nothing about the checks).
  const typename A::template Q<0> fractions[3] = {A::template q<0>(0.5), A::template q<0>(0.25),
                                                  A::template q<0>(0.75)};
  for (int i = 0; i < 60 && !(abs_scaled<A>(x_bad - x_good) < tol); ++i) {
    X mid{};
    Candidate<A> c;
    for (const auto& f : fractions) {
      mid = x_good + (x_bad - x_good) * f;
      c = trial(mid);
      if (c.solved) break;
    }
    if (c.ok()) {
      x_good = mid; good = c;
    } else {
      x_bad = mid;
      if (c.solved || !bad.solved) bad = c;  // keep a solved rejection: it names the limit
    }
  }
  return x_good;
}

// The sequencer's walk in t_A at a fixed injection (R-446 Sec. 5.4 with Fig. 5.7: "the sequencer
// changes the t_A ... until both criteria are satisfied ... then continues to change the t_A until
// a minimum Delta V_T condition is found"; the vertical lines of Fig. 5.7, which R-446 8.2 reuses
// for the abort aim point). From t_start, t_A moves by `step` (either sign): the first trial
// passing both checks is Point 2; the walk goes on until Delta V_T rises (Point 3: golden section
// to `tol` between the trials either side of the best), or until the trials leave the acceptable
// zone while Delta V_T still falls (the minimum is the zone's edge, bisected: `constrained`), or
// until a trial leaves the band searched (`in_band`) or t_A reaches zero (the best so far,
// `constrained`). A trial whose conic routines failed is stepped over. `found` is false when no
// trial passed both checks. `rise_margin` (null: none, the Ch. 5 sequencer): a trial whose Delta V_T
// is above the best by no more than the margin is a flat step, not a rise, and the walk goes on (on
// a flat Delta V_T curve the fixed-point noise between neighbouring trials otherwise ends the walk
// on a spurious rise); the golden section then brackets every trial since the one before the best.
template <class A>
struct WalkOutcome {
  bool found = false;
  bool constrained = false;
  bool at_start = false;  // Delta V_T rose from the walk's first trial: the minimum may lie before it
  Candidate<A> aim;
};

template <class A, class X, class Trial, class InBand>
WalkOutcome<A> walk_to_minimum(Trial&& trial, InBand&& in_band, X t_start, X step, X tol,
                               const typename Scaled<A>::Spd* rise_margin = nullptr) {
  WalkOutcome<A> out;
  const X zero{};
  X t_a = t_start;
  bool have_best = false;
  int best_at = -1;  // the walk's step at which `best` was found
  Candidate<A> best, before_best;
  auto golden = [&](X a, X b) { return golden_section<A>(trial, a, b, tol, best, true); };
  auto edge = [&](Candidate<A> good, Candidate<A> bad) {
    bisect_edge<A>(trial, good.t_a, bad.t_a, tol, good, bad);
    return good;
  };
  for (int i = 0; i < 720; ++i, t_a = t_a + step) {
    if (t_a <= zero) break;
    const Candidate<A> c = trial(t_a);
    if (!in_band(c)) break;
    if (!c.solved) continue;  // a conic routine failed here: step over it, not out of the zone
    if (c.ok()) {
      if (!have_best || c.dvt < best.dvt) {
        before_best = have_best ? best : c;
        best = c;
        best_at = i;
        have_best = true;
      } else if (rise_margin != nullptr && c.dvt <= best.dvt + *rise_margin) {
        continue;  // flat within the margin: not a rise
      } else {  // Delta V_T rose: the minimum lies between before_best and c
        out.aim = golden(before_best.t_a, c.t_a);
        out.at_start = best_at == 0;
        out.found = true;
        return out;
      }
    } else if (have_best) {
      if (c.dvt > best.dvt) {  // left the zone after Delta V_T rose: the minimum is inside
        out.aim = golden(before_best.t_a, c.t_a);
      } else {  // left the zone while Delta V_T still fell: the minimum is on its edge
        out.constrained = true;
        out.aim = edge(best, c);
      }
      out.found = true;
      return out;
    }
  }
  if (!have_best) return out;
  out.found = true;
  out.constrained = true;  // still falling at the band edge
  out.aim = best;
  return out;
}

}  // namespace lgc::targeting
