#pragma once
// Attitude steering through the IMU CDU error counters, for a program that commands a thrust
// direction each guidance pass (P12, P63): CALCGA's gimbal angles (calcga.hpp) become counts, and
// the difference from the angles already driven to (CDUC, in the counters' own form,
// cdu_angles.hpp) goes into CDUXCMD..CDUZCMD when the step completes (read-modify-write of a
// counter the drive is emptying, as under INHINT). The truth slews the LEM to the attitude at
// which the gimbals read the commanded angles, at its rate limit.
//
//   CDUC   x3   2^15/rev   angles the error counters have been driven to (found or allocated:
//                           one set per computer, shared with any program that steers before)
#include <cstdint>

#include "lgc/erasable/layout.hpp"
#include "lgc/exec/computer.hpp"
#include "lgc/io/channel_bits.hpp"
#include "lgc/programs/calcga.hpp"
#include "lgc/programs/cdu_angles.hpp"

namespace lgc::programs {

// A gimbal angle (fraction of a revolution) as CDU counts, 2^15 per revolution, rounded.
template <class A>
std::int32_t cdu_counts_of(typename A::template Q<0, fx::dim::Rev> a) {
  if constexpr (A::kFlight) {
    const std::int32_t lsb = a.lsbs();  // 2^-28 rev
    return static_cast<std::int32_t>((lsb + (lsb >= 0 ? 4096 : -4096)) / 8192);
  } else {
    return static_cast<std::int32_t>(std::lround(a * 32768.0));
  }
}

// A mark cycle's look (P20's mark_cycle.hpp, the CMC's cmc_monitor_program.cpp): the IMU CDU
// error counters driven by imu[3] and the RR's OPTX, OPTY by rr[2] when the step completes
// (read-modify-write of counters the drive is emptying), and the five drives enabled.
inline void drive_imu_and_rr_at_completion(Context& ctx, Computer& c, const std::int32_t* imu, const std::int32_t* rr) {
  ctx.at_completion([&c, imu, rr](sim::time_ns) {
    Erasable& m = c.erasable();
    const addr::address_t cmd[5] = {addr::kCduXCmd, static_cast<addr::address_t>(addr::kCduXCmd + 1),
                                    static_cast<addr::address_t>(addr::kCduXCmd + 2), addr::kOptXCmd, addr::kOptYCmd};
    for (int i = 0; i < 5; ++i) m.write(cmd[i], sp_raw(sp_value(m.read(cmd[i])) + (i < 3 ? imu[i] : rr[i - 3])));
  });
  for (const auto ch : {io::chan::kDriveCduX, io::chan::kDriveCduY, io::chan::kDriveCduZ, io::chan::kDriveOptX, io::chan::kDriveOptY})
    ctx.set_channel(ch, true);
}

template <class A>
class CduSteering {
 public:
  explicit CduSteering(Computer& c) : c_(c) {
    const ErasableVar* v = c.registry().find("CDUC");
    cduc_ = v ? v : &c.registry().allocate("CDUC", 3, -1, "rev");
  }

  // Drives toward g. `engaged` is the program's own flag: false on the first pass (or after a
  // restart dropped the error counters), when enabling the counters makes the CDUs' present
  // readings the commanded angles.
  void drive(Context& ctx, const GimbalCommand<A>& g, bool& engaged) {
    Erasable& e = ctx.erasable();
    if (!engaged) {
      ctx.set_channel(io::chan::kEnableImuErrorCounters, true);
      for (int i = 0; i < 3; ++i)
        put_cdu(e, static_cast<addr::address_t>(cduc_->address + i),
                get_cdu(e, static_cast<addr::address_t>(addr::kCduX + i)));
      engaged = true;
    }
    const std::int32_t want[3] = {cdu_counts_of<A>(g.outer), cdu_counts_of<A>(g.inner), cdu_counts_of<A>(g.middle)};
    for (int i = 0; i < 3; ++i) {
      const auto cduc = static_cast<addr::address_t>(cduc_->address + i);
      const std::int32_t w = wrap_counts(want[i]);
      drive_[i] = wrap_counts(w - get_cdu(e, cduc));
      put_cdu(e, cduc, w);
    }
    ctx.at_completion([this](sim::time_ns) {
      Erasable& m = c_.erasable();
      for (int i = 0; i < 3; ++i) {
        const auto a = static_cast<addr::address_t>(addr::kCduXCmd + i);
        m.write(a, sp_raw(sp_value(m.read(a)) + drive_[i]));
      }
    });
    ctx.set_channel(io::chan::kDriveCduX, true);
    ctx.set_channel(io::chan::kDriveCduY, true);
    ctx.set_channel(io::chan::kDriveCduZ, true);
  }

  // After a GOJAM disabled the error counters: the commanded-angle counters are zeroed so the
  // next pass starts the drive afresh (the caller clears its `engaged`).
  static void reset_after_restart(Erasable& e) {
    for (int i = 0; i < 3; ++i) e.write(static_cast<addr::address_t>(addr::kCduXCmd + i), kPlusZero);
  }

 private:
  Computer& c_;
  const ErasableVar* cduc_;
  std::int32_t drive_[3] = {0, 0, 0};
};

}  // namespace lgc::programs
