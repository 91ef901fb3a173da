#pragma once
// The CMC's first midcourse correction for a LEM under its back-up G&N (program
// `cmc_backup_targeting`, config csm.cmc.backup_targeting; R-446 9.2.3 and 9.2.3.1, Figs. 9.3 and
// 9.4; docs/emergency-launch.md, "Figs. 9.3/9.4 in the loop").
//
// R-446 9.2.3: after the LEM's injection "the CSM primary G&N system and rendezvous radar are used
// to determine the LEM orbit and the velocity corrections required by the LEM", with "the aim point
// minimum Delta V, two-impulse program (Section 5.4)"; the result "is transmitted from the CSM to
// the LEM by voice or data link" (9.2.1). Here: at t1 - lead_s a Waitlist task starts the job
// BGTARG (priority csm.cmc.backup_targeting.priority) on the CMC's own words:
//   step 0  the LEM's estimate of cmc_monitor (CMRLEM, CMVLEM at CMTMARK: the navigator after its
//           last marks) carried to t1 by Kepler; the CSM's own state (RCSM, VCSM at TCSM) to t1;
//           the aim point search of R-446 8.2 / 5.4 (lgc/targeting/abort_aimpoint.hpp, the LGC's
//           coast-abort search) on the family phi 340 -> 185 deg;
//   step 1  the same on the family 10 -> 175 deg; the lower Delta V_T within the 630 fps budget
//           and the 50,000 ft perilune is the pad: Delta V1 (MCI), t1, the arrival time t1 + t_A.
// The search's MCTs are charged through the CMC's Executive as the job's (flight arithmetic).
// The pad goes out on the CMC's downlink; the crew reads it to the LEM (tools/lgc-bench/voice_pad).
//
// Erasable block:
//   name      words  scale        what
//   BGFLAG    SP     B14          1 scheduled, 2 searching, 4 pad ready, 8 no aim point, 16 no estimate
//   BGSEQ     SP     B14          pad number (1 when the pad is ready)
//   BGTIG     DP     B28 cs       t1, the time of the impulse Delta V1
//   BGDELV    DP x3  B7 m/cs      Delta V1 = V1 - V'_LEM(t1), MCI
//   BGDV1, BGDV2, BGDVT  DP  B7 m/cs  |Delta V1|, |Delta V2|, Delta V_T
//   BGTARR    DP     B28 cs       t1 + t_A: the intercept
//   BGPHI2    DP     B0 rev       phi_2, the central angle from the LEM at t1 to the aim point
//   BGTNAV    DP     B28 cs       the time of the navigated state the pad was computed from
//   BGTRIAL   SP     B14          Fig. 5.6 trials of the two walks
//   BGR1, BGV1  DP x3  B27 m, B7 m/cs  the LEM at t1 as the search took it (the estimate's conic)
//   BGSIGP, BGSIGV  DP  B24 m, B7 m/cs  cmc_monitor's sigmas (CMSIGP, CMSIGV) at BGTNAV
// Alarms (the bench's codes): 1640 no aim point within the budget and the perilune limit; 1641 no
// LEM estimate (no marks yet) or its Kepler failed. No restart group: a restart during the search
// loses the pad (docs/emergency-launch.md, what is left).
#include <memory>

#include "lgc/programs/program_registry.hpp"

namespace lgc::programs {

namespace backup_targeting_alarm {
inline constexpr int kNoAimPoint = 1640;
inline constexpr int kNoEstimate = 1641;
}  // namespace backup_targeting_alarm

namespace backup_targeting_flag {
inline constexpr int kScheduled = 1, kSearching = 2, kPadReady = 4, kNoAimPoint = 8, kNoEstimate = 16;
}  // namespace backup_targeting_flag

std::unique_ptr<Started> start_cmc_backup_targeting(StartContext& ctx);

}  // namespace lgc::programs
