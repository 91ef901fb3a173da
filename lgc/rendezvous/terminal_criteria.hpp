#pragma once
// The terminal R-Rdot criteria (R-446 7.2.4.2, 7.6.2): when a thrust period starts, and the desired
// range rate Rdot_d that sets its time to go T_GO = R / Rdot_d (Fig. 7.14).
//
// Fixed schedule (7.2.4.2; Fig. 7.43): at 5 nm to -100 fps, at 1.5 nm to -20, at 0.25 nm to -5.
// A point is skipped when the vehicles already close no faster than desired (Fig. 8.18 text).
//
// Parabolic (7.6.2; Fig. 7.44), referenced to the docking conditions R_dock = 500 ft,
// Rdot_dock = -5 fps: with the "braking level" a = (Rdot - Rdot_dock)^2 / 2 (R - R_dock),
//   engine on  when a >= 1/3 fps^2,  engine off when a <= 1/6 fps^2.
// R-446 prints "(R + 5 fps)^2"; the quantity that is squared is the range rate (Rdot + 5 fps), the
// closing speed left above the docking one: a is then the constant deceleration that would
// reach -5 fps at 500 ft, and the pair is a hysteresis about the parabola a = 1/4 fps^2.
// The LGC steers a thrust period by Lambert to an aim point (Fig. 7.15), so the engine-off level is
// turned into a desired range rate at the present range,
//   Rdot_d = Rdot_dock - sqrt(2 a_off (R - R_dock)),
// which is the range rate at which the engine-off criterion holds (the impulsive view of 7.2.4.2).
// The final thrust period goes to Rdot_dock itself: see CriteriaConfig::min_coast_s.
//
// CriteriaOn<A> is the criterion on the terminal words (terminal_scales.hpp: range B16 m, range
// rate B1 m/cs); the braking level is compared as (Rdot - Rdot_dock)^2 >= 2 a_on (R - R_dock), both
// sides at B3 m^2/cs^2, which needs no division and holds any closing rate the B1 rate holds.
// Criteria (terminal_reference.hpp) is its reference instance in SI, for the harness and the tests.
#include <algorithm>
#include <array>

#include "lgc/orbit/detail.hpp"
#include "lgc/rendezvous/terminal_config.hpp"
#include "lgc/rendezvous/terminal_scales.hpp"

namespace lgc::rendezvous::terminal {

template <class A>
struct ThrustCallOn {
  bool thrust = false;  // a thrust period starts now
  bool final = false;   // it is the last one (its desired range rate is the docking one)
  typename Words<A>::Rate rdot_d{};  // the desired range rate (< 0), m/cs
  int point = -1;       // fixed schedule: index of the schedule point; parabolic: count
};

template <class A>
class CriteriaOn {
 public:
  using W = Words<A>;
  static constexpr int kMaxPoints = 8;

  // The pad load: the criterion's constants on their scales.
  explicit CriteriaOn(const CriteriaConfig& c)
      : parabolic_(c.kind == CriteriaKind::parabolic),
        n_(static_cast<int>(std::min<std::size_t>(c.schedule_range_nm.size(), kMaxPoints))),
        r_dock_(A::template q<16, fdim::M>(c.dock_range_ft * kFtToM)),
        rdot_dock_(rate(c.dock_rdot_fps)),
        skip_(rate(c.skip_margin_fps)),
        two_a_on_(A::template q<-13, fdim::MPerCs2>(2.0 * c.a_on_fps2 * kFtToM * 1e-4)),
        two_a_off_(A::template q<-13, fdim::MPerCs2>(2.0 * c.a_off_fps2 * kFtToM * 1e-4)),
        coast_frac_(A::template q<1>(1.0 - c.a_off_fps2 / c.a_on_fps2)),
        min_coast_(A::template q<17, fdim::Cs>(c.min_coast_s * 100.0)) {
    for (int k = 0; k < n_; ++k) {
      range_[k] = A::template q<16, fdim::M>(c.schedule_range_nm[k] * kNmToM);
      rdot_[k] = rate(c.schedule_rdot_fps[k]);
    }
  }

  // Called at each guidance cycle of a coast with the estimated range and range rate. A point
  // that is passed is consumed whether or not it asks for thrust.
  ThrustCallOn<A> check(typename W::Range range, typename W::Rate rdot) {
    ThrustCallOn<A> call;
    if (!parabolic_) {
      while (next_ < n_ && range <= range_[next_]) {
        const int k = next_++;
        if (rdot < rdot_[k] - skip_) call = {true, k == n_ - 1, rdot_[k], k};  // closing faster than desired
      }
      return call;
    }
    const typename W::Range x = range - r_dock_;
    if (!(x > typename W::Range{}) || !(rdot < rdot_dock_) || done_) return call;
    const typename W::Rate d = rdot - rdot_dock_;
    // a >= a_on  <=>  d^2 >= 2 a_on x (B3 m^2/cs^2 both).
    if (fx::rescale<3>(d * d) < fx::rescale<3>(two_a_on_ * x)) return call;
    call.thrust = true;
    call.point = count_++;
    call.rdot_d = engine_off_rdot(x);
    // After this thrust period the vehicles would close at Rdot_d until a reaches a_on again, at
    // x_next = x a_off / a_on: the coast from x to x_next at |Rdot_d| (the distance covered while
    // thrusting is ignored). Too short a coast: this is the final thrust period.
    const typename W::Dt coast = lgc::orbit::detail::div<17>(x * coast_frac_, -call.rdot_d);
    if (coast < min_coast_) {
      call.final = true;
      call.rdot_d = rdot_dock_;
      done_ = true;
    }
    return call;
  }

  // The range rate on the engine-off parabola at R - R_dock = x: Rdot_dock - sqrt(2 a_off x).
  typename W::Rate engine_off_rdot(typename W::Range x) const {
    const typename W::Range zero{};
    const auto s = fx::sqrt(fx::rescale<4>(two_a_off_ * (x < zero ? zero : x)));  // B4 -> B2 m/cs
    return rdot_dock_ - fx::rescale<1>(s);
  }
  // The phase ends at the docking range (7.6.1).
  bool at_docking_range(typename W::Range range) const { return range <= r_dock_; }
  bool parabolic() const { return parabolic_; }

 private:
  template <class T>
  static typename W::Rate rate(T fps) { return A::template q<1, fdim::MPerCs>(fps * kFtToM * 0.01); }

  bool parabolic_;
  int n_;
  typename W::Range r_dock_;
  typename W::Rate rdot_dock_, skip_;
  typename A::template Q<-13, fdim::MPerCs2> two_a_on_, two_a_off_;
  typename A::template Q<1> coast_frac_;
  typename W::Dt min_coast_;
  std::array<typename W::Range, kMaxPoints> range_{};
  std::array<typename W::Rate, kMaxPoints> rdot_{};
  int next_ = 0;   // fixed schedule: next point
  int count_ = 0;  // parabolic: thrust periods called
  bool done_ = false;
};

}  // namespace lgc::rendezvous::terminal
