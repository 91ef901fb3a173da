# The R-446 registry: every check of a number against R-446 that goes through r446::check
# (tests/acceptance/r446_registry.hpp) is listed here once, as a disagreement or as reproduced.
# Format, noise bands and the procedure (record a disagreement, update a guarded value):
# docs/disagreements.md. measured: our value from a real run (see run); the test fails when
# ours leaves measured +/- band, or when the check comes to agree with R-446.
disagreements:
  - id: fig5_8.optimum_dv_window.above
    r446: "Fig. 5.8 / Sec. 5.4, optimum-Delta V launch window, above 180 deg"
    units: "s"
    r446_value: 140
    measured: 69.6131093
    difference: -70.3869  # measured - r446_value; the check: check |ours - R-446| <= 20
    band: 7.0e-05
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value, far above a compiler's reordering (~1e-12), far below any model change"
    run: "test_aimpoint_fig5_8 AimpointFig5_8.OptimumDvWindows140And60s; scenarios/r446/fig5_8.yaml; recorded 2026-12-22 at main 63f4b49 + this change (the same value at 0db9072)"
    arithmetic: "double harness (lgc/targeting, reference instance; the flight instance agrees within one 2 s row)"
    cause: "Delta V_T is about 40 fps too high where the Delta V limit binds, so the windows are short. The program reads I0 as R-446's text defines it (the site I0 off the CSM plane, R'_LEM carried along the track: Secs. 5.3-5.4, the ascent's geometry too, tools/ground/ascent_case). R-446 inconsistency shown: tools/proto/i0_reading.py (two-body, a textbook Lambert) finds that every Chapter 5.4/6.4 Delta V2 at I0 = 0.5 deg (Figs. 6.8, 6.10, 6.13's rows, Fig. 5.7's point 5) needs R'_LEM 0.80-0.82 I0 off the plane, and the program run with 0.8 I0 gives Fig. 5.8's windows (137.2 s and 59.4 s against 140 and 60), while Fig. 7.26's 2.2 deg ascent needs 0.989 I0 (reproduced, 321.4 against 319 fps). No single reading makes both chapters hold; no factor is applied."
    docs: "docs/lgc-ascent.md#the-i0-reading"
  - id: fig5_8.optimum_dv_window.below
    r446: "Fig. 5.8 / Sec. 5.4, optimum-Delta V launch window, below 180 deg"
    units: "s"
    r446_value: 60
    measured: 28.66422148
    difference: -31.3358  # measured - r446_value; the check: check |ours - R-446| <= 20
    band: 2.9e-05
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value, far above a compiler's reordering (~1e-12), far below any model change"
    run: "test_aimpoint_fig5_8 AimpointFig5_8.OptimumDvWindows140And60s; scenarios/r446/fig5_8.yaml; recorded 2026-12-22 at main 63f4b49 + this change (the same value at 0db9072)"
    arithmetic: "double harness (lgc/targeting, reference instance; the flight instance agrees within one 2 s row)"
    cause: "Delta V_T is about 40 fps too high where the Delta V limit binds, so the windows are short. The program reads I0 as R-446's text defines it (the site I0 off the CSM plane, R'_LEM carried along the track: Secs. 5.3-5.4, the ascent's geometry too, tools/ground/ascent_case). R-446 inconsistency shown: tools/proto/i0_reading.py (two-body, a textbook Lambert) finds that every Chapter 5.4/6.4 Delta V2 at I0 = 0.5 deg (Figs. 6.8, 6.10, 6.13's rows, Fig. 5.7's point 5) needs R'_LEM 0.80-0.82 I0 off the plane, and the program run with 0.8 I0 gives Fig. 5.8's windows (137.2 s and 59.4 s against 140 and 60), while Fig. 7.26's 2.2 deg ascent needs 0.989 I0 (reproduced, 321.4 against 319 fps). No single reading makes both chapters hold; no factor is applied."
    docs: "docs/lgc-ascent.md#the-i0-reading"
  - id: fig6_13.delay_100s.h_perilune.lgc
    r446: "Fig. 6.13, launch delay 100 s, perilune altitude"
    units: "ft"
    r446_value: 21200
    measured: 16229.5409
    difference: -4970.46  # measured - r446_value; the check: check |ours - R-446| <= 3000
    band: 0.016
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value, far above a compiler's reordering (~1e-12), far below any model change"
    run: "test_lgc_ascent Rows/LgcAscentFig6_13.LaunchDelayRow/delay_100s; scenarios/r446/fig6_8.yaml (its seed) with ascent_case.launch_delay_s; recorded 2026-12-22 at main 63f4b49 + this change (the same value at 0db9072); moved from 16152.47 on 2026-12-24: this row's first cycles predict the burnout before the guidance clock's origin, where ascent_intercept.hpp now forms the free-fall time at B28 from the two times rounded to the centisecond (the abort's free fall needs it); the perilune moves 66 ft with that 1 cs; moved 2026-12-24 on r446causes: I0 read as the site's offset from the CSM plane (R-446 5.3-5.4, one geometry with lgc/targeting; tools/proto/i0_reading.py), the ascent yawing into the plane of R'_LEM and the aim point"
    arithmetic: "the LGC on the bench (P12 and SERVICER in fixed point, IMU and CDU models; scenario seed)"
    cause: "Our alpha1 is 0.06-0.10 deg below R-446's on every row, and at -1.1 to -1.4 deg the perilune moves about 40,000 ft per degree. Traced to the powered range (9.86 deg against R-446's 164 nm = 9.99 deg), which the p1/p2 steering profile sets (R-446's p-functions are not given)."
    docs: "docs/lgc-ascent.md#known-disagreements"
  - id: fig6_13.delay_100s.h_perilune.ref
    r446: "Fig. 6.13, launch delay 100 s, perilune altitude"
    units: "ft"
    r446_value: 21200
    measured: 16548.32324
    difference: -4651.68  # measured - r446_value; the check: check |ours - R-446| <= 3000
    band: 0.017
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value, far above a compiler's reordering (~1e-12), far below any model change"
    run: "test_ascent_fig6_13 Rows/AscentFig6_13.LaunchDelayRow/delay_100s; no random draw; recorded 2026-12-22 at main 63f4b49 + this change (the same value at 0db9072); moved 2026-12-24 on r446causes: I0 read as the site's offset from the CSM plane (R-446 5.3-5.4, one geometry with lgc/targeting; tools/proto/i0_reading.py), the ascent yawing into the plane of R'_LEM and the aim point"
    arithmetic: "double harness (lgc::guidance, RefArith, on the truth simulation, perfect navigation)"
    cause: "Our alpha1 is 0.06-0.10 deg below R-446's on every row, and at -1.1 to -1.4 deg the perilune moves about 40,000 ft per degree. Traced to the powered range (9.86 deg against R-446's 164 nm = 9.99 deg), which the p1/p2 steering profile sets (R-446's p-functions are not given)."
    docs: "docs/lgc-ascent.md#known-disagreements"
  - id: fig6_13.delay_80s.h_perilune.lgc
    r446: "Fig. 6.13, launch delay 80 s, perilune altitude"
    units: "ft"
    r446_value: 36200
    measured: 32322.36162
    difference: -3877.64  # measured - r446_value; the check: check |ours - R-446| <= 3000
    band: 0.032
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value, far above a compiler's reordering (~1e-12), far below any model change"
    run: "test_lgc_ascent Rows/LgcAscentFig6_13.LaunchDelayRow/delay_80s; scenarios/r446/fig6_8.yaml (its seed) with ascent_case.launch_delay_s; recorded 2026-12-22 at main 63f4b49 + this change (the same value at 0db9072); moved from 16152.47 on 2026-12-24: this row's first cycles predict the burnout before the guidance clock's origin, where ascent_intercept.hpp now forms the free-fall time at B28 from the two times rounded to the centisecond (the abort's free fall needs it); the perilune moves 66 ft with that 1 cs; moved 2026-12-24 on r446causes: I0 read as the site's offset from the CSM plane (R-446 5.3-5.4, one geometry with lgc/targeting; tools/proto/i0_reading.py), the ascent yawing into the plane of R'_LEM and the aim point"
    arithmetic: "the LGC on the bench (P12 and SERVICER in fixed point, IMU and CDU models; scenario seed)"
    cause: "Our alpha1 is 0.06-0.10 deg below R-446's on every row, and at -1.1 to -1.4 deg the perilune moves about 40,000 ft per degree. Traced to the powered range (9.86 deg against R-446's 164 nm = 9.99 deg), which the p1/p2 steering profile sets (R-446's p-functions are not given)."
    docs: "docs/lgc-ascent.md#known-disagreements"
  - id: fig6_13.delay_80s.h_perilune.ref
    r446: "Fig. 6.13, launch delay 80 s, perilune altitude"
    units: "ft"
    r446_value: 36200
    measured: 32636.34002
    difference: -3563.66  # measured - r446_value; the check: check |ours - R-446| <= 3000
    band: 0.033
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value, far above a compiler's reordering (~1e-12), far below any model change"
    run: "test_ascent_fig6_13 Rows/AscentFig6_13.LaunchDelayRow/delay_80s; no random draw; recorded 2026-12-22 at main 63f4b49 + this change (the same value at 0db9072); moved 2026-12-24 on r446causes: I0 read as the site's offset from the CSM plane (R-446 5.3-5.4, one geometry with lgc/targeting; tools/proto/i0_reading.py), the ascent yawing into the plane of R'_LEM and the aim point"
    arithmetic: "double harness (lgc::guidance, RefArith, on the truth simulation, perfect navigation)"
    cause: "Our alpha1 is 0.06-0.10 deg below R-446's on every row, and at -1.1 to -1.4 deg the perilune moves about 40,000 ft per degree. Traced to the powered range (9.86 deg against R-446's 164 nm = 9.99 deg), which the p1/p2 steering profile sets (R-446's p-functions are not given)."
    docs: "docs/lgc-ascent.md#known-disagreements"
  - id: fig6_14.dvt_difference_0_90s
    r446: "Fig. 6.14 / Sec. 6.4, dV_T(0 s) - dV_T(90 s delay), 'only 31 ft/sec'"
    units: "fps"
    r446_value: 31
    measured: 25.89916741
    difference: -5.10083  # measured - r446_value; the check: check |ours - R-446| <= 1
    band: 2.6e-05
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value, far above a compiler's reordering (~1e-12), far below any model change"
    run: "test_ascent_fig6_14 AscentFig6_14.LaunchDelayTrends; no random draw; recorded 2026-12-22 at main 63f4b49 + this change; moved 2026-12-24 on r446causes: I0 read as the site's offset from the CSM plane (R-446 5.3-5.4, one geometry with lgc/targeting; tools/proto/i0_reading.py), the ascent yawing into the plane of R'_LEM and the aim point"
    arithmetic: "double harness (lgc::guidance, RefArith, on the truth simulation, perfect navigation)"
    cause: "Found by tightening the bound (issue 18 item 6; it was +/-15 fps, 48 %). Two parts, both traced: Delta V2's fall with the delay (22.7 fps over 0-90 s with R-446's I0 as the site's offset, whose out-of-plane part of 84 fps does not fall; R-446's Chapter 6 numbers behave as 0.8 I0, docs/lgc-ascent.md 'The I0 reading', tools/proto/i0_reading.py), and Delta V lost, which follows our steering profile (p1 = 1, p2 = T - t; R-446's p-functions are not given). Not closed: the share of each is not separated from R-446's numbers."
    docs: "docs/lgc-ascent.md#differences-from-r-446-and-why"
  - id: fig6_15.dv_lost_difference
    r446: "Fig. 6.15, Delta V lost: difference between the +/- injection flight-path angles (Figs. 6.8, 6.10)"
    units: "fps"
    r446_value: 10
    measured: 1.858705835
    difference: -8.14129  # measured - r446_value; the check: check |ours - R-446| <= 5
    band: 1.9e-06
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value, far above a compiler's reordering (~1e-12), far below any model change"
    run: "test_ascent_fig6_8 AscentFig6_12.AccelerationsAndCutoffBand; no random draw; recorded 2026-12-22 at main 63f4b49 + this change; moved 2026-12-24 on r446causes: I0 read as the site's offset from the CSM plane (R-446 5.3-5.4, one geometry with lgc/targeting; tools/proto/i0_reading.py), the ascent yawing into the plane of R'_LEM and the aim point"
    arithmetic: "double harness (lgc::guidance, RefArith, on the truth simulation, perfect navigation)"
    cause: "The check's R-446 value is a misreading (shown from R-446's own numbers): tools/proto/fig6_13_dv_lost.py takes Delta V lost = Delta V_T - (V1 + Delta V2) from each Fig. 6.13 row: 466, 467, 470, 472, 475, 477 fps for alpha1 +0.26 .. -1.42 deg, 11 fps over the window (Fig. 6.15's 'approximately 10 ft/sec ... over a normal direct ascent launch window'), a slope of -6.9 fps/deg, which gives 3.0 +/- 1.1 fps between Fig. 6.8's +0.26 and Fig. 6.10's -0.18 deg, the pair this check compares; ours 1.86 fps. Over Fig. 6.13's own window ours spreads 18 fps (475.3 to 493.3, slope -10.5 fps/deg): that difference follows our p1 = 1, p2 = T - t steering profile (R-446's p-functions are not given). The check should compare the window's spread; left as is for the lead."
    docs: "docs/disagreements.md#causes-traced-2026-12-24"
  - id: fig7_22.row1.sum_rms.lgc
    r446: "Fig. 7.22, first row (0.33 %, 1 mr), sum of the per-correction rms Delta-V, on the bench"
    units: "fps"
    r446_value: 27
    measured: 29.21550661
    difference: 2.215506608  # measured - r446_value; the check: R-446 inside our bootstrap interval 27.17504141 .. 31.38882228
    band: 2.15
    noise: monte carlo
    band_why: "twice the sampling error of the sum from the run's own bootstrap interval, 2 (31.389 - 27.175) / 3.92"
    run: "test_lgc_rendezvous_montecarlo LgcRendezvousMonteCarlo.Fig7_22FirstRowOnTheBench; 100 seeded runs of scenarios/r446/p20_fig7_22.yaml; recorded 2026-12-24 on branch p20wire (issue 13 step 2 wired)"
    arithmetic: "the LGC in fixed point on the bench (P20's navigation and midcourse decision on the words)"
    cause: "Traced to sampling (issue 18): the independent linear-covariance study (tools/proto/fig7_40_lincov.py --fig722; numpy, no bench code) gives Fig. 7.22 row 1 as 540 s 13.8, 1380 s 7.8, 25 nm 5.8 fps, sum 27.33: R-446's 27.0 is its expectation (the 40 % point of a 100-run sum). Flying each correction 4 s after its mark, as the LGC's decision in its own job does, gives 27.41 (+0.08). Our statistic, the sum of the per-correction rms of 100 runs, has the 95 % range [25.15, 29.44] fps in a linear Monte Carlo of the study (1000 sets of 100): ours, 29.22, is inside (96th percentile), as was 28.71 with the shadow decision (90th): the 100 seeds lie high. In 5.0 % of the sets R-446's 27.0 falls below a bootstrap interval as wide as ours (2.04 fps below the sum). Not traced: the rest of the +0.51 fps the decision on the words moved, mostly the second correction, 8.1 -> 8.7 fps (the study's 97th percentile; that rms has a sampling sd of about 0.47 fps); candidates as before, the C* rows carried and X carried in pieces of 60 s. Excluded later (session 19, seed by seed on 100-run campaigns of main's binary; the shadow decision cannot be rerun, 3f4e8aa removed it): the C* rows and X in 60 s pieces (with lem.lgc.rendezvous.twin=true the flight SVC ratio and its double twin differ by at most 1.0e-4 over 3,400 decisions, and no decision differs); a seed firing at another mark (the closest margins are 3.4e-4 to 7.3e-4 below 0.3; moving the threshold to 0.301 or 0.299 moves 1-2 seeds by one mark and the second correction's rms by at most 0.015 fps). A fresh draw of the mark noise alone (first_mark_s 60 -> 61..66, seven campaigns) moves the second correction's rms over 7.87-9.10 fps (sd 0.43) and the sum over 29.49-30.71 (sd 0.40); main's binary now gives 29.49 (15.06 / 8.99 / 5.44), inside this entry's band. Whether the +0.6 fps was paired or a partial re-draw needs the binary before 3f4e8aa run on the same seeds."
    docs: "docs/lgc-rendezvous.md#the-midcourse-decision-on-the-words-issue-13-step-2"
  - id: fig7_23.no_midcourse_mean_dv
    r446: "Fig. 7.23 (D-8), average Delta-V at 25 nm without midcourse corrections (74 fps)"
    units: "fps"
    r446_value: 74
    measured: 51.90407125
    difference: -22.0959  # measured - r446_value; the check: check |ours - R-446| <= 7.4
    band: 14.81
    noise: monte carlo
    band_why: "twice the sampling error of a mean over 200 runs, 2 sd / sqrt(200), sd from the run's rms 116.9 and mean 51.9 fps"
    run: "test_rndz_mid_abort RndzMidAbortFig7_23.NoMidcourseCorrectionAverage74fps; 200 draws, fig8_18_abort_d8.yaml with monte_carlo_sets and midcourse.ratio=0; recorded 2026-12-23 at main 897dbbc + this change"
    arithmetic: "double harness (lgc::rendezvous Navigator<RefArith> and MidcourseLogic on the test's two-body truth)"
    cause: "Without midcourse corrections the 25 nm correction of D-8 averages 51.9 fps over 200 draws (rms 116.9, a long tail) against R-446's 74. D-8 meets the CSM radius 0.08 nm below its apolune, so the approach is nearly tangential and the Delta-V at 25 nm is very sensitive to the error; the same D-8 factor as the first SVC correction (Fig. 7.40 item 4) is not seen here in the bench's nonlinear mean. Traced with tools/proto/fig7_40_lincov.py (linear covariance, the consistent study R-446's statistics are): the Delta-V at 25 nm without corrections scales with the injection sigmas; with Fig. 7.27's covariance item 1 gives a mean |Delta-V| of 67.3 fps (rms 81.3) against R-446's 70 (bench 70.4), so Fig. 7.22's 70 is Fig. 7.27's covariance, while D-8 gives 36.4 (rms 44.6): R-446's 74 needs the sigmas x2.0 (mean) or x1.66 (rms), the order of the x1.45-1.75 that D-8's first corrections need (Fig. 7.23, Fig. 7.40 item 4). R-446's D-8 study used an injection covariance about 2-4 x Fig. 7.27's, not Fig. 7.27's as 8.5 says for Fig. 8.18. The bench's 51.9 above the linear 36.4 is the nonlinear tail of the tangential approach (rms 116.9)."
    docs: "docs/lgc-rendezvous.md#the-aborts-d-8-and-d-2-figs-817-818-740-items-4-5"
  - id: fig7_23.row1.t1_s
    r446: "Fig. 7.23 (D-8), 0.33% Rdot 1 mr, time of the first correction (840 s)"
    units: "s"
    r446_value: 840
    measured: 1020
    difference: 180  # measured - r446_value; the check: check |ours - R-446| <= 60
    band: 60
    noise: monte carlo
    band_why: "the median of SVC times over 200 runs lies on the 60 s mark grid; a redraw moves it by at most one mark"
    run: "test_rndz_mid_fig7_40 Items/RndzMidFig7_40.Row/item4_SVC; 200 draws, fig8_18_abort_d8.yaml with monte_carlo_sets(1 mr, 0.33 %); recorded 2026-12-23 at main 897dbbc + this change"
    arithmetic: "double harness (lgc::rendezvous Navigator<RefArith> and MidcourseLogic on the test's two-body truth)"
    cause: "D-8's first (band-delayed) correction is 16.4 fps rms against R-446's 27.1; the later ones agree (6.3 / 5.8, 2.2 / 2.4). Our SVC ratio is 0.37 at the band exit (840 s, 159 deg to go, Fig. 7.23's time) and reaches 0.3 at 1020 s (17 min, Fig. 7.40's printed time); without the angle-bias states the first correction comes at 840 s and the second at 1860 s, Fig. 7.23's two times, but still with 17.8 fps. The first correction is mostly in-plane (shrinking the in-plane errors 100x leaves 7 fps in all, 5.2 in the first). R-446's D-8 injection covariance, if it used its own (7.5.3 on Fig. 7.41), is not in our copy (Fig. 8.9 has no numbers). The TC 5/20/40 first correction is printed 1.5 fps, but the printed total 35.8 is the sum with 15.0 (15.0 + 14.6 + 6 + 0.2): a misprint; ours 9.2. Traced: tools/proto/fig7_40_lincov.py (an independent linear-covariance study: two-body conics, Phi by differences of Kepler's map, a Kalman filter on range rate and two angles with two bias states, R-446's X recursion, SVC test, 180 +/- 20 deg band and linearised Lambert C*; truth and filter covariances carried jointly) reproduces Fig. 7.22's six rows with R-446's SVC times (first corrections within 0.1 fps, sums within 0.6) and Fig. 7.40 items 1-3 as the bench does (items 1-2 within 1.1 fps per correction, item 1 SVC 9 min 13.8, 23 min 7.8, 5.8; item 3's TC second corrections 1.6-2.8 fps off, as the bench's), and the bench's D-8 row with Fig. 7.27's covariance (17 min 16.7, 34 min 6.2, 2.2; TC 5/20/40 8.9, 11.1, 7.3, 0.6): no bench bug. R-446's D-8 numbers imply an injection covariance about 1.45^2 = 2.1 x Fig. 7.27's (E_LEM)_0 with no angle-bias states: that one setting gives all six rows of Fig. 7.23 (first correction at 840 s in each, 25.7-26.2 fps against 25.9-27.1; second 6.5-12.7 against 5.8-12.5 fps, at 1680-2040 s against 1800-1980; the last 0.9-1.3 fps high, as items 1-2's) and the TC 5-min 14.8 fps (15.0); the TC 10-min 21.5 needs x1.75, Fig. 7.23's 74 fps without corrections x1.66 (rms) to x2.0 (mean). With the bias states of Fig. 7.27 (which items 1-2 need for their 9/23 and 10/26 min) no scale puts the first correction at 840 s below x2.3 (40 fps). The TC rows' later corrections do not follow that scale (at x1.45: 20-min 10.7 against 14.6, 25-min 9.9 against 6.9, 40-min 8.8 and 5.7 against 6 and 4.2). 8.5 says Fig. 8.18 used all of Fig. 7.27 but the injection errors and 8.3.3 calls hover-abort errors 'only slightly larger' than the ascent's; Fig. 8.8's sigmas (300 s abort) give 19.4-21.2 fps. So R-446's D-8 study used an injection covariance about 2 x Fig. 7.27's (the hover abort's own, Fig. 8.9, printed as a picture only) and no bias states: R-446's text and numbers disagree; the bench follows the text."
    docs: "docs/lgc-rendezvous.md#the-aborts-d-8-and-d-2-figs-817-818-740-items-4-5"
  - id: fig7_30_7_32.total_dv.mean_rank
    r446: "Figs. 7.30/7.32, cases 1-2 and 4-14, total Delta-V: mean rank of R-446's value in our ensembles"
    units: "rank (0..1)"
    r446_value: 0.5
    measured: 0.7476923077
    difference: 0.247692  # measured - r446_value; the check: check |ours - R-446| <= 0.1569255907
    band: 0.0217
    noise: monte carlo
    band_why: "twice the sampling error of the mean of 13 ranks, each a fraction of 100 seeded runs: sqrt(sum p(1-p) / 100) / 13"
    run: "test_rndz_mid_cases RndzMidRelations.MeanRankOfR446InOurEnsembles; 100 draws per case, seeds of run_ensemble, scenarios/r446/rendezvous/fig7_3*_case*.yaml; recorded 2026-12-22 at main 63f4b49 + this change (the same value at 0db9072)"
    arithmetic: "double harness (lgc::rendezvous Navigator<RefArith> and MidcourseLogic on the test's two-body truth)"
    cause: "Traced (issue 18): R-446's stated inputs give our ensembles, and R-446's 13 values fit them if its cases shared one noise draw; shown by a linear Monte Carlo of the independent covariance study (tools/proto/fig7_40_lincov.py --cases; numpy, no bench code; our readings: Fig. 7.27's errors all +, Z from case 1's 8.44 nm, 5 mr biases; 4000 draws a case). Its medians are within 0.1-0.8 fps of ours except in cases 5-6 (74.8 / 75.3 against our 73.2 / 72.5 fps). Traced (case56): (1) the study's geometry is the mirror of ours through the CSM's plane (its wedge rotates the CSM's normal by +2.2 deg about the aim point, ours the LEM's: its LEM starts above the CSM's plane, ours below); it flips Z for that, but not the beta bias: beta, along the CSM's orbit normal, changes sign under the mirror, theta does not, so its 'both biases +' is our (-b, +b). Without noise or pointing the two agree, each bias reading mapped: case 1 with 30 mr, ours (+,+) 19.77 / 1.76 / 2.40 fps, the study's (-,+) 19.74 / 1.74 / 2.44, and the other three sign pairs within 0.15 fps; with the study's beta bias negated its medians become 74.4 / 73.5 fps (case 4 28.6; the other cases within 0.6 fps of before but case 7, 35.2 against our 34.4); (2) our last correction is at our estimated 25 nm on the flown trajectory, 2043 / 2045 s at 3 x the errors (2058 s in case 1), the study's at the nominal 2064 s: at our times its medians are 74.06 / 73.16 fps; (3) the 0.9 / 0.7 fps left are in the noisy runs' last correction (rms ours 7.83, the study 8.74 fps in case 5): 0.42 / 0.50 / 0.91 fps at 1 / 2 / 3 x the errors, the size of the other cases' agreement; without noise the three corrections agree within 0.3 fps at 3 x (ours 55.80 / 9.80 / 7.57, the study 55.51 / 10.07 / 7.69), and with noise our mean last-correction vector is 6.78 fps against its noise-free 7.57, which a linear system cannot give: our filter's nonlinearity at 3 x the errors. Not the linearisation of the 540 s correction (59.41 fps both linear and nonlinear at 3 x), the filter's prior (standard, not scaled, in both: R-446 7.4.2's errors 'in error by a factor of 3'), which errors are tripled (all six injection errors, in both) or the pointing (the same model). Flown on our side with the study's reading (bias [-b, +b]) our medians are 73.5 / 73.9 fps. R-446 gives no bias signs; its case 6 is 2 fps above case 5, ours 0.7 below, ours with the study's reading 0.4 above. With the study's beta bias negated its mean rank is 0.734 (cases 4-6 at 0.65, 0.79, 0.93). R-446's ranks in the study as run are 0.34, 0.70, 0.67, 0.76, 0.85, 0.98, 0.56, 0.49, 0.62, 0.72, 0.81, 0.99, 0.97: mean 0.728 (ours 0.748), above the median in 11 of 13, as ours. Drawn independently that mean should be 0.5 +/- 0.157; without cases 7, 13 and 14 (0.97-0.99 in both) it is 0.652, inside 0.5 +/- 0.179. If R-446 flew every case with the same noise sequence (R-446 does not say), the ranks share one draw: the study's 95 % range of the mean rank is then [0.162, 0.889], and 16 % of the draws reach 0.728 (14 % reach 0.748). Case 13's 53.4 fps lies at the study's 99th percentile while the study gives R-446's own Fig. 7.24 statistic for that tracking (34.8-35.8 against 34.3 fps): a high draw of the angle noise, which the optics case 14 shares. Case 7 read as sigmas x 10 puts R-446 at rank 0.63 but needs 5 corrections (R-446 4)."
    docs: "docs/lgc-rendezvous.md#known-disagreements (Midcourse)"
  - id: fig7_30_case03.corrections
    r446: "Fig. 7.30, case 3, number of corrections"
    units: "corrections"
    r446_value: 3
    measured: 4
    difference: 1  # measured - r446_value; the check: check |ours - R-446| <= 0
    band: 0
    noise: monte carlo
    band_why: "an integer (the modal count of the seeded ensemble): any change is a change to look at"
    run: "test_rndz_mid_cases Fig7_30_7_32/RndzMidCase.NumberOfCorrections/fig7_30_case03; 100 draws per case, seeds 1..100 of run_ensemble, scenarios/r446/rendezvous/fig7_30_case03.yaml; recorded 2026-12-22 at main 63f4b49 + this change (the same value at 0db9072)"
    arithmetic: "double harness (lgc::rendezvous Navigator<RefArith> and MidcourseLogic on the test's two-body truth)"
    cause: "Case 3 (15 mr bias not estimated): the result depends on the bias signs relative to the geometry, which R-446 does not give; over the four sign readings our medians span 59-118 fps and 1300-3730 ft, containing R-446's 90.4 fps and 3720 ft (test Case3BiasSignReadings), no single reading matching both; without bias states E shrinks faster, so SVC fires at 420, ~1300 and ~1950 s: four corrections with the final one."
    docs: "docs/lgc-rendezvous.md#known-disagreements (Midcourse)"
  - id: fig7_30_case03.final_miss
    r446: "Fig. 7.30, case 3, final miss"
    units: "ft"
    r446_value: 3720
    measured: 1294.644613
    difference: -2425.36  # measured - r446_value; the check: check R-446 inside our interval 891.6364762 .. 1709.635481
    band: 52.306
    noise: monte carlo
    band_why: "twice the sampling error of the median of 100 seeded runs: 1.2533 x sd / sqrt(100), sd = (q97.5 - q2.5) / 3.92 = 209 from this run"
    run: "test_rndz_mid_cases Fig7_30_7_32/RndzMidCase.FinalMiss/fig7_30_case03; 100 draws per case, seeds 1..100 of run_ensemble, scenarios/r446/rendezvous/fig7_30_case03.yaml; recorded 2026-12-22 at main 63f4b49 + this change (the same value at 0db9072)"
    arithmetic: "double harness (lgc::rendezvous Navigator<RefArith> and MidcourseLogic on the test's two-body truth)"
    cause: "Case 3 (15 mr bias not estimated): the result depends on the bias signs relative to the geometry, which R-446 does not give; over the four sign readings our medians span 59-118 fps and 1300-3730 ft, containing R-446's 90.4 fps and 3720 ft (test Case3BiasSignReadings), no single reading matching both; without bias states E shrinks faster, so SVC fires at 420, ~1300 and ~1950 s: four corrections with the final one."
    docs: "docs/lgc-rendezvous.md#known-disagreements (Midcourse)"
  - id: fig7_30_case03.total_dv
    r446: "Fig. 7.30, case 3, total Delta-V"
    units: "fps"
    r446_value: 90.4
    measured: 117.9863873
    difference: 27.5864  # measured - r446_value; the check: check R-446 inside our interval 100.654078 .. 139.2537741
    band: 2.468
    noise: monte carlo
    band_why: "twice the sampling error of the median of 100 seeded runs: 1.2533 x sd / sqrt(100), sd = (q97.5 - q2.5) / 3.92 = 9.85 from this run"
    run: "test_rndz_mid_cases Fig7_30_7_32/RndzMidCase.TotalDeltaV/fig7_30_case03; 100 draws per case, seeds 1..100 of run_ensemble, scenarios/r446/rendezvous/fig7_30_case03.yaml; recorded 2026-12-22 at main 63f4b49 + this change (the same value at 0db9072)"
    arithmetic: "double harness (lgc::rendezvous Navigator<RefArith> and MidcourseLogic on the test's two-body truth)"
    cause: "Case 3 (15 mr bias not estimated): the result depends on the bias signs relative to the geometry, which R-446 does not give; over the four sign readings our medians span 59-118 fps and 1300-3730 ft, containing R-446's 90.4 fps and 3720 ft (test Case3BiasSignReadings), no single reading matching both; without bias states E shrinks faster, so SVC fires at 420, ~1300 and ~1950 s: four corrections with the final one."
    docs: "docs/lgc-rendezvous.md#known-disagreements (Midcourse)"
  - id: fig7_30_case06.total_dv
    r446: "Fig. 7.30, case 6, total Delta-V"
    units: "fps"
    r446_value: 80
    measured: 72.51053708
    difference: -7.48946  # measured - r446_value; the check: check R-446 inside our interval 64.96220801 .. 79.38289855
    band: 0.922
    noise: monte carlo
    band_why: "twice the sampling error of the median of 100 seeded runs: 1.2533 x sd / sqrt(100), sd = (q97.5 - q2.5) / 3.92 = 3.68 from this run"
    run: "test_rndz_mid_cases Fig7_30_7_32/RndzMidCase.TotalDeltaV/fig7_30_case06; 100 draws per case, seeds 1..100 of run_ensemble, scenarios/r446/rendezvous/fig7_30_case06.yaml; recorded 2026-12-22 at main 63f4b49 + this change (the same value at 0db9072)"
    arithmetic: "double harness (lgc::rendezvous Navigator<RefArith> and MidcourseLogic on the test's two-body truth)"
    cause: "Case 6 (3 x injection errors, 30 mr bias): R-446's 80 fps is 0.6 fps above our 97.5 % quantile. Our 3 x cases run 5-7 fps below R-446's at the median (case 5: 73 against 78, inside); no geometry reading moves them by more than 3 fps; the 30 mr bias costs us nothing over 5 mr where R-446's adds 2 fps (cases 1 -> 4: us +1.2, R-446 +3.6). With 28 interval checks at 95 %, one exceedance is also what chance gives."
    docs: "docs/lgc-rendezvous.md#known-disagreements (Midcourse)"
  - id: fig7_33.reference_miss
    r446: "Fig. 7.33, closest approach of the reference trajectory to the actual CSM (case 12's errors)"
    units: "nm"
    r446_value: 6.5
    measured: 8.361091257
    difference: 1.86109  # measured - r446_value; the check: check |ours - R-446| <= 0.65
    band: 8.4e-06
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value, far above a compiler's reordering (~1e-12), far below any model change"
    run: "test_rndz_mid_cases RndzMidRelations.Fig7_33ReferenceTrajectoryMiss; fig7_32_case12.yaml with injection_errors.scale=0.0 (no draw); recorded 2026-12-22 at main 63f4b49 + this change (the same value at 0db9072)"
    arithmetic: "double harness (the test's two-body truth; no draw)"
    cause: "R-446's 6.5 nm is not reproducible from its own printed errors (R-446 inconsistency shown): tools/proto/fig7_33_reference_miss.py (two-body RK4 and a textbook Lambert, numpy) flies Fig. 7.26's nominal ascent against the CSM with Case 11's printed ephemeris errors (-8700, -790, -1750 ft, -0.7, -7.6, -2.9 fps) under every sign reading of R-446's X (along track) and Z (normal) axes and of the error's sense, with Case 10's mu error applied to the CSM alone, to both vehicles, or not at all: the closest approaches fall in 1.3-2.1, 4.3-5.7, 8.0-8.7 and 11.5-12.3 nm, never 6.5; the readings whose X sign gives Case 11's 16.1 nm with the LEM's errors added give 8.0-8.7 nm (both vehicles in mu_act) or 5.5-5.7 nm (the CSM alone). The bench's 8.361 nm is the script's 8.36 for its reading (X along track, Z along -(R x V), actual - estimated, both vehicles in mu_act)."
    docs: "docs/disagreements.md#causes-traced-2026-12-24"
  - id: fig7_40.item1_TC_10_25.last_rms
    r446: "Fig. 7.40, item 1 TC 10 25, rms of the last (25 nm) correction"
    units: "fps"
    r446_value: 3.8
    measured: 4.558413002
    difference: 0.758413  # measured - r446_value; the check: check |ours - R-446| <= 0.57
    band: 0.456
    noise: monte carlo
    band_why: "twice the sampling error of an rms over 200 seeded runs, rms / sqrt(2 x 200)"
    run: "test_rndz_mid_fig7_40 Items/RndzMidFig7_40.Row/item1_TC_10_25; 200 draws, seeds of run_ensemble, fig7_30_case01.yaml with the item's sets; recorded 2026-12-22 at main 63f4b49 + this change (the same value at 0db9072)"
    arithmetic: "double harness (lgc::rendezvous Navigator<RefArith> and MidcourseLogic on the test's two-body truth)"
    cause: "Traced (issue 18): R-446's stated inputs give ours, shown by an independent linear-covariance study (tools/proto/fig7_40_lincov.py --last; numpy, no bench code; Fig. 7.27's (E_LEM)_0 for truth and filter, the bias states, 10 mr pointing). It gives 4.69 fps for this last correction (ours 4.56, R-446 3.8); an rms of 200 draws, our statistic, has the 95 % range [4.28, 5.11] there: ours inside, R-446's 19 % below the study and outside. The study gives the row's earlier corrections as R-446 does (14.6, 8.0 against 14.6, 8.0 fps) and Fig. 7.22's last corrections within 0.6 fps. Excluded, each with the study: the angle-bias estimation (a bias prior and actual bias of 1, 2, 5 or 10 mr, or a 5 mr actual bias under the 10 mr prior, leaves item 1 TC 10/25's last correction at 4.1-4.7 fps and item 2's at 2.9-3.5 (SVC), 5.6-6.1 (TC 5/20) and 3.0-3.4 (TC 10/25); removing the bias states gives item 1 TC 10/25 R-446's 3.8 but its 25-min correction falls to 6.5 against 8.0, TC 5/20's 20-min to 8.9 against 12.1, and SVC fires at 7/21 and 8/23 min against 9/23 and 10/26); where 25 nm falls (the last correction 15 s earlier, as R-446's 2050 s against our 2064: -0.06 to -0.24 fps; R-446's value needs it 84 s early, at 29.4 nm, while item 1 SVC, Fig. 7.22 row 1, reaches R-446's 5.5 at -23 s); the 10 mr pointing (0 or 20 mr: within 0.05 fps); the definition of the number (the filter's sqrt(DELV) equals the truth's rms within 0.01 fps; the X-update form drops out, B(t25) Phi (I + J B(t2)) is 1e-17 of B Phi or less (zero to rounding); a mean |dV| instead of the rms fits three rows, 6.56, 3.97 and 2.52 against 6.6, 3.8 and 2.5, and misses the others, 4.89 against 5.5 (also Fig. 7.22's row 1), 5.18 against 4.7 and 2.91 against 2.4, while R-446's first corrections are rms, 11.8 as a mean against 13.8; a free arrival time takes 25-37 % off every row, item 1 SVC 4.0 against 5.5). R-446 itself: by its own Figs. 7.11/7.13 (E not changed by a correction, a fixed-T_A retarget) the last correction depends only on the time t2 of the correction before it (the study: sqrt(F(t2) - F(t25)) and the rows TC 5/t2 and TC 10/t2 agree within 0.03 fps) and cannot grow as t2 moves later. R-446's item 2 prints 2.4 fps after a 25-min correction (TC 10/25) below 2.5 after a 26-min one (SVC): that needs the 26-min mark to add no information, F(25 min) - F(26 min) <= 0.0 fps^2 with its rounding, against 2.9 fps^2 from its stated tracking; its item 1 increments F(20) - F(23) and F(23) - F(25) are 13.3 and 15.8 fps^2 against the stated tracking's 25.7 and 11.4, so no one change of the late tracking gives its rows."
    docs: "docs/lgc-rendezvous.md#known-disagreements (Midcourse)"
  - id: fig7_40.item2_SVC.last_rms
    r446: "Fig. 7.40, item 2 SVC, rms of the last (25 nm) correction"
    units: "fps"
    r446_value: 2.5
    measured: 2.903197446
    difference: 0.403197  # measured - r446_value; the check: check |ours - R-446| <= 0.375
    band: 0.29
    noise: monte carlo
    band_why: "twice the sampling error of an rms over 200 seeded runs, rms / sqrt(2 x 200)"
    run: "test_rndz_mid_fig7_40 Items/RndzMidFig7_40.Row/item2_SVC; 200 draws, seeds of run_ensemble, fig7_30_case01.yaml with the item's sets; recorded 2026-12-22 at main 63f4b49 + this change (the same value at 0db9072)"
    arithmetic: "double harness (lgc::rendezvous Navigator<RefArith> and MidcourseLogic on the test's two-body truth)"
    cause: "Traced (issue 18): R-446's stated inputs give ours, shown by an independent linear-covariance study (tools/proto/fig7_40_lincov.py --last; numpy, no bench code; Fig. 7.27's (E_LEM)_0 for truth and filter, the bias states, 10 mr pointing). It gives 2.97 fps for this last correction (ours 2.90, R-446 2.5); an rms of 200 draws, our statistic, has the 95 % range [2.71, 3.23] there: ours inside, R-446's 16 % below the study and outside. The study gives the row's earlier corrections as R-446 does (13.3, 7.4 against 13.2, 7.2 fps) and Fig. 7.22's last corrections within 0.6 fps. Excluded, each with the study: the angle-bias estimation (a bias prior and actual bias of 1, 2, 5 or 10 mr, or a 5 mr actual bias under the 10 mr prior, leaves item 1 TC 10/25's last correction at 4.1-4.7 fps and item 2's at 2.9-3.5 (SVC), 5.6-6.1 (TC 5/20) and 3.0-3.4 (TC 10/25); removing the bias states gives item 1 TC 10/25 R-446's 3.8 but its 25-min correction falls to 6.5 against 8.0, TC 5/20's 20-min to 8.9 against 12.1, and SVC fires at 7/21 and 8/23 min against 9/23 and 10/26); where 25 nm falls (the last correction 15 s earlier, as R-446's 2050 s against our 2064: -0.06 to -0.24 fps; R-446's value needs it 82 s early, at 27.6 nm, while item 1 SVC, Fig. 7.22 row 1, reaches R-446's 5.5 at -23 s); the 10 mr pointing (0 or 20 mr: within 0.05 fps); the definition of the number (the filter's sqrt(DELV) equals the truth's rms within 0.01 fps; the X-update form drops out, B(t25) Phi (I + J B(t2)) is 1e-17 of B Phi or less (zero to rounding); a mean |dV| instead of the rms fits three rows, 6.56, 3.97 and 2.52 against 6.6, 3.8 and 2.5, and misses the others, 4.89 against 5.5 (also Fig. 7.22's row 1), 5.18 against 4.7 and 2.91 against 2.4, while R-446's first corrections are rms, 11.8 as a mean against 13.8; a free arrival time takes 25-37 % off every row, item 1 SVC 4.0 against 5.5). R-446 itself: by its own Figs. 7.11/7.13 (E not changed by a correction, a fixed-T_A retarget) the last correction depends only on the time t2 of the correction before it (the study: sqrt(F(t2) - F(t25)) and the rows TC 5/t2 and TC 10/t2 agree within 0.03 fps) and cannot grow as t2 moves later. R-446's item 2 prints 2.4 fps after a 25-min correction (TC 10/25) below 2.5 after a 26-min one (SVC): that needs the 26-min mark to add no information, F(25 min) - F(26 min) <= 0.0 fps^2 with its rounding, against 2.9 fps^2 from its stated tracking; its item 1 increments F(20) - F(23) and F(23) - F(25) are 13.3 and 15.8 fps^2 against the stated tracking's 25.7 and 11.4, so no one change of the late tracking gives its rows."
    docs: "docs/lgc-rendezvous.md#known-disagreements (Midcourse)"
  - id: fig7_40.item2_TC_10_25.last_rms
    r446: "Fig. 7.40, item 2 TC 10 25, rms of the last (25 nm) correction"
    units: "fps"
    r446_value: 2.4
    measured: 3.316227756
    difference: 0.916228  # measured - r446_value; the check: check |ours - R-446| <= 0.36
    band: 0.332
    noise: monte carlo
    band_why: "twice the sampling error of an rms over 200 seeded runs, rms / sqrt(2 x 200)"
    run: "test_rndz_mid_fig7_40 Items/RndzMidFig7_40.Row/item2_TC_10_25; 200 draws, seeds of run_ensemble, fig7_30_case01.yaml with the item's sets; recorded 2026-12-22 at main 63f4b49 + this change (the same value at 0db9072)"
    arithmetic: "double harness (lgc::rendezvous Navigator<RefArith> and MidcourseLogic on the test's two-body truth)"
    cause: "Traced (issue 18): R-446's stated inputs give ours, shown by an independent linear-covariance study (tools/proto/fig7_40_lincov.py --last; numpy, no bench code; Fig. 7.27's (E_LEM)_0 for truth and filter, the bias states, 10 mr pointing). It gives 3.43 fps for this last correction (ours 3.32, R-446 2.4); an rms of 200 draws, our statistic, has the 95 % range [3.13, 3.73] there: ours inside, R-446's 30 % below the study and outside. The study gives the row's earlier corrections as R-446 does (13.3, 6.9 against 13.2, 6.7 fps) and Fig. 7.22's last corrections within 0.6 fps. Excluded, each with the study: the angle-bias estimation (a bias prior and actual bias of 1, 2, 5 or 10 mr, or a 5 mr actual bias under the 10 mr prior, leaves item 1 TC 10/25's last correction at 4.1-4.7 fps and item 2's at 2.9-3.5 (SVC), 5.6-6.1 (TC 5/20) and 3.0-3.4 (TC 10/25); removing the bias states gives item 1 TC 10/25 R-446's 3.8 but its 25-min correction falls to 6.5 against 8.0, TC 5/20's 20-min to 8.9 against 12.1, and SVC fires at 7/21 and 8/23 min against 9/23 and 10/26); where 25 nm falls (the last correction 15 s earlier, as R-446's 2050 s against our 2064: -0.06 to -0.24 fps; R-446's value needs it 198 s early, at 31.6 nm, while item 1 SVC, Fig. 7.22 row 1, reaches R-446's 5.5 at -23 s); the 10 mr pointing (0 or 20 mr: within 0.05 fps); the definition of the number (the filter's sqrt(DELV) equals the truth's rms within 0.01 fps; the X-update form drops out, B(t25) Phi (I + J B(t2)) is 1e-17 of B Phi or less (zero to rounding); a mean |dV| instead of the rms fits three rows, 6.56, 3.97 and 2.52 against 6.6, 3.8 and 2.5, and misses the others, 4.89 against 5.5 (also Fig. 7.22's row 1), 5.18 against 4.7 and 2.91 against 2.4, while R-446's first corrections are rms, 11.8 as a mean against 13.8; a free arrival time takes 25-37 % off every row, item 1 SVC 4.0 against 5.5). R-446 itself: by its own Figs. 7.11/7.13 (E not changed by a correction, a fixed-T_A retarget) the last correction depends only on the time t2 of the correction before it (the study: sqrt(F(t2) - F(t25)) and the rows TC 5/t2 and TC 10/t2 agree within 0.03 fps) and cannot grow as t2 moves later. R-446's item 2 prints 2.4 fps after a 25-min correction (TC 10/25) below 2.5 after a 26-min one (SVC): that needs the 26-min mark to add no information, F(25 min) - F(26 min) <= 0.0 fps^2 with its rounding, against 2.9 fps^2 from its stated tracking; its item 1 increments F(20) - F(23) and F(23) - F(25) are 13.3 and 15.8 fps^2 against the stated tracking's 25.7 and 11.4, so no one change of the late tracking gives its rows."
    docs: "docs/lgc-rendezvous.md#known-disagreements (Midcourse)"
  - id: fig7_40.item2_TC_5_20.last_rms
    r446: "Fig. 7.40, item 2 TC 5 20, rms of the last (25 nm) correction"
    units: "fps"
    r446_value: 4.7
    measured: 5.668891849
    difference: 0.968892  # measured - r446_value; the check: check |ours - R-446| <= 0.705
    band: 0.567
    noise: monte carlo
    band_why: "twice the sampling error of an rms over 200 seeded runs, rms / sqrt(2 x 200)"
    run: "test_rndz_mid_fig7_40 Items/RndzMidFig7_40.Row/item2_TC_5_20; 200 draws, seeds of run_ensemble, fig7_30_case01.yaml with the item's sets; recorded 2026-12-22 at main 63f4b49 + this change (the same value at 0db9072)"
    arithmetic: "double harness (lgc::rendezvous Navigator<RefArith> and MidcourseLogic on the test's two-body truth)"
    cause: "Traced (issue 18): R-446's stated inputs give ours, shown by an independent linear-covariance study (tools/proto/fig7_40_lincov.py --last; numpy, no bench code; Fig. 7.27's (E_LEM)_0 for truth and filter, the bias states, 10 mr pointing). It gives 6.08 fps for this last correction (ours 5.67, R-446 4.7); an rms of 200 draws, our statistic, has the 95 % range [5.55, 6.60] there: ours inside, R-446's 23 % below the study and outside. The study gives the row's earlier corrections as R-446 does (9.6, 9.9 against 9.6, 9.6 fps) and Fig. 7.22's last corrections within 0.6 fps. Excluded, each with the study: the angle-bias estimation (a bias prior and actual bias of 1, 2, 5 or 10 mr, or a 5 mr actual bias under the 10 mr prior, leaves item 1 TC 10/25's last correction at 4.1-4.7 fps and item 2's at 2.9-3.5 (SVC), 5.6-6.1 (TC 5/20) and 3.0-3.4 (TC 10/25); removing the bias states gives item 1 TC 10/25 R-446's 3.8 but its 25-min correction falls to 6.5 against 8.0, TC 5/20's 20-min to 8.9 against 12.1, and SVC fires at 7/21 and 8/23 min against 9/23 and 10/26); where 25 nm falls (the last correction 15 s earlier, as R-446's 2050 s against our 2064: -0.06 to -0.24 fps; R-446's value needs it 192 s early, at 31.4 nm, while item 1 SVC, Fig. 7.22 row 1, reaches R-446's 5.5 at -23 s); the 10 mr pointing (0 or 20 mr: within 0.05 fps); the definition of the number (the filter's sqrt(DELV) equals the truth's rms within 0.01 fps; the X-update form drops out, B(t25) Phi (I + J B(t2)) is 1e-17 of B Phi or less (zero to rounding); a mean |dV| instead of the rms fits three rows, 6.56, 3.97 and 2.52 against 6.6, 3.8 and 2.5, and misses the others, 4.89 against 5.5 (also Fig. 7.22's row 1), 5.18 against 4.7 and 2.91 against 2.4, while R-446's first corrections are rms, 11.8 as a mean against 13.8; a free arrival time takes 25-37 % off every row, item 1 SVC 4.0 against 5.5). R-446 itself: by its own Figs. 7.11/7.13 (E not changed by a correction, a fixed-T_A retarget) the last correction depends only on the time t2 of the correction before it (the study: sqrt(F(t2) - F(t25)) and the rows TC 5/t2 and TC 10/t2 agree within 0.03 fps) and cannot grow as t2 moves later. R-446's item 2 prints 2.4 fps after a 25-min correction (TC 10/25) below 2.5 after a 26-min one (SVC): that needs the 26-min mark to add no information, F(25 min) - F(26 min) <= 0.0 fps^2 with its rounding, against 2.9 fps^2 from its stated tracking; its item 1 increments F(20) - F(23) and F(23) - F(25) are 13.3 and 15.8 fps^2 against the stated tracking's 25.7 and 11.4, so no one change of the late tracking gives its rows."
    docs: "docs/lgc-rendezvous.md#known-disagreements (Midcourse)"
  - id: fig7_40.item4.tc10_below_svc
    r446: "Fig. 7.40 / 7.5.3, item 4 (D-8): TC 10/25 total rms below SVC's (1 = holds)"
    units: "count"
    r446_value: 1
    measured: 0
    difference: -1  # measured - r446_value; the check: check |ours - R-446| <= 0
    band: 0
    noise: deterministic
    band_why: "a count (or a yes/no) from seeded runs: integers use band 0"
    run: "test_rndz_mid_fig7_40 RndzMidFig7_40Conclusions.AbortsFixedTimeAgainstSvc; 200 draws per logic as the Items rows; recorded 2026-12-23 at main 897dbbc + this change"
    arithmetic: "double harness (lgc::rendezvous Navigator<RefArith> and MidcourseLogic on the test's two-body truth)"
    cause: "D-8's first (band-delayed) correction is 16.4 fps rms against R-446's 27.1; the later ones agree (6.3 / 5.8, 2.2 / 2.4). Our SVC ratio is 0.37 at the band exit (840 s, 159 deg to go, Fig. 7.23's time) and reaches 0.3 at 1020 s (17 min, Fig. 7.40's printed time); without the angle-bias states the first correction comes at 840 s and the second at 1860 s, Fig. 7.23's two times, but still with 17.8 fps. The first correction is mostly in-plane (shrinking the in-plane errors 100x leaves 7 fps in all, 5.2 in the first). R-446's D-8 injection covariance, if it used its own (7.5.3 on Fig. 7.41), is not in our copy (Fig. 8.9 has no numbers). The TC 5/20/40 first correction is printed 1.5 fps, but the printed total 35.8 is the sum with 15.0 (15.0 + 14.6 + 6 + 0.2): a misprint; ours 9.2. Traced: tools/proto/fig7_40_lincov.py (an independent linear-covariance study: two-body conics, Phi by differences of Kepler's map, a Kalman filter on range rate and two angles with two bias states, R-446's X recursion, SVC test, 180 +/- 20 deg band and linearised Lambert C*; truth and filter covariances carried jointly) reproduces Fig. 7.22's six rows with R-446's SVC times (first corrections within 0.1 fps, sums within 0.6) and Fig. 7.40 items 1-3 as the bench does (items 1-2 within 1.1 fps per correction, item 1 SVC 9 min 13.8, 23 min 7.8, 5.8; item 3's TC second corrections 1.6-2.8 fps off, as the bench's), and the bench's D-8 row with Fig. 7.27's covariance (17 min 16.7, 34 min 6.2, 2.2; TC 5/20/40 8.9, 11.1, 7.3, 0.6): no bench bug. R-446's D-8 numbers imply an injection covariance about 1.45^2 = 2.1 x Fig. 7.27's (E_LEM)_0 with no angle-bias states: that one setting gives all six rows of Fig. 7.23 (first correction at 840 s in each, 25.7-26.2 fps against 25.9-27.1; second 6.5-12.7 against 5.8-12.5 fps, at 1680-2040 s against 1800-1980; the last 0.9-1.3 fps high, as items 1-2's) and the TC 5-min 14.8 fps (15.0); the TC 10-min 21.5 needs x1.75, Fig. 7.23's 74 fps without corrections x1.66 (rms) to x2.0 (mean). With the bias states of Fig. 7.27 (which items 1-2 need for their 9/23 and 10/26 min) no scale puts the first correction at 840 s below x2.3 (40 fps). The TC rows' later corrections do not follow that scale (at x1.45: 20-min 10.7 against 14.6, 25-min 9.9 against 6.9, 40-min 8.8 and 5.7 against 6 and 4.2). 8.5 says Fig. 8.18 used all of Fig. 7.27 but the injection errors and 8.3.3 calls hover-abort errors 'only slightly larger' than the ascent's; Fig. 8.8's sigmas (300 s abort) give 19.4-21.2 fps. So R-446's D-8 study used an injection covariance about 2 x Fig. 7.27's (the hover abort's own, Fig. 8.9, printed as a picture only) and no bias states: R-446's text and numbers disagree; the bench follows the text."
    docs: "docs/lgc-rendezvous.md#the-aborts-d-8-and-d-2-figs-817-818-740-items-4-5"
  - id: fig7_40.item4_SVC.rms1
    r446: "Fig. 7.40, item 4 (abort D-8) SVC, rms of correction 1"
    units: "fps"
    r446_value: 27.1
    measured: 16.41917872
    difference: -10.6808  # measured - r446_value; the check: check |ours - R-446| <= 4.065
    band: 1.64192
    noise: monte carlo
    band_why: "twice the sampling error of an rms over 200 seeded runs, rms / sqrt(2 x 200) (the total: the sum of its terms' bands)"
    run: "test_rndz_mid_fig7_40 Items/RndzMidFig7_40.Row/item4_SVC; 200 draws, seeds of run_ensemble from the case file's seed 1, fig8_18_abort_d8.yaml with monte_carlo_sets(1 mr, 0.33 %) and the row's logic; recorded 2026-12-23 at main 897dbbc + this change"
    arithmetic: "double harness (lgc::rendezvous Navigator<RefArith> and MidcourseLogic on the test's two-body truth)"
    cause: "D-8's first (band-delayed) correction is 16.4 fps rms against R-446's 27.1; the later ones agree (6.3 / 5.8, 2.2 / 2.4). Our SVC ratio is 0.37 at the band exit (840 s, 159 deg to go, Fig. 7.23's time) and reaches 0.3 at 1020 s (17 min, Fig. 7.40's printed time); without the angle-bias states the first correction comes at 840 s and the second at 1860 s, Fig. 7.23's two times, but still with 17.8 fps. The first correction is mostly in-plane (shrinking the in-plane errors 100x leaves 7 fps in all, 5.2 in the first). R-446's D-8 injection covariance, if it used its own (7.5.3 on Fig. 7.41), is not in our copy (Fig. 8.9 has no numbers). The TC 5/20/40 first correction is printed 1.5 fps, but the printed total 35.8 is the sum with 15.0 (15.0 + 14.6 + 6 + 0.2): a misprint; ours 9.2. Traced: tools/proto/fig7_40_lincov.py (an independent linear-covariance study: two-body conics, Phi by differences of Kepler's map, a Kalman filter on range rate and two angles with two bias states, R-446's X recursion, SVC test, 180 +/- 20 deg band and linearised Lambert C*; truth and filter covariances carried jointly) reproduces Fig. 7.22's six rows with R-446's SVC times (first corrections within 0.1 fps, sums within 0.6) and Fig. 7.40 items 1-3 as the bench does (items 1-2 within 1.1 fps per correction, item 1 SVC 9 min 13.8, 23 min 7.8, 5.8; item 3's TC second corrections 1.6-2.8 fps off, as the bench's), and the bench's D-8 row with Fig. 7.27's covariance (17 min 16.7, 34 min 6.2, 2.2; TC 5/20/40 8.9, 11.1, 7.3, 0.6): no bench bug. R-446's D-8 numbers imply an injection covariance about 1.45^2 = 2.1 x Fig. 7.27's (E_LEM)_0 with no angle-bias states: that one setting gives all six rows of Fig. 7.23 (first correction at 840 s in each, 25.7-26.2 fps against 25.9-27.1; second 6.5-12.7 against 5.8-12.5 fps, at 1680-2040 s against 1800-1980; the last 0.9-1.3 fps high, as items 1-2's) and the TC 5-min 14.8 fps (15.0); the TC 10-min 21.5 needs x1.75, Fig. 7.23's 74 fps without corrections x1.66 (rms) to x2.0 (mean). With the bias states of Fig. 7.27 (which items 1-2 need for their 9/23 and 10/26 min) no scale puts the first correction at 840 s below x2.3 (40 fps). The TC rows' later corrections do not follow that scale (at x1.45: 20-min 10.7 against 14.6, 25-min 9.9 against 6.9, 40-min 8.8 and 5.7 against 6 and 4.2). 8.5 says Fig. 8.18 used all of Fig. 7.27 but the injection errors and 8.3.3 calls hover-abort errors 'only slightly larger' than the ascent's; Fig. 8.8's sigmas (300 s abort) give 19.4-21.2 fps. So R-446's D-8 study used an injection covariance about 2 x Fig. 7.27's (the hover abort's own, Fig. 8.9, printed as a picture only) and no bias states: R-446's text and numbers disagree; the bench follows the text."
    docs: "docs/lgc-rendezvous.md#the-aborts-d-8-and-d-2-figs-817-818-740-items-4-5"
  - id: fig7_40.item4_SVC.t2_min
    r446: "Fig. 7.40, item 4 (abort D-8) SVC, time of SVC correction 2"
    units: "min"
    r446_value: 31
    measured: 34
    difference: 3  # measured - r446_value; the check: check |ours - R-446| <= 1
    band: 1
    noise: monte carlo
    band_why: "the median of SVC times over 200 runs lies on the 60 s mark grid; a redraw moves it by at most one mark"
    run: "test_rndz_mid_fig7_40 Items/RndzMidFig7_40.Row/item4_SVC; 200 draws, seeds of run_ensemble from the case file's seed 1, fig8_18_abort_d8.yaml with monte_carlo_sets(1 mr, 0.33 %) and the row's logic; recorded 2026-12-23 at main 897dbbc + this change"
    arithmetic: "double harness (lgc::rendezvous Navigator<RefArith> and MidcourseLogic on the test's two-body truth)"
    cause: "D-8's first (band-delayed) correction is 16.4 fps rms against R-446's 27.1; the later ones agree (6.3 / 5.8, 2.2 / 2.4). Our SVC ratio is 0.37 at the band exit (840 s, 159 deg to go, Fig. 7.23's time) and reaches 0.3 at 1020 s (17 min, Fig. 7.40's printed time); without the angle-bias states the first correction comes at 840 s and the second at 1860 s, Fig. 7.23's two times, but still with 17.8 fps. The first correction is mostly in-plane (shrinking the in-plane errors 100x leaves 7 fps in all, 5.2 in the first). R-446's D-8 injection covariance, if it used its own (7.5.3 on Fig. 7.41), is not in our copy (Fig. 8.9 has no numbers). The TC 5/20/40 first correction is printed 1.5 fps, but the printed total 35.8 is the sum with 15.0 (15.0 + 14.6 + 6 + 0.2): a misprint; ours 9.2. Traced: tools/proto/fig7_40_lincov.py (an independent linear-covariance study: two-body conics, Phi by differences of Kepler's map, a Kalman filter on range rate and two angles with two bias states, R-446's X recursion, SVC test, 180 +/- 20 deg band and linearised Lambert C*; truth and filter covariances carried jointly) reproduces Fig. 7.22's six rows with R-446's SVC times (first corrections within 0.1 fps, sums within 0.6) and Fig. 7.40 items 1-3 as the bench does (items 1-2 within 1.1 fps per correction, item 1 SVC 9 min 13.8, 23 min 7.8, 5.8; item 3's TC second corrections 1.6-2.8 fps off, as the bench's), and the bench's D-8 row with Fig. 7.27's covariance (17 min 16.7, 34 min 6.2, 2.2; TC 5/20/40 8.9, 11.1, 7.3, 0.6): no bench bug. R-446's D-8 numbers imply an injection covariance about 1.45^2 = 2.1 x Fig. 7.27's (E_LEM)_0 with no angle-bias states: that one setting gives all six rows of Fig. 7.23 (first correction at 840 s in each, 25.7-26.2 fps against 25.9-27.1; second 6.5-12.7 against 5.8-12.5 fps, at 1680-2040 s against 1800-1980; the last 0.9-1.3 fps high, as items 1-2's) and the TC 5-min 14.8 fps (15.0); the TC 10-min 21.5 needs x1.75, Fig. 7.23's 74 fps without corrections x1.66 (rms) to x2.0 (mean). With the bias states of Fig. 7.27 (which items 1-2 need for their 9/23 and 10/26 min) no scale puts the first correction at 840 s below x2.3 (40 fps). The TC rows' later corrections do not follow that scale (at x1.45: 20-min 10.7 against 14.6, 25-min 9.9 against 6.9, 40-min 8.8 and 5.7 against 6 and 4.2). 8.5 says Fig. 8.18 used all of Fig. 7.27 but the injection errors and 8.3.3 calls hover-abort errors 'only slightly larger' than the ascent's; Fig. 8.8's sigmas (300 s abort) give 19.4-21.2 fps. So R-446's D-8 study used an injection covariance about 2 x Fig. 7.27's (the hover abort's own, Fig. 8.9, printed as a picture only) and no bias states: R-446's text and numbers disagree; the bench follows the text."
    docs: "docs/lgc-rendezvous.md#the-aborts-d-8-and-d-2-figs-817-818-740-items-4-5"
  - id: fig7_40.item4_SVC.total_rms
    r446: "Fig. 7.40, item 4 (abort D-8) SVC, total rms Delta-V"
    units: "fps"
    r446_value: 35.3
    measured: 24.98250742
    difference: -10.3175  # measured - r446_value; the check: check |ours - R-446| <= 3.53
    band: 2.49825
    noise: monte carlo
    band_why: "twice the sampling error of an rms over 200 seeded runs, rms / sqrt(2 x 200) (the total: the sum of its terms' bands)"
    run: "test_rndz_mid_fig7_40 Items/RndzMidFig7_40.Row/item4_SVC; 200 draws, seeds of run_ensemble from the case file's seed 1, fig8_18_abort_d8.yaml with monte_carlo_sets(1 mr, 0.33 %) and the row's logic; recorded 2026-12-23 at main 897dbbc + this change"
    arithmetic: "double harness (lgc::rendezvous Navigator<RefArith> and MidcourseLogic on the test's two-body truth)"
    cause: "D-8's first (band-delayed) correction is 16.4 fps rms against R-446's 27.1; the later ones agree (6.3 / 5.8, 2.2 / 2.4). Our SVC ratio is 0.37 at the band exit (840 s, 159 deg to go, Fig. 7.23's time) and reaches 0.3 at 1020 s (17 min, Fig. 7.40's printed time); without the angle-bias states the first correction comes at 840 s and the second at 1860 s, Fig. 7.23's two times, but still with 17.8 fps. The first correction is mostly in-plane (shrinking the in-plane errors 100x leaves 7 fps in all, 5.2 in the first). R-446's D-8 injection covariance, if it used its own (7.5.3 on Fig. 7.41), is not in our copy (Fig. 8.9 has no numbers). The TC 5/20/40 first correction is printed 1.5 fps, but the printed total 35.8 is the sum with 15.0 (15.0 + 14.6 + 6 + 0.2): a misprint; ours 9.2. Traced: tools/proto/fig7_40_lincov.py (an independent linear-covariance study: two-body conics, Phi by differences of Kepler's map, a Kalman filter on range rate and two angles with two bias states, R-446's X recursion, SVC test, 180 +/- 20 deg band and linearised Lambert C*; truth and filter covariances carried jointly) reproduces Fig. 7.22's six rows with R-446's SVC times (first corrections within 0.1 fps, sums within 0.6) and Fig. 7.40 items 1-3 as the bench does (items 1-2 within 1.1 fps per correction, item 1 SVC 9 min 13.8, 23 min 7.8, 5.8; item 3's TC second corrections 1.6-2.8 fps off, as the bench's), and the bench's D-8 row with Fig. 7.27's covariance (17 min 16.7, 34 min 6.2, 2.2; TC 5/20/40 8.9, 11.1, 7.3, 0.6): no bench bug. R-446's D-8 numbers imply an injection covariance about 1.45^2 = 2.1 x Fig. 7.27's (E_LEM)_0 with no angle-bias states: that one setting gives all six rows of Fig. 7.23 (first correction at 840 s in each, 25.7-26.2 fps against 25.9-27.1; second 6.5-12.7 against 5.8-12.5 fps, at 1680-2040 s against 1800-1980; the last 0.9-1.3 fps high, as items 1-2's) and the TC 5-min 14.8 fps (15.0); the TC 10-min 21.5 needs x1.75, Fig. 7.23's 74 fps without corrections x1.66 (rms) to x2.0 (mean). With the bias states of Fig. 7.27 (which items 1-2 need for their 9/23 and 10/26 min) no scale puts the first correction at 840 s below x2.3 (40 fps). The TC rows' later corrections do not follow that scale (at x1.45: 20-min 10.7 against 14.6, 25-min 9.9 against 6.9, 40-min 8.8 and 5.7 against 6 and 4.2). 8.5 says Fig. 8.18 used all of Fig. 7.27 but the injection errors and 8.3.3 calls hover-abort errors 'only slightly larger' than the ascent's; Fig. 8.8's sigmas (300 s abort) give 19.4-21.2 fps. So R-446's D-8 study used an injection covariance about 2 x Fig. 7.27's (the hover abort's own, Fig. 8.9, printed as a picture only) and no bias states: R-446's text and numbers disagree; the bench follows the text."
    docs: "docs/lgc-rendezvous.md#the-aborts-d-8-and-d-2-figs-817-818-740-items-4-5"
  - id: fig7_40.item4_TC_10_25_40.rms1
    r446: "Fig. 7.40, item 4 (abort D-8) TC 10/25/40, rms of correction 1"
    units: "fps"
    r446_value: 21.5
    measured: 11.64773411
    difference: -9.85227  # measured - r446_value; the check: check |ours - R-446| <= 3.225
    band: 1.16477
    noise: monte carlo
    band_why: "twice the sampling error of an rms over 200 seeded runs, rms / sqrt(2 x 200) (the total: the sum of its terms' bands)"
    run: "test_rndz_mid_fig7_40 Items/RndzMidFig7_40.Row/item4_TC_10_25_40; 200 draws, seeds of run_ensemble from the case file's seed 1, fig8_18_abort_d8.yaml with monte_carlo_sets(1 mr, 0.33 %) and the row's logic; recorded 2026-12-23 at main 897dbbc + this change"
    arithmetic: "double harness (lgc::rendezvous Navigator<RefArith> and MidcourseLogic on the test's two-body truth)"
    cause: "D-8's first (band-delayed) correction is 16.4 fps rms against R-446's 27.1; the later ones agree (6.3 / 5.8, 2.2 / 2.4). Our SVC ratio is 0.37 at the band exit (840 s, 159 deg to go, Fig. 7.23's time) and reaches 0.3 at 1020 s (17 min, Fig. 7.40's printed time); without the angle-bias states the first correction comes at 840 s and the second at 1860 s, Fig. 7.23's two times, but still with 17.8 fps. The first correction is mostly in-plane (shrinking the in-plane errors 100x leaves 7 fps in all, 5.2 in the first). R-446's D-8 injection covariance, if it used its own (7.5.3 on Fig. 7.41), is not in our copy (Fig. 8.9 has no numbers). The TC 5/20/40 first correction is printed 1.5 fps, but the printed total 35.8 is the sum with 15.0 (15.0 + 14.6 + 6 + 0.2): a misprint; ours 9.2. Traced: tools/proto/fig7_40_lincov.py (an independent linear-covariance study: two-body conics, Phi by differences of Kepler's map, a Kalman filter on range rate and two angles with two bias states, R-446's X recursion, SVC test, 180 +/- 20 deg band and linearised Lambert C*; truth and filter covariances carried jointly) reproduces Fig. 7.22's six rows with R-446's SVC times (first corrections within 0.1 fps, sums within 0.6) and Fig. 7.40 items 1-3 as the bench does (items 1-2 within 1.1 fps per correction, item 1 SVC 9 min 13.8, 23 min 7.8, 5.8; item 3's TC second corrections 1.6-2.8 fps off, as the bench's), and the bench's D-8 row with Fig. 7.27's covariance (17 min 16.7, 34 min 6.2, 2.2; TC 5/20/40 8.9, 11.1, 7.3, 0.6): no bench bug. R-446's D-8 numbers imply an injection covariance about 1.45^2 = 2.1 x Fig. 7.27's (E_LEM)_0 with no angle-bias states: that one setting gives all six rows of Fig. 7.23 (first correction at 840 s in each, 25.7-26.2 fps against 25.9-27.1; second 6.5-12.7 against 5.8-12.5 fps, at 1680-2040 s against 1800-1980; the last 0.9-1.3 fps high, as items 1-2's) and the TC 5-min 14.8 fps (15.0); the TC 10-min 21.5 needs x1.75, Fig. 7.23's 74 fps without corrections x1.66 (rms) to x2.0 (mean). With the bias states of Fig. 7.27 (which items 1-2 need for their 9/23 and 10/26 min) no scale puts the first correction at 840 s below x2.3 (40 fps). The TC rows' later corrections do not follow that scale (at x1.45: 20-min 10.7 against 14.6, 25-min 9.9 against 6.9, 40-min 8.8 and 5.7 against 6 and 4.2). 8.5 says Fig. 8.18 used all of Fig. 7.27 but the injection errors and 8.3.3 calls hover-abort errors 'only slightly larger' than the ascent's; Fig. 8.8's sigmas (300 s abort) give 19.4-21.2 fps. So R-446's D-8 study used an injection covariance about 2 x Fig. 7.27's (the hover abort's own, Fig. 8.9, printed as a picture only) and no bias states: R-446's text and numbers disagree; the bench follows the text."
    docs: "docs/lgc-rendezvous.md#the-aborts-d-8-and-d-2-figs-817-818-740-items-4-5"
  - id: fig7_40.item4_TC_10_25_40.rms2
    r446: "Fig. 7.40, item 4 (abort D-8) TC 10/25/40, rms of correction 2"
    units: "fps"
    r446_value: 6.9
    measured: 8.682598894
    difference: 1.7826  # measured - r446_value; the check: check |ours - R-446| <= 1.035
    band: 0.86826
    noise: monte carlo
    band_why: "twice the sampling error of an rms over 200 seeded runs, rms / sqrt(2 x 200) (the total: the sum of its terms' bands)"
    run: "test_rndz_mid_fig7_40 Items/RndzMidFig7_40.Row/item4_TC_10_25_40; 200 draws, seeds of run_ensemble from the case file's seed 1, fig8_18_abort_d8.yaml with monte_carlo_sets(1 mr, 0.33 %) and the row's logic; recorded 2026-12-23 at main 897dbbc + this change"
    arithmetic: "double harness (lgc::rendezvous Navigator<RefArith> and MidcourseLogic on the test's two-body truth)"
    cause: "D-8's first (band-delayed) correction is 16.4 fps rms against R-446's 27.1; the later ones agree (6.3 / 5.8, 2.2 / 2.4). Our SVC ratio is 0.37 at the band exit (840 s, 159 deg to go, Fig. 7.23's time) and reaches 0.3 at 1020 s (17 min, Fig. 7.40's printed time); without the angle-bias states the first correction comes at 840 s and the second at 1860 s, Fig. 7.23's two times, but still with 17.8 fps. The first correction is mostly in-plane (shrinking the in-plane errors 100x leaves 7 fps in all, 5.2 in the first). R-446's D-8 injection covariance, if it used its own (7.5.3 on Fig. 7.41), is not in our copy (Fig. 8.9 has no numbers). The TC 5/20/40 first correction is printed 1.5 fps, but the printed total 35.8 is the sum with 15.0 (15.0 + 14.6 + 6 + 0.2): a misprint; ours 9.2. Traced: tools/proto/fig7_40_lincov.py (an independent linear-covariance study: two-body conics, Phi by differences of Kepler's map, a Kalman filter on range rate and two angles with two bias states, R-446's X recursion, SVC test, 180 +/- 20 deg band and linearised Lambert C*; truth and filter covariances carried jointly) reproduces Fig. 7.22's six rows with R-446's SVC times (first corrections within 0.1 fps, sums within 0.6) and Fig. 7.40 items 1-3 as the bench does (items 1-2 within 1.1 fps per correction, item 1 SVC 9 min 13.8, 23 min 7.8, 5.8; item 3's TC second corrections 1.6-2.8 fps off, as the bench's), and the bench's D-8 row with Fig. 7.27's covariance (17 min 16.7, 34 min 6.2, 2.2; TC 5/20/40 8.9, 11.1, 7.3, 0.6): no bench bug. R-446's D-8 numbers imply an injection covariance about 1.45^2 = 2.1 x Fig. 7.27's (E_LEM)_0 with no angle-bias states: that one setting gives all six rows of Fig. 7.23 (first correction at 840 s in each, 25.7-26.2 fps against 25.9-27.1; second 6.5-12.7 against 5.8-12.5 fps, at 1680-2040 s against 1800-1980; the last 0.9-1.3 fps high, as items 1-2's) and the TC 5-min 14.8 fps (15.0); the TC 10-min 21.5 needs x1.75, Fig. 7.23's 74 fps without corrections x1.66 (rms) to x2.0 (mean). With the bias states of Fig. 7.27 (which items 1-2 need for their 9/23 and 10/26 min) no scale puts the first correction at 840 s below x2.3 (40 fps). The TC rows' later corrections do not follow that scale (at x1.45: 20-min 10.7 against 14.6, 25-min 9.9 against 6.9, 40-min 8.8 and 5.7 against 6 and 4.2). 8.5 says Fig. 8.18 used all of Fig. 7.27 but the injection errors and 8.3.3 calls hover-abort errors 'only slightly larger' than the ascent's; Fig. 8.8's sigmas (300 s abort) give 19.4-21.2 fps. So R-446's D-8 study used an injection covariance about 2 x Fig. 7.27's (the hover abort's own, Fig. 8.9, printed as a picture only) and no bias states: R-446's text and numbers disagree; the bench follows the text."
    docs: "docs/lgc-rendezvous.md#the-aborts-d-8-and-d-2-figs-817-818-740-items-4-5"
  - id: fig7_40.item4_TC_10_25_40.rms3
    r446: "Fig. 7.40, item 4 (abort D-8) TC 10/25/40, rms of correction 3"
    units: "fps"
    r446_value: 4.2
    measured: 4.945822767
    difference: 0.745823  # measured - r446_value; the check: check |ours - R-446| <= 0.63
    band: 0.494582
    noise: monte carlo
    band_why: "twice the sampling error of an rms over 200 seeded runs, rms / sqrt(2 x 200) (the total: the sum of its terms' bands)"
    run: "test_rndz_mid_fig7_40 Items/RndzMidFig7_40.Row/item4_TC_10_25_40; 200 draws, seeds of run_ensemble from the case file's seed 1, fig8_18_abort_d8.yaml with monte_carlo_sets(1 mr, 0.33 %) and the row's logic; recorded 2026-12-23 at main 897dbbc + this change"
    arithmetic: "double harness (lgc::rendezvous Navigator<RefArith> and MidcourseLogic on the test's two-body truth)"
    cause: "D-8's first (band-delayed) correction is 16.4 fps rms against R-446's 27.1; the later ones agree (6.3 / 5.8, 2.2 / 2.4). Our SVC ratio is 0.37 at the band exit (840 s, 159 deg to go, Fig. 7.23's time) and reaches 0.3 at 1020 s (17 min, Fig. 7.40's printed time); without the angle-bias states the first correction comes at 840 s and the second at 1860 s, Fig. 7.23's two times, but still with 17.8 fps. The first correction is mostly in-plane (shrinking the in-plane errors 100x leaves 7 fps in all, 5.2 in the first). R-446's D-8 injection covariance, if it used its own (7.5.3 on Fig. 7.41), is not in our copy (Fig. 8.9 has no numbers). The TC 5/20/40 first correction is printed 1.5 fps, but the printed total 35.8 is the sum with 15.0 (15.0 + 14.6 + 6 + 0.2): a misprint; ours 9.2. Traced: tools/proto/fig7_40_lincov.py (an independent linear-covariance study: two-body conics, Phi by differences of Kepler's map, a Kalman filter on range rate and two angles with two bias states, R-446's X recursion, SVC test, 180 +/- 20 deg band and linearised Lambert C*; truth and filter covariances carried jointly) reproduces Fig. 7.22's six rows with R-446's SVC times (first corrections within 0.1 fps, sums within 0.6) and Fig. 7.40 items 1-3 as the bench does (items 1-2 within 1.1 fps per correction, item 1 SVC 9 min 13.8, 23 min 7.8, 5.8; item 3's TC second corrections 1.6-2.8 fps off, as the bench's), and the bench's D-8 row with Fig. 7.27's covariance (17 min 16.7, 34 min 6.2, 2.2; TC 5/20/40 8.9, 11.1, 7.3, 0.6): no bench bug. R-446's D-8 numbers imply an injection covariance about 1.45^2 = 2.1 x Fig. 7.27's (E_LEM)_0 with no angle-bias states: that one setting gives all six rows of Fig. 7.23 (first correction at 840 s in each, 25.7-26.2 fps against 25.9-27.1; second 6.5-12.7 against 5.8-12.5 fps, at 1680-2040 s against 1800-1980; the last 0.9-1.3 fps high, as items 1-2's) and the TC 5-min 14.8 fps (15.0); the TC 10-min 21.5 needs x1.75, Fig. 7.23's 74 fps without corrections x1.66 (rms) to x2.0 (mean). With the bias states of Fig. 7.27 (which items 1-2 need for their 9/23 and 10/26 min) no scale puts the first correction at 840 s below x2.3 (40 fps). The TC rows' later corrections do not follow that scale (at x1.45: 20-min 10.7 against 14.6, 25-min 9.9 against 6.9, 40-min 8.8 and 5.7 against 6 and 4.2). 8.5 says Fig. 8.18 used all of Fig. 7.27 but the injection errors and 8.3.3 calls hover-abort errors 'only slightly larger' than the ascent's; Fig. 8.8's sigmas (300 s abort) give 19.4-21.2 fps. So R-446's D-8 study used an injection covariance about 2 x Fig. 7.27's (the hover abort's own, Fig. 8.9, printed as a picture only) and no bias states: R-446's text and numbers disagree; the bench follows the text."
    docs: "docs/lgc-rendezvous.md#the-aborts-d-8-and-d-2-figs-817-818-740-items-4-5"
  - id: fig7_40.item4_TC_10_25_40.rms4
    r446: "Fig. 7.40, item 4 (abort D-8) TC 10/25/40, rms of correction 4"
    units: "fps"
    r446_value: 0.2
    measured: 0.5411106208
    difference: 0.341111  # measured - r446_value; the check: check |ours - R-446| <= 0.03
    band: 0.0541111
    noise: monte carlo
    band_why: "twice the sampling error of an rms over 200 seeded runs, rms / sqrt(2 x 200) (the total: the sum of its terms' bands)"
    run: "test_rndz_mid_fig7_40 Items/RndzMidFig7_40.Row/item4_TC_10_25_40; 200 draws, seeds of run_ensemble from the case file's seed 1, fig8_18_abort_d8.yaml with monte_carlo_sets(1 mr, 0.33 %) and the row's logic; recorded 2026-12-23 at main 897dbbc + this change"
    arithmetic: "double harness (lgc::rendezvous Navigator<RefArith> and MidcourseLogic on the test's two-body truth)"
    cause: "D-8's first (band-delayed) correction is 16.4 fps rms against R-446's 27.1; the later ones agree (6.3 / 5.8, 2.2 / 2.4). Our SVC ratio is 0.37 at the band exit (840 s, 159 deg to go, Fig. 7.23's time) and reaches 0.3 at 1020 s (17 min, Fig. 7.40's printed time); without the angle-bias states the first correction comes at 840 s and the second at 1860 s, Fig. 7.23's two times, but still with 17.8 fps. The first correction is mostly in-plane (shrinking the in-plane errors 100x leaves 7 fps in all, 5.2 in the first). R-446's D-8 injection covariance, if it used its own (7.5.3 on Fig. 7.41), is not in our copy (Fig. 8.9 has no numbers). The TC 5/20/40 first correction is printed 1.5 fps, but the printed total 35.8 is the sum with 15.0 (15.0 + 14.6 + 6 + 0.2): a misprint; ours 9.2. Traced: tools/proto/fig7_40_lincov.py (an independent linear-covariance study: two-body conics, Phi by differences of Kepler's map, a Kalman filter on range rate and two angles with two bias states, R-446's X recursion, SVC test, 180 +/- 20 deg band and linearised Lambert C*; truth and filter covariances carried jointly) reproduces Fig. 7.22's six rows with R-446's SVC times (first corrections within 0.1 fps, sums within 0.6) and Fig. 7.40 items 1-3 as the bench does (items 1-2 within 1.1 fps per correction, item 1 SVC 9 min 13.8, 23 min 7.8, 5.8; item 3's TC second corrections 1.6-2.8 fps off, as the bench's), and the bench's D-8 row with Fig. 7.27's covariance (17 min 16.7, 34 min 6.2, 2.2; TC 5/20/40 8.9, 11.1, 7.3, 0.6): no bench bug. R-446's D-8 numbers imply an injection covariance about 1.45^2 = 2.1 x Fig. 7.27's (E_LEM)_0 with no angle-bias states: that one setting gives all six rows of Fig. 7.23 (first correction at 840 s in each, 25.7-26.2 fps against 25.9-27.1; second 6.5-12.7 against 5.8-12.5 fps, at 1680-2040 s against 1800-1980; the last 0.9-1.3 fps high, as items 1-2's) and the TC 5-min 14.8 fps (15.0); the TC 10-min 21.5 needs x1.75, Fig. 7.23's 74 fps without corrections x1.66 (rms) to x2.0 (mean). With the bias states of Fig. 7.27 (which items 1-2 need for their 9/23 and 10/26 min) no scale puts the first correction at 840 s below x2.3 (40 fps). The TC rows' later corrections do not follow that scale (at x1.45: 20-min 10.7 against 14.6, 25-min 9.9 against 6.9, 40-min 8.8 and 5.7 against 6 and 4.2). 8.5 says Fig. 8.18 used all of Fig. 7.27 but the injection errors and 8.3.3 calls hover-abort errors 'only slightly larger' than the ascent's; Fig. 8.8's sigmas (300 s abort) give 19.4-21.2 fps. So R-446's D-8 study used an injection covariance about 2 x Fig. 7.27's (the hover abort's own, Fig. 8.9, printed as a picture only) and no bias states: R-446's text and numbers disagree; the bench follows the text."
    docs: "docs/lgc-rendezvous.md#the-aborts-d-8-and-d-2-figs-817-818-740-items-4-5"
  - id: fig7_40.item4_TC_10_25_40.total_rms
    r446: "Fig. 7.40, item 4 (abort D-8) TC 10/25/40, total rms Delta-V"
    units: "fps"
    r446_value: 32.8
    measured: 25.81726639
    difference: -6.98273  # measured - r446_value; the check: check |ours - R-446| <= 3.28
    band: 2.58173
    noise: monte carlo
    band_why: "twice the sampling error of an rms over 200 seeded runs, rms / sqrt(2 x 200) (the total: the sum of its terms' bands)"
    run: "test_rndz_mid_fig7_40 Items/RndzMidFig7_40.Row/item4_TC_10_25_40; 200 draws, seeds of run_ensemble from the case file's seed 1, fig8_18_abort_d8.yaml with monte_carlo_sets(1 mr, 0.33 %) and the row's logic; recorded 2026-12-23 at main 897dbbc + this change"
    arithmetic: "double harness (lgc::rendezvous Navigator<RefArith> and MidcourseLogic on the test's two-body truth)"
    cause: "D-8's first (band-delayed) correction is 16.4 fps rms against R-446's 27.1; the later ones agree (6.3 / 5.8, 2.2 / 2.4). Our SVC ratio is 0.37 at the band exit (840 s, 159 deg to go, Fig. 7.23's time) and reaches 0.3 at 1020 s (17 min, Fig. 7.40's printed time); without the angle-bias states the first correction comes at 840 s and the second at 1860 s, Fig. 7.23's two times, but still with 17.8 fps. The first correction is mostly in-plane (shrinking the in-plane errors 100x leaves 7 fps in all, 5.2 in the first). R-446's D-8 injection covariance, if it used its own (7.5.3 on Fig. 7.41), is not in our copy (Fig. 8.9 has no numbers). The TC 5/20/40 first correction is printed 1.5 fps, but the printed total 35.8 is the sum with 15.0 (15.0 + 14.6 + 6 + 0.2): a misprint; ours 9.2. Traced: tools/proto/fig7_40_lincov.py (an independent linear-covariance study: two-body conics, Phi by differences of Kepler's map, a Kalman filter on range rate and two angles with two bias states, R-446's X recursion, SVC test, 180 +/- 20 deg band and linearised Lambert C*; truth and filter covariances carried jointly) reproduces Fig. 7.22's six rows with R-446's SVC times (first corrections within 0.1 fps, sums within 0.6) and Fig. 7.40 items 1-3 as the bench does (items 1-2 within 1.1 fps per correction, item 1 SVC 9 min 13.8, 23 min 7.8, 5.8; item 3's TC second corrections 1.6-2.8 fps off, as the bench's), and the bench's D-8 row with Fig. 7.27's covariance (17 min 16.7, 34 min 6.2, 2.2; TC 5/20/40 8.9, 11.1, 7.3, 0.6): no bench bug. R-446's D-8 numbers imply an injection covariance about 1.45^2 = 2.1 x Fig. 7.27's (E_LEM)_0 with no angle-bias states: that one setting gives all six rows of Fig. 7.23 (first correction at 840 s in each, 25.7-26.2 fps against 25.9-27.1; second 6.5-12.7 against 5.8-12.5 fps, at 1680-2040 s against 1800-1980; the last 0.9-1.3 fps high, as items 1-2's) and the TC 5-min 14.8 fps (15.0); the TC 10-min 21.5 needs x1.75, Fig. 7.23's 74 fps without corrections x1.66 (rms) to x2.0 (mean). With the bias states of Fig. 7.27 (which items 1-2 need for their 9/23 and 10/26 min) no scale puts the first correction at 840 s below x2.3 (40 fps). The TC rows' later corrections do not follow that scale (at x1.45: 20-min 10.7 against 14.6, 25-min 9.9 against 6.9, 40-min 8.8 and 5.7 against 6 and 4.2). 8.5 says Fig. 8.18 used all of Fig. 7.27 but the injection errors and 8.3.3 calls hover-abort errors 'only slightly larger' than the ascent's; Fig. 8.8's sigmas (300 s abort) give 19.4-21.2 fps. So R-446's D-8 study used an injection covariance about 2 x Fig. 7.27's (the hover abort's own, Fig. 8.9, printed as a picture only) and no bias states: R-446's text and numbers disagree; the bench follows the text."
    docs: "docs/lgc-rendezvous.md#the-aborts-d-8-and-d-2-figs-817-818-740-items-4-5"
  - id: fig7_40.item4_TC_5_20_40.rms1
    r446: "Fig. 7.40, item 4 (abort D-8) TC 5/20/40, rms of correction 1"
    units: "fps"
    r446_value: 1.5
    measured: 9.204750548
    difference: 7.70475  # measured - r446_value; the check: check |ours - R-446| <= 0.225
    band: 0.920475
    noise: monte carlo
    band_why: "twice the sampling error of an rms over 200 seeded runs, rms / sqrt(2 x 200) (the total: the sum of its terms' bands)"
    run: "test_rndz_mid_fig7_40 Items/RndzMidFig7_40.Row/item4_TC_5_20_40; 200 draws, seeds of run_ensemble from the case file's seed 1, fig8_18_abort_d8.yaml with monte_carlo_sets(1 mr, 0.33 %) and the row's logic; recorded 2026-12-23 at main 897dbbc + this change"
    arithmetic: "double harness (lgc::rendezvous Navigator<RefArith> and MidcourseLogic on the test's two-body truth)"
    cause: "R-446 inconsistency shown: tools/proto/fig7_40_sums.py adds every Fig. 7.40 row; each printed total is its row's sum to the printed digit except this one, 1.5 + 14.6 + 6 + 0.2 = 22.3 against the printed 35.8, which is the sum with 15.0 here: the printed 1.5 is a misprint of 15.0. Against 15.0 ours (9.2) is still low, as D-8's other first corrections are (item 4 SVC 16.4 against 27.1, TC 10/25/40 11.6 against 21.5): that part is traced by tools/proto/fig7_40_lincov.py: Fig. 7.27's covariance gives 8.9 fps (the bench's 9.2), and R-446's D-8 numbers imply an injection covariance about 2 x Fig. 7.27's without bias states (x1.45 in sigma: 14.8 fps here, Fig. 7.23's six rows within 1 fps), against 8.5's text that Fig. 8.18 used Fig. 7.27's."
    docs: "docs/lgc-rendezvous.md#the-aborts-d-8-and-d-2-figs-817-818-740-items-4-5"
  - id: fig7_40.item4_TC_5_20_40.rms2
    r446: "Fig. 7.40, item 4 (abort D-8) TC 5/20/40, rms of correction 2"
    units: "fps"
    r446_value: 14.6
    measured: 10.67593573
    difference: -3.92406  # measured - r446_value; the check: check |ours - R-446| <= 2.19
    band: 1.06759
    noise: monte carlo
    band_why: "twice the sampling error of an rms over 200 seeded runs, rms / sqrt(2 x 200) (the total: the sum of its terms' bands)"
    run: "test_rndz_mid_fig7_40 Items/RndzMidFig7_40.Row/item4_TC_5_20_40; 200 draws, seeds of run_ensemble from the case file's seed 1, fig8_18_abort_d8.yaml with monte_carlo_sets(1 mr, 0.33 %) and the row's logic; recorded 2026-12-23 at main 897dbbc + this change"
    arithmetic: "double harness (lgc::rendezvous Navigator<RefArith> and MidcourseLogic on the test's two-body truth)"
    cause: "D-8's first (band-delayed) correction is 16.4 fps rms against R-446's 27.1; the later ones agree (6.3 / 5.8, 2.2 / 2.4). Our SVC ratio is 0.37 at the band exit (840 s, 159 deg to go, Fig. 7.23's time) and reaches 0.3 at 1020 s (17 min, Fig. 7.40's printed time); without the angle-bias states the first correction comes at 840 s and the second at 1860 s, Fig. 7.23's two times, but still with 17.8 fps. The first correction is mostly in-plane (shrinking the in-plane errors 100x leaves 7 fps in all, 5.2 in the first). R-446's D-8 injection covariance, if it used its own (7.5.3 on Fig. 7.41), is not in our copy (Fig. 8.9 has no numbers). The TC 5/20/40 first correction is printed 1.5 fps, but the printed total 35.8 is the sum with 15.0 (15.0 + 14.6 + 6 + 0.2): a misprint; ours 9.2. Traced: tools/proto/fig7_40_lincov.py (an independent linear-covariance study: two-body conics, Phi by differences of Kepler's map, a Kalman filter on range rate and two angles with two bias states, R-446's X recursion, SVC test, 180 +/- 20 deg band and linearised Lambert C*; truth and filter covariances carried jointly) reproduces Fig. 7.22's six rows with R-446's SVC times (first corrections within 0.1 fps, sums within 0.6) and Fig. 7.40 items 1-3 as the bench does (items 1-2 within 1.1 fps per correction, item 1 SVC 9 min 13.8, 23 min 7.8, 5.8; item 3's TC second corrections 1.6-2.8 fps off, as the bench's), and the bench's D-8 row with Fig. 7.27's covariance (17 min 16.7, 34 min 6.2, 2.2; TC 5/20/40 8.9, 11.1, 7.3, 0.6): no bench bug. R-446's D-8 numbers imply an injection covariance about 1.45^2 = 2.1 x Fig. 7.27's (E_LEM)_0 with no angle-bias states: that one setting gives all six rows of Fig. 7.23 (first correction at 840 s in each, 25.7-26.2 fps against 25.9-27.1; second 6.5-12.7 against 5.8-12.5 fps, at 1680-2040 s against 1800-1980; the last 0.9-1.3 fps high, as items 1-2's) and the TC 5-min 14.8 fps (15.0); the TC 10-min 21.5 needs x1.75, Fig. 7.23's 74 fps without corrections x1.66 (rms) to x2.0 (mean). With the bias states of Fig. 7.27 (which items 1-2 need for their 9/23 and 10/26 min) no scale puts the first correction at 840 s below x2.3 (40 fps). The TC rows' later corrections do not follow that scale (at x1.45: 20-min 10.7 against 14.6, 25-min 9.9 against 6.9, 40-min 8.8 and 5.7 against 6 and 4.2). 8.5 says Fig. 8.18 used all of Fig. 7.27 but the injection errors and 8.3.3 calls hover-abort errors 'only slightly larger' than the ascent's; Fig. 8.8's sigmas (300 s abort) give 19.4-21.2 fps. So R-446's D-8 study used an injection covariance about 2 x Fig. 7.27's (the hover abort's own, Fig. 8.9, printed as a picture only) and no bias states: R-446's text and numbers disagree; the bench follows the text."
    docs: "docs/lgc-rendezvous.md#the-aborts-d-8-and-d-2-figs-817-818-740-items-4-5"
  - id: fig7_40.item4_TC_5_20_40.rms4
    r446: "Fig. 7.40, item 4 (abort D-8) TC 5/20/40, rms of correction 4"
    units: "fps"
    r446_value: 0.2
    measured: 0.5426226767
    difference: 0.342623  # measured - r446_value; the check: check |ours - R-446| <= 0.03
    band: 0.0542623
    noise: monte carlo
    band_why: "twice the sampling error of an rms over 200 seeded runs, rms / sqrt(2 x 200) (the total: the sum of its terms' bands)"
    run: "test_rndz_mid_fig7_40 Items/RndzMidFig7_40.Row/item4_TC_5_20_40; 200 draws, seeds of run_ensemble from the case file's seed 1, fig8_18_abort_d8.yaml with monte_carlo_sets(1 mr, 0.33 %) and the row's logic; recorded 2026-12-23 at main 897dbbc + this change"
    arithmetic: "double harness (lgc::rendezvous Navigator<RefArith> and MidcourseLogic on the test's two-body truth)"
    cause: "D-8's first (band-delayed) correction is 16.4 fps rms against R-446's 27.1; the later ones agree (6.3 / 5.8, 2.2 / 2.4). Our SVC ratio is 0.37 at the band exit (840 s, 159 deg to go, Fig. 7.23's time) and reaches 0.3 at 1020 s (17 min, Fig. 7.40's printed time); without the angle-bias states the first correction comes at 840 s and the second at 1860 s, Fig. 7.23's two times, but still with 17.8 fps. The first correction is mostly in-plane (shrinking the in-plane errors 100x leaves 7 fps in all, 5.2 in the first). R-446's D-8 injection covariance, if it used its own (7.5.3 on Fig. 7.41), is not in our copy (Fig. 8.9 has no numbers). The TC 5/20/40 first correction is printed 1.5 fps, but the printed total 35.8 is the sum with 15.0 (15.0 + 14.6 + 6 + 0.2): a misprint; ours 9.2. Traced: tools/proto/fig7_40_lincov.py (an independent linear-covariance study: two-body conics, Phi by differences of Kepler's map, a Kalman filter on range rate and two angles with two bias states, R-446's X recursion, SVC test, 180 +/- 20 deg band and linearised Lambert C*; truth and filter covariances carried jointly) reproduces Fig. 7.22's six rows with R-446's SVC times (first corrections within 0.1 fps, sums within 0.6) and Fig. 7.40 items 1-3 as the bench does (items 1-2 within 1.1 fps per correction, item 1 SVC 9 min 13.8, 23 min 7.8, 5.8; item 3's TC second corrections 1.6-2.8 fps off, as the bench's), and the bench's D-8 row with Fig. 7.27's covariance (17 min 16.7, 34 min 6.2, 2.2; TC 5/20/40 8.9, 11.1, 7.3, 0.6): no bench bug. R-446's D-8 numbers imply an injection covariance about 1.45^2 = 2.1 x Fig. 7.27's (E_LEM)_0 with no angle-bias states: that one setting gives all six rows of Fig. 7.23 (first correction at 840 s in each, 25.7-26.2 fps against 25.9-27.1; second 6.5-12.7 against 5.8-12.5 fps, at 1680-2040 s against 1800-1980; the last 0.9-1.3 fps high, as items 1-2's) and the TC 5-min 14.8 fps (15.0); the TC 10-min 21.5 needs x1.75, Fig. 7.23's 74 fps without corrections x1.66 (rms) to x2.0 (mean). With the bias states of Fig. 7.27 (which items 1-2 need for their 9/23 and 10/26 min) no scale puts the first correction at 840 s below x2.3 (40 fps). The TC rows' later corrections do not follow that scale (at x1.45: 20-min 10.7 against 14.6, 25-min 9.9 against 6.9, 40-min 8.8 and 5.7 against 6 and 4.2). 8.5 says Fig. 8.18 used all of Fig. 7.27 but the injection errors and 8.3.3 calls hover-abort errors 'only slightly larger' than the ascent's; Fig. 8.8's sigmas (300 s abort) give 19.4-21.2 fps. So R-446's D-8 study used an injection covariance about 2 x Fig. 7.27's (the hover abort's own, Fig. 8.9, printed as a picture only) and no bias states: R-446's text and numbers disagree; the bench follows the text."
    docs: "docs/lgc-rendezvous.md#the-aborts-d-8-and-d-2-figs-817-818-740-items-4-5"
  - id: fig7_40.item4_TC_5_20_40.total_rms
    r446: "Fig. 7.40, item 4 (abort D-8) TC 5/20/40, total rms Delta-V"
    units: "fps"
    r446_value: 35.8
    measured: 27.30361369
    difference: -8.49639  # measured - r446_value; the check: check |ours - R-446| <= 3.58
    band: 2.73036
    noise: monte carlo
    band_why: "twice the sampling error of an rms over 200 seeded runs, rms / sqrt(2 x 200) (the total: the sum of its terms' bands)"
    run: "test_rndz_mid_fig7_40 Items/RndzMidFig7_40.Row/item4_TC_5_20_40; 200 draws, seeds of run_ensemble from the case file's seed 1, fig8_18_abort_d8.yaml with monte_carlo_sets(1 mr, 0.33 %) and the row's logic; recorded 2026-12-23 at main 897dbbc + this change"
    arithmetic: "double harness (lgc::rendezvous Navigator<RefArith> and MidcourseLogic on the test's two-body truth)"
    cause: "D-8's first (band-delayed) correction is 16.4 fps rms against R-446's 27.1; the later ones agree (6.3 / 5.8, 2.2 / 2.4). Our SVC ratio is 0.37 at the band exit (840 s, 159 deg to go, Fig. 7.23's time) and reaches 0.3 at 1020 s (17 min, Fig. 7.40's printed time); without the angle-bias states the first correction comes at 840 s and the second at 1860 s, Fig. 7.23's two times, but still with 17.8 fps. The first correction is mostly in-plane (shrinking the in-plane errors 100x leaves 7 fps in all, 5.2 in the first). R-446's D-8 injection covariance, if it used its own (7.5.3 on Fig. 7.41), is not in our copy (Fig. 8.9 has no numbers). The TC 5/20/40 first correction is printed 1.5 fps, but the printed total 35.8 is the sum with 15.0 (15.0 + 14.6 + 6 + 0.2): a misprint; ours 9.2. Traced: tools/proto/fig7_40_lincov.py (an independent linear-covariance study: two-body conics, Phi by differences of Kepler's map, a Kalman filter on range rate and two angles with two bias states, R-446's X recursion, SVC test, 180 +/- 20 deg band and linearised Lambert C*; truth and filter covariances carried jointly) reproduces Fig. 7.22's six rows with R-446's SVC times (first corrections within 0.1 fps, sums within 0.6) and Fig. 7.40 items 1-3 as the bench does (items 1-2 within 1.1 fps per correction, item 1 SVC 9 min 13.8, 23 min 7.8, 5.8; item 3's TC second corrections 1.6-2.8 fps off, as the bench's), and the bench's D-8 row with Fig. 7.27's covariance (17 min 16.7, 34 min 6.2, 2.2; TC 5/20/40 8.9, 11.1, 7.3, 0.6): no bench bug. R-446's D-8 numbers imply an injection covariance about 1.45^2 = 2.1 x Fig. 7.27's (E_LEM)_0 with no angle-bias states: that one setting gives all six rows of Fig. 7.23 (first correction at 840 s in each, 25.7-26.2 fps against 25.9-27.1; second 6.5-12.7 against 5.8-12.5 fps, at 1680-2040 s against 1800-1980; the last 0.9-1.3 fps high, as items 1-2's) and the TC 5-min 14.8 fps (15.0); the TC 10-min 21.5 needs x1.75, Fig. 7.23's 74 fps without corrections x1.66 (rms) to x2.0 (mean). With the bias states of Fig. 7.27 (which items 1-2 need for their 9/23 and 10/26 min) no scale puts the first correction at 840 s below x2.3 (40 fps). The TC rows' later corrections do not follow that scale (at x1.45: 20-min 10.7 against 14.6, 25-min 9.9 against 6.9, 40-min 8.8 and 5.7 against 6 and 4.2). 8.5 says Fig. 8.18 used all of Fig. 7.27 but the injection errors and 8.3.3 calls hover-abort errors 'only slightly larger' than the ascent's; Fig. 8.8's sigmas (300 s abort) give 19.4-21.2 fps. So R-446's D-8 study used an injection covariance about 2 x Fig. 7.27's (the hover abort's own, Fig. 8.9, printed as a picture only) and no bias states: R-446's text and numbers disagree; the bench follows the text."
    docs: "docs/lgc-rendezvous.md#the-aborts-d-8-and-d-2-figs-817-818-740-items-4-5"
  - id: fig7_40.item5_SVC.rms1
    r446: "Fig. 7.40, item 5 (abort D-2) SVC, rms of correction 1"
    units: "fps"
    r446_value: 10.2
    measured: 20.39155314
    difference: 10.1916  # measured - r446_value; the check: check |ours - R-446| <= 1.53
    band: 2.03916
    noise: monte carlo
    band_why: "twice the sampling error of an rms over 200 seeded runs, rms / sqrt(2 x 200) (the total: the sum of its terms' bands)"
    run: "test_rndz_mid_fig7_40 Items/RndzMidFig7_40.Row/item5_SVC; 200 draws, seeds of run_ensemble from the case file's seed 1, fig8_17_abort_d2.yaml with monte_carlo_sets(1 mr, 0.33 %) and the row's logic; recorded 2026-12-23 at main 897dbbc + this change"
    arithmetic: "double harness (lgc::rendezvous Navigator<RefArith> and MidcourseLogic on the test's two-body truth)"
    cause: "R-446's D-2 numbers that scale with the injection errors are about half ours, while its geometry numbers agree (closing velocity 336 against our 343 fps, first correction at 219 against 220 nm). Our required Delta-V (sqrt(DELU + DELV)) grows from 11 fps at 2 min to 18 fps at 10 min, not Fig. 7.41's 'extremely flat ... buildup'; R-446's 5-min and 10-min corrections (2.5, 5.7 fps) are a third of ours (9.4, 15.1). Sec. 7.5.3 says Fig. 7.41 (D-2) used 'the initial covariance matrix associated with this particular trajectory' (Fig. 8.13's, withheld from our copy); we draw and filter with Fig. 7.27's. Fig. 8.7's sigmas without correlations give 29.7 fps (ours 30.8), Fig. 7.27 without cross terms 29.3: the shape of the matrix does not close the gap; halving the errors and the prior gives 18.1. Halving the drawn errors alone (filter unchanged) gives 20.2: the first correction halves (11.0) but the later ones stay (4.5, 2.5, 2.2 against R-446's 1.7, 1.4, 0.3). They carry the uncertainty of the first correction (our sqrt(DELU) is 6 fps at 28 min), so the rest of the gap is in the navigation at D-2's long ranges (150-226 nm, the longest of any case). Traced: tools/proto/fig7_40_lincov.py (an independent linear-covariance study: two-body conics, Phi by differences of Kepler's map, a Kalman filter on range rate and two angles with two bias states, R-446's X recursion, SVC test, 180 +/- 20 deg band and linearised Lambert C*; truth and filter covariances carried jointly) reproduces Fig. 7.22's six rows with R-446's SVC times (first corrections within 0.1 fps, sums within 0.6) and Fig. 7.40 items 1-3 as the bench does (items 1-2 within 1.1 fps per correction, item 1 SVC 9 min 13.8, 23 min 7.8, 5.8; item 3's TC second corrections 1.6-2.8 fps off, as the bench's), and the bench's D-2 row with Fig. 7.27's covariance (28 min 20.6, 47 min 5.3, 63 min 2.7, 2.2; TC 10/25/40/60 15.0, 7.5, 4.9, 4.0, 2.9): no bench bug. R-446's item 5 is an inconsistency inside R-446, shown by that study: its first corrections imply an injection covariance of (0.25-0.48)^2 x Fig. 7.27's (SVC 10.2 fps: sigmas x0.45 without bias states, then at the 25-min band exit as R-446's dagger, x0.48 with them, at 31 min; TC 10-min 5.7: x0.35, x0.45 with; TC 5-min 2.5: x0.25, x0.38 with), the factor of Fig. 8.17's uncorrected miss too (12.2 nm against 21.4 for Fig. 7.27's errors, 0.57), but its later corrections are below what Fig. 7.27's tracking gives at D-2's ranges under any injection covariance tried: with almost none (sigmas x0.05) the TC 10/25/40/60 row's 60-min and 25 nm corrections are still 1.2-1.3 and 1.6-1.7 fps (R-446 0.6 and 1.2); of 150 random covariance shapes, those giving its 10-min 5.7 fps leave at least 1.3 and 1.7; with the filter on Fig. 7.27's matrix (8.5: Fig. 8.17 'used the standard LEM ascent injection matrix') the tracking alone, with no injection error, gives 5.4, 6.5, 3.7, 3.7, 2.8 fps on that row, each above R-446's, and a correction's mean square only grows with the injection covariance. Its TC 5/20 row's 20-min 9.5 fps (in the band) needs the correction without the 7.5.2 projection (at x0.3: 9.0 without it, 3.7 with it), where item 3's rows need the projection (without it item 3's 10-min correction is 218 fps). So R-446's item 5 used a covariance about 0.2 x Fig. 7.27's (its own, 7.5.3; Fig. 8.13's, withheld), not Fig. 7.27's as 8.5 says, and its late corrections do not follow from its stated tracking."
    docs: "docs/lgc-rendezvous.md#the-aborts-d-8-and-d-2-figs-817-818-740-items-4-5"
  - id: fig7_40.item5_SVC.rms2
    r446: "Fig. 7.40, item 5 (abort D-2) SVC, rms of correction 2"
    units: "fps"
    r446_value: 1.7
    measured: 5.540272634
    difference: 3.84027  # measured - r446_value; the check: check |ours - R-446| <= 0.255
    band: 0.554027
    noise: monte carlo
    band_why: "twice the sampling error of an rms over 200 seeded runs, rms / sqrt(2 x 200) (the total: the sum of its terms' bands)"
    run: "test_rndz_mid_fig7_40 Items/RndzMidFig7_40.Row/item5_SVC; 200 draws, seeds of run_ensemble from the case file's seed 1, fig8_17_abort_d2.yaml with monte_carlo_sets(1 mr, 0.33 %) and the row's logic; recorded 2026-12-23 at main 897dbbc + this change"
    arithmetic: "double harness (lgc::rendezvous Navigator<RefArith> and MidcourseLogic on the test's two-body truth)"
    cause: "R-446's D-2 numbers that scale with the injection errors are about half ours, while its geometry numbers agree (closing velocity 336 against our 343 fps, first correction at 219 against 220 nm). Our required Delta-V (sqrt(DELU + DELV)) grows from 11 fps at 2 min to 18 fps at 10 min, not Fig. 7.41's 'extremely flat ... buildup'; R-446's 5-min and 10-min corrections (2.5, 5.7 fps) are a third of ours (9.4, 15.1). Sec. 7.5.3 says Fig. 7.41 (D-2) used 'the initial covariance matrix associated with this particular trajectory' (Fig. 8.13's, withheld from our copy); we draw and filter with Fig. 7.27's. Fig. 8.7's sigmas without correlations give 29.7 fps (ours 30.8), Fig. 7.27 without cross terms 29.3: the shape of the matrix does not close the gap; halving the errors and the prior gives 18.1. Halving the drawn errors alone (filter unchanged) gives 20.2: the first correction halves (11.0) but the later ones stay (4.5, 2.5, 2.2 against R-446's 1.7, 1.4, 0.3). They carry the uncertainty of the first correction (our sqrt(DELU) is 6 fps at 28 min), so the rest of the gap is in the navigation at D-2's long ranges (150-226 nm, the longest of any case). Traced: tools/proto/fig7_40_lincov.py (an independent linear-covariance study: two-body conics, Phi by differences of Kepler's map, a Kalman filter on range rate and two angles with two bias states, R-446's X recursion, SVC test, 180 +/- 20 deg band and linearised Lambert C*; truth and filter covariances carried jointly) reproduces Fig. 7.22's six rows with R-446's SVC times (first corrections within 0.1 fps, sums within 0.6) and Fig. 7.40 items 1-3 as the bench does (items 1-2 within 1.1 fps per correction, item 1 SVC 9 min 13.8, 23 min 7.8, 5.8; item 3's TC second corrections 1.6-2.8 fps off, as the bench's), and the bench's D-2 row with Fig. 7.27's covariance (28 min 20.6, 47 min 5.3, 63 min 2.7, 2.2; TC 10/25/40/60 15.0, 7.5, 4.9, 4.0, 2.9): no bench bug. R-446's item 5 is an inconsistency inside R-446, shown by that study: its first corrections imply an injection covariance of (0.25-0.48)^2 x Fig. 7.27's (SVC 10.2 fps: sigmas x0.45 without bias states, then at the 25-min band exit as R-446's dagger, x0.48 with them, at 31 min; TC 10-min 5.7: x0.35, x0.45 with; TC 5-min 2.5: x0.25, x0.38 with), the factor of Fig. 8.17's uncorrected miss too (12.2 nm against 21.4 for Fig. 7.27's errors, 0.57), but its later corrections are below what Fig. 7.27's tracking gives at D-2's ranges under any injection covariance tried: with almost none (sigmas x0.05) the TC 10/25/40/60 row's 60-min and 25 nm corrections are still 1.2-1.3 and 1.6-1.7 fps (R-446 0.6 and 1.2); of 150 random covariance shapes, those giving its 10-min 5.7 fps leave at least 1.3 and 1.7; with the filter on Fig. 7.27's matrix (8.5: Fig. 8.17 'used the standard LEM ascent injection matrix') the tracking alone, with no injection error, gives 5.4, 6.5, 3.7, 3.7, 2.8 fps on that row, each above R-446's, and a correction's mean square only grows with the injection covariance. Its TC 5/20 row's 20-min 9.5 fps (in the band) needs the correction without the 7.5.2 projection (at x0.3: 9.0 without it, 3.7 with it), where item 3's rows need the projection (without it item 3's 10-min correction is 218 fps). So R-446's item 5 used a covariance about 0.2 x Fig. 7.27's (its own, 7.5.3; Fig. 8.13's, withheld), not Fig. 7.27's as 8.5 says, and its late corrections do not follow from its stated tracking."
    docs: "docs/lgc-rendezvous.md#the-aborts-d-8-and-d-2-figs-817-818-740-items-4-5"
  - id: fig7_40.item5_SVC.rms3
    r446: "Fig. 7.40, item 5 (abort D-2) SVC, rms of correction 3"
    units: "fps"
    r446_value: 1.4
    measured: 2.587381156
    difference: 1.18738  # measured - r446_value; the check: check |ours - R-446| <= 0.21
    band: 0.258738
    noise: monte carlo
    band_why: "twice the sampling error of an rms over 200 seeded runs, rms / sqrt(2 x 200) (the total: the sum of its terms' bands)"
    run: "test_rndz_mid_fig7_40 Items/RndzMidFig7_40.Row/item5_SVC; 200 draws, seeds of run_ensemble from the case file's seed 1, fig8_17_abort_d2.yaml with monte_carlo_sets(1 mr, 0.33 %) and the row's logic; recorded 2026-12-23 at main 897dbbc + this change"
    arithmetic: "double harness (lgc::rendezvous Navigator<RefArith> and MidcourseLogic on the test's two-body truth)"
    cause: "R-446's D-2 numbers that scale with the injection errors are about half ours, while its geometry numbers agree (closing velocity 336 against our 343 fps, first correction at 219 against 220 nm). Our required Delta-V (sqrt(DELU + DELV)) grows from 11 fps at 2 min to 18 fps at 10 min, not Fig. 7.41's 'extremely flat ... buildup'; R-446's 5-min and 10-min corrections (2.5, 5.7 fps) are a third of ours (9.4, 15.1). Sec. 7.5.3 says Fig. 7.41 (D-2) used 'the initial covariance matrix associated with this particular trajectory' (Fig. 8.13's, withheld from our copy); we draw and filter with Fig. 7.27's. Fig. 8.7's sigmas without correlations give 29.7 fps (ours 30.8), Fig. 7.27 without cross terms 29.3: the shape of the matrix does not close the gap; halving the errors and the prior gives 18.1. Halving the drawn errors alone (filter unchanged) gives 20.2: the first correction halves (11.0) but the later ones stay (4.5, 2.5, 2.2 against R-446's 1.7, 1.4, 0.3). They carry the uncertainty of the first correction (our sqrt(DELU) is 6 fps at 28 min), so the rest of the gap is in the navigation at D-2's long ranges (150-226 nm, the longest of any case). Traced: tools/proto/fig7_40_lincov.py (an independent linear-covariance study: two-body conics, Phi by differences of Kepler's map, a Kalman filter on range rate and two angles with two bias states, R-446's X recursion, SVC test, 180 +/- 20 deg band and linearised Lambert C*; truth and filter covariances carried jointly) reproduces Fig. 7.22's six rows with R-446's SVC times (first corrections within 0.1 fps, sums within 0.6) and Fig. 7.40 items 1-3 as the bench does (items 1-2 within 1.1 fps per correction, item 1 SVC 9 min 13.8, 23 min 7.8, 5.8; item 3's TC second corrections 1.6-2.8 fps off, as the bench's), and the bench's D-2 row with Fig. 7.27's covariance (28 min 20.6, 47 min 5.3, 63 min 2.7, 2.2; TC 10/25/40/60 15.0, 7.5, 4.9, 4.0, 2.9): no bench bug. R-446's item 5 is an inconsistency inside R-446, shown by that study: its first corrections imply an injection covariance of (0.25-0.48)^2 x Fig. 7.27's (SVC 10.2 fps: sigmas x0.45 without bias states, then at the 25-min band exit as R-446's dagger, x0.48 with them, at 31 min; TC 10-min 5.7: x0.35, x0.45 with; TC 5-min 2.5: x0.25, x0.38 with), the factor of Fig. 8.17's uncorrected miss too (12.2 nm against 21.4 for Fig. 7.27's errors, 0.57), but its later corrections are below what Fig. 7.27's tracking gives at D-2's ranges under any injection covariance tried: with almost none (sigmas x0.05) the TC 10/25/40/60 row's 60-min and 25 nm corrections are still 1.2-1.3 and 1.6-1.7 fps (R-446 0.6 and 1.2); of 150 random covariance shapes, those giving its 10-min 5.7 fps leave at least 1.3 and 1.7; with the filter on Fig. 7.27's matrix (8.5: Fig. 8.17 'used the standard LEM ascent injection matrix') the tracking alone, with no injection error, gives 5.4, 6.5, 3.7, 3.7, 2.8 fps on that row, each above R-446's, and a correction's mean square only grows with the injection covariance. Its TC 5/20 row's 20-min 9.5 fps (in the band) needs the correction without the 7.5.2 projection (at x0.3: 9.0 without it, 3.7 with it), where item 3's rows need the projection (without it item 3's 10-min correction is 218 fps). So R-446's item 5 used a covariance about 0.2 x Fig. 7.27's (its own, 7.5.3; Fig. 8.13's, withheld), not Fig. 7.27's as 8.5 says, and its late corrections do not follow from its stated tracking."
    docs: "docs/lgc-rendezvous.md#the-aborts-d-8-and-d-2-figs-817-818-740-items-4-5"
  - id: fig7_40.item5_SVC.rms4
    r446: "Fig. 7.40, item 5 (abort D-2) SVC, rms of correction 4"
    units: "fps"
    r446_value: 0.3
    measured: 2.257475581
    difference: 1.95748  # measured - r446_value; the check: check |ours - R-446| <= 0.045
    band: 0.225748
    noise: monte carlo
    band_why: "twice the sampling error of an rms over 200 seeded runs, rms / sqrt(2 x 200) (the total: the sum of its terms' bands)"
    run: "test_rndz_mid_fig7_40 Items/RndzMidFig7_40.Row/item5_SVC; 200 draws, seeds of run_ensemble from the case file's seed 1, fig8_17_abort_d2.yaml with monte_carlo_sets(1 mr, 0.33 %) and the row's logic; recorded 2026-12-23 at main 897dbbc + this change"
    arithmetic: "double harness (lgc::rendezvous Navigator<RefArith> and MidcourseLogic on the test's two-body truth)"
    cause: "R-446's D-2 numbers that scale with the injection errors are about half ours, while its geometry numbers agree (closing velocity 336 against our 343 fps, first correction at 219 against 220 nm). Our required Delta-V (sqrt(DELU + DELV)) grows from 11 fps at 2 min to 18 fps at 10 min, not Fig. 7.41's 'extremely flat ... buildup'; R-446's 5-min and 10-min corrections (2.5, 5.7 fps) are a third of ours (9.4, 15.1). Sec. 7.5.3 says Fig. 7.41 (D-2) used 'the initial covariance matrix associated with this particular trajectory' (Fig. 8.13's, withheld from our copy); we draw and filter with Fig. 7.27's. Fig. 8.7's sigmas without correlations give 29.7 fps (ours 30.8), Fig. 7.27 without cross terms 29.3: the shape of the matrix does not close the gap; halving the errors and the prior gives 18.1. Halving the drawn errors alone (filter unchanged) gives 20.2: the first correction halves (11.0) but the later ones stay (4.5, 2.5, 2.2 against R-446's 1.7, 1.4, 0.3). They carry the uncertainty of the first correction (our sqrt(DELU) is 6 fps at 28 min), so the rest of the gap is in the navigation at D-2's long ranges (150-226 nm, the longest of any case). Traced: tools/proto/fig7_40_lincov.py (an independent linear-covariance study: two-body conics, Phi by differences of Kepler's map, a Kalman filter on range rate and two angles with two bias states, R-446's X recursion, SVC test, 180 +/- 20 deg band and linearised Lambert C*; truth and filter covariances carried jointly) reproduces Fig. 7.22's six rows with R-446's SVC times (first corrections within 0.1 fps, sums within 0.6) and Fig. 7.40 items 1-3 as the bench does (items 1-2 within 1.1 fps per correction, item 1 SVC 9 min 13.8, 23 min 7.8, 5.8; item 3's TC second corrections 1.6-2.8 fps off, as the bench's), and the bench's D-2 row with Fig. 7.27's covariance (28 min 20.6, 47 min 5.3, 63 min 2.7, 2.2; TC 10/25/40/60 15.0, 7.5, 4.9, 4.0, 2.9): no bench bug. R-446's item 5 is an inconsistency inside R-446, shown by that study: its first corrections imply an injection covariance of (0.25-0.48)^2 x Fig. 7.27's (SVC 10.2 fps: sigmas x0.45 without bias states, then at the 25-min band exit as R-446's dagger, x0.48 with them, at 31 min; TC 10-min 5.7: x0.35, x0.45 with; TC 5-min 2.5: x0.25, x0.38 with), the factor of Fig. 8.17's uncorrected miss too (12.2 nm against 21.4 for Fig. 7.27's errors, 0.57), but its later corrections are below what Fig. 7.27's tracking gives at D-2's ranges under any injection covariance tried: with almost none (sigmas x0.05) the TC 10/25/40/60 row's 60-min and 25 nm corrections are still 1.2-1.3 and 1.6-1.7 fps (R-446 0.6 and 1.2); of 150 random covariance shapes, those giving its 10-min 5.7 fps leave at least 1.3 and 1.7; with the filter on Fig. 7.27's matrix (8.5: Fig. 8.17 'used the standard LEM ascent injection matrix') the tracking alone, with no injection error, gives 5.4, 6.5, 3.7, 3.7, 2.8 fps on that row, each above R-446's, and a correction's mean square only grows with the injection covariance. Its TC 5/20 row's 20-min 9.5 fps (in the band) needs the correction without the 7.5.2 projection (at x0.3: 9.0 without it, 3.7 with it), where item 3's rows need the projection (without it item 3's 10-min correction is 218 fps). So R-446's item 5 used a covariance about 0.2 x Fig. 7.27's (its own, 7.5.3; Fig. 8.13's, withheld), not Fig. 7.27's as 8.5 says, and its late corrections do not follow from its stated tracking."
    docs: "docs/lgc-rendezvous.md#the-aborts-d-8-and-d-2-figs-817-818-740-items-4-5"
  - id: fig7_40.item5_SVC.t1_min
    r446: "Fig. 7.40, item 5 (abort D-2) SVC, time of SVC correction 1"
    units: "min"
    r446_value: 25
    measured: 28
    difference: 3  # measured - r446_value; the check: check |ours - R-446| <= 1
    band: 1
    noise: monte carlo
    band_why: "the median of SVC times over 200 runs lies on the 60 s mark grid; a redraw moves it by at most one mark"
    run: "test_rndz_mid_fig7_40 Items/RndzMidFig7_40.Row/item5_SVC; 200 draws, seeds of run_ensemble from the case file's seed 1, fig8_17_abort_d2.yaml with monte_carlo_sets(1 mr, 0.33 %) and the row's logic; recorded 2026-12-23 at main 897dbbc + this change"
    arithmetic: "double harness (lgc::rendezvous Navigator<RefArith> and MidcourseLogic on the test's two-body truth)"
    cause: "R-446's D-2 numbers that scale with the injection errors are about half ours, while its geometry numbers agree (closing velocity 336 against our 343 fps, first correction at 219 against 220 nm). Our required Delta-V (sqrt(DELU + DELV)) grows from 11 fps at 2 min to 18 fps at 10 min, not Fig. 7.41's 'extremely flat ... buildup'; R-446's 5-min and 10-min corrections (2.5, 5.7 fps) are a third of ours (9.4, 15.1). Sec. 7.5.3 says Fig. 7.41 (D-2) used 'the initial covariance matrix associated with this particular trajectory' (Fig. 8.13's, withheld from our copy); we draw and filter with Fig. 7.27's. Fig. 8.7's sigmas without correlations give 29.7 fps (ours 30.8), Fig. 7.27 without cross terms 29.3: the shape of the matrix does not close the gap; halving the errors and the prior gives 18.1. Halving the drawn errors alone (filter unchanged) gives 20.2: the first correction halves (11.0) but the later ones stay (4.5, 2.5, 2.2 against R-446's 1.7, 1.4, 0.3). They carry the uncertainty of the first correction (our sqrt(DELU) is 6 fps at 28 min), so the rest of the gap is in the navigation at D-2's long ranges (150-226 nm, the longest of any case). Traced: tools/proto/fig7_40_lincov.py (an independent linear-covariance study: two-body conics, Phi by differences of Kepler's map, a Kalman filter on range rate and two angles with two bias states, R-446's X recursion, SVC test, 180 +/- 20 deg band and linearised Lambert C*; truth and filter covariances carried jointly) reproduces Fig. 7.22's six rows with R-446's SVC times (first corrections within 0.1 fps, sums within 0.6) and Fig. 7.40 items 1-3 as the bench does (items 1-2 within 1.1 fps per correction, item 1 SVC 9 min 13.8, 23 min 7.8, 5.8; item 3's TC second corrections 1.6-2.8 fps off, as the bench's), and the bench's D-2 row with Fig. 7.27's covariance (28 min 20.6, 47 min 5.3, 63 min 2.7, 2.2; TC 10/25/40/60 15.0, 7.5, 4.9, 4.0, 2.9): no bench bug. R-446's item 5 is an inconsistency inside R-446, shown by that study: its first corrections imply an injection covariance of (0.25-0.48)^2 x Fig. 7.27's (SVC 10.2 fps: sigmas x0.45 without bias states, then at the 25-min band exit as R-446's dagger, x0.48 with them, at 31 min; TC 10-min 5.7: x0.35, x0.45 with; TC 5-min 2.5: x0.25, x0.38 with), the factor of Fig. 8.17's uncorrected miss too (12.2 nm against 21.4 for Fig. 7.27's errors, 0.57), but its later corrections are below what Fig. 7.27's tracking gives at D-2's ranges under any injection covariance tried: with almost none (sigmas x0.05) the TC 10/25/40/60 row's 60-min and 25 nm corrections are still 1.2-1.3 and 1.6-1.7 fps (R-446 0.6 and 1.2); of 150 random covariance shapes, those giving its 10-min 5.7 fps leave at least 1.3 and 1.7; with the filter on Fig. 7.27's matrix (8.5: Fig. 8.17 'used the standard LEM ascent injection matrix') the tracking alone, with no injection error, gives 5.4, 6.5, 3.7, 3.7, 2.8 fps on that row, each above R-446's, and a correction's mean square only grows with the injection covariance. Its TC 5/20 row's 20-min 9.5 fps (in the band) needs the correction without the 7.5.2 projection (at x0.3: 9.0 without it, 3.7 with it), where item 3's rows need the projection (without it item 3's 10-min correction is 218 fps). So R-446's item 5 used a covariance about 0.2 x Fig. 7.27's (its own, 7.5.3; Fig. 8.13's, withheld), not Fig. 7.27's as 8.5 says, and its late corrections do not follow from its stated tracking."
    docs: "docs/lgc-rendezvous.md#the-aborts-d-8-and-d-2-figs-817-818-740-items-4-5"
  - id: fig7_40.item5_SVC.t2_min
    r446: "Fig. 7.40, item 5 (abort D-2) SVC, time of SVC correction 2"
    units: "min"
    r446_value: 43
    measured: 47
    difference: 4  # measured - r446_value; the check: check |ours - R-446| <= 1
    band: 1
    noise: monte carlo
    band_why: "the median of SVC times over 200 runs lies on the 60 s mark grid; a redraw moves it by at most one mark"
    run: "test_rndz_mid_fig7_40 Items/RndzMidFig7_40.Row/item5_SVC; 200 draws, seeds of run_ensemble from the case file's seed 1, fig8_17_abort_d2.yaml with monte_carlo_sets(1 mr, 0.33 %) and the row's logic; recorded 2026-12-23 at main 897dbbc + this change"
    arithmetic: "double harness (lgc::rendezvous Navigator<RefArith> and MidcourseLogic on the test's two-body truth)"
    cause: "R-446's D-2 numbers that scale with the injection errors are about half ours, while its geometry numbers agree (closing velocity 336 against our 343 fps, first correction at 219 against 220 nm). Our required Delta-V (sqrt(DELU + DELV)) grows from 11 fps at 2 min to 18 fps at 10 min, not Fig. 7.41's 'extremely flat ... buildup'; R-446's 5-min and 10-min corrections (2.5, 5.7 fps) are a third of ours (9.4, 15.1). Sec. 7.5.3 says Fig. 7.41 (D-2) used 'the initial covariance matrix associated with this particular trajectory' (Fig. 8.13's, withheld from our copy); we draw and filter with Fig. 7.27's. Fig. 8.7's sigmas without correlations give 29.7 fps (ours 30.8), Fig. 7.27 without cross terms 29.3: the shape of the matrix does not close the gap; halving the errors and the prior gives 18.1. Halving the drawn errors alone (filter unchanged) gives 20.2: the first correction halves (11.0) but the later ones stay (4.5, 2.5, 2.2 against R-446's 1.7, 1.4, 0.3). They carry the uncertainty of the first correction (our sqrt(DELU) is 6 fps at 28 min), so the rest of the gap is in the navigation at D-2's long ranges (150-226 nm, the longest of any case). Traced: tools/proto/fig7_40_lincov.py (an independent linear-covariance study: two-body conics, Phi by differences of Kepler's map, a Kalman filter on range rate and two angles with two bias states, R-446's X recursion, SVC test, 180 +/- 20 deg band and linearised Lambert C*; truth and filter covariances carried jointly) reproduces Fig. 7.22's six rows with R-446's SVC times (first corrections within 0.1 fps, sums within 0.6) and Fig. 7.40 items 1-3 as the bench does (items 1-2 within 1.1 fps per correction, item 1 SVC 9 min 13.8, 23 min 7.8, 5.8; item 3's TC second corrections 1.6-2.8 fps off, as the bench's), and the bench's D-2 row with Fig. 7.27's covariance (28 min 20.6, 47 min 5.3, 63 min 2.7, 2.2; TC 10/25/40/60 15.0, 7.5, 4.9, 4.0, 2.9): no bench bug. R-446's item 5 is an inconsistency inside R-446, shown by that study: its first corrections imply an injection covariance of (0.25-0.48)^2 x Fig. 7.27's (SVC 10.2 fps: sigmas x0.45 without bias states, then at the 25-min band exit as R-446's dagger, x0.48 with them, at 31 min; TC 10-min 5.7: x0.35, x0.45 with; TC 5-min 2.5: x0.25, x0.38 with), the factor of Fig. 8.17's uncorrected miss too (12.2 nm against 21.4 for Fig. 7.27's errors, 0.57), but its later corrections are below what Fig. 7.27's tracking gives at D-2's ranges under any injection covariance tried: with almost none (sigmas x0.05) the TC 10/25/40/60 row's 60-min and 25 nm corrections are still 1.2-1.3 and 1.6-1.7 fps (R-446 0.6 and 1.2); of 150 random covariance shapes, those giving its 10-min 5.7 fps leave at least 1.3 and 1.7; with the filter on Fig. 7.27's matrix (8.5: Fig. 8.17 'used the standard LEM ascent injection matrix') the tracking alone, with no injection error, gives 5.4, 6.5, 3.7, 3.7, 2.8 fps on that row, each above R-446's, and a correction's mean square only grows with the injection covariance. Its TC 5/20 row's 20-min 9.5 fps (in the band) needs the correction without the 7.5.2 projection (at x0.3: 9.0 without it, 3.7 with it), where item 3's rows need the projection (without it item 3's 10-min correction is 218 fps). So R-446's item 5 used a covariance about 0.2 x Fig. 7.27's (its own, 7.5.3; Fig. 8.13's, withheld), not Fig. 7.27's as 8.5 says, and its late corrections do not follow from its stated tracking."
    docs: "docs/lgc-rendezvous.md#the-aborts-d-8-and-d-2-figs-817-818-740-items-4-5"
  - id: fig7_40.item5_SVC.t3_min
    r446: "Fig. 7.40, item 5 (abort D-2) SVC, time of SVC correction 3"
    units: "min"
    r446_value: 71
    measured: 63
    difference: -8  # measured - r446_value; the check: check |ours - R-446| <= 1
    band: 1
    noise: monte carlo
    band_why: "the median of SVC times over 200 runs lies on the 60 s mark grid; a redraw moves it by at most one mark"
    run: "test_rndz_mid_fig7_40 Items/RndzMidFig7_40.Row/item5_SVC; 200 draws, seeds of run_ensemble from the case file's seed 1, fig8_17_abort_d2.yaml with monte_carlo_sets(1 mr, 0.33 %) and the row's logic; recorded 2026-12-23 at main 897dbbc + this change"
    arithmetic: "double harness (lgc::rendezvous Navigator<RefArith> and MidcourseLogic on the test's two-body truth)"
    cause: "R-446's D-2 numbers that scale with the injection errors are about half ours, while its geometry numbers agree (closing velocity 336 against our 343 fps, first correction at 219 against 220 nm). Our required Delta-V (sqrt(DELU + DELV)) grows from 11 fps at 2 min to 18 fps at 10 min, not Fig. 7.41's 'extremely flat ... buildup'; R-446's 5-min and 10-min corrections (2.5, 5.7 fps) are a third of ours (9.4, 15.1). Sec. 7.5.3 says Fig. 7.41 (D-2) used 'the initial covariance matrix associated with this particular trajectory' (Fig. 8.13's, withheld from our copy); we draw and filter with Fig. 7.27's. Fig. 8.7's sigmas without correlations give 29.7 fps (ours 30.8), Fig. 7.27 without cross terms 29.3: the shape of the matrix does not close the gap; halving the errors and the prior gives 18.1. Halving the drawn errors alone (filter unchanged) gives 20.2: the first correction halves (11.0) but the later ones stay (4.5, 2.5, 2.2 against R-446's 1.7, 1.4, 0.3). They carry the uncertainty of the first correction (our sqrt(DELU) is 6 fps at 28 min), so the rest of the gap is in the navigation at D-2's long ranges (150-226 nm, the longest of any case). Traced: tools/proto/fig7_40_lincov.py (an independent linear-covariance study: two-body conics, Phi by differences of Kepler's map, a Kalman filter on range rate and two angles with two bias states, R-446's X recursion, SVC test, 180 +/- 20 deg band and linearised Lambert C*; truth and filter covariances carried jointly) reproduces Fig. 7.22's six rows with R-446's SVC times (first corrections within 0.1 fps, sums within 0.6) and Fig. 7.40 items 1-3 as the bench does (items 1-2 within 1.1 fps per correction, item 1 SVC 9 min 13.8, 23 min 7.8, 5.8; item 3's TC second corrections 1.6-2.8 fps off, as the bench's), and the bench's D-2 row with Fig. 7.27's covariance (28 min 20.6, 47 min 5.3, 63 min 2.7, 2.2; TC 10/25/40/60 15.0, 7.5, 4.9, 4.0, 2.9): no bench bug. R-446's item 5 is an inconsistency inside R-446, shown by that study: its first corrections imply an injection covariance of (0.25-0.48)^2 x Fig. 7.27's (SVC 10.2 fps: sigmas x0.45 without bias states, then at the 25-min band exit as R-446's dagger, x0.48 with them, at 31 min; TC 10-min 5.7: x0.35, x0.45 with; TC 5-min 2.5: x0.25, x0.38 with), the factor of Fig. 8.17's uncorrected miss too (12.2 nm against 21.4 for Fig. 7.27's errors, 0.57), but its later corrections are below what Fig. 7.27's tracking gives at D-2's ranges under any injection covariance tried: with almost none (sigmas x0.05) the TC 10/25/40/60 row's 60-min and 25 nm corrections are still 1.2-1.3 and 1.6-1.7 fps (R-446 0.6 and 1.2); of 150 random covariance shapes, those giving its 10-min 5.7 fps leave at least 1.3 and 1.7; with the filter on Fig. 7.27's matrix (8.5: Fig. 8.17 'used the standard LEM ascent injection matrix') the tracking alone, with no injection error, gives 5.4, 6.5, 3.7, 3.7, 2.8 fps on that row, each above R-446's, and a correction's mean square only grows with the injection covariance. Its TC 5/20 row's 20-min 9.5 fps (in the band) needs the correction without the 7.5.2 projection (at x0.3: 9.0 without it, 3.7 with it), where item 3's rows need the projection (without it item 3's 10-min correction is 218 fps). So R-446's item 5 used a covariance about 0.2 x Fig. 7.27's (its own, 7.5.3; Fig. 8.13's, withheld), not Fig. 7.27's as 8.5 says, and its late corrections do not follow from its stated tracking."
    docs: "docs/lgc-rendezvous.md#the-aborts-d-8-and-d-2-figs-817-818-740-items-4-5"
  - id: fig7_40.item5_SVC.total_rms
    r446: "Fig. 7.40, item 5 (abort D-2) SVC, total rms Delta-V"
    units: "fps"
    r446_value: 13.6
    measured: 30.77668251
    difference: 17.1767  # measured - r446_value; the check: check |ours - R-446| <= 1.36
    band: 3.07767
    noise: monte carlo
    band_why: "twice the sampling error of an rms over 200 seeded runs, rms / sqrt(2 x 200) (the total: the sum of its terms' bands)"
    run: "test_rndz_mid_fig7_40 Items/RndzMidFig7_40.Row/item5_SVC; 200 draws, seeds of run_ensemble from the case file's seed 1, fig8_17_abort_d2.yaml with monte_carlo_sets(1 mr, 0.33 %) and the row's logic; recorded 2026-12-23 at main 897dbbc + this change"
    arithmetic: "double harness (lgc::rendezvous Navigator<RefArith> and MidcourseLogic on the test's two-body truth)"
    cause: "R-446's D-2 numbers that scale with the injection errors are about half ours, while its geometry numbers agree (closing velocity 336 against our 343 fps, first correction at 219 against 220 nm). Our required Delta-V (sqrt(DELU + DELV)) grows from 11 fps at 2 min to 18 fps at 10 min, not Fig. 7.41's 'extremely flat ... buildup'; R-446's 5-min and 10-min corrections (2.5, 5.7 fps) are a third of ours (9.4, 15.1). Sec. 7.5.3 says Fig. 7.41 (D-2) used 'the initial covariance matrix associated with this particular trajectory' (Fig. 8.13's, withheld from our copy); we draw and filter with Fig. 7.27's. Fig. 8.7's sigmas without correlations give 29.7 fps (ours 30.8), Fig. 7.27 without cross terms 29.3: the shape of the matrix does not close the gap; halving the errors and the prior gives 18.1. Halving the drawn errors alone (filter unchanged) gives 20.2: the first correction halves (11.0) but the later ones stay (4.5, 2.5, 2.2 against R-446's 1.7, 1.4, 0.3). They carry the uncertainty of the first correction (our sqrt(DELU) is 6 fps at 28 min), so the rest of the gap is in the navigation at D-2's long ranges (150-226 nm, the longest of any case). Traced: tools/proto/fig7_40_lincov.py (an independent linear-covariance study: two-body conics, Phi by differences of Kepler's map, a Kalman filter on range rate and two angles with two bias states, R-446's X recursion, SVC test, 180 +/- 20 deg band and linearised Lambert C*; truth and filter covariances carried jointly) reproduces Fig. 7.22's six rows with R-446's SVC times (first corrections within 0.1 fps, sums within 0.6) and Fig. 7.40 items 1-3 as the bench does (items 1-2 within 1.1 fps per correction, item 1 SVC 9 min 13.8, 23 min 7.8, 5.8; item 3's TC second corrections 1.6-2.8 fps off, as the bench's), and the bench's D-2 row with Fig. 7.27's covariance (28 min 20.6, 47 min 5.3, 63 min 2.7, 2.2; TC 10/25/40/60 15.0, 7.5, 4.9, 4.0, 2.9): no bench bug. R-446's item 5 is an inconsistency inside R-446, shown by that study: its first corrections imply an injection covariance of (0.25-0.48)^2 x Fig. 7.27's (SVC 10.2 fps: sigmas x0.45 without bias states, then at the 25-min band exit as R-446's dagger, x0.48 with them, at 31 min; TC 10-min 5.7: x0.35, x0.45 with; TC 5-min 2.5: x0.25, x0.38 with), the factor of Fig. 8.17's uncorrected miss too (12.2 nm against 21.4 for Fig. 7.27's errors, 0.57), but its later corrections are below what Fig. 7.27's tracking gives at D-2's ranges under any injection covariance tried: with almost none (sigmas x0.05) the TC 10/25/40/60 row's 60-min and 25 nm corrections are still 1.2-1.3 and 1.6-1.7 fps (R-446 0.6 and 1.2); of 150 random covariance shapes, those giving its 10-min 5.7 fps leave at least 1.3 and 1.7; with the filter on Fig. 7.27's matrix (8.5: Fig. 8.17 'used the standard LEM ascent injection matrix') the tracking alone, with no injection error, gives 5.4, 6.5, 3.7, 3.7, 2.8 fps on that row, each above R-446's, and a correction's mean square only grows with the injection covariance. Its TC 5/20 row's 20-min 9.5 fps (in the band) needs the correction without the 7.5.2 projection (at x0.3: 9.0 without it, 3.7 with it), where item 3's rows need the projection (without it item 3's 10-min correction is 218 fps). So R-446's item 5 used a covariance about 0.2 x Fig. 7.27's (its own, 7.5.3; Fig. 8.13's, withheld), not Fig. 7.27's as 8.5 says, and its late corrections do not follow from its stated tracking."
    docs: "docs/lgc-rendezvous.md#the-aborts-d-8-and-d-2-figs-817-818-740-items-4-5"
  - id: fig7_40.item5_TC_10_25_40_60.rms1
    r446: "Fig. 7.40, item 5 (abort D-2) TC 10/25/40/60, rms of correction 1"
    units: "fps"
    r446_value: 5.7
    measured: 15.09275103
    difference: 9.39275  # measured - r446_value; the check: check |ours - R-446| <= 0.855
    band: 1.50928
    noise: monte carlo
    band_why: "twice the sampling error of an rms over 200 seeded runs, rms / sqrt(2 x 200) (the total: the sum of its terms' bands)"
    run: "test_rndz_mid_fig7_40 Items/RndzMidFig7_40.Row/item5_TC_10_25_40_60; 200 draws, seeds of run_ensemble from the case file's seed 1, fig8_17_abort_d2.yaml with monte_carlo_sets(1 mr, 0.33 %) and the row's logic; recorded 2026-12-23 at main 897dbbc + this change"
    arithmetic: "double harness (lgc::rendezvous Navigator<RefArith> and MidcourseLogic on the test's two-body truth)"
    cause: "R-446's D-2 numbers that scale with the injection errors are about half ours, while its geometry numbers agree (closing velocity 336 against our 343 fps, first correction at 219 against 220 nm). Our required Delta-V (sqrt(DELU + DELV)) grows from 11 fps at 2 min to 18 fps at 10 min, not Fig. 7.41's 'extremely flat ... buildup'; R-446's 5-min and 10-min corrections (2.5, 5.7 fps) are a third of ours (9.4, 15.1). Sec. 7.5.3 says Fig. 7.41 (D-2) used 'the initial covariance matrix associated with this particular trajectory' (Fig. 8.13's, withheld from our copy); we draw and filter with Fig. 7.27's. Fig. 8.7's sigmas without correlations give 29.7 fps (ours 30.8), Fig. 7.27 without cross terms 29.3: the shape of the matrix does not close the gap; halving the errors and the prior gives 18.1. Halving the drawn errors alone (filter unchanged) gives 20.2: the first correction halves (11.0) but the later ones stay (4.5, 2.5, 2.2 against R-446's 1.7, 1.4, 0.3). They carry the uncertainty of the first correction (our sqrt(DELU) is 6 fps at 28 min), so the rest of the gap is in the navigation at D-2's long ranges (150-226 nm, the longest of any case). Traced: tools/proto/fig7_40_lincov.py (an independent linear-covariance study: two-body conics, Phi by differences of Kepler's map, a Kalman filter on range rate and two angles with two bias states, R-446's X recursion, SVC test, 180 +/- 20 deg band and linearised Lambert C*; truth and filter covariances carried jointly) reproduces Fig. 7.22's six rows with R-446's SVC times (first corrections within 0.1 fps, sums within 0.6) and Fig. 7.40 items 1-3 as the bench does (items 1-2 within 1.1 fps per correction, item 1 SVC 9 min 13.8, 23 min 7.8, 5.8; item 3's TC second corrections 1.6-2.8 fps off, as the bench's), and the bench's D-2 row with Fig. 7.27's covariance (28 min 20.6, 47 min 5.3, 63 min 2.7, 2.2; TC 10/25/40/60 15.0, 7.5, 4.9, 4.0, 2.9): no bench bug. R-446's item 5 is an inconsistency inside R-446, shown by that study: its first corrections imply an injection covariance of (0.25-0.48)^2 x Fig. 7.27's (SVC 10.2 fps: sigmas x0.45 without bias states, then at the 25-min band exit as R-446's dagger, x0.48 with them, at 31 min; TC 10-min 5.7: x0.35, x0.45 with; TC 5-min 2.5: x0.25, x0.38 with), the factor of Fig. 8.17's uncorrected miss too (12.2 nm against 21.4 for Fig. 7.27's errors, 0.57), but its later corrections are below what Fig. 7.27's tracking gives at D-2's ranges under any injection covariance tried: with almost none (sigmas x0.05) the TC 10/25/40/60 row's 60-min and 25 nm corrections are still 1.2-1.3 and 1.6-1.7 fps (R-446 0.6 and 1.2); of 150 random covariance shapes, those giving its 10-min 5.7 fps leave at least 1.3 and 1.7; with the filter on Fig. 7.27's matrix (8.5: Fig. 8.17 'used the standard LEM ascent injection matrix') the tracking alone, with no injection error, gives 5.4, 6.5, 3.7, 3.7, 2.8 fps on that row, each above R-446's, and a correction's mean square only grows with the injection covariance. Its TC 5/20 row's 20-min 9.5 fps (in the band) needs the correction without the 7.5.2 projection (at x0.3: 9.0 without it, 3.7 with it), where item 3's rows need the projection (without it item 3's 10-min correction is 218 fps). So R-446's item 5 used a covariance about 0.2 x Fig. 7.27's (its own, 7.5.3; Fig. 8.13's, withheld), not Fig. 7.27's as 8.5 says, and its late corrections do not follow from its stated tracking."
    docs: "docs/lgc-rendezvous.md#the-aborts-d-8-and-d-2-figs-817-818-740-items-4-5"
  - id: fig7_40.item5_TC_10_25_40_60.rms2
    r446: "Fig. 7.40, item 5 (abort D-2) TC 10/25/40/60, rms of correction 2"
    units: "fps"
    r446_value: 5.7
    measured: 7.27971747
    difference: 1.57972  # measured - r446_value; the check: check |ours - R-446| <= 0.855
    band: 0.727972
    noise: monte carlo
    band_why: "twice the sampling error of an rms over 200 seeded runs, rms / sqrt(2 x 200) (the total: the sum of its terms' bands)"
    run: "test_rndz_mid_fig7_40 Items/RndzMidFig7_40.Row/item5_TC_10_25_40_60; 200 draws, seeds of run_ensemble from the case file's seed 1, fig8_17_abort_d2.yaml with monte_carlo_sets(1 mr, 0.33 %) and the row's logic; recorded 2026-12-23 at main 897dbbc + this change"
    arithmetic: "double harness (lgc::rendezvous Navigator<RefArith> and MidcourseLogic on the test's two-body truth)"
    cause: "R-446's D-2 numbers that scale with the injection errors are about half ours, while its geometry numbers agree (closing velocity 336 against our 343 fps, first correction at 219 against 220 nm). Our required Delta-V (sqrt(DELU + DELV)) grows from 11 fps at 2 min to 18 fps at 10 min, not Fig. 7.41's 'extremely flat ... buildup'; R-446's 5-min and 10-min corrections (2.5, 5.7 fps) are a third of ours (9.4, 15.1). Sec. 7.5.3 says Fig. 7.41 (D-2) used 'the initial covariance matrix associated with this particular trajectory' (Fig. 8.13's, withheld from our copy); we draw and filter with Fig. 7.27's. Fig. 8.7's sigmas without correlations give 29.7 fps (ours 30.8), Fig. 7.27 without cross terms 29.3: the shape of the matrix does not close the gap; halving the errors and the prior gives 18.1. Halving the drawn errors alone (filter unchanged) gives 20.2: the first correction halves (11.0) but the later ones stay (4.5, 2.5, 2.2 against R-446's 1.7, 1.4, 0.3). They carry the uncertainty of the first correction (our sqrt(DELU) is 6 fps at 28 min), so the rest of the gap is in the navigation at D-2's long ranges (150-226 nm, the longest of any case). Traced: tools/proto/fig7_40_lincov.py (an independent linear-covariance study: two-body conics, Phi by differences of Kepler's map, a Kalman filter on range rate and two angles with two bias states, R-446's X recursion, SVC test, 180 +/- 20 deg band and linearised Lambert C*; truth and filter covariances carried jointly) reproduces Fig. 7.22's six rows with R-446's SVC times (first corrections within 0.1 fps, sums within 0.6) and Fig. 7.40 items 1-3 as the bench does (items 1-2 within 1.1 fps per correction, item 1 SVC 9 min 13.8, 23 min 7.8, 5.8; item 3's TC second corrections 1.6-2.8 fps off, as the bench's), and the bench's D-2 row with Fig. 7.27's covariance (28 min 20.6, 47 min 5.3, 63 min 2.7, 2.2; TC 10/25/40/60 15.0, 7.5, 4.9, 4.0, 2.9): no bench bug. R-446's item 5 is an inconsistency inside R-446, shown by that study: its first corrections imply an injection covariance of (0.25-0.48)^2 x Fig. 7.27's (SVC 10.2 fps: sigmas x0.45 without bias states, then at the 25-min band exit as R-446's dagger, x0.48 with them, at 31 min; TC 10-min 5.7: x0.35, x0.45 with; TC 5-min 2.5: x0.25, x0.38 with), the factor of Fig. 8.17's uncorrected miss too (12.2 nm against 21.4 for Fig. 7.27's errors, 0.57), but its later corrections are below what Fig. 7.27's tracking gives at D-2's ranges under any injection covariance tried: with almost none (sigmas x0.05) the TC 10/25/40/60 row's 60-min and 25 nm corrections are still 1.2-1.3 and 1.6-1.7 fps (R-446 0.6 and 1.2); of 150 random covariance shapes, those giving its 10-min 5.7 fps leave at least 1.3 and 1.7; with the filter on Fig. 7.27's matrix (8.5: Fig. 8.17 'used the standard LEM ascent injection matrix') the tracking alone, with no injection error, gives 5.4, 6.5, 3.7, 3.7, 2.8 fps on that row, each above R-446's, and a correction's mean square only grows with the injection covariance. Its TC 5/20 row's 20-min 9.5 fps (in the band) needs the correction without the 7.5.2 projection (at x0.3: 9.0 without it, 3.7 with it), where item 3's rows need the projection (without it item 3's 10-min correction is 218 fps). So R-446's item 5 used a covariance about 0.2 x Fig. 7.27's (its own, 7.5.3; Fig. 8.13's, withheld), not Fig. 7.27's as 8.5 says, and its late corrections do not follow from its stated tracking."
    docs: "docs/lgc-rendezvous.md#the-aborts-d-8-and-d-2-figs-817-818-740-items-4-5"
  - id: fig7_40.item5_TC_10_25_40_60.rms3
    r446: "Fig. 7.40, item 5 (abort D-2) TC 10/25/40/60, rms of correction 3"
    units: "fps"
    r446_value: 1.5
    measured: 4.880856804
    difference: 3.38086  # measured - r446_value; the check: check |ours - R-446| <= 0.225
    band: 0.488086
    noise: monte carlo
    band_why: "twice the sampling error of an rms over 200 seeded runs, rms / sqrt(2 x 200) (the total: the sum of its terms' bands)"
    run: "test_rndz_mid_fig7_40 Items/RndzMidFig7_40.Row/item5_TC_10_25_40_60; 200 draws, seeds of run_ensemble from the case file's seed 1, fig8_17_abort_d2.yaml with monte_carlo_sets(1 mr, 0.33 %) and the row's logic; recorded 2026-12-23 at main 897dbbc + this change"
    arithmetic: "double harness (lgc::rendezvous Navigator<RefArith> and MidcourseLogic on the test's two-body truth)"
    cause: "R-446's D-2 numbers that scale with the injection errors are about half ours, while its geometry numbers agree (closing velocity 336 against our 343 fps, first correction at 219 against 220 nm). Our required Delta-V (sqrt(DELU + DELV)) grows from 11 fps at 2 min to 18 fps at 10 min, not Fig. 7.41's 'extremely flat ... buildup'; R-446's 5-min and 10-min corrections (2.5, 5.7 fps) are a third of ours (9.4, 15.1). Sec. 7.5.3 says Fig. 7.41 (D-2) used 'the initial covariance matrix associated with this particular trajectory' (Fig. 8.13's, withheld from our copy); we draw and filter with Fig. 7.27's. Fig. 8.7's sigmas without correlations give 29.7 fps (ours 30.8), Fig. 7.27 without cross terms 29.3: the shape of the matrix does not close the gap; halving the errors and the prior gives 18.1. Halving the drawn errors alone (filter unchanged) gives 20.2: the first correction halves (11.0) but the later ones stay (4.5, 2.5, 2.2 against R-446's 1.7, 1.4, 0.3). They carry the uncertainty of the first correction (our sqrt(DELU) is 6 fps at 28 min), so the rest of the gap is in the navigation at D-2's long ranges (150-226 nm, the longest of any case). Traced: tools/proto/fig7_40_lincov.py (an independent linear-covariance study: two-body conics, Phi by differences of Kepler's map, a Kalman filter on range rate and two angles with two bias states, R-446's X recursion, SVC test, 180 +/- 20 deg band and linearised Lambert C*; truth and filter covariances carried jointly) reproduces Fig. 7.22's six rows with R-446's SVC times (first corrections within 0.1 fps, sums within 0.6) and Fig. 7.40 items 1-3 as the bench does (items 1-2 within 1.1 fps per correction, item 1 SVC 9 min 13.8, 23 min 7.8, 5.8; item 3's TC second corrections 1.6-2.8 fps off, as the bench's), and the bench's D-2 row with Fig. 7.27's covariance (28 min 20.6, 47 min 5.3, 63 min 2.7, 2.2; TC 10/25/40/60 15.0, 7.5, 4.9, 4.0, 2.9): no bench bug. R-446's item 5 is an inconsistency inside R-446, shown by that study: its first corrections imply an injection covariance of (0.25-0.48)^2 x Fig. 7.27's (SVC 10.2 fps: sigmas x0.45 without bias states, then at the 25-min band exit as R-446's dagger, x0.48 with them, at 31 min; TC 10-min 5.7: x0.35, x0.45 with; TC 5-min 2.5: x0.25, x0.38 with), the factor of Fig. 8.17's uncorrected miss too (12.2 nm against 21.4 for Fig. 7.27's errors, 0.57), but its later corrections are below what Fig. 7.27's tracking gives at D-2's ranges under any injection covariance tried: with almost none (sigmas x0.05) the TC 10/25/40/60 row's 60-min and 25 nm corrections are still 1.2-1.3 and 1.6-1.7 fps (R-446 0.6 and 1.2); of 150 random covariance shapes, those giving its 10-min 5.7 fps leave at least 1.3 and 1.7; with the filter on Fig. 7.27's matrix (8.5: Fig. 8.17 'used the standard LEM ascent injection matrix') the tracking alone, with no injection error, gives 5.4, 6.5, 3.7, 3.7, 2.8 fps on that row, each above R-446's, and a correction's mean square only grows with the injection covariance. Its TC 5/20 row's 20-min 9.5 fps (in the band) needs the correction without the 7.5.2 projection (at x0.3: 9.0 without it, 3.7 with it), where item 3's rows need the projection (without it item 3's 10-min correction is 218 fps). So R-446's item 5 used a covariance about 0.2 x Fig. 7.27's (its own, 7.5.3; Fig. 8.13's, withheld), not Fig. 7.27's as 8.5 says, and its late corrections do not follow from its stated tracking."
    docs: "docs/lgc-rendezvous.md#the-aborts-d-8-and-d-2-figs-817-818-740-items-4-5"
  - id: fig7_40.item5_TC_10_25_40_60.rms4
    r446: "Fig. 7.40, item 5 (abort D-2) TC 10/25/40/60, rms of correction 4"
    units: "fps"
    r446_value: 0.6
    measured: 3.837485737
    difference: 3.23749  # measured - r446_value; the check: check |ours - R-446| <= 0.09
    band: 0.383749
    noise: monte carlo
    band_why: "twice the sampling error of an rms over 200 seeded runs, rms / sqrt(2 x 200) (the total: the sum of its terms' bands)"
    run: "test_rndz_mid_fig7_40 Items/RndzMidFig7_40.Row/item5_TC_10_25_40_60; 200 draws, seeds of run_ensemble from the case file's seed 1, fig8_17_abort_d2.yaml with monte_carlo_sets(1 mr, 0.33 %) and the row's logic; recorded 2026-12-23 at main 897dbbc + this change"
    arithmetic: "double harness (lgc::rendezvous Navigator<RefArith> and MidcourseLogic on the test's two-body truth)"
    cause: "R-446's D-2 numbers that scale with the injection errors are about half ours, while its geometry numbers agree (closing velocity 336 against our 343 fps, first correction at 219 against 220 nm). Our required Delta-V (sqrt(DELU + DELV)) grows from 11 fps at 2 min to 18 fps at 10 min, not Fig. 7.41's 'extremely flat ... buildup'; R-446's 5-min and 10-min corrections (2.5, 5.7 fps) are a third of ours (9.4, 15.1). Sec. 7.5.3 says Fig. 7.41 (D-2) used 'the initial covariance matrix associated with this particular trajectory' (Fig. 8.13's, withheld from our copy); we draw and filter with Fig. 7.27's. Fig. 8.7's sigmas without correlations give 29.7 fps (ours 30.8), Fig. 7.27 without cross terms 29.3: the shape of the matrix does not close the gap; halving the errors and the prior gives 18.1. Halving the drawn errors alone (filter unchanged) gives 20.2: the first correction halves (11.0) but the later ones stay (4.5, 2.5, 2.2 against R-446's 1.7, 1.4, 0.3). They carry the uncertainty of the first correction (our sqrt(DELU) is 6 fps at 28 min), so the rest of the gap is in the navigation at D-2's long ranges (150-226 nm, the longest of any case). Traced: tools/proto/fig7_40_lincov.py (an independent linear-covariance study: two-body conics, Phi by differences of Kepler's map, a Kalman filter on range rate and two angles with two bias states, R-446's X recursion, SVC test, 180 +/- 20 deg band and linearised Lambert C*; truth and filter covariances carried jointly) reproduces Fig. 7.22's six rows with R-446's SVC times (first corrections within 0.1 fps, sums within 0.6) and Fig. 7.40 items 1-3 as the bench does (items 1-2 within 1.1 fps per correction, item 1 SVC 9 min 13.8, 23 min 7.8, 5.8; item 3's TC second corrections 1.6-2.8 fps off, as the bench's), and the bench's D-2 row with Fig. 7.27's covariance (28 min 20.6, 47 min 5.3, 63 min 2.7, 2.2; TC 10/25/40/60 15.0, 7.5, 4.9, 4.0, 2.9): no bench bug. R-446's item 5 is an inconsistency inside R-446, shown by that study: its first corrections imply an injection covariance of (0.25-0.48)^2 x Fig. 7.27's (SVC 10.2 fps: sigmas x0.45 without bias states, then at the 25-min band exit as R-446's dagger, x0.48 with them, at 31 min; TC 10-min 5.7: x0.35, x0.45 with; TC 5-min 2.5: x0.25, x0.38 with), the factor of Fig. 8.17's uncorrected miss too (12.2 nm against 21.4 for Fig. 7.27's errors, 0.57), but its later corrections are below what Fig. 7.27's tracking gives at D-2's ranges under any injection covariance tried: with almost none (sigmas x0.05) the TC 10/25/40/60 row's 60-min and 25 nm corrections are still 1.2-1.3 and 1.6-1.7 fps (R-446 0.6 and 1.2); of 150 random covariance shapes, those giving its 10-min 5.7 fps leave at least 1.3 and 1.7; with the filter on Fig. 7.27's matrix (8.5: Fig. 8.17 'used the standard LEM ascent injection matrix') the tracking alone, with no injection error, gives 5.4, 6.5, 3.7, 3.7, 2.8 fps on that row, each above R-446's, and a correction's mean square only grows with the injection covariance. Its TC 5/20 row's 20-min 9.5 fps (in the band) needs the correction without the 7.5.2 projection (at x0.3: 9.0 without it, 3.7 with it), where item 3's rows need the projection (without it item 3's 10-min correction is 218 fps). So R-446's item 5 used a covariance about 0.2 x Fig. 7.27's (its own, 7.5.3; Fig. 8.13's, withheld), not Fig. 7.27's as 8.5 says, and its late corrections do not follow from its stated tracking."
    docs: "docs/lgc-rendezvous.md#the-aborts-d-8-and-d-2-figs-817-818-740-items-4-5"
  - id: fig7_40.item5_TC_10_25_40_60.rms5
    r446: "Fig. 7.40, item 5 (abort D-2) TC 10/25/40/60, rms of correction 5"
    units: "fps"
    r446_value: 1.2
    measured: 3.103483882
    difference: 1.90348  # measured - r446_value; the check: check |ours - R-446| <= 0.18
    band: 0.310348
    noise: monte carlo
    band_why: "twice the sampling error of an rms over 200 seeded runs, rms / sqrt(2 x 200) (the total: the sum of its terms' bands)"
    run: "test_rndz_mid_fig7_40 Items/RndzMidFig7_40.Row/item5_TC_10_25_40_60; 200 draws, seeds of run_ensemble from the case file's seed 1, fig8_17_abort_d2.yaml with monte_carlo_sets(1 mr, 0.33 %) and the row's logic; recorded 2026-12-23 at main 897dbbc + this change"
    arithmetic: "double harness (lgc::rendezvous Navigator<RefArith> and MidcourseLogic on the test's two-body truth)"
    cause: "R-446's D-2 numbers that scale with the injection errors are about half ours, while its geometry numbers agree (closing velocity 336 against our 343 fps, first correction at 219 against 220 nm). Our required Delta-V (sqrt(DELU + DELV)) grows from 11 fps at 2 min to 18 fps at 10 min, not Fig. 7.41's 'extremely flat ... buildup'; R-446's 5-min and 10-min corrections (2.5, 5.7 fps) are a third of ours (9.4, 15.1). Sec. 7.5.3 says Fig. 7.41 (D-2) used 'the initial covariance matrix associated with this particular trajectory' (Fig. 8.13's, withheld from our copy); we draw and filter with Fig. 7.27's. Fig. 8.7's sigmas without correlations give 29.7 fps (ours 30.8), Fig. 7.27 without cross terms 29.3: the shape of the matrix does not close the gap; halving the errors and the prior gives 18.1. Halving the drawn errors alone (filter unchanged) gives 20.2: the first correction halves (11.0) but the later ones stay (4.5, 2.5, 2.2 against R-446's 1.7, 1.4, 0.3). They carry the uncertainty of the first correction (our sqrt(DELU) is 6 fps at 28 min), so the rest of the gap is in the navigation at D-2's long ranges (150-226 nm, the longest of any case). Traced: tools/proto/fig7_40_lincov.py (an independent linear-covariance study: two-body conics, Phi by differences of Kepler's map, a Kalman filter on range rate and two angles with two bias states, R-446's X recursion, SVC test, 180 +/- 20 deg band and linearised Lambert C*; truth and filter covariances carried jointly) reproduces Fig. 7.22's six rows with R-446's SVC times (first corrections within 0.1 fps, sums within 0.6) and Fig. 7.40 items 1-3 as the bench does (items 1-2 within 1.1 fps per correction, item 1 SVC 9 min 13.8, 23 min 7.8, 5.8; item 3's TC second corrections 1.6-2.8 fps off, as the bench's), and the bench's D-2 row with Fig. 7.27's covariance (28 min 20.6, 47 min 5.3, 63 min 2.7, 2.2; TC 10/25/40/60 15.0, 7.5, 4.9, 4.0, 2.9): no bench bug. R-446's item 5 is an inconsistency inside R-446, shown by that study: its first corrections imply an injection covariance of (0.25-0.48)^2 x Fig. 7.27's (SVC 10.2 fps: sigmas x0.45 without bias states, then at the 25-min band exit as R-446's dagger, x0.48 with them, at 31 min; TC 10-min 5.7: x0.35, x0.45 with; TC 5-min 2.5: x0.25, x0.38 with), the factor of Fig. 8.17's uncorrected miss too (12.2 nm against 21.4 for Fig. 7.27's errors, 0.57), but its later corrections are below what Fig. 7.27's tracking gives at D-2's ranges under any injection covariance tried: with almost none (sigmas x0.05) the TC 10/25/40/60 row's 60-min and 25 nm corrections are still 1.2-1.3 and 1.6-1.7 fps (R-446 0.6 and 1.2); of 150 random covariance shapes, those giving its 10-min 5.7 fps leave at least 1.3 and 1.7; with the filter on Fig. 7.27's matrix (8.5: Fig. 8.17 'used the standard LEM ascent injection matrix') the tracking alone, with no injection error, gives 5.4, 6.5, 3.7, 3.7, 2.8 fps on that row, each above R-446's, and a correction's mean square only grows with the injection covariance. Its TC 5/20 row's 20-min 9.5 fps (in the band) needs the correction without the 7.5.2 projection (at x0.3: 9.0 without it, 3.7 with it), where item 3's rows need the projection (without it item 3's 10-min correction is 218 fps). So R-446's item 5 used a covariance about 0.2 x Fig. 7.27's (its own, 7.5.3; Fig. 8.13's, withheld), not Fig. 7.27's as 8.5 says, and its late corrections do not follow from its stated tracking."
    docs: "docs/lgc-rendezvous.md#the-aborts-d-8-and-d-2-figs-817-818-740-items-4-5"
  - id: fig7_40.item5_TC_10_25_40_60.total_rms
    r446: "Fig. 7.40, item 5 (abort D-2) TC 10/25/40/60, total rms Delta-V"
    units: "fps"
    r446_value: 14.7
    measured: 34.19429492
    difference: 19.4943  # measured - r446_value; the check: check |ours - R-446| <= 1.47
    band: 3.41943
    noise: monte carlo
    band_why: "twice the sampling error of an rms over 200 seeded runs, rms / sqrt(2 x 200) (the total: the sum of its terms' bands)"
    run: "test_rndz_mid_fig7_40 Items/RndzMidFig7_40.Row/item5_TC_10_25_40_60; 200 draws, seeds of run_ensemble from the case file's seed 1, fig8_17_abort_d2.yaml with monte_carlo_sets(1 mr, 0.33 %) and the row's logic; recorded 2026-12-23 at main 897dbbc + this change"
    arithmetic: "double harness (lgc::rendezvous Navigator<RefArith> and MidcourseLogic on the test's two-body truth)"
    cause: "R-446's D-2 numbers that scale with the injection errors are about half ours, while its geometry numbers agree (closing velocity 336 against our 343 fps, first correction at 219 against 220 nm). Our required Delta-V (sqrt(DELU + DELV)) grows from 11 fps at 2 min to 18 fps at 10 min, not Fig. 7.41's 'extremely flat ... buildup'; R-446's 5-min and 10-min corrections (2.5, 5.7 fps) are a third of ours (9.4, 15.1). Sec. 7.5.3 says Fig. 7.41 (D-2) used 'the initial covariance matrix associated with this particular trajectory' (Fig. 8.13's, withheld from our copy); we draw and filter with Fig. 7.27's. Fig. 8.7's sigmas without correlations give 29.7 fps (ours 30.8), Fig. 7.27 without cross terms 29.3: the shape of the matrix does not close the gap; halving the errors and the prior gives 18.1. Halving the drawn errors alone (filter unchanged) gives 20.2: the first correction halves (11.0) but the later ones stay (4.5, 2.5, 2.2 against R-446's 1.7, 1.4, 0.3). They carry the uncertainty of the first correction (our sqrt(DELU) is 6 fps at 28 min), so the rest of the gap is in the navigation at D-2's long ranges (150-226 nm, the longest of any case). Traced: tools/proto/fig7_40_lincov.py (an independent linear-covariance study: two-body conics, Phi by differences of Kepler's map, a Kalman filter on range rate and two angles with two bias states, R-446's X recursion, SVC test, 180 +/- 20 deg band and linearised Lambert C*; truth and filter covariances carried jointly) reproduces Fig. 7.22's six rows with R-446's SVC times (first corrections within 0.1 fps, sums within 0.6) and Fig. 7.40 items 1-3 as the bench does (items 1-2 within 1.1 fps per correction, item 1 SVC 9 min 13.8, 23 min 7.8, 5.8; item 3's TC second corrections 1.6-2.8 fps off, as the bench's), and the bench's D-2 row with Fig. 7.27's covariance (28 min 20.6, 47 min 5.3, 63 min 2.7, 2.2; TC 10/25/40/60 15.0, 7.5, 4.9, 4.0, 2.9): no bench bug. R-446's item 5 is an inconsistency inside R-446, shown by that study: its first corrections imply an injection covariance of (0.25-0.48)^2 x Fig. 7.27's (SVC 10.2 fps: sigmas x0.45 without bias states, then at the 25-min band exit as R-446's dagger, x0.48 with them, at 31 min; TC 10-min 5.7: x0.35, x0.45 with; TC 5-min 2.5: x0.25, x0.38 with), the factor of Fig. 8.17's uncorrected miss too (12.2 nm against 21.4 for Fig. 7.27's errors, 0.57), but its later corrections are below what Fig. 7.27's tracking gives at D-2's ranges under any injection covariance tried: with almost none (sigmas x0.05) the TC 10/25/40/60 row's 60-min and 25 nm corrections are still 1.2-1.3 and 1.6-1.7 fps (R-446 0.6 and 1.2); of 150 random covariance shapes, those giving its 10-min 5.7 fps leave at least 1.3 and 1.7; with the filter on Fig. 7.27's matrix (8.5: Fig. 8.17 'used the standard LEM ascent injection matrix') the tracking alone, with no injection error, gives 5.4, 6.5, 3.7, 3.7, 2.8 fps on that row, each above R-446's, and a correction's mean square only grows with the injection covariance. Its TC 5/20 row's 20-min 9.5 fps (in the band) needs the correction without the 7.5.2 projection (at x0.3: 9.0 without it, 3.7 with it), where item 3's rows need the projection (without it item 3's 10-min correction is 218 fps). So R-446's item 5 used a covariance about 0.2 x Fig. 7.27's (its own, 7.5.3; Fig. 8.13's, withheld), not Fig. 7.27's as 8.5 says, and its late corrections do not follow from its stated tracking."
    docs: "docs/lgc-rendezvous.md#the-aborts-d-8-and-d-2-figs-817-818-740-items-4-5"
  - id: fig7_40.item5_TC_5_20_40_60.rms1
    r446: "Fig. 7.40, item 5 (abort D-2) TC 5/20/40/60, rms of correction 1"
    units: "fps"
    r446_value: 2.5
    measured: 9.417841207
    difference: 6.91784  # measured - r446_value; the check: check |ours - R-446| <= 0.375
    band: 0.941784
    noise: monte carlo
    band_why: "twice the sampling error of an rms over 200 seeded runs, rms / sqrt(2 x 200) (the total: the sum of its terms' bands)"
    run: "test_rndz_mid_fig7_40 Items/RndzMidFig7_40.Row/item5_TC_5_20_40_60; 200 draws, seeds of run_ensemble from the case file's seed 1, fig8_17_abort_d2.yaml with monte_carlo_sets(1 mr, 0.33 %) and the row's logic; recorded 2026-12-23 at main 897dbbc + this change"
    arithmetic: "double harness (lgc::rendezvous Navigator<RefArith> and MidcourseLogic on the test's two-body truth)"
    cause: "R-446's D-2 numbers that scale with the injection errors are about half ours, while its geometry numbers agree (closing velocity 336 against our 343 fps, first correction at 219 against 220 nm). Our required Delta-V (sqrt(DELU + DELV)) grows from 11 fps at 2 min to 18 fps at 10 min, not Fig. 7.41's 'extremely flat ... buildup'; R-446's 5-min and 10-min corrections (2.5, 5.7 fps) are a third of ours (9.4, 15.1). Sec. 7.5.3 says Fig. 7.41 (D-2) used 'the initial covariance matrix associated with this particular trajectory' (Fig. 8.13's, withheld from our copy); we draw and filter with Fig. 7.27's. Fig. 8.7's sigmas without correlations give 29.7 fps (ours 30.8), Fig. 7.27 without cross terms 29.3: the shape of the matrix does not close the gap; halving the errors and the prior gives 18.1. Halving the drawn errors alone (filter unchanged) gives 20.2: the first correction halves (11.0) but the later ones stay (4.5, 2.5, 2.2 against R-446's 1.7, 1.4, 0.3). They carry the uncertainty of the first correction (our sqrt(DELU) is 6 fps at 28 min), so the rest of the gap is in the navigation at D-2's long ranges (150-226 nm, the longest of any case). Traced: tools/proto/fig7_40_lincov.py (an independent linear-covariance study: two-body conics, Phi by differences of Kepler's map, a Kalman filter on range rate and two angles with two bias states, R-446's X recursion, SVC test, 180 +/- 20 deg band and linearised Lambert C*; truth and filter covariances carried jointly) reproduces Fig. 7.22's six rows with R-446's SVC times (first corrections within 0.1 fps, sums within 0.6) and Fig. 7.40 items 1-3 as the bench does (items 1-2 within 1.1 fps per correction, item 1 SVC 9 min 13.8, 23 min 7.8, 5.8; item 3's TC second corrections 1.6-2.8 fps off, as the bench's), and the bench's D-2 row with Fig. 7.27's covariance (28 min 20.6, 47 min 5.3, 63 min 2.7, 2.2; TC 10/25/40/60 15.0, 7.5, 4.9, 4.0, 2.9): no bench bug. R-446's item 5 is an inconsistency inside R-446, shown by that study: its first corrections imply an injection covariance of (0.25-0.48)^2 x Fig. 7.27's (SVC 10.2 fps: sigmas x0.45 without bias states, then at the 25-min band exit as R-446's dagger, x0.48 with them, at 31 min; TC 10-min 5.7: x0.35, x0.45 with; TC 5-min 2.5: x0.25, x0.38 with), the factor of Fig. 8.17's uncorrected miss too (12.2 nm against 21.4 for Fig. 7.27's errors, 0.57), but its later corrections are below what Fig. 7.27's tracking gives at D-2's ranges under any injection covariance tried: with almost none (sigmas x0.05) the TC 10/25/40/60 row's 60-min and 25 nm corrections are still 1.2-1.3 and 1.6-1.7 fps (R-446 0.6 and 1.2); of 150 random covariance shapes, those giving its 10-min 5.7 fps leave at least 1.3 and 1.7; with the filter on Fig. 7.27's matrix (8.5: Fig. 8.17 'used the standard LEM ascent injection matrix') the tracking alone, with no injection error, gives 5.4, 6.5, 3.7, 3.7, 2.8 fps on that row, each above R-446's, and a correction's mean square only grows with the injection covariance. Its TC 5/20 row's 20-min 9.5 fps (in the band) needs the correction without the 7.5.2 projection (at x0.3: 9.0 without it, 3.7 with it), where item 3's rows need the projection (without it item 3's 10-min correction is 218 fps). So R-446's item 5 used a covariance about 0.2 x Fig. 7.27's (its own, 7.5.3; Fig. 8.13's, withheld), not Fig. 7.27's as 8.5 says, and its late corrections do not follow from its stated tracking."
    docs: "docs/lgc-rendezvous.md#the-aborts-d-8-and-d-2-figs-817-818-740-items-4-5"
  - id: fig7_40.item5_TC_5_20_40_60.rms3
    r446: "Fig. 7.40, item 5 (abort D-2) TC 5/20/40/60, rms of correction 3"
    units: "fps"
    r446_value: 2.8
    measured: 7.163841126
    difference: 4.36384  # measured - r446_value; the check: check |ours - R-446| <= 0.42
    band: 0.716384
    noise: monte carlo
    band_why: "twice the sampling error of an rms over 200 seeded runs, rms / sqrt(2 x 200) (the total: the sum of its terms' bands)"
    run: "test_rndz_mid_fig7_40 Items/RndzMidFig7_40.Row/item5_TC_5_20_40_60; 200 draws, seeds of run_ensemble from the case file's seed 1, fig8_17_abort_d2.yaml with monte_carlo_sets(1 mr, 0.33 %) and the row's logic; recorded 2026-12-23 at main 897dbbc + this change"
    arithmetic: "double harness (lgc::rendezvous Navigator<RefArith> and MidcourseLogic on the test's two-body truth)"
    cause: "R-446's D-2 numbers that scale with the injection errors are about half ours, while its geometry numbers agree (closing velocity 336 against our 343 fps, first correction at 219 against 220 nm). Our required Delta-V (sqrt(DELU + DELV)) grows from 11 fps at 2 min to 18 fps at 10 min, not Fig. 7.41's 'extremely flat ... buildup'; R-446's 5-min and 10-min corrections (2.5, 5.7 fps) are a third of ours (9.4, 15.1). Sec. 7.5.3 says Fig. 7.41 (D-2) used 'the initial covariance matrix associated with this particular trajectory' (Fig. 8.13's, withheld from our copy); we draw and filter with Fig. 7.27's. Fig. 8.7's sigmas without correlations give 29.7 fps (ours 30.8), Fig. 7.27 without cross terms 29.3: the shape of the matrix does not close the gap; halving the errors and the prior gives 18.1. Halving the drawn errors alone (filter unchanged) gives 20.2: the first correction halves (11.0) but the later ones stay (4.5, 2.5, 2.2 against R-446's 1.7, 1.4, 0.3). They carry the uncertainty of the first correction (our sqrt(DELU) is 6 fps at 28 min), so the rest of the gap is in the navigation at D-2's long ranges (150-226 nm, the longest of any case). Traced: tools/proto/fig7_40_lincov.py (an independent linear-covariance study: two-body conics, Phi by differences of Kepler's map, a Kalman filter on range rate and two angles with two bias states, R-446's X recursion, SVC test, 180 +/- 20 deg band and linearised Lambert C*; truth and filter covariances carried jointly) reproduces Fig. 7.22's six rows with R-446's SVC times (first corrections within 0.1 fps, sums within 0.6) and Fig. 7.40 items 1-3 as the bench does (items 1-2 within 1.1 fps per correction, item 1 SVC 9 min 13.8, 23 min 7.8, 5.8; item 3's TC second corrections 1.6-2.8 fps off, as the bench's), and the bench's D-2 row with Fig. 7.27's covariance (28 min 20.6, 47 min 5.3, 63 min 2.7, 2.2; TC 10/25/40/60 15.0, 7.5, 4.9, 4.0, 2.9): no bench bug. R-446's item 5 is an inconsistency inside R-446, shown by that study: its first corrections imply an injection covariance of (0.25-0.48)^2 x Fig. 7.27's (SVC 10.2 fps: sigmas x0.45 without bias states, then at the 25-min band exit as R-446's dagger, x0.48 with them, at 31 min; TC 10-min 5.7: x0.35, x0.45 with; TC 5-min 2.5: x0.25, x0.38 with), the factor of Fig. 8.17's uncorrected miss too (12.2 nm against 21.4 for Fig. 7.27's errors, 0.57), but its later corrections are below what Fig. 7.27's tracking gives at D-2's ranges under any injection covariance tried: with almost none (sigmas x0.05) the TC 10/25/40/60 row's 60-min and 25 nm corrections are still 1.2-1.3 and 1.6-1.7 fps (R-446 0.6 and 1.2); of 150 random covariance shapes, those giving its 10-min 5.7 fps leave at least 1.3 and 1.7; with the filter on Fig. 7.27's matrix (8.5: Fig. 8.17 'used the standard LEM ascent injection matrix') the tracking alone, with no injection error, gives 5.4, 6.5, 3.7, 3.7, 2.8 fps on that row, each above R-446's, and a correction's mean square only grows with the injection covariance. Its TC 5/20 row's 20-min 9.5 fps (in the band) needs the correction without the 7.5.2 projection (at x0.3: 9.0 without it, 3.7 with it), where item 3's rows need the projection (without it item 3's 10-min correction is 218 fps). So R-446's item 5 used a covariance about 0.2 x Fig. 7.27's (its own, 7.5.3; Fig. 8.13's, withheld), not Fig. 7.27's as 8.5 says, and its late corrections do not follow from its stated tracking."
    docs: "docs/lgc-rendezvous.md#the-aborts-d-8-and-d-2-figs-817-818-740-items-4-5"
  - id: fig7_40.item5_TC_5_20_40_60.rms4
    r446: "Fig. 7.40, item 5 (abort D-2) TC 5/20/40/60, rms of correction 4"
    units: "fps"
    r446_value: 0.5
    measured: 3.872818774
    difference: 3.37282  # measured - r446_value; the check: check |ours - R-446| <= 0.075
    band: 0.387282
    noise: monte carlo
    band_why: "twice the sampling error of an rms over 200 seeded runs, rms / sqrt(2 x 200) (the total: the sum of its terms' bands)"
    run: "test_rndz_mid_fig7_40 Items/RndzMidFig7_40.Row/item5_TC_5_20_40_60; 200 draws, seeds of run_ensemble from the case file's seed 1, fig8_17_abort_d2.yaml with monte_carlo_sets(1 mr, 0.33 %) and the row's logic; recorded 2026-12-23 at main 897dbbc + this change"
    arithmetic: "double harness (lgc::rendezvous Navigator<RefArith> and MidcourseLogic on the test's two-body truth)"
    cause: "R-446's D-2 numbers that scale with the injection errors are about half ours, while its geometry numbers agree (closing velocity 336 against our 343 fps, first correction at 219 against 220 nm). Our required Delta-V (sqrt(DELU + DELV)) grows from 11 fps at 2 min to 18 fps at 10 min, not Fig. 7.41's 'extremely flat ... buildup'; R-446's 5-min and 10-min corrections (2.5, 5.7 fps) are a third of ours (9.4, 15.1). Sec. 7.5.3 says Fig. 7.41 (D-2) used 'the initial covariance matrix associated with this particular trajectory' (Fig. 8.13's, withheld from our copy); we draw and filter with Fig. 7.27's. Fig. 8.7's sigmas without correlations give 29.7 fps (ours 30.8), Fig. 7.27 without cross terms 29.3: the shape of the matrix does not close the gap; halving the errors and the prior gives 18.1. Halving the drawn errors alone (filter unchanged) gives 20.2: the first correction halves (11.0) but the later ones stay (4.5, 2.5, 2.2 against R-446's 1.7, 1.4, 0.3). They carry the uncertainty of the first correction (our sqrt(DELU) is 6 fps at 28 min), so the rest of the gap is in the navigation at D-2's long ranges (150-226 nm, the longest of any case). Traced: tools/proto/fig7_40_lincov.py (an independent linear-covariance study: two-body conics, Phi by differences of Kepler's map, a Kalman filter on range rate and two angles with two bias states, R-446's X recursion, SVC test, 180 +/- 20 deg band and linearised Lambert C*; truth and filter covariances carried jointly) reproduces Fig. 7.22's six rows with R-446's SVC times (first corrections within 0.1 fps, sums within 0.6) and Fig. 7.40 items 1-3 as the bench does (items 1-2 within 1.1 fps per correction, item 1 SVC 9 min 13.8, 23 min 7.8, 5.8; item 3's TC second corrections 1.6-2.8 fps off, as the bench's), and the bench's D-2 row with Fig. 7.27's covariance (28 min 20.6, 47 min 5.3, 63 min 2.7, 2.2; TC 10/25/40/60 15.0, 7.5, 4.9, 4.0, 2.9): no bench bug. R-446's item 5 is an inconsistency inside R-446, shown by that study: its first corrections imply an injection covariance of (0.25-0.48)^2 x Fig. 7.27's (SVC 10.2 fps: sigmas x0.45 without bias states, then at the 25-min band exit as R-446's dagger, x0.48 with them, at 31 min; TC 10-min 5.7: x0.35, x0.45 with; TC 5-min 2.5: x0.25, x0.38 with), the factor of Fig. 8.17's uncorrected miss too (12.2 nm against 21.4 for Fig. 7.27's errors, 0.57), but its later corrections are below what Fig. 7.27's tracking gives at D-2's ranges under any injection covariance tried: with almost none (sigmas x0.05) the TC 10/25/40/60 row's 60-min and 25 nm corrections are still 1.2-1.3 and 1.6-1.7 fps (R-446 0.6 and 1.2); of 150 random covariance shapes, those giving its 10-min 5.7 fps leave at least 1.3 and 1.7; with the filter on Fig. 7.27's matrix (8.5: Fig. 8.17 'used the standard LEM ascent injection matrix') the tracking alone, with no injection error, gives 5.4, 6.5, 3.7, 3.7, 2.8 fps on that row, each above R-446's, and a correction's mean square only grows with the injection covariance. Its TC 5/20 row's 20-min 9.5 fps (in the band) needs the correction without the 7.5.2 projection (at x0.3: 9.0 without it, 3.7 with it), where item 3's rows need the projection (without it item 3's 10-min correction is 218 fps). So R-446's item 5 used a covariance about 0.2 x Fig. 7.27's (its own, 7.5.3; Fig. 8.13's, withheld), not Fig. 7.27's as 8.5 says, and its late corrections do not follow from its stated tracking."
    docs: "docs/lgc-rendezvous.md#the-aborts-d-8-and-d-2-figs-817-818-740-items-4-5"
  - id: fig7_40.item5_TC_5_20_40_60.rms5
    r446: "Fig. 7.40, item 5 (abort D-2) TC 5/20/40/60, rms of correction 5"
    units: "fps"
    r446_value: 1.2
    measured: 3.099763046
    difference: 1.89976  # measured - r446_value; the check: check |ours - R-446| <= 0.18
    band: 0.309976
    noise: monte carlo
    band_why: "twice the sampling error of an rms over 200 seeded runs, rms / sqrt(2 x 200) (the total: the sum of its terms' bands)"
    run: "test_rndz_mid_fig7_40 Items/RndzMidFig7_40.Row/item5_TC_5_20_40_60; 200 draws, seeds of run_ensemble from the case file's seed 1, fig8_17_abort_d2.yaml with monte_carlo_sets(1 mr, 0.33 %) and the row's logic; recorded 2026-12-23 at main 897dbbc + this change"
    arithmetic: "double harness (lgc::rendezvous Navigator<RefArith> and MidcourseLogic on the test's two-body truth)"
    cause: "R-446's D-2 numbers that scale with the injection errors are about half ours, while its geometry numbers agree (closing velocity 336 against our 343 fps, first correction at 219 against 220 nm). Our required Delta-V (sqrt(DELU + DELV)) grows from 11 fps at 2 min to 18 fps at 10 min, not Fig. 7.41's 'extremely flat ... buildup'; R-446's 5-min and 10-min corrections (2.5, 5.7 fps) are a third of ours (9.4, 15.1). Sec. 7.5.3 says Fig. 7.41 (D-2) used 'the initial covariance matrix associated with this particular trajectory' (Fig. 8.13's, withheld from our copy); we draw and filter with Fig. 7.27's. Fig. 8.7's sigmas without correlations give 29.7 fps (ours 30.8), Fig. 7.27 without cross terms 29.3: the shape of the matrix does not close the gap; halving the errors and the prior gives 18.1. Halving the drawn errors alone (filter unchanged) gives 20.2: the first correction halves (11.0) but the later ones stay (4.5, 2.5, 2.2 against R-446's 1.7, 1.4, 0.3). They carry the uncertainty of the first correction (our sqrt(DELU) is 6 fps at 28 min), so the rest of the gap is in the navigation at D-2's long ranges (150-226 nm, the longest of any case). Traced: tools/proto/fig7_40_lincov.py (an independent linear-covariance study: two-body conics, Phi by differences of Kepler's map, a Kalman filter on range rate and two angles with two bias states, R-446's X recursion, SVC test, 180 +/- 20 deg band and linearised Lambert C*; truth and filter covariances carried jointly) reproduces Fig. 7.22's six rows with R-446's SVC times (first corrections within 0.1 fps, sums within 0.6) and Fig. 7.40 items 1-3 as the bench does (items 1-2 within 1.1 fps per correction, item 1 SVC 9 min 13.8, 23 min 7.8, 5.8; item 3's TC second corrections 1.6-2.8 fps off, as the bench's), and the bench's D-2 row with Fig. 7.27's covariance (28 min 20.6, 47 min 5.3, 63 min 2.7, 2.2; TC 10/25/40/60 15.0, 7.5, 4.9, 4.0, 2.9): no bench bug. R-446's item 5 is an inconsistency inside R-446, shown by that study: its first corrections imply an injection covariance of (0.25-0.48)^2 x Fig. 7.27's (SVC 10.2 fps: sigmas x0.45 without bias states, then at the 25-min band exit as R-446's dagger, x0.48 with them, at 31 min; TC 10-min 5.7: x0.35, x0.45 with; TC 5-min 2.5: x0.25, x0.38 with), the factor of Fig. 8.17's uncorrected miss too (12.2 nm against 21.4 for Fig. 7.27's errors, 0.57), but its later corrections are below what Fig. 7.27's tracking gives at D-2's ranges under any injection covariance tried: with almost none (sigmas x0.05) the TC 10/25/40/60 row's 60-min and 25 nm corrections are still 1.2-1.3 and 1.6-1.7 fps (R-446 0.6 and 1.2); of 150 random covariance shapes, those giving its 10-min 5.7 fps leave at least 1.3 and 1.7; with the filter on Fig. 7.27's matrix (8.5: Fig. 8.17 'used the standard LEM ascent injection matrix') the tracking alone, with no injection error, gives 5.4, 6.5, 3.7, 3.7, 2.8 fps on that row, each above R-446's, and a correction's mean square only grows with the injection covariance. Its TC 5/20 row's 20-min 9.5 fps (in the band) needs the correction without the 7.5.2 projection (at x0.3: 9.0 without it, 3.7 with it), where item 3's rows need the projection (without it item 3's 10-min correction is 218 fps). So R-446's item 5 used a covariance about 0.2 x Fig. 7.27's (its own, 7.5.3; Fig. 8.13's, withheld), not Fig. 7.27's as 8.5 says, and its late corrections do not follow from its stated tracking."
    docs: "docs/lgc-rendezvous.md#the-aborts-d-8-and-d-2-figs-817-818-740-items-4-5"
  - id: fig7_40.item5_TC_5_20_40_60.total_rms
    r446: "Fig. 7.40, item 5 (abort D-2) TC 5/20/40/60, total rms Delta-V"
    units: "fps"
    r446_value: 16.5
    measured: 33.56720031
    difference: 17.0672  # measured - r446_value; the check: check |ours - R-446| <= 1.65
    band: 3.35672
    noise: monte carlo
    band_why: "twice the sampling error of an rms over 200 seeded runs, rms / sqrt(2 x 200) (the total: the sum of its terms' bands)"
    run: "test_rndz_mid_fig7_40 Items/RndzMidFig7_40.Row/item5_TC_5_20_40_60; 200 draws, seeds of run_ensemble from the case file's seed 1, fig8_17_abort_d2.yaml with monte_carlo_sets(1 mr, 0.33 %) and the row's logic; recorded 2026-12-23 at main 897dbbc + this change"
    arithmetic: "double harness (lgc::rendezvous Navigator<RefArith> and MidcourseLogic on the test's two-body truth)"
    cause: "R-446's D-2 numbers that scale with the injection errors are about half ours, while its geometry numbers agree (closing velocity 336 against our 343 fps, first correction at 219 against 220 nm). Our required Delta-V (sqrt(DELU + DELV)) grows from 11 fps at 2 min to 18 fps at 10 min, not Fig. 7.41's 'extremely flat ... buildup'; R-446's 5-min and 10-min corrections (2.5, 5.7 fps) are a third of ours (9.4, 15.1). Sec. 7.5.3 says Fig. 7.41 (D-2) used 'the initial covariance matrix associated with this particular trajectory' (Fig. 8.13's, withheld from our copy); we draw and filter with Fig. 7.27's. Fig. 8.7's sigmas without correlations give 29.7 fps (ours 30.8), Fig. 7.27 without cross terms 29.3: the shape of the matrix does not close the gap; halving the errors and the prior gives 18.1. Halving the drawn errors alone (filter unchanged) gives 20.2: the first correction halves (11.0) but the later ones stay (4.5, 2.5, 2.2 against R-446's 1.7, 1.4, 0.3). They carry the uncertainty of the first correction (our sqrt(DELU) is 6 fps at 28 min), so the rest of the gap is in the navigation at D-2's long ranges (150-226 nm, the longest of any case). Traced: tools/proto/fig7_40_lincov.py (an independent linear-covariance study: two-body conics, Phi by differences of Kepler's map, a Kalman filter on range rate and two angles with two bias states, R-446's X recursion, SVC test, 180 +/- 20 deg band and linearised Lambert C*; truth and filter covariances carried jointly) reproduces Fig. 7.22's six rows with R-446's SVC times (first corrections within 0.1 fps, sums within 0.6) and Fig. 7.40 items 1-3 as the bench does (items 1-2 within 1.1 fps per correction, item 1 SVC 9 min 13.8, 23 min 7.8, 5.8; item 3's TC second corrections 1.6-2.8 fps off, as the bench's), and the bench's D-2 row with Fig. 7.27's covariance (28 min 20.6, 47 min 5.3, 63 min 2.7, 2.2; TC 10/25/40/60 15.0, 7.5, 4.9, 4.0, 2.9): no bench bug. R-446's item 5 is an inconsistency inside R-446, shown by that study: its first corrections imply an injection covariance of (0.25-0.48)^2 x Fig. 7.27's (SVC 10.2 fps: sigmas x0.45 without bias states, then at the 25-min band exit as R-446's dagger, x0.48 with them, at 31 min; TC 10-min 5.7: x0.35, x0.45 with; TC 5-min 2.5: x0.25, x0.38 with), the factor of Fig. 8.17's uncorrected miss too (12.2 nm against 21.4 for Fig. 7.27's errors, 0.57), but its later corrections are below what Fig. 7.27's tracking gives at D-2's ranges under any injection covariance tried: with almost none (sigmas x0.05) the TC 10/25/40/60 row's 60-min and 25 nm corrections are still 1.2-1.3 and 1.6-1.7 fps (R-446 0.6 and 1.2); of 150 random covariance shapes, those giving its 10-min 5.7 fps leave at least 1.3 and 1.7; with the filter on Fig. 7.27's matrix (8.5: Fig. 8.17 'used the standard LEM ascent injection matrix') the tracking alone, with no injection error, gives 5.4, 6.5, 3.7, 3.7, 2.8 fps on that row, each above R-446's, and a correction's mean square only grows with the injection covariance. Its TC 5/20 row's 20-min 9.5 fps (in the band) needs the correction without the 7.5.2 projection (at x0.3: 9.0 without it, 3.7 with it), where item 3's rows need the projection (without it item 3's 10-min correction is 218 fps). So R-446's item 5 used a covariance about 0.2 x Fig. 7.27's (its own, 7.5.3; Fig. 8.13's, withheld), not Fig. 7.27's as 8.5 says, and its late corrections do not follow from its stated tracking."
    docs: "docs/lgc-rendezvous.md#the-aborts-d-8-and-d-2-figs-817-818-740-items-4-5"
  - id: fig7_43.aim_shift_literal
    r446: "Fig. 7.43 / 7.6.2, aim point 'shifted a total of 22.4 degrees', read as the angle to the last aim point"
    units: "deg"
    r446_value: 22.4
    measured: 27.56947697
    difference: 5.16948  # measured - r446_value; the check: check |ours - R-446| <= 1
    band: 2.8e-05
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value, far above a compiler's reordering (~1e-12), far below any model change"
    run: "test_rndz_term_fig7_43 RndzTermFig743.LastAimPointShiftLiteralReading; no random draw; recorded 2026-12-22 at main 63f4b49 + this change (the same value at 0db9072); moved 2026-12-24 on r446causes: the harness's coast now starts from the one I0 geometry (tools/ground/ascent_case: R'_LEM I0 off the CSM plane, t_FF from the along-track angle), I0 solved for the same 5 nm range rate, turned into the LEM-plane frame"
    arithmetic: "double harness (lgc::rendezvous::terminal on the truth simulation, perfect navigation)"
    cause: "R-446's 22.4 deg is the CSM's travel from T_A to the end of the phase (reproduced, test FixedScheduleDeltaV). Read literally, as the angle to the last aim point R_CM(T'_A), it is 304 s past the last thrust point and ~100 s past 500 ft, hence about 5 deg more."
    docs: "docs/lgc-rendezvous.md#readings-and-findings (Terminal phase)"
  - id: fig7_43.duration_explicit
    r446: "Fig. 7.43, duration of the terminal phase (5 nm to 500 ft) flown with explicit guidance"
    units: "s"
    r446_value: 671.2
    measured: 763.8268748
    difference: 92.6269  # measured - r446_value; the check: check |ours - R-446| <= 20
    band: 0.00076
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value, far above a compiler's reordering (~1e-12), far below any model change"
    run: "test_rndz_term_fig7_43 RndzTermFig743.FixedScheduleExplicitGuidance; no random draw; recorded 2026-12-22 at main 63f4b49 + this change (the same value at 0db9072); re-recorded 2026-12-24 on p20merge (issue 13): the thrust points found a cycle ahead (BurnConfig::thrust_point_ahead), the aim point from the states carried to the next PIPTIME by Average-G; moved 2026-12-24 on r446causes: the harness's coast now starts from the one I0 geometry (tools/ground/ascent_case: R'_LEM I0 off the CSM plane, t_FF from the along-track angle), I0 solved for the same 5 nm range rate, turned into the LEM-plane frame"
    arithmetic: "double harness (lgc::rendezvous::terminal on the truth simulation, perfect navigation)"
    cause: "Explicit guidance (7.6.1) arrives at T'_A and leaves each finite burn slower than Rdot_d, so the phase lasts about 90 s longer; R-446's timeline is that of Delta-V-hat applied as measured (7.2.4.2), which test FixedScheduleDeltaV reproduces."
    docs: "docs/lgc-rendezvous.md#readings-and-findings (Terminal phase)"
  - id: fig7_45.case1_burn
    r446: "Fig. 7.45, case 1, ascent-engine burn time"
    units: "s"
    r446_value: 8.9
    measured: 8.647266948
    difference: -0.252733  # measured - r446_value; the check: check |ours - R-446| <= 0.15
    band: 8.6e-06
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value, far above a compiler's reordering (~1e-12), far below any model change"
    run: "test_rndz_term_fig7_45 RndzTermFig745.Case1BurnTimeAgainstR446; no random draw; recorded 2026-12-22 at main 63f4b49 + this change (the same value at 0db9072); moved 2026-12-24 on r446causes: the harness's coast now starts from the one I0 geometry (tools/ground/ascent_case: R'_LEM I0 off the CSM plane, t_FF from the along-track angle), I0 solved for the same 5 nm range rate, turned into the LEM-plane frame"
    arithmetic: "double harness (lgc::rendezvous::terminal on the truth simulation)"
    cause: "R-446's 8.9 s is 0.28 s above the rocket equation for its own 4480 lb, 3500 lbf, Isp 306 s and 219 fps (8.62 s); ours is that."
    docs: "docs/lgc-rendezvous.md#readings-and-findings (Terminal phase)"
  - id: fig7_45.case3_coast
    r446: "Fig. 7.45, case 3, coast B to E (reorientation 90 deg)"
    units: "s"
    r446_value: 15
    measured: 11.28361015
    difference: -3.71639  # measured - r446_value; the check: check |ours - R-446| <= 2
    band: 1.1e-05
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value, far above a compiler's reordering (~1e-12), far below any model change"
    run: "test_rndz_term_fig7_45 RndzTermFig745.Case3ReorientationCoastAgainstR446; no random draw; recorded 2026-12-22 at main 63f4b49 (11.29197619, the same at 0db9072); re-recorded 2026-12-24 on branch p20term (issue 13): the ascent engine's stop at -200 fps is now set as a cutoff is, at the first cycle that predicts it within cutoff_window_s (3 s) rather than within the 2 s cycle, so the LGC sets it before it is due; predicted from that earlier cycle's d(Rdot)/dt the stop comes 8 ms earlier and the coast B-E is 0.0083 s shorter; moved 2026-12-24 on r446causes: the harness's coast now starts from the one I0 geometry (tools/ground/ascent_case: R'_LEM I0 off the CSM plane, t_FF from the along-track angle), I0 solved for the same 5 nm range rate, turned into the LEM-plane frame"
    arithmetic: "double harness (lgc::rendezvous::terminal on the truth simulation)"
    cause: "A kinematic 10 deg/s slew (the truth simulation's rate limit) turns 90 deg in 9 s, plus the wait for the next 2 s guidance cycle; R-446's 15 s implies a slower turn or a settling time it does not state."
    docs: "docs/lgc-rendezvous.md#readings-and-findings (Terminal phase)"
  - id: fig8_17.corrections
    r446: "Sec. 8.5 / Fig. 8.17 (D-2), number of midcourse corrections (3)"
    units: "count"
    r446_value: 3
    measured: 4
    difference: 1  # measured - r446_value; the check: check |ours - R-446| <= 0
    band: 0
    noise: deterministic
    band_why: "a count (or a yes/no) from seeded runs: integers use band 0"
    run: "test_rndz_mid_abort Fig8_17_8_18/RndzMidAbortSingle.Trajectory/D2; 100 draws of radar noise and pointing with the file's fixed injection errors, fig8_17_abort_d2.yaml; recorded 2026-12-23 at main 897dbbc + this change"
    arithmetic: "double harness (lgc::rendezvous Navigator<RefArith> and MidcourseLogic on the test's two-body truth)"
    cause: "Fig. 8.17's injection errors are not in our copy ('similar to those in Fig. 8.13 when a positive sign is chosen for all components'; Fig. 8.13's numbers withheld); we use Fig. 8.7's 1-sigma values (the 150 s abort of the Hohmann landing), all positive, on the local axes of the ascent cases. They give an uncorrected miss of 24.2 nm against R-446's 12.2 and a first correction of 32 fps, so the total is 40 fps against 17.3 (Fig. 7.27's errors give 21.4 nm and 38 fps). The count: R-446's three corrections end at 105 nm, so its count leaves out the 25 nm correction; ours has three SVC corrections too, the third at 79 nm (63 min), plus the 25 nm one. The geometry agrees: first correction at 220 nm against 219. Same D-2 factor of about 2 as Fig. 7.40 item 5."
    docs: "docs/lgc-rendezvous.md#the-aborts-d-8-and-d-2-figs-817-818-740-items-4-5"
  - id: fig8_17.first_range
    r446: "Sec. 8.5 / Fig. 8.17 (D-2), range of the first correction (219 nm)"
    units: "nm"
    r446_value: 219
    measured: 220.2622173
    difference: 1.26222  # measured - r446_value; the check: check |ours - R-446| <= 0.8052487483
    band: 0.805
    noise: monte carlo
    band_why: "the median range at an SVC correction moves with its time, which a redraw moves by at most one mark: the range closed in 60 s there"
    run: "test_rndz_mid_abort Fig8_17_8_18/RndzMidAbortSingle.Trajectory/D2; 100 draws of radar noise and pointing with the file's fixed injection errors, fig8_17_abort_d2.yaml; recorded 2026-12-23 at main 897dbbc + this change"
    arithmetic: "double harness (lgc::rendezvous Navigator<RefArith> and MidcourseLogic on the test's two-body truth)"
    cause: "Fig. 8.17's injection errors are not in our copy ('similar to those in Fig. 8.13 when a positive sign is chosen for all components'; Fig. 8.13's numbers withheld); we use Fig. 8.7's 1-sigma values (the 150 s abort of the Hohmann landing), all positive, on the local axes of the ascent cases. They give an uncorrected miss of 24.2 nm against R-446's 12.2 and a first correction of 32 fps, so the total is 40 fps against 17.3 (Fig. 7.27's errors give 21.4 nm and 38 fps). The count: R-446's three corrections end at 105 nm, so its count leaves out the 25 nm correction; ours has three SVC corrections too, the third at 79 nm (63 min), plus the 25 nm one. The geometry agrees: first correction at 220 nm against 219. Same D-2 factor of about 2 as Fig. 7.40 item 5."
    docs: "docs/lgc-rendezvous.md#the-aborts-d-8-and-d-2-figs-817-818-740-items-4-5"
  - id: fig8_17.last_range
    r446: "Sec. 8.5 / Fig. 8.17 (D-2), range of the third correction (105 nm)"
    units: "nm"
    r446_value: 105
    measured: 79.3810254
    difference: -25.619  # measured - r446_value; the check: check |ours - R-446| <= 5.035791595
    band: 5.036
    noise: monte carlo
    band_why: "the median range at an SVC correction moves with its time, which a redraw moves by at most one mark: the range closed in 60 s there"
    run: "test_rndz_mid_abort Fig8_17_8_18/RndzMidAbortSingle.Trajectory/D2; 100 draws of radar noise and pointing with the file's fixed injection errors, fig8_17_abort_d2.yaml; recorded 2026-12-23 at main 897dbbc + this change"
    arithmetic: "double harness (lgc::rendezvous Navigator<RefArith> and MidcourseLogic on the test's two-body truth)"
    cause: "Fig. 8.17's injection errors are not in our copy ('similar to those in Fig. 8.13 when a positive sign is chosen for all components'; Fig. 8.13's numbers withheld); we use Fig. 8.7's 1-sigma values (the 150 s abort of the Hohmann landing), all positive, on the local axes of the ascent cases. They give an uncorrected miss of 24.2 nm against R-446's 12.2 and a first correction of 32 fps, so the total is 40 fps against 17.3 (Fig. 7.27's errors give 21.4 nm and 38 fps). The count: R-446's three corrections end at 105 nm, so its count leaves out the 25 nm correction; ours has three SVC corrections too, the third at 79 nm (63 min), plus the 25 nm one. The geometry agrees: first correction at 220 nm against 219. Same D-2 factor of about 2 as Fig. 7.40 item 5."
    docs: "docs/lgc-rendezvous.md#the-aborts-d-8-and-d-2-figs-817-818-740-items-4-5"
  - id: fig8_17.total_dv
    r446: "Sec. 8.5 / Fig. 8.17 (D-2), total midcourse Delta-V (17.3 fps)"
    units: "fps"
    r446_value: 17.3
    measured: 39.96984619
    difference: 22.6698  # measured - r446_value; the check: check R-446 inside our interval 35.46115209 .. 46.04553084
    band: 0.677
    noise: monte carlo
    band_why: "twice the sampling error of a median of 100 runs, 1.2533 sd / sqrt(100), sd = (q97.5 - q2.5) / 3.92"
    run: "test_rndz_mid_abort Fig8_17_8_18/RndzMidAbortSingle.Trajectory/D2; 100 draws of radar noise and pointing with the file's fixed injection errors, fig8_17_abort_d2.yaml; recorded 2026-12-23 at main 897dbbc + this change"
    arithmetic: "double harness (lgc::rendezvous Navigator<RefArith> and MidcourseLogic on the test's two-body truth)"
    cause: "Fig. 8.17's injection errors are not in our copy ('similar to those in Fig. 8.13 when a positive sign is chosen for all components'; Fig. 8.13's numbers withheld); we use Fig. 8.7's 1-sigma values (the 150 s abort of the Hohmann landing), all positive, on the local axes of the ascent cases. They give an uncorrected miss of 24.2 nm against R-446's 12.2 and a first correction of 32 fps, so the total is 40 fps against 17.3 (Fig. 7.27's errors give 21.4 nm and 38 fps). The count: R-446's three corrections end at 105 nm, so its count leaves out the 25 nm correction; ours has three SVC corrections too, the third at 79 nm (63 min), plus the 25 nm one. The geometry agrees: first correction at 220 nm against 219. Same D-2 factor of about 2 as Fig. 7.40 item 5."
    docs: "docs/lgc-rendezvous.md#the-aborts-d-8-and-d-2-figs-817-818-740-items-4-5"
  - id: fig8_17.uncorrected_miss
    r446: "Sec. 8.5 / Fig. 8.17 (D-2), uncorrected closest approach (12.2 nm)"
    units: "nm"
    r446_value: 12.2
    measured: 24.21376182
    difference: 12.0138  # measured - r446_value; the check: check |ours - R-446| <= 1.22
    band: 2.4e-05
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value, far above a compiler's reordering (~1e-12), far below any model change"
    run: "test_rndz_mid_abort Fig8_17_8_18/RndzMidAbortSingle.Trajectory/D2; 100 draws of radar noise and pointing with the file's fixed injection errors, fig8_17_abort_d2.yaml; recorded 2026-12-23 at main 897dbbc + this change"
    arithmetic: "double harness (lgc::rendezvous Navigator<RefArith> and MidcourseLogic on the test's two-body truth)"
    cause: "Fig. 8.17's injection errors are not in our copy ('similar to those in Fig. 8.13 when a positive sign is chosen for all components'; Fig. 8.13's numbers withheld); we use Fig. 8.7's 1-sigma values (the 150 s abort of the Hohmann landing), all positive, on the local axes of the ascent cases. They give an uncorrected miss of 24.2 nm against R-446's 12.2 and a first correction of 32 fps, so the total is 40 fps against 17.3 (Fig. 7.27's errors give 21.4 nm and 38 fps). The count: R-446's three corrections end at 105 nm, so its count leaves out the 25 nm correction; ours has three SVC corrections too, the third at 79 nm (63 min), plus the 25 nm one. The geometry agrees: first correction at 220 nm against 219. Same D-2 factor of about 2 as Fig. 7.40 item 5."
    docs: "docs/lgc-rendezvous.md#the-aborts-d-8-and-d-2-figs-817-818-740-items-4-5"
  - id: fig8_18.corrections
    r446: "Sec. 8.5 / Fig. 8.18 (D-8), number of midcourse corrections (4)"
    units: "count"
    r446_value: 4
    measured: 3
    difference: -1  # measured - r446_value; the check: check |ours - R-446| <= 0
    band: 0
    noise: deterministic
    band_why: "a count (or a yes/no) from seeded runs: integers use band 0"
    run: "test_rndz_mid_abort Fig8_17_8_18/RndzMidAbortSingle.Trajectory/D8; 100 draws of radar noise and pointing with the file's fixed injection errors, fig8_18_abort_d8.yaml; recorded 2026-12-23 at main 897dbbc + this change"
    arithmetic: "double harness (lgc::rendezvous Navigator<RefArith> and MidcourseLogic on the test's two-body truth)"
    cause: "Fig. 8.18's injection errors are not in our copy ('as listed'; Fig. 8.9, the hover abort, has no numbers either). We use Fig. 7.27's standard errors, all positive (8.3.3: hover-abort injection errors 'only slightly larger than those of the ascent injection'). They give an uncorrected miss of 4.1 nm against R-446's 10.8, and two SVC corrections plus the 25 nm one (30.3 fps) against four (48.4). Fig. 8.8's errors (the 300 s abort) give 8.4 nm and 42.5 fps [37.8, 46.6]. The first correction comes at 17 min (1020 s, set by the ratio, not the band) at 117 nm; R-446's 125 nm is at about 15.5 min on our geometry. With the projection (7.5.2) nothing changes, because our first correction is not held by the band; R-446's was (8.5), so its projection saved 8 fps."
    docs: "docs/lgc-rendezvous.md#the-aborts-d-8-and-d-2-figs-817-818-740-items-4-5"
  - id: fig8_18.first_range
    r446: "Sec. 8.5 / Fig. 8.18 (D-8), range of the first correction (125 nm)"
    units: "nm"
    r446_value: 125
    measured: 117.1780156
    difference: -7.82198  # measured - r446_value; the check: check |ours - R-446| <= 5.805827206
    band: 5.806
    noise: monte carlo
    band_why: "the median range at an SVC correction moves with its time, which a redraw moves by at most one mark: the range closed in 60 s there"
    run: "test_rndz_mid_abort Fig8_17_8_18/RndzMidAbortSingle.Trajectory/D8; 100 draws of radar noise and pointing with the file's fixed injection errors, fig8_18_abort_d8.yaml; recorded 2026-12-23 at main 897dbbc + this change"
    arithmetic: "double harness (lgc::rendezvous Navigator<RefArith> and MidcourseLogic on the test's two-body truth)"
    cause: "Fig. 8.18's injection errors are not in our copy ('as listed'; Fig. 8.9, the hover abort, has no numbers either). We use Fig. 7.27's standard errors, all positive (8.3.3: hover-abort injection errors 'only slightly larger than those of the ascent injection'). They give an uncorrected miss of 4.1 nm against R-446's 10.8, and two SVC corrections plus the 25 nm one (30.3 fps) against four (48.4). Fig. 8.8's errors (the 300 s abort) give 8.4 nm and 42.5 fps [37.8, 46.6]. The first correction comes at 17 min (1020 s, set by the ratio, not the band) at 117 nm; R-446's 125 nm is at about 15.5 min on our geometry. With the projection (7.5.2) nothing changes, because our first correction is not held by the band; R-446's was (8.5), so its projection saved 8 fps."
    docs: "docs/lgc-rendezvous.md#the-aborts-d-8-and-d-2-figs-817-818-740-items-4-5"
  - id: fig8_18.projection_total_dv
    r446: "Sec. 8.5 (D-8), total with the 7.5.2 projection (40 fps)"
    units: "fps"
    r446_value: 40
    measured: 30.28006008
    difference: -9.71994  # measured - r446_value; the check: check R-446 inside our interval 26.74237986 .. 35.02353314
    band: 0.53
    noise: monte carlo
    band_why: "twice the sampling error of a median of 100 runs, 1.2533 sd / sqrt(100), sd = (q97.5 - q2.5) / 3.92"
    run: "test_rndz_mid_abort RndzMidAbortProjection.D8ReducesTo40fps; 100 draws of radar noise and pointing, fig8_18_abort_d8.yaml with midcourse.band_policy=project; recorded 2026-12-23 at main 897dbbc + this change"
    arithmetic: "double harness (lgc::rendezvous Navigator<RefArith> and MidcourseLogic on the test's two-body truth)"
    cause: "Fig. 8.18's injection errors are not in our copy ('as listed'; Fig. 8.9, the hover abort, has no numbers either). We use Fig. 7.27's standard errors, all positive (8.3.3: hover-abort injection errors 'only slightly larger than those of the ascent injection'). They give an uncorrected miss of 4.1 nm against R-446's 10.8, and two SVC corrections plus the 25 nm one (30.3 fps) against four (48.4). Fig. 8.8's errors (the 300 s abort) give 8.4 nm and 42.5 fps [37.8, 46.6]. The first correction comes at 17 min (1020 s, set by the ratio, not the band) at 117 nm; R-446's 125 nm is at about 15.5 min on our geometry. With the projection (7.5.2) nothing changes, because our first correction is not held by the band; R-446's was (8.5), so its projection saved 8 fps."
    docs: "docs/lgc-rendezvous.md#the-aborts-d-8-and-d-2-figs-817-818-740-items-4-5"
  - id: fig8_18.total_dv
    r446: "Sec. 8.5 / Fig. 8.18 (D-8), total midcourse Delta-V (48.4 fps)"
    units: "fps"
    r446_value: 48.4
    measured: 30.28006008
    difference: -18.1199  # measured - r446_value; the check: check R-446 inside our interval 26.74237986 .. 35.02353314
    band: 0.53
    noise: monte carlo
    band_why: "twice the sampling error of a median of 100 runs, 1.2533 sd / sqrt(100), sd = (q97.5 - q2.5) / 3.92"
    run: "test_rndz_mid_abort Fig8_17_8_18/RndzMidAbortSingle.Trajectory/D8; 100 draws of radar noise and pointing with the file's fixed injection errors, fig8_18_abort_d8.yaml; recorded 2026-12-23 at main 897dbbc + this change"
    arithmetic: "double harness (lgc::rendezvous Navigator<RefArith> and MidcourseLogic on the test's two-body truth)"
    cause: "Fig. 8.18's injection errors are not in our copy ('as listed'; Fig. 8.9, the hover abort, has no numbers either). We use Fig. 7.27's standard errors, all positive (8.3.3: hover-abort injection errors 'only slightly larger than those of the ascent injection'). They give an uncorrected miss of 4.1 nm against R-446's 10.8, and two SVC corrections plus the 25 nm one (30.3 fps) against four (48.4). Fig. 8.8's errors (the 300 s abort) give 8.4 nm and 42.5 fps [37.8, 46.6]. The first correction comes at 17 min (1020 s, set by the ratio, not the band) at 117 nm; R-446's 125 nm is at about 15.5 min on our geometry. With the projection (7.5.2) nothing changes, because our first correction is not held by the band; R-446's was (8.5), so its projection saved 8 fps."
    docs: "docs/lgc-rendezvous.md#the-aborts-d-8-and-d-2-figs-817-818-740-items-4-5"
  - id: fig8_18.uncorrected_miss
    r446: "Sec. 8.5 / Fig. 8.18 (D-8), uncorrected closest approach (10.8 nm)"
    units: "nm"
    r446_value: 10.8
    measured: 4.072809972
    difference: -6.72719  # measured - r446_value; the check: check |ours - R-446| <= 1.08
    band: 4.1e-06
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value, far above a compiler's reordering (~1e-12), far below any model change"
    run: "test_rndz_mid_abort Fig8_17_8_18/RndzMidAbortSingle.Trajectory/D8; 100 draws of radar noise and pointing with the file's fixed injection errors, fig8_18_abort_d8.yaml; recorded 2026-12-23 at main 897dbbc + this change"
    arithmetic: "double harness (lgc::rendezvous Navigator<RefArith> and MidcourseLogic on the test's two-body truth)"
    cause: "Fig. 8.18's injection errors are not in our copy ('as listed'; Fig. 8.9, the hover abort, has no numbers either). We use Fig. 7.27's standard errors, all positive (8.3.3: hover-abort injection errors 'only slightly larger than those of the ascent injection'). They give an uncorrected miss of 4.1 nm against R-446's 10.8, and two SVC corrections plus the 25 nm one (30.3 fps) against four (48.4). Fig. 8.8's errors (the 300 s abort) give 8.4 nm and 42.5 fps [37.8, 46.6]. The first correction comes at 17 min (1020 s, set by the ratio, not the band) at 117 nm; R-446's 125 nm is at about 15.5 min on our geometry. With the projection (7.5.2) nothing changes, because our first correction is not held by the band; R-446's was (8.5), so its projection saved 8 fps."
    docs: "docs/lgc-rendezvous.md#the-aborts-d-8-and-d-2-figs-817-818-740-items-4-5"
  - id: table5_2.case1.pos1
    r446: "Table 5.2, case 1, position RSS at the end of the first tracking sector"
    units: "ft"
    r446_value: 2650
    measured: 3512.496064
    difference: 862.496  # measured - r446_value; the check: check |ours - R-446| <= 662.5
    band: 0.0035
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value, far above a compiler's reordering (~1e-12), far below any model change"
    run: "test_surface_table5_2 Cases/Table52.RssAgainstR446/Case1Pos1; no random draw; recorded 2026-12-22 at main 63f4b49 + this change (the same value at 0db9072)"
    arithmetic: "double harness (covariance recursion of lgc::rendezvous SurfaceNavigator, site error a consider parameter)"
    cause: "The landing site's 3060 ft dX (downrange) maps one to one into the CSM's downrange error (a consider parameter; estimating the site instead changes it by under 5 %): a ~3100 ft floor under the CSM RSS that R-446's 2650-3230 ft first-sector values sit below; with dX read as crossrange the first-sector RSS is 2250-4940 ft."
    docs: "docs/lgc-rendezvous.md#surface-tracking"
  - id: table5_2.case1.vel1
    r446: "Table 5.2, case 1, velocity RSS at the end of the first tracking sector"
    units: "fps"
    r446_value: 3
    measured: 4.756090848
    difference: 1.75609  # measured - r446_value; the check: check |ours - R-446| <= 0.75
    band: 4.8e-06
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value, far above a compiler's reordering (~1e-12), far below any model change"
    run: "test_surface_table5_2 Cases/Table52.RssAgainstR446/Case1Vel1; no random draw; recorded 2026-12-22 at main 63f4b49 + this change (the same value at 0db9072)"
    arithmetic: "double harness (covariance recursion of lgc::rendezvous SurfaceNavigator, site error a consider parameter)"
    cause: "The table's initial CSM sigmas read as uncorrelated leave its 27.9 fps Y (radial) velocity to 146 s of tracking: 4.8 fps left with angles, 18-27 fps with range or range rate only. R-446's initial covariance was orbit-propagated (5.3.2) and its correlations are not printed; with corr(X, Ydot) = -0.99 case 6 gives 11,040 ft / 10.5 fps against 11,030 / 9.9."
    docs: "docs/lgc-rendezvous.md#surface-tracking"
  - id: table5_2.case2.pos1
    r446: "Table 5.2, case 2, position RSS at the end of the first tracking sector"
    units: "ft"
    r446_value: 2830
    measured: 3716.102489
    difference: 886.102  # measured - r446_value; the check: check |ours - R-446| <= 707.5
    band: 0.0037
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value, far above a compiler's reordering (~1e-12), far below any model change"
    run: "test_surface_table5_2 Cases/Table52.RssAgainstR446/Case2Pos1; no random draw; recorded 2026-12-22 at main 63f4b49 + this change (the same value at 0db9072)"
    arithmetic: "double harness (covariance recursion of lgc::rendezvous SurfaceNavigator, site error a consider parameter)"
    cause: "The landing site's 3060 ft dX (downrange) maps one to one into the CSM's downrange error (a consider parameter; estimating the site instead changes it by under 5 %): a ~3100 ft floor under the CSM RSS that R-446's 2650-3230 ft first-sector values sit below; with dX read as crossrange the first-sector RSS is 2250-4940 ft."
    docs: "docs/lgc-rendezvous.md#surface-tracking"
  - id: table5_2.case2.vel1
    r446: "Table 5.2, case 2, velocity RSS at the end of the first tracking sector"
    units: "fps"
    r446_value: 3.1
    measured: 11.76725316
    difference: 8.66725  # measured - r446_value; the check: check |ours - R-446| <= 0.775
    band: 1.2e-05
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value, far above a compiler's reordering (~1e-12), far below any model change"
    run: "test_surface_table5_2 Cases/Table52.RssAgainstR446/Case2Vel1; no random draw; recorded 2026-12-22 at main 63f4b49 + this change (the same value at 0db9072)"
    arithmetic: "double harness (covariance recursion of lgc::rendezvous SurfaceNavigator, site error a consider parameter)"
    cause: "The table's initial CSM sigmas read as uncorrelated leave its 27.9 fps Y (radial) velocity to 146 s of tracking: 4.8 fps left with angles, 18-27 fps with range or range rate only. R-446's initial covariance was orbit-propagated (5.3.2) and its correlations are not printed; with corr(X, Ydot) = -0.99 case 6 gives 11,040 ft / 10.5 fps against 11,030 / 9.9."
    docs: "docs/lgc-rendezvous.md#surface-tracking"
  - id: table5_2.case2.vel_overhead
    r446: "Table 5.2, case 2, velocity RSS overhead at launch"
    units: "fps"
    r446_value: 3.8
    measured: 12.64939634
    difference: 8.8494  # measured - r446_value; the check: check |ours - R-446| <= 0.95
    band: 1.3e-05
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value, far above a compiler's reordering (~1e-12), far below any model change"
    run: "test_surface_table5_2 Cases/Table52.RssAgainstR446/Case2VelOverhead; no random draw; recorded 2026-12-22 at main 63f4b49 + this change (the same value at 0db9072)"
    arithmetic: "double harness (covariance recursion of lgc::rendezvous SurfaceNavigator, site error a consider parameter)"
    cause: "The table's initial CSM sigmas read as uncorrelated leave its 27.9 fps Y (radial) velocity to 146 s of tracking: 4.8 fps left with angles, 18-27 fps with range or range rate only. R-446's initial covariance was orbit-propagated (5.3.2) and its correlations are not printed; with corr(X, Ydot) = -0.99 case 6 gives 11,040 ft / 10.5 fps against 11,030 / 9.9."
    docs: "docs/lgc-rendezvous.md#surface-tracking"
  - id: table5_2.case3.pos1
    r446: "Table 5.2, case 3, position RSS at the end of the first tracking sector"
    units: "ft"
    r446_value: 2650
    measured: 4699.829217
    difference: 2049.83  # measured - r446_value; the check: check |ours - R-446| <= 662.5
    band: 0.0047
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value, far above a compiler's reordering (~1e-12), far below any model change"
    run: "test_surface_table5_2 Cases/Table52.RssAgainstR446/Case3Pos1; no random draw; recorded 2026-12-22 at main 63f4b49 + this change (the same value at 0db9072)"
    arithmetic: "double harness (covariance recursion of lgc::rendezvous SurfaceNavigator, site error a consider parameter)"
    cause: "The landing site's 3060 ft dX (downrange) maps one to one into the CSM's downrange error (a consider parameter; estimating the site instead changes it by under 5 %): a ~3100 ft floor under the CSM RSS that R-446's 2650-3230 ft first-sector values sit below; with dX read as crossrange the first-sector RSS is 2250-4940 ft."
    docs: "docs/lgc-rendezvous.md#surface-tracking"
  - id: table5_2.case3.vel1
    r446: "Table 5.2, case 3, velocity RSS at the end of the first tracking sector"
    units: "fps"
    r446_value: 2.7
    measured: 21.73022635
    difference: 19.0302  # measured - r446_value; the check: check |ours - R-446| <= 0.675
    band: 2.2e-05
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value, far above a compiler's reordering (~1e-12), far below any model change"
    run: "test_surface_table5_2 Cases/Table52.RssAgainstR446/Case3Vel1; no random draw; recorded 2026-12-22 at main 63f4b49 + this change (the same value at 0db9072)"
    arithmetic: "double harness (covariance recursion of lgc::rendezvous SurfaceNavigator, site error a consider parameter)"
    cause: "The table's initial CSM sigmas read as uncorrelated leave its 27.9 fps Y (radial) velocity to 146 s of tracking: 4.8 fps left with angles, 18-27 fps with range or range rate only. R-446's initial covariance was orbit-propagated (5.3.2) and its correlations are not printed; with corr(X, Ydot) = -0.99 case 6 gives 11,040 ft / 10.5 fps against 11,030 / 9.9."
    docs: "docs/lgc-rendezvous.md#surface-tracking"
  - id: table5_2.case3.vel_overhead
    r446: "Table 5.2, case 3, velocity RSS overhead at launch"
    units: "fps"
    r446_value: 3.8
    measured: 19.91296412
    difference: 16.113  # measured - r446_value; the check: check |ours - R-446| <= 0.95
    band: 2.0e-05
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value, far above a compiler's reordering (~1e-12), far below any model change"
    run: "test_surface_table5_2 Cases/Table52.RssAgainstR446/Case3VelOverhead; no random draw; recorded 2026-12-22 at main 63f4b49 + this change (the same value at 0db9072)"
    arithmetic: "double harness (covariance recursion of lgc::rendezvous SurfaceNavigator, site error a consider parameter)"
    cause: "The table's initial CSM sigmas read as uncorrelated leave its 27.9 fps Y (radial) velocity to 146 s of tracking: 4.8 fps left with angles, 18-27 fps with range or range rate only. R-446's initial covariance was orbit-propagated (5.3.2) and its correlations are not printed; with corr(X, Ydot) = -0.99 case 6 gives 11,040 ft / 10.5 fps against 11,030 / 9.9."
    docs: "docs/lgc-rendezvous.md#surface-tracking"
  - id: table5_2.case4.pos1
    r446: "Table 5.2, case 4, position RSS at the end of the first tracking sector"
    units: "ft"
    r446_value: 3230
    measured: 5629.361014
    difference: 2399.36  # measured - r446_value; the check: check |ours - R-446| <= 807.5
    band: 0.0056
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value, far above a compiler's reordering (~1e-12), far below any model change"
    run: "test_surface_table5_2 Cases/Table52.RssAgainstR446/Case4Pos1; no random draw; recorded 2026-12-22 at main 63f4b49 + this change (the same value at 0db9072)"
    arithmetic: "double harness (covariance recursion of lgc::rendezvous SurfaceNavigator, site error a consider parameter)"
    cause: "The landing site's 3060 ft dX (downrange) maps one to one into the CSM's downrange error (a consider parameter; estimating the site instead changes it by under 5 %): a ~3100 ft floor under the CSM RSS that R-446's 2650-3230 ft first-sector values sit below; with dX read as crossrange the first-sector RSS is 2250-4940 ft."
    docs: "docs/lgc-rendezvous.md#surface-tracking"
  - id: table5_2.case4.vel1
    r446: "Table 5.2, case 4, velocity RSS at the end of the first tracking sector"
    units: "fps"
    r446_value: 3.2
    measured: 26.27797979
    difference: 23.078  # measured - r446_value; the check: check |ours - R-446| <= 0.8
    band: 2.6e-05
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value, far above a compiler's reordering (~1e-12), far below any model change"
    run: "test_surface_table5_2 Cases/Table52.RssAgainstR446/Case4Vel1; no random draw; recorded 2026-12-22 at main 63f4b49 + this change (the same value at 0db9072)"
    arithmetic: "double harness (covariance recursion of lgc::rendezvous SurfaceNavigator, site error a consider parameter)"
    cause: "The table's initial CSM sigmas read as uncorrelated leave its 27.9 fps Y (radial) velocity to 146 s of tracking: 4.8 fps left with angles, 18-27 fps with range or range rate only. R-446's initial covariance was orbit-propagated (5.3.2) and its correlations are not printed; with corr(X, Ydot) = -0.99 case 6 gives 11,040 ft / 10.5 fps against 11,030 / 9.9."
    docs: "docs/lgc-rendezvous.md#surface-tracking"
  - id: table5_2.case4.vel_overhead
    r446: "Table 5.2, case 4, velocity RSS overhead at launch"
    units: "fps"
    r446_value: 5.2
    measured: 25.49908561
    difference: 20.2991  # measured - r446_value; the check: check |ours - R-446| <= 1.3
    band: 2.5e-05
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value, far above a compiler's reordering (~1e-12), far below any model change"
    run: "test_surface_table5_2 Cases/Table52.RssAgainstR446/Case4VelOverhead; no random draw; recorded 2026-12-22 at main 63f4b49 + this change (the same value at 0db9072)"
    arithmetic: "double harness (covariance recursion of lgc::rendezvous SurfaceNavigator, site error a consider parameter)"
    cause: "The table's initial CSM sigmas read as uncorrelated leave its 27.9 fps Y (radial) velocity to 146 s of tracking: 4.8 fps left with angles, 18-27 fps with range or range rate only. R-446's initial covariance was orbit-propagated (5.3.2) and its correlations are not printed; with corr(X, Ydot) = -0.99 case 6 gives 11,040 ft / 10.5 fps against 11,030 / 9.9."
    docs: "docs/lgc-rendezvous.md#surface-tracking"
  - id: table5_2.case5.pos_overhead
    r446: "Table 5.2, case 5, position RSS overhead at launch"
    units: "ft"
    r446_value: 3760
    measured: 5029.188522
    difference: 1269.19  # measured - r446_value; the check: check |ours - R-446| <= 940
    band: 0.005
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value, far above a compiler's reordering (~1e-12), far below any model change"
    run: "test_surface_table5_2 Cases/Table52.RssAgainstR446/Case5PosOverhead; no random draw; recorded 2026-12-22 at main 63f4b49 + this change (the same value at 0db9072)"
    arithmetic: "double harness (covariance recursion of lgc::rendezvous SurfaceNavigator, site error a consider parameter)"
    cause: "The landing site's 3060 ft dX (downrange) maps one to one into the CSM's downrange error (a consider parameter; estimating the site instead changes it by under 5 %): a ~3100 ft floor under the CSM RSS that R-446's 2650-3230 ft first-sector values sit below; with dX read as crossrange the first-sector RSS is 2250-4940 ft."
    docs: "docs/lgc-rendezvous.md#surface-tracking"
  - id: table5_2.case5.vel1
    r446: "Table 5.2, case 5, velocity RSS at the end of the first tracking sector"
    units: "fps"
    r446_value: 3.5
    measured: 23.60112804
    difference: 20.1011  # measured - r446_value; the check: check |ours - R-446| <= 0.875
    band: 2.4e-05
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value, far above a compiler's reordering (~1e-12), far below any model change"
    run: "test_surface_table5_2 Cases/Table52.RssAgainstR446/Case5Vel1; no random draw; recorded 2026-12-22 at main 63f4b49 + this change (the same value at 0db9072)"
    arithmetic: "double harness (covariance recursion of lgc::rendezvous SurfaceNavigator, site error a consider parameter)"
    cause: "The table's initial CSM sigmas read as uncorrelated leave its 27.9 fps Y (radial) velocity to 146 s of tracking: 4.8 fps left with angles, 18-27 fps with range or range rate only. R-446's initial covariance was orbit-propagated (5.3.2) and its correlations are not printed; with corr(X, Ydot) = -0.99 case 6 gives 11,040 ft / 10.5 fps against 11,030 / 9.9."
    docs: "docs/lgc-rendezvous.md#surface-tracking"
  - id: table5_2.case5.vel_overhead
    r446: "Table 5.2, case 5, velocity RSS overhead at launch"
    units: "fps"
    r446_value: 3.6
    measured: 21.27529412
    difference: 17.6753  # measured - r446_value; the check: check |ours - R-446| <= 0.9
    band: 2.1e-05
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value, far above a compiler's reordering (~1e-12), far below any model change"
    run: "test_surface_table5_2 Cases/Table52.RssAgainstR446/Case5VelOverhead; no random draw; recorded 2026-12-22 at main 63f4b49 + this change (the same value at 0db9072)"
    arithmetic: "double harness (covariance recursion of lgc::rendezvous SurfaceNavigator, site error a consider parameter)"
    cause: "The table's initial CSM sigmas read as uncorrelated leave its 27.9 fps Y (radial) velocity to 146 s of tracking: 4.8 fps left with angles, 18-27 fps with range or range rate only. R-446's initial covariance was orbit-propagated (5.3.2) and its correlations are not printed; with corr(X, Ydot) = -0.99 case 6 gives 11,040 ft / 10.5 fps against 11,030 / 9.9."
    docs: "docs/lgc-rendezvous.md#surface-tracking"
  - id: table5_2.case6.vel1
    r446: "Table 5.2, case 6, velocity RSS at the end of the first tracking sector"
    units: "fps"
    r446_value: 9.9
    measured: 26.92981017
    difference: 17.0298  # measured - r446_value; the check: check |ours - R-446| <= 2.475
    band: 2.7e-05
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value, far above a compiler's reordering (~1e-12), far below any model change"
    run: "test_surface_table5_2 Cases/Table52.RssAgainstR446/Case6Vel1; no random draw; recorded 2026-12-22 at main 63f4b49 + this change (the same value at 0db9072)"
    arithmetic: "double harness (covariance recursion of lgc::rendezvous SurfaceNavigator, site error a consider parameter)"
    cause: "The table's initial CSM sigmas read as uncorrelated leave its 27.9 fps Y (radial) velocity to 146 s of tracking: 4.8 fps left with angles, 18-27 fps with range or range rate only. R-446's initial covariance was orbit-propagated (5.3.2) and its correlations are not printed; with corr(X, Ydot) = -0.99 case 6 gives 11,040 ft / 10.5 fps against 11,030 / 9.9."
    docs: "docs/lgc-rendezvous.md#surface-tracking"
  - id: table5_2.case6.vel_overhead
    r446: "Table 5.2, case 6, velocity RSS overhead at launch"
    units: "fps"
    r446_value: 11.6
    measured: 26.79360339
    difference: 15.1936  # measured - r446_value; the check: check |ours - R-446| <= 2.9
    band: 2.7e-05
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value, far above a compiler's reordering (~1e-12), far below any model change"
    run: "test_surface_table5_2 Cases/Table52.RssAgainstR446/Case6VelOverhead; no random draw; recorded 2026-12-22 at main 63f4b49 + this change (the same value at 0db9072)"
    arithmetic: "double harness (covariance recursion of lgc::rendezvous SurfaceNavigator, site error a consider parameter)"
    cause: "The table's initial CSM sigmas read as uncorrelated leave its 27.9 fps Y (radial) velocity to 146 s of tracking: 4.8 fps left with angles, 18-27 fps with range or range rate only. R-446's initial covariance was orbit-propagated (5.3.2) and its correlations are not printed; with corr(X, Ydot) = -0.99 case 6 gives 11,040 ft / 10.5 fps against 11,030 / 9.9."
    docs: "docs/lgc-rendezvous.md#surface-tracking"
  - id: fig8_4.case2.dh_ft
    r446: "Fig. 8.4 case2, Delta h, the altitude loss after the abort"
    units: "ft"
    r446_value: 850
    measured: 1881.8678
    difference: 1031.8678  # measured - r446_value; the check: check |ours - R-446| <= 1000
    band: 0.00188
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value"
    run: "test_lgc_abort LgcAbort.Fig8_4StagedAborts; scenarios/r446/abort_hohmann_*.yaml; recorded 2026-12-24 at main 897dbbc + the abort change"
    arithmetic: "flight (P63 and P70/P71 on the LGC's fixed point, SERVICER from the IMU model's PIPA pulses)"
    cause: "An unstated choice and an R-446 inconsistency, quantified by tools/proto/fig8_4_abort_causes.py (point-mass abort burn with R-446 6.2 E guidance; it gives the bench's own 150 s abort 1,829 ft against the flown 1,882). (1) The reorientation: the bench holds the braking attitude 2.5 s after the abort (its latency to the turn; 417 ft: 1,412 ft without it), turns at 10 deg/s and holds 45 deg to abort + 22 s (29 ft against the configured 12 s); R-446 8.3.2 read literally (turn from the abort, E guidance on reaching 45 deg) gives 1,439 ft from the same state, and gives R-446's own equal-period 1,015 ft within 9 ft (1,006) from the bench's equal-period state. (2) The state: with that profile R-446's 850 ft together with its 154 s burn need v_h 3,746 fps and a sink of -99.8 fps at 150 s (the same fit gives theta_T - theta_1 = 7.00 deg, R-446 7.0, not fitted), where the bench flies 4,355 fps and -140.7 fps to meet R-446's R_1 132 nm, which needs >= 4,377 fps: R-446's abort rows and its landing rows at 150 s cannot both hold (see fig8_4.case2.t_t_s)."
    docs: "docs/lgc-abort.md#figures"
  - id: fig8_4.case2.t_t_s
    r446: "Fig. 8.4 case2, t_T, landing and abort time to injection"
    units: "s"
    r446_value: 304
    measured: 272.59
    difference: -31.41  # measured - r446_value; the check: check |ours - R-446| <= 30
    band: 0.000273
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value"
    run: "test_lgc_abort LgcAbort.Fig8_4StagedAborts; scenarios/r446/abort_hohmann_*.yaml; recorded 2026-12-24 at main 897dbbc + the abort change; moved on 2026-12-24 when the abort's sampling moved onto READACCS and the abort job split in two steps (the abort's times by up to 0.5 s); re-recorded 2026-12-24 (the polynomial carried to the hover, 460 s)"
    arithmetic: "flight (P63 and P70/P71 on the LGC's fixed point, SERVICER from the IMU model's PIPA pulses)"
    cause: "An R-446 inconsistency, shown by tools/proto/fig8_4_abort_causes.py (rocket equation, R-446's numbers, a point-mass abort burn that gives the bench's flown 121.6 s burn to 0.1 s). R-446's t_T 304 s is 154 s of its ascent engine from 8,835 lb: 2,189 fps (ours 1,701). From h_1 43,200 ft that burn needs v_h 3,746-3,844 fps at 150 s, and then covers 7.00-7.01 deg, R-446's theta_T - theta_1 = 7.0. But R-446's R_1 132 nm (theta_1 8.1 deg) at 150 s needs v_h >= 4,377 fps even braking at the most its >= 17,767 lb LEM (its own 548 s staging) gets from 10,500 lbf; from 4,377 fps the burn is 120.0 s. The bench fits R_1 (127.5 nm, 4,355 fps), so it burns 30 s less."
    docs: "docs/lgc-abort.md#figures"
  - id: fig8_4.case3.dh_ft
    r446: "Fig. 8.4 case3, Delta h, the altitude loss after the abort"
    units: "ft"
    r446_value: 4000
    measured: 2456.751117
    difference: -1543.248883  # measured - r446_value; the check: check |ours - R-446| <= 1000
    band: 0.00246
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value"
    run: "test_lgc_abort LgcAbort.Fig8_4StagedAborts; scenarios/r446/abort_hohmann_*.yaml; recorded 2026-12-24 at main 897dbbc + the abort change; re-recorded 2026-12-24 (the polynomial carried to the hover, 460 s)"
    arithmetic: "flight (P63 and P70/P71 on the LGC's fixed point, SERVICER from the IMU model's PIPA pulses)"
    cause: "As case 2 (tools/proto/fig8_4_abort_causes.py): the minimum comes ~35 s after the abort, in the E guidance, so Delta h also depends on its radial program (R-446 6.2.2: its p1, p2 not printed; the calculation gives the bench's 2,401 against the flown 2,457, the equal-period 4,612 against 5,062). With R-446 8.3.2's profile R-446's 4,000 ft and 285 s burn need v_h 1,598 fps and a sink of -196 fps at 300 s, the bench flies 2,018 fps and -143.4 fps (its equal-period LEM: 1,516 fps, -195.5 fps, and R-446's equal-period 4,207 ft). R-446's 150 s and 300 s sinks average 148 fps, near its rows' mean 155.5 fps, so its Hohmann abort rows describe an equal-period-like landing, not the one its R_1 rows (which the bench fits) describe."
    docs: "docs/lgc-abort.md#figures"
  - id: fig8_4.case3.theta_f_deg
    r446: "Fig. 8.4 case3, theta_f, the CSM ahead of the LEM at injection"
    units: "deg"
    r446_value: -2.43
    measured: -3.651573799
    difference: -1.221573799  # measured - r446_value; the check: check |ours - R-446| <= 1
    band: 3.65e-06
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value"
    run: "test_lgc_abort LgcAbort.Fig8_4StagedAborts; scenarios/r446/abort_hohmann_*.yaml; recorded 2026-12-24 at main 897dbbc + the abort change; re-recorded 2026-12-24 (the polynomial carried to the hover, 460 s)"
    arithmetic: "flight (P63 and P70/P71 on the LGC's fixed point, SERVICER from the IMU model's PIPA pulses)"
    cause: "The phase at injection follows t_T and theta_T."
    docs: "docs/lgc-abort.md#figures"
  - id: fig8_5.t354_staged.theta_f_deg
    r446: "Fig. 8.5 t354_staged, theta_f, the CSM ahead of the LEM at injection"
    units: "deg"
    r446_value: 1.3
    measured: 0.09773588235
    difference: -1.202264118  # measured - r446_value; the check: check |ours - R-446| <= 1
    band: 1.0e-06
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value"
    run: "test_lgc_abort LgcAbort.Fig8_5StagingEffects; scenarios/r446/abort_hohmann_*.yaml; recorded 2026-12-24 at main 897dbbc + the abort change; moved on 2026-12-24 when the abort's sampling moved onto READACCS and the abort job split in two steps (the abort's times by up to 0.5 s); re-recorded 2026-12-24 (the polynomial carried to the hover, 460 s)"
    arithmetic: "flight (P63 and P70/P71 on the LGC's fixed point, SERVICER from the IMU model's PIPA pulses)"
    cause: "The phase at injection follows t_T and theta_T."
    docs: "docs/lgc-abort.md#figures"
  - id: fig8_5.t150.t_t_s
    r446: "Fig. 8.5 t150, t_T, landing and abort time to injection"
    units: "s"
    r446_value: 292
    measured: 259.48
    difference: -32.52  # measured - r446_value; the check: check |ours - R-446| <= 30
    band: 0.000259
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value"
    run: "test_lgc_abort LgcAbort.Fig8_5StagingEffects; scenarios/r446/abort_hohmann_*.yaml; recorded 2026-12-24 at main 897dbbc + the abort change; re-recorded 2026-12-24 (the polynomial carried to the hover, 460 s)"
    arithmetic: "flight (P63 and P70/P71 on the LGC's fixed point, SERVICER from the IMU model's PIPA pulses)"
    cause: "As fig8_4.case2.t_t_s (tools/proto/fig8_4_abort_causes.py): R-446's unstaged t_T 292 s is 142 s of the DPS; with the staged row's Delta V it needs 24,483 lb at 150 s, and full thrust from 150 to 354 s onto its 17,767 lb gives 24,884 lb, so R-446's abort rows describe a LEM at full thrust; from v_h 3,746 fps and 24,884 lb the calculation burns 145.0 s covering 6.57 deg (R-446 142 s, 6.5 deg); from the bench's 4,355 fps and 23,150 lb 108.2 s (flown 109.0). R-446's R_1 132 nm needs >= 4,377 fps: the two cannot both hold."
    docs: "docs/lgc-abort.md#figures"
  - id: fig8_5.t354.t_stage_s
    r446: "Fig. 8.5 t354, t_stage, the staging time"
    units: "s"
    r446_value: 548
    measured: 513.87
    difference: -34.13  # measured - r446_value; the check: check |ours - R-446| <= 30
    band: 0.000514
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value"
    run: "test_lgc_abort LgcAbort.Fig8_5StagingEffects; scenarios/r446/abort_hohmann_*.yaml; recorded 2026-12-24 at main 897dbbc + the abort change"
    arithmetic: "flight (P63 and P70/P71 on the LGC's fixed point, SERVICER from the IMU model's PIPA pulses)"
    cause: "An R-446 inconsistency and an unstated choice (tools/proto/fig8_4_abort_causes.py). R-446's 548 s and 603 s at 10,500 lbf (34.88 lb/s) mean 17,767 lb at 354 s and 16,023 lb at 459 s; its own abort rows agree (staged/unstaged Delta V 5,354/5,330 fps at 354 s, 5,965/5,912 at 459 s). But its landing rows theta_1(150) 8.1, theta_1(250) 11.6 deg and R_1(300) 205 nm need a mean braking of 6.97 m/s^2 over 150-300 s (5.69 at the worst rounding and R 1738 km), which 10,500 lbf gives only to a LEM under 18,097 lb; a LEM >= 17,767 lb at 300 s gets at most 5.17. R-446 prints no weight at ignition: the bench's 26,290 lb (ours, fitted to the landing rows) weighs 16,542 lb at 355 s, so it stages at 355 + 5,542 / 34.88 = 513.9 s (measured 513.87)."
    docs: "docs/lgc-abort.md#figures"
  - id: fig8_5.t459.t_stage_s
    r446: "Fig. 8.5 t459, t_stage, the staging time"
    units: "s"
    r446_value: 603
    measured: 549
    difference: -54  # measured - r446_value; the check: check |ours - R-446| <= 30
    band: 0.000549
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value"
    run: "test_lgc_abort LgcAbort.Fig8_5StagingEffects; scenarios/r446/abort_hohmann_*.yaml; recorded 2026-12-24 at main 897dbbc + the abort change"
    arithmetic: "flight (P63 and P70/P71 on the LGC's fixed point, SERVICER from the IMU model's PIPA pulses)"
    cause: "As fig8_5.t354.t_stage_s (tools/proto/fig8_4_abort_causes.py): R-446's 603 s means 16,023 lb at 459 s, consistent with its own abort rows (staged/unstaged 5,965/5,912 fps) but not with its landing rows' braking for any LEM that heavy. The bench's LEM, fitted to the landing rows from 26,290 lb at ignition (ours; R-446 prints none), weighs 14,099 lb at 460 s and stages at 460 + 3,099 / 34.88 = 548.9 s (measured 549)."
    docs: "docs/lgc-abort.md#figures"
  - id: fig8_2.row1.phi2.ref
    r446: "Fig. 8.2, phi_1 28.9 deg, abort trajectory central angle phi_2 (double)"
    units: "deg"
    r446_value: 292
    measured: 186
    difference: -106.0000  # measured - r446_value; the check: |ours - R-446| <= 5
    band: 0.00019
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value, far above a compiler's reordering (~1e-12), far below any model change"
    run: "test_abort_fig8_2 AbortFig8_2.TableRowsReference; tools/ground/abort_case (Fig. 8.2 geometry, profile r446), AbortAimConfig defaults; recorded at branch abortaim"
    arithmetic: "double harness (lgc/targeting abort_aimpoint, reference instance)"
    cause: "Delta V_T is flat along the vertical line: R-446's own phi_2 lies on our trajectory family (there our Delta V1, Delta V2 and h_per are within 1.0 fps and 0.17 nm of R-446's in every row, test TrajectoryAtR446Phi2), so the trajectory computation, the phase angle (theta_0 within 0.04 deg) and the rendezvous point agree; only where the search stops differs. Here Delta V_T falls monotonically from 340 deg to the 185 deg end of the above-180 range (146.6 fps at 303 deg, 145.5 at R-446's 292, 142.5 at 186: 0.02-0.07 fps per degree), so the minimum is on the range's end (status constrained); R-446's 292 deg costs 3.0 fps more (its 'near optimum'). Minimising Delta V1 alone gives 340 deg, further away. No reading found that stops at 292 deg for this row and at the minimum for rows 3-6."
    docs: "docs/lgc-abort-targeting.md#fig-82-side-by-side"
  - id: fig8_2.row2.phi2.ref
    r446: "Fig. 8.2, phi_1 58.4 deg, abort trajectory central angle phi_2 (double)"
    units: "deg"
    r446_value: 295
    measured: 302.3111629
    difference: +7.3112  # measured - r446_value; the check: |ours - R-446| <= 5
    band: 0.0003
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value, far above a compiler's reordering (~1e-12), far below any model change"
    run: "test_abort_fig8_2 AbortFig8_2.TableRowsReference; tools/ground/abort_case (Fig. 8.2 geometry, profile r446), AbortAimConfig defaults; recorded at branch abortaim"
    arithmetic: "double harness (lgc/targeting abort_aimpoint, reference instance)"
    cause: "Delta V_T is flat along the vertical line: R-446's own phi_2 lies on our trajectory family (there our Delta V1, Delta V2 and h_per are within 1.0 fps and 0.17 nm of R-446's in every row, test TrajectoryAtR446Phi2), so the trajectory computation, the phase angle (theta_0 within 0.04 deg) and the rendezvous point agree; only where the search stops differs. Here the free minimum (238.4 fps at 302 deg) is 0.6 fps below R-446's 295 deg (239.0 fps); Delta V_T stays within 0.6 fps over 295-305 deg, so a few tenths of a fps (R-446's lunar constants, its search's tolerance) move the minimum by 7 deg; Delta V1, Delta V2 and h_per agree within the tolerances. Minimising Delta V1 alone gives 330 deg."
    docs: "docs/lgc-abort-targeting.md#fig-82-side-by-side"
  - id: fig8_2.row1.phi2.flight
    r446: "Fig. 8.2, phi_1 28.9 deg, abort trajectory central angle phi_2 (flight fixed point)"
    units: "deg"
    r446_value: 292
    measured: 185.0336105
    difference: -106.9664  # measured - r446_value; the check: |ours - R-446| <= 5
    band: 0.00019
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value, far above a compiler's reordering (~1e-12), far below any model change"
    run: "test_abort_fig8_2 AbortFig8_2.TableRowsFlight; tools/ground/abort_case (Fig. 8.2 geometry, profile r446), AbortAimConfig defaults; recorded at branch abortaim"
    arithmetic: "flight fixed point (lgc/targeting abort_aimpoint, FlightArith, charging MCTs; not on the bench)"
    cause: "Delta V_T is flat along the vertical line: R-446's own phi_2 lies on our trajectory family (there our Delta V1, Delta V2 and h_per are within 1.0 fps and 0.17 nm of R-446's in every row, test TrajectoryAtR446Phi2), so the trajectory computation, the phase angle (theta_0 within 0.04 deg) and the rendezvous point agree; only where the search stops differs. Here Delta V_T falls monotonically from 340 deg to the 185 deg end of the above-180 range (146.6 fps at 303 deg, 145.5 at R-446's 292, 142.5 at 186: 0.02-0.07 fps per degree), so the minimum is on the range's end (status constrained); R-446's 292 deg costs 3.0 fps more (its 'near optimum'). Minimising Delta V1 alone gives 340 deg, further away. No reading found that stops at 292 deg for this row and at the minimum for rows 3-6."
    docs: "docs/lgc-abort-targeting.md#fig-82-side-by-side"
  - id: fig8_2.row2.phi2.flight
    r446: "Fig. 8.2, phi_1 58.4 deg, abort trajectory central angle phi_2 (flight fixed point)"
    units: "deg"
    r446_value: 295
    measured: 301.5529865
    difference: +6.5530  # measured - r446_value; the check: |ours - R-446| <= 5
    band: 0.0003
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value, far above a compiler's reordering (~1e-12), far below any model change"
    run: "test_abort_fig8_2 AbortFig8_2.TableRowsFlight; tools/ground/abort_case (Fig. 8.2 geometry, profile r446), AbortAimConfig defaults; recorded at branch abortaim"
    arithmetic: "flight fixed point (lgc/targeting abort_aimpoint, FlightArith, charging MCTs; not on the bench)"
    cause: "Delta V_T is flat along the vertical line: R-446's own phi_2 lies on our trajectory family (there our Delta V1, Delta V2 and h_per are within 1.0 fps and 0.17 nm of R-446's in every row, test TrajectoryAtR446Phi2), so the trajectory computation, the phase angle (theta_0 within 0.04 deg) and the rendezvous point agree; only where the search stops differs. Here the free minimum (238.4 fps at 302 deg) is 0.6 fps below R-446's 295 deg (239.0 fps); Delta V_T stays within 0.6 fps over 295-305 deg, so a few tenths of a fps (R-446's lunar constants, its search's tolerance) move the minimum by 7 deg; Delta V1, Delta V2 and h_per agree within the tolerances. Minimising Delta V1 alone gives 330 deg."
    docs: "docs/lgc-abort-targeting.md#fig-82-side-by-side"
  - id: fig8_3.t459.phi_deg
    r446: "Fig. 8.3 abort at 459 s, phi, the abort trajectory central angle"
    units: "deg"
    r446_value: 157
    measured: 165.2975542
    difference: 8.2975542  # measured - r446_value; the check: check |ours - R-446| <= 5
    band: 0.000165
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value"
    run: "test_lgc_abort_fig8_3 LgcAbortFig8_3.GeneralAbortTrajectories; scenarios/r446/abort_hohmann_459.yaml; recorded 2026-12-24 at main 4987f2d + this change; re-recorded 2026-12-24 (the polynomial carried to the hover, 460 s)"
    arithmetic: "reference (lgc/targeting abort_aimpoint's double instance) from the truth's burnout state of the LGC-flown abort"
    cause: "R-446 inconsistency shown (tools/proto/fig8_3_t459_causes.py Parts 1-2, two-body, independent of the bench; ctest fig8_3_t459_causes): its 459 s row and its own Fig. 8.4 theta_f (+8.04 deg, t_T 810 s) cannot both hold at the stated 50,000 ft burnout and 80 nm CSM. The search needs only the burnout radius and theta_f; from R-446's Fig. 8.4 theta_f it reproduces R-446's 0, 300 and 519 s rows within the tolerances. At 459 s the minimum is free (the 30,000 ft limit binds neither R-446's row nor ours): an apolune-tangent transfer, its apolune on the CSM's circle, along which V_co + Delta V2 stays within 0.3 fps (5,677.7-5,678.0) for every perilune 4.94-8.23 nm; each perilune fixes phi, V_co, Delta V2 and the theta_f that brings the CSM there with the LEM. R-446's cells lie on it (phi 157 -> perilune 5.48 nm, V_co 5577 -> 5.62, Delta V2 101 -> 5.56; its 5.8 nm -> phi 158.4), which needs theta_f +6.96 to +7.09 deg. From its own +8.04 the minimum is 167.8 deg, 7.46 nm (V_co 5579.4, Delta V2 98.3); no trial from +8.04 at 100-175 deg has a perilune below 7.28 nm (at 157 deg 7.31 nm), and no burnout altitude 40,000-60,000 ft brings phi below 166 deg. phi moves 9.9 deg per deg of theta_f. Ours, from the bench's flown burnout (theta_f +7.78, 50,018.8 ft), is 165.3 deg, 7.12 nm (the bench's numbers, recomputed independently): between R-446's row and R-446's own theta_f's minimum, which is 10.8 deg and 1.66 nm from its row."
    docs: "docs/lgc-abort.md#fig-83-the-general-abort-trajectories"
  - id: fig8_3.t459.h_per_nm
    r446: "Fig. 8.3 abort at 459 s, the abort trajectory perilune"
    units: "nm"
    r446_value: 5.8
    measured: 7.119268686
    difference: 1.319268686  # measured - r446_value; the check: check |ours - R-446| <= 1
    band: 7.12e-06
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value"
    run: "test_lgc_abort_fig8_3 LgcAbortFig8_3.GeneralAbortTrajectories; scenarios/r446/abort_hohmann_459.yaml; recorded 2026-12-24 at main 4987f2d + this change; re-recorded 2026-12-24 (the polynomial carried to the hover, 460 s)"
    arithmetic: "reference (lgc/targeting abort_aimpoint's double instance) from the truth's burnout state of the LGC-flown abort"
    cause: "R-446 inconsistency shown (tools/proto/fig8_3_t459_causes.py Parts 1-2, two-body, independent of the bench; ctest fig8_3_t459_causes): its 459 s row and its own Fig. 8.4 theta_f (+8.04 deg, t_T 810 s) cannot both hold at the stated 50,000 ft burnout and 80 nm CSM. The search needs only the burnout radius and theta_f; from R-446's Fig. 8.4 theta_f it reproduces R-446's 0, 300 and 519 s rows within the tolerances. At 459 s the minimum is free (the 30,000 ft limit binds neither R-446's row nor ours): an apolune-tangent transfer, its apolune on the CSM's circle, along which V_co + Delta V2 stays within 0.3 fps (5,677.7-5,678.0) for every perilune 4.94-8.23 nm; each perilune fixes phi, V_co, Delta V2 and the theta_f that brings the CSM there with the LEM. R-446's cells lie on it (phi 157 -> perilune 5.48 nm, V_co 5577 -> 5.62, Delta V2 101 -> 5.56; its 5.8 nm -> phi 158.4), which needs theta_f +6.96 to +7.09 deg. From its own +8.04 the minimum is 167.8 deg, 7.46 nm (V_co 5579.4, Delta V2 98.3); no trial from +8.04 at 100-175 deg has a perilune below 7.28 nm (at 157 deg 7.31 nm), and no burnout altitude 40,000-60,000 ft brings phi below 166 deg. phi moves 9.9 deg per deg of theta_f. Ours, from the bench's flown burnout (theta_f +7.78, 50,018.8 ft), is 165.3 deg, 7.12 nm (the bench's numbers, recomputed independently): between R-446's row and R-446's own theta_f's minimum, which is 10.8 deg and 1.66 nm from its row."
    docs: "docs/lgc-abort.md#fig-83-the-general-abort-trajectories"
  - id: fig8_7.sigma_x.imu_only.lgc
    r446: "Fig. 8.7, error volume at injection of the abort at 150 s (Hohmann, staged), sigma_x (range), 68 %"
    units: "ft"
    r446_value: 3280
    measured: 353.1223936
    difference: -2926.88  # measured - r446_value; the check: R-446 inside our 95 % chi-square interval 310 .. 410.2
    band: 50.2
    noise: monte carlo
    band_why: "twice the sampling error of a standard deviation over 100 seeded runs, 2 sd / sqrt(2 (n - 1))"
    run: "test_lgc_abort_error_volumes Figs8_7to8_10/LgcAbortErrorVolumes.InjectionSigmasFromTheImuErrors/abort_150s; 100 runs of scenarios/r446/abort_hohmann_150.yaml (seed 1, montecarlo_seed) with lem.imu.preset=r446_fig6_17 and the LR through R12; recorded 2026-12-24 at main 39d788a + this change"
    arithmetic: "the LGC on the bench (P63 with R12, then P70/P71 and SERVICER in fixed point, IMU and CDU models)"
    cause: "IMU errors only: R-446's volume propagates the LEM's navigation uncertainty at the landing's ignition (perilune, Fig. 3.28) through the landing and the abort and adds the IMU's; Fig. 3.28 is not in our copy and no perilune uncertainty is quoted in Chs. 5-9, so the LGC's load here is the truth. The Fig. 6.17 IMU errors explain 1.2 % of R-446's variance on this axis (353.1 of 3280 ft); the rest, sqrt(R-446^2 - ours^2) = 3261 ft, is what the perilune navigation would have to contribute at injection."
    docs: "docs/lgc-abort.md#error-volumes-at-injection-figs-87-810"
  - id: fig8_7.sigma_y.imu_only.lgc
    r446: "Fig. 8.7, error volume at injection of the abort at 150 s (Hohmann, staged), sigma_y (altitude), 68 %"
    units: "ft"
    r446_value: 2280
    measured: 354.9648096
    difference: -1925.04  # measured - r446_value; the check: R-446 inside our 95 % chi-square interval 311.7 .. 412.4
    band: 50.5
    noise: monte carlo
    band_why: "twice the sampling error of a standard deviation over 100 seeded runs, 2 sd / sqrt(2 (n - 1))"
    run: "test_lgc_abort_error_volumes Figs8_7to8_10/LgcAbortErrorVolumes.InjectionSigmasFromTheImuErrors/abort_150s; 100 runs of scenarios/r446/abort_hohmann_150.yaml (seed 1, montecarlo_seed) with lem.imu.preset=r446_fig6_17 and the LR through R12; recorded 2026-12-24 at main 39d788a + this change"
    arithmetic: "the LGC on the bench (P63 with R12, then P70/P71 and SERVICER in fixed point, IMU and CDU models)"
    cause: "IMU errors only: R-446's volume propagates the LEM's navigation uncertainty at the landing's ignition (perilune, Fig. 3.28) through the landing and the abort and adds the IMU's; Fig. 3.28 is not in our copy and no perilune uncertainty is quoted in Chs. 5-9, so the LGC's load here is the truth. The Fig. 6.17 IMU errors explain 2.4 % of R-446's variance on this axis (355 of 2280 ft); the rest, sqrt(R-446^2 - ours^2) = 2252 ft, is what the perilune navigation would have to contribute at injection."
    docs: "docs/lgc-abort.md#error-volumes-at-injection-figs-87-810"
  - id: fig8_7.sigma_z.imu_only.lgc
    r446: "Fig. 8.7, error volume at injection of the abort at 150 s (Hohmann, staged), sigma_z (track), 68 %"
    units: "ft"
    r446_value: 1830
    measured: 362.6767799
    difference: -1467.32  # measured - r446_value; the check: R-446 inside our 95 % chi-square interval 318.4 .. 421.3
    band: 51.5
    noise: monte carlo
    band_why: "twice the sampling error of a standard deviation over 100 seeded runs, 2 sd / sqrt(2 (n - 1))"
    run: "test_lgc_abort_error_volumes Figs8_7to8_10/LgcAbortErrorVolumes.InjectionSigmasFromTheImuErrors/abort_150s; 100 runs of scenarios/r446/abort_hohmann_150.yaml (seed 1, montecarlo_seed) with lem.imu.preset=r446_fig6_17 and the LR through R12; recorded 2026-12-24 at main 39d788a + this change"
    arithmetic: "the LGC on the bench (P63 with R12, then P70/P71 and SERVICER in fixed point, IMU and CDU models)"
    cause: "IMU errors only: R-446's volume propagates the LEM's navigation uncertainty at the landing's ignition (perilune, Fig. 3.28) through the landing and the abort and adds the IMU's; Fig. 3.28 is not in our copy and no perilune uncertainty is quoted in Chs. 5-9, so the LGC's load here is the truth. The Fig. 6.17 IMU errors explain 3.9 % of R-446's variance on this axis (362.7 of 1830 ft); the rest, sqrt(R-446^2 - ours^2) = 1794 ft, is what the perilune navigation would have to contribute at injection."
    docs: "docs/lgc-abort.md#error-volumes-at-injection-figs-87-810"
  - id: fig8_7.sigma_xdot.imu_only.lgc
    r446: "Fig. 8.7, error volume at injection of the abort at 150 s (Hohmann, staged), sigma_xdot (range rate), 68 %"
    units: "fps"
    r446_value: 4
    measured: 2.219270252
    difference: -1.78073  # measured - r446_value; the check: R-446 inside our 95 % chi-square interval 1.949 .. 2.578
    band: 0.315
    noise: monte carlo
    band_why: "twice the sampling error of a standard deviation over 100 seeded runs, 2 sd / sqrt(2 (n - 1))"
    run: "test_lgc_abort_error_volumes Figs8_7to8_10/LgcAbortErrorVolumes.InjectionSigmasFromTheImuErrors/abort_150s; 100 runs of scenarios/r446/abort_hohmann_150.yaml (seed 1, montecarlo_seed) with lem.imu.preset=r446_fig6_17 and the LR through R12; recorded 2026-12-24 at main 39d788a + this change"
    arithmetic: "the LGC on the bench (P63 with R12, then P70/P71 and SERVICER in fixed point, IMU and CDU models)"
    cause: "IMU errors only: R-446's volume propagates the LEM's navigation uncertainty at the landing's ignition (perilune, Fig. 3.28) through the landing and the abort and adds the IMU's; Fig. 3.28 is not in our copy and no perilune uncertainty is quoted in Chs. 5-9, so the LGC's load here is the truth. The Fig. 6.17 IMU errors explain 30.8 % of R-446's variance on this axis (2.219 of 4 fps); the rest, sqrt(R-446^2 - ours^2) = 3.328 fps, is what the perilune navigation would have to contribute at injection."
    docs: "docs/lgc-abort.md#error-volumes-at-injection-figs-87-810"
  - id: fig8_7.sigma_ydot.imu_only.lgc
    r446: "Fig. 8.7, error volume at injection of the abort at 150 s (Hohmann, staged), sigma_ydot (altitude rate), 68 %"
    units: "fps"
    r446_value: 5.9
    measured: 2.208061964
    difference: -3.69194  # measured - r446_value; the check: R-446 inside our 95 % chi-square interval 1.939 .. 2.565
    band: 0.314
    noise: monte carlo
    band_why: "twice the sampling error of a standard deviation over 100 seeded runs, 2 sd / sqrt(2 (n - 1))"
    run: "test_lgc_abort_error_volumes Figs8_7to8_10/LgcAbortErrorVolumes.InjectionSigmasFromTheImuErrors/abort_150s; 100 runs of scenarios/r446/abort_hohmann_150.yaml (seed 1, montecarlo_seed) with lem.imu.preset=r446_fig6_17 and the LR through R12; recorded 2026-12-24 at main 39d788a + this change"
    arithmetic: "the LGC on the bench (P63 with R12, then P70/P71 and SERVICER in fixed point, IMU and CDU models)"
    cause: "IMU errors only: R-446's volume propagates the LEM's navigation uncertainty at the landing's ignition (perilune, Fig. 3.28) through the landing and the abort and adds the IMU's; Fig. 3.28 is not in our copy and no perilune uncertainty is quoted in Chs. 5-9, so the LGC's load here is the truth. The Fig. 6.17 IMU errors explain 14.0 % of R-446's variance on this axis (2.208 of 5.9 fps); the rest, sqrt(R-446^2 - ours^2) = 5.471 fps, is what the perilune navigation would have to contribute at injection."
    docs: "docs/lgc-abort.md#error-volumes-at-injection-figs-87-810"
  - id: fig8_7.sigma_zdot.imu_only.lgc
    r446: "Fig. 8.7, error volume at injection of the abort at 150 s (Hohmann, staged), sigma_zdot (track rate), 68 %"
    units: "fps"
    r446_value: 4.1
    measured: 2.022549319
    difference: -2.07745  # measured - r446_value; the check: R-446 inside our 95 % chi-square interval 1.776 .. 2.35
    band: 0.287
    noise: monte carlo
    band_why: "twice the sampling error of a standard deviation over 100 seeded runs, 2 sd / sqrt(2 (n - 1))"
    run: "test_lgc_abort_error_volumes Figs8_7to8_10/LgcAbortErrorVolumes.InjectionSigmasFromTheImuErrors/abort_150s; 100 runs of scenarios/r446/abort_hohmann_150.yaml (seed 1, montecarlo_seed) with lem.imu.preset=r446_fig6_17 and the LR through R12; recorded 2026-12-24 at main 39d788a + this change"
    arithmetic: "the LGC on the bench (P63 with R12, then P70/P71 and SERVICER in fixed point, IMU and CDU models)"
    cause: "IMU errors only: R-446's volume propagates the LEM's navigation uncertainty at the landing's ignition (perilune, Fig. 3.28) through the landing and the abort and adds the IMU's; Fig. 3.28 is not in our copy and no perilune uncertainty is quoted in Chs. 5-9, so the LGC's load here is the truth. The Fig. 6.17 IMU errors explain 24.3 % of R-446's variance on this axis (2.023 of 4.1 fps); the rest, sqrt(R-446^2 - ours^2) = 3.566 fps, is what the perilune navigation would have to contribute at injection."
    docs: "docs/lgc-abort.md#error-volumes-at-injection-figs-87-810"
  - id: fig8_8.sigma_x.imu_only.lgc
    r446: "Fig. 8.8, error volume at injection of the abort at 300 s (Hohmann, staged), sigma_x (range), 68 %"
    units: "ft"
    r446_value: 3520
    measured: 1275.197705
    difference: -2244.8  # measured - r446_value; the check: R-446 inside our 95 % chi-square interval 1120 .. 1481
    band: 181
    noise: monte carlo
    band_why: "twice the sampling error of a standard deviation over 100 seeded runs, 2 sd / sqrt(2 (n - 1))"
    run: "test_lgc_abort_error_volumes Figs8_7to8_10/LgcAbortErrorVolumes.InjectionSigmasFromTheImuErrors/abort_300s; 100 runs of scenarios/r446/abort_hohmann_300.yaml (seed 1, montecarlo_seed) with lem.imu.preset=r446_fig6_17 and the LR through R12; recorded 2026-12-24 at main 39d788a + this change"
    arithmetic: "the LGC on the bench (P63 with R12, then P70/P71 and SERVICER in fixed point, IMU and CDU models)"
    cause: "IMU errors only: R-446's volume propagates the LEM's navigation uncertainty at the landing's ignition (perilune, Fig. 3.28) through the landing and the abort and adds the IMU's; Fig. 3.28 is not in our copy and no perilune uncertainty is quoted in Chs. 5-9, so the LGC's load here is the truth. The Fig. 6.17 IMU errors explain 13.1 % of R-446's variance on this axis (1275 of 3520 ft); the rest, sqrt(R-446^2 - ours^2) = 3281 ft, is what the perilune navigation would have to contribute at injection."
    docs: "docs/lgc-abort.md#error-volumes-at-injection-figs-87-810"
  - id: fig8_8.sigma_y.imu_only.lgc
    r446: "Fig. 8.8, error volume at injection of the abort at 300 s (Hohmann, staged), sigma_y (altitude), 68 %"
    units: "ft"
    r446_value: 3780
    measured: 1095.441154
    difference: -2684.56  # measured - r446_value; the check: R-446 inside our 95 % chi-square interval 961.8 .. 1273
    band: 156
    noise: monte carlo
    band_why: "twice the sampling error of a standard deviation over 100 seeded runs, 2 sd / sqrt(2 (n - 1))"
    run: "test_lgc_abort_error_volumes Figs8_7to8_10/LgcAbortErrorVolumes.InjectionSigmasFromTheImuErrors/abort_300s; 100 runs of scenarios/r446/abort_hohmann_300.yaml (seed 1, montecarlo_seed) with lem.imu.preset=r446_fig6_17 and the LR through R12; recorded 2026-12-24 at main 39d788a + this change"
    arithmetic: "the LGC on the bench (P63 with R12, then P70/P71 and SERVICER in fixed point, IMU and CDU models)"
    cause: "IMU errors only: R-446's volume propagates the LEM's navigation uncertainty at the landing's ignition (perilune, Fig. 3.28) through the landing and the abort and adds the IMU's; Fig. 3.28 is not in our copy and no perilune uncertainty is quoted in Chs. 5-9, so the LGC's load here is the truth. The Fig. 6.17 IMU errors explain 8.4 % of R-446's variance on this axis (1095 of 3780 ft); the rest, sqrt(R-446^2 - ours^2) = 3618 ft, is what the perilune navigation would have to contribute at injection."
    docs: "docs/lgc-abort.md#error-volumes-at-injection-figs-87-810"
  - id: fig8_8.sigma_z.imu_only.lgc
    r446: "Fig. 8.8, error volume at injection of the abort at 300 s (Hohmann, staged), sigma_z (track), 68 %"
    units: "ft"
    r446_value: 2830
    measured: 1544.086604
    difference: -1285.91  # measured - r446_value; the check: R-446 inside our 95 % chi-square interval 1356 .. 1794
    band: 219
    noise: monte carlo
    band_why: "twice the sampling error of a standard deviation over 100 seeded runs, 2 sd / sqrt(2 (n - 1))"
    run: "test_lgc_abort_error_volumes Figs8_7to8_10/LgcAbortErrorVolumes.InjectionSigmasFromTheImuErrors/abort_300s; 100 runs of scenarios/r446/abort_hohmann_300.yaml (seed 1, montecarlo_seed) with lem.imu.preset=r446_fig6_17 and the LR through R12; recorded 2026-12-24 at main 39d788a + this change"
    arithmetic: "the LGC on the bench (P63 with R12, then P70/P71 and SERVICER in fixed point, IMU and CDU models)"
    cause: "IMU errors only: R-446's volume propagates the LEM's navigation uncertainty at the landing's ignition (perilune, Fig. 3.28) through the landing and the abort and adds the IMU's; Fig. 3.28 is not in our copy and no perilune uncertainty is quoted in Chs. 5-9, so the LGC's load here is the truth. The Fig. 6.17 IMU errors explain 29.8 % of R-446's variance on this axis (1544 of 2830 ft); the rest, sqrt(R-446^2 - ours^2) = 2372 ft, is what the perilune navigation would have to contribute at injection."
    docs: "docs/lgc-abort.md#error-volumes-at-injection-figs-87-810"
  - id: fig8_8.sigma_xdot.imu_only.lgc
    r446: "Fig. 8.8, error volume at injection of the abort at 300 s (Hohmann, staged), sigma_xdot (range rate), 68 %"
    units: "fps"
    r446_value: 5.1
    measured: 4.134402108
    difference: -0.965598  # measured - r446_value; the check: R-446 inside our 95 % chi-square interval 3.63 .. 4.803
    band: 0.588
    noise: monte carlo
    band_why: "twice the sampling error of a standard deviation over 100 seeded runs, 2 sd / sqrt(2 (n - 1))"
    run: "test_lgc_abort_error_volumes Figs8_7to8_10/LgcAbortErrorVolumes.InjectionSigmasFromTheImuErrors/abort_300s; 100 runs of scenarios/r446/abort_hohmann_300.yaml (seed 1, montecarlo_seed) with lem.imu.preset=r446_fig6_17 and the LR through R12; recorded 2026-12-24 at main 39d788a + this change"
    arithmetic: "the LGC on the bench (P63 with R12, then P70/P71 and SERVICER in fixed point, IMU and CDU models)"
    cause: "IMU errors only: R-446's volume propagates the LEM's navigation uncertainty at the landing's ignition (perilune, Fig. 3.28) through the landing and the abort and adds the IMU's; Fig. 3.28 is not in our copy and no perilune uncertainty is quoted in Chs. 5-9, so the LGC's load here is the truth. The Fig. 6.17 IMU errors explain 65.7 % of R-446's variance on this axis (4.134 of 5.1 fps); the rest, sqrt(R-446^2 - ours^2) = 2.986 fps, is what the perilune navigation would have to contribute at injection."
    docs: "docs/lgc-abort.md#error-volumes-at-injection-figs-87-810"
  - id: fig8_8.sigma_ydot.imu_only.lgc
    r446: "Fig. 8.8, error volume at injection of the abort at 300 s (Hohmann, staged), sigma_ydot (altitude rate), 68 %"
    units: "fps"
    r446_value: 7.8
    measured: 4.508188289
    difference: -3.29181  # measured - r446_value; the check: R-446 inside our 95 % chi-square interval 3.958 .. 5.237
    band: 0.641
    noise: monte carlo
    band_why: "twice the sampling error of a standard deviation over 100 seeded runs, 2 sd / sqrt(2 (n - 1))"
    run: "test_lgc_abort_error_volumes Figs8_7to8_10/LgcAbortErrorVolumes.InjectionSigmasFromTheImuErrors/abort_300s; 100 runs of scenarios/r446/abort_hohmann_300.yaml (seed 1, montecarlo_seed) with lem.imu.preset=r446_fig6_17 and the LR through R12; recorded 2026-12-24 at main 39d788a + this change"
    arithmetic: "the LGC on the bench (P63 with R12, then P70/P71 and SERVICER in fixed point, IMU and CDU models)"
    cause: "IMU errors only: R-446's volume propagates the LEM's navigation uncertainty at the landing's ignition (perilune, Fig. 3.28) through the landing and the abort and adds the IMU's; Fig. 3.28 is not in our copy and no perilune uncertainty is quoted in Chs. 5-9, so the LGC's load here is the truth. The Fig. 6.17 IMU errors explain 33.4 % of R-446's variance on this axis (4.508 of 7.8 fps); the rest, sqrt(R-446^2 - ours^2) = 6.365 fps, is what the perilune navigation would have to contribute at injection."
    docs: "docs/lgc-abort.md#error-volumes-at-injection-figs-87-810"
  - id: fig8_8.sigma_zdot.imu_only.lgc
    r446: "Fig. 8.8, error volume at injection of the abort at 300 s (Hohmann, staged), sigma_zdot (track rate), 68 %"
    units: "fps"
    r446_value: 5.3
    measured: 3.857958362
    difference: -1.44204  # measured - r446_value; the check: R-446 inside our 95 % chi-square interval 3.387 .. 4.482
    band: 0.548
    noise: monte carlo
    band_why: "twice the sampling error of a standard deviation over 100 seeded runs, 2 sd / sqrt(2 (n - 1))"
    run: "test_lgc_abort_error_volumes Figs8_7to8_10/LgcAbortErrorVolumes.InjectionSigmasFromTheImuErrors/abort_300s; 100 runs of scenarios/r446/abort_hohmann_300.yaml (seed 1, montecarlo_seed) with lem.imu.preset=r446_fig6_17 and the LR through R12; recorded 2026-12-24 at main 39d788a + this change"
    arithmetic: "the LGC on the bench (P63 with R12, then P70/P71 and SERVICER in fixed point, IMU and CDU models)"
    cause: "IMU errors only: R-446's volume propagates the LEM's navigation uncertainty at the landing's ignition (perilune, Fig. 3.28) through the landing and the abort and adds the IMU's; Fig. 3.28 is not in our copy and no perilune uncertainty is quoted in Chs. 5-9, so the LGC's load here is the truth. The Fig. 6.17 IMU errors explain 53.0 % of R-446's variance on this axis (3.858 of 5.3 fps); the rest, sqrt(R-446^2 - ours^2) = 3.634 fps, is what the perilune navigation would have to contribute at injection."
    docs: "docs/lgc-abort.md#error-volumes-at-injection-figs-87-810"
  - id: fig8_6.t150_staged.t_a_s
    r446: "Fig. 8.6, abort at 150 s (staged at the abort), t_A, the time of arrival (from TIG)"
    units: "-"
    r446_value: 5917
    measured: 6008.52
    difference: 91.52  # measured - r446_value; the check: check |ours - R-446| <= 60
    band: 0.00601
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value"
    run: "test_lgc_abort LgcAbort.Fig8_6PrecomputedAimPointTrajectories; scenarios/r446/abort_hohmann_*.yaml; recorded 2026-12-24; re-recorded 2026-12-24 (the polynomial carried to the hover, 460 s)"
    arithmetic: "flight (P63 and P70/P71 on the LGC's fixed point)"
    cause: "Fig. 8.6's t_A is R-446's polynomial's output; ours is tools/proto/abort_polynomial.py's cubic for the bench's own landing, carried to the hover (460 s; worst residual 100 s), with R-446 8.3.2's own estimate of the injection (the same time and central angle as the landing to the abort point): later than R-446's by 92 s (150 s), 218 s (250 s), 456 s (354 s) and 317 s (459 s), and the free fall and central angle with it. R-446 does not say how it estimated its injections. Independently (the conic of tools/proto/abort_polynomial.py, not the LGC's code): from R-446's own Fig. 8.5 injections (t_T, theta_f) the horizontal rendezvous meets the CSM 75, 88, 216 and 25 s later than R-446's t_A (150*, 250*, 354*, 459*), so R-446's aim points are not those conics either; from our flown injections 51, 293 and 88 s (150*, 354*, 459*). Not explained further."
    docs: "docs/lgc-abort.md#figures"
  - id: fig8_6.t150_staged.phi_deg
    r446: "Fig. 8.6, abort at 150 s (staged at the abort), phi, the free-fall central angle (injection to the aim point; delta-phi is its unstaged-minus-staged difference)"
    units: "deg"
    r446_value: 265
    measured: 270.3635764
    difference: +5.363576  # measured - r446_value; the check: check |ours - R-446| <= 5
    band: 0.000270
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value"
    run: "test_lgc_abort LgcAbort.Fig8_6PrecomputedAimPointTrajectories; scenarios/r446/abort_hohmann_*.yaml; recorded 2026-12-24; re-recorded 2026-12-24 (the polynomial carried to the hover, 460 s); re-measured 2026-12-25 at branch fix912: compared with our phi_free_fall_deg (injection to the CSM at t_A), as R-446's phi is; before, with our phi_deg (abort point to the aim point, R-446's phi_T): no flown value moved"
    arithmetic: "flight (P63 and P70/P71 on the LGC's fixed point)"
    cause: "R-446's phi is the free fall's central angle, injection to the aim point: its delta-phi column is the unstaged row's phi less the staged row's (0.5, 1.9, 1.2, -0.7), 'the free fall trajectory central angle ... compared'; its phi_T (the same in both rows of a pair) is the powered and free-fall angle, abort point to the aim point (fig8_6.*.phi_t_deg; docs/lgc-abort.md). Ours is the same angle: Fig. 8.6's t_A is R-446's polynomial's output; ours is tools/proto/abort_polynomial.py's cubic for the bench's own landing, carried to the hover (460 s; worst residual 100 s), with R-446 8.3.2's own estimate of the injection (the same time and central angle as the landing to the abort point): later than R-446's by 92 s (150 s), 218 s (250 s), 456 s (354 s) and 317 s (459 s), and the free fall and central angle with it. R-446 does not say how it estimated its injections. Independently (the conic of tools/proto/abort_polynomial.py, not the LGC's code): from R-446's own Fig. 8.5 injections (t_T, theta_f) the horizontal rendezvous meets the CSM 75, 88, 216 and 25 s later than R-446's t_A (150*, 250*, 354*, 459*), so R-446's aim points are not those conics either; from our flown injections 51, 293 and 88 s (150*, 354*, 459*). Not explained further."
    docs: "docs/lgc-abort.md#figures"
  - id: fig8_6.t150_staged.t_ff_s
    r446: "Fig. 8.6, abort at 150 s (staged at the abort), t, the free-fall time"
    units: "-"
    r446_value: 5613
    measured: 5735.93
    difference: 122.93  # measured - r446_value; the check: check |ours - R-446| <= 60
    band: 0.00574
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value"
    run: "test_lgc_abort LgcAbort.Fig8_6PrecomputedAimPointTrajectories; scenarios/r446/abort_hohmann_*.yaml; recorded 2026-12-24; re-recorded 2026-12-24 (the polynomial carried to the hover, 460 s)"
    arithmetic: "flight (P63 and P70/P71 on the LGC's fixed point)"
    cause: "Fig. 8.6's t_A is R-446's polynomial's output; ours is tools/proto/abort_polynomial.py's cubic for the bench's own landing, carried to the hover (460 s; worst residual 100 s), with R-446 8.3.2's own estimate of the injection (the same time and central angle as the landing to the abort point): later than R-446's by 92 s (150 s), 218 s (250 s), 456 s (354 s) and 317 s (459 s), and the free fall and central angle with it. R-446 does not say how it estimated its injections. Independently (the conic of tools/proto/abort_polynomial.py, not the LGC's code): from R-446's own Fig. 8.5 injections (t_T, theta_f) the horizontal rendezvous meets the CSM 75, 88, 216 and 25 s later than R-446's t_A (150*, 250*, 354*, 459*), so R-446's aim points are not those conics either; from our flown injections 51, 293 and 88 s (150*, 354*, 459*). Not explained further."
    docs: "docs/lgc-abort.md#figures"
  - id: fig8_6.t150.t_a_s
    r446: "Fig. 8.6, abort at 150 s (the descent stage used to 11,000 lb), t_A, the time of arrival (from TIG)"
    units: "-"
    r446_value: 5917
    measured: 6008.52
    difference: 91.52  # measured - r446_value; the check: check |ours - R-446| <= 60
    band: 0.00601
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value"
    run: "test_lgc_abort LgcAbort.Fig8_6PrecomputedAimPointTrajectories; scenarios/r446/abort_hohmann_*.yaml; recorded 2026-12-24; re-recorded 2026-12-24 (the polynomial carried to the hover, 460 s)"
    arithmetic: "flight (P63 and P70/P71 on the LGC's fixed point)"
    cause: "Fig. 8.6's t_A is R-446's polynomial's output; ours is tools/proto/abort_polynomial.py's cubic for the bench's own landing, carried to the hover (460 s; worst residual 100 s), with R-446 8.3.2's own estimate of the injection (the same time and central angle as the landing to the abort point): later than R-446's by 92 s (150 s), 218 s (250 s), 456 s (354 s) and 317 s (459 s), and the free fall and central angle with it. R-446 does not say how it estimated its injections. Independently (the conic of tools/proto/abort_polynomial.py, not the LGC's code): from R-446's own Fig. 8.5 injections (t_T, theta_f) the horizontal rendezvous meets the CSM 75, 88, 216 and 25 s later than R-446's t_A (150*, 250*, 354*, 459*), so R-446's aim points are not those conics either; from our flown injections 51, 293 and 88 s (150*, 354*, 459*). Not explained further."
    docs: "docs/lgc-abort.md#figures"
  - id: fig8_6.t150.phi_deg
    r446: "Fig. 8.6, abort at 150 s (the descent stage used to 11,000 lb), phi, the free-fall central angle (injection to the aim point; delta-phi is its unstaged-minus-staged difference)"
    units: "deg"
    r446_value: 265.5
    measured: 271.0194794
    difference: +5.519479  # measured - r446_value; the check: check |ours - R-446| <= 5
    band: 0.000271
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value"
    run: "test_lgc_abort LgcAbort.Fig8_6PrecomputedAimPointTrajectories; scenarios/r446/abort_hohmann_*.yaml; recorded 2026-12-24; re-recorded 2026-12-24 (the polynomial carried to the hover, 460 s); re-measured 2026-12-25 at branch fix912: compared with our phi_free_fall_deg (injection to the CSM at t_A), as R-446's phi is; before, with our phi_deg (abort point to the aim point, R-446's phi_T): no flown value moved"
    arithmetic: "flight (P63 and P70/P71 on the LGC's fixed point)"
    cause: "R-446's phi is the free fall's central angle, injection to the aim point: its delta-phi column is the unstaged row's phi less the staged row's (0.5, 1.9, 1.2, -0.7), 'the free fall trajectory central angle ... compared'; its phi_T (the same in both rows of a pair) is the powered and free-fall angle, abort point to the aim point (fig8_6.*.phi_t_deg; docs/lgc-abort.md). Ours is the same angle: Fig. 8.6's t_A is R-446's polynomial's output; ours is tools/proto/abort_polynomial.py's cubic for the bench's own landing, carried to the hover (460 s; worst residual 100 s), with R-446 8.3.2's own estimate of the injection (the same time and central angle as the landing to the abort point): later than R-446's by 92 s (150 s), 218 s (250 s), 456 s (354 s) and 317 s (459 s), and the free fall and central angle with it. R-446 does not say how it estimated its injections. Independently (the conic of tools/proto/abort_polynomial.py, not the LGC's code): from R-446's own Fig. 8.5 injections (t_T, theta_f) the horizontal rendezvous meets the CSM 75, 88, 216 and 25 s later than R-446's t_A (150*, 250*, 354*, 459*), so R-446's aim points are not those conics either; from our flown injections 51, 293 and 88 s (150*, 354*, 459*). Not explained further."
    docs: "docs/lgc-abort.md#figures"
  - id: fig8_6.t150.t_ff_s
    r446: "Fig. 8.6, abort at 150 s (the descent stage used to 11,000 lb), t, the free-fall time"
    units: "-"
    r446_value: 5625
    measured: 5749.04
    difference: 124.04  # measured - r446_value; the check: check |ours - R-446| <= 60
    band: 0.00575
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value"
    run: "test_lgc_abort LgcAbort.Fig8_6PrecomputedAimPointTrajectories; scenarios/r446/abort_hohmann_*.yaml; recorded 2026-12-24; re-recorded 2026-12-24 (the polynomial carried to the hover, 460 s)"
    arithmetic: "flight (P63 and P70/P71 on the LGC's fixed point)"
    cause: "Fig. 8.6's t_A is R-446's polynomial's output; ours is tools/proto/abort_polynomial.py's cubic for the bench's own landing, carried to the hover (460 s; worst residual 100 s), with R-446 8.3.2's own estimate of the injection (the same time and central angle as the landing to the abort point): later than R-446's by 92 s (150 s), 218 s (250 s), 456 s (354 s) and 317 s (459 s), and the free fall and central angle with it. R-446 does not say how it estimated its injections. Independently (the conic of tools/proto/abort_polynomial.py, not the LGC's code): from R-446's own Fig. 8.5 injections (t_T, theta_f) the horizontal rendezvous meets the CSM 75, 88, 216 and 25 s later than R-446's t_A (150*, 250*, 354*, 459*), so R-446's aim points are not those conics either; from our flown injections 51, 293 and 88 s (150*, 354*, 459*). Not explained further."
    docs: "docs/lgc-abort.md#figures"
  - id: fig8_6.t250.t_a_s
    r446: "Fig. 8.6, abort at 250 s (the descent stage used to 11,000 lb), t_A, the time of arrival (from TIG)"
    units: "-"
    r446_value: 5906
    measured: 6123.75
    difference: 217.75  # measured - r446_value; the check: check |ours - R-446| <= 60
    band: 0.00612
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value"
    run: "test_lgc_abort LgcAbort.Fig8_6PrecomputedAimPointTrajectories; scenarios/r446/abort_hohmann_*.yaml; recorded 2026-12-24; re-recorded 2026-12-24 (the polynomial carried to the hover, 460 s)"
    arithmetic: "flight (P63 and P70/P71 on the LGC's fixed point)"
    cause: "Fig. 8.6's t_A is R-446's polynomial's output; ours is tools/proto/abort_polynomial.py's cubic for the bench's own landing, carried to the hover (460 s; worst residual 100 s), with R-446 8.3.2's own estimate of the injection (the same time and central angle as the landing to the abort point): later than R-446's by 92 s (150 s), 218 s (250 s), 456 s (354 s) and 317 s (459 s), and the free fall and central angle with it. R-446 does not say how it estimated its injections. Independently (the conic of tools/proto/abort_polynomial.py, not the LGC's code): from R-446's own Fig. 8.5 injections (t_T, theta_f) the horizontal rendezvous meets the CSM 75, 88, 216 and 25 s later than R-446's t_A (150*, 250*, 354*, 459*), so R-446's aim points are not those conics either; from our flown injections 51, 293 and 88 s (150*, 354*, 459*). Not explained further."
    docs: "docs/lgc-abort.md#figures"
  - id: fig8_6.t250.phi_deg
    r446: "Fig. 8.6, abort at 250 s (the descent stage used to 11,000 lb), phi, the free-fall central angle (injection to the aim point; delta-phi is its unstaged-minus-staged difference)"
    units: "deg"
    r446_value: 260.4
    measured: 271.7540648
    difference: +11.35406  # measured - r446_value; the check: check |ours - R-446| <= 5
    band: 0.000272
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value"
    run: "test_lgc_abort LgcAbort.Fig8_6PrecomputedAimPointTrajectories; scenarios/r446/abort_hohmann_*.yaml; recorded 2026-12-24; re-recorded 2026-12-24 (the polynomial carried to the hover, 460 s); re-measured 2026-12-25 at branch fix912: compared with our phi_free_fall_deg (injection to the CSM at t_A), as R-446's phi is; before, with our phi_deg (abort point to the aim point, R-446's phi_T): no flown value moved"
    arithmetic: "flight (P63 and P70/P71 on the LGC's fixed point)"
    cause: "R-446's phi is the free fall's central angle, injection to the aim point: its delta-phi column is the unstaged row's phi less the staged row's (0.5, 1.9, 1.2, -0.7), 'the free fall trajectory central angle ... compared'; its phi_T (the same in both rows of a pair) is the powered and free-fall angle, abort point to the aim point (fig8_6.*.phi_t_deg; docs/lgc-abort.md). Ours is the same angle: Fig. 8.6's t_A is R-446's polynomial's output; ours is tools/proto/abort_polynomial.py's cubic for the bench's own landing, carried to the hover (460 s; worst residual 100 s), with R-446 8.3.2's own estimate of the injection (the same time and central angle as the landing to the abort point): later than R-446's by 92 s (150 s), 218 s (250 s), 456 s (354 s) and 317 s (459 s), and the free fall and central angle with it. R-446 does not say how it estimated its injections. Independently (the conic of tools/proto/abort_polynomial.py, not the LGC's code): from R-446's own Fig. 8.5 injections (t_T, theta_f) the horizontal rendezvous meets the CSM 75, 88, 216 and 25 s later than R-446's t_A (150*, 250*, 354*, 459*), so R-446's aim points are not those conics either; from our flown injections 51, 293 and 88 s (150*, 354*, 459*). Not explained further."
    docs: "docs/lgc-abort.md#figures"
  - id: fig8_6.t250.phi_t_deg
    r446: "Fig. 8.6, abort at 250 s (the descent stage used to 11,000 lb), phi_T, the powered and free-fall central angle (abort point to the aim point; the same in both rows of a pair)"
    units: "deg"
    r446_value: 268
    measured: 278.2995826
    difference: +10.29958  # measured - r446_value; the check: check |ours - R-446| <= 5
    band: 0.000278
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value"
    run: "test_lgc_abort LgcAbort.Fig8_6PrecomputedAimPointTrajectories; scenarios/r446/abort_hohmann_*.yaml; recorded 2026-12-25 at branch fix912 (a new check: our phi_deg, abort point to the CSM at t_A, was compared with R-446's phi before)"
    arithmetic: "flight (P63 and P70/P71 on the LGC's fixed point)"
    cause: "Our t_A is 218 s later than R-446's (fig8_6.t250.t_a_s), and the CSM turns 0.0488 deg/s: 10.6 deg of the 10.3. The aim point's cause: Fig. 8.6's t_A is R-446's polynomial's output; ours is tools/proto/abort_polynomial.py's cubic for the bench's own landing, carried to the hover (460 s; worst residual 100 s), with R-446 8.3.2's own estimate of the injection (the same time and central angle as the landing to the abort point): later than R-446's by 92 s (150 s), 218 s (250 s), 456 s (354 s) and 317 s (459 s), and the free fall and central angle with it. R-446 does not say how it estimated its injections. Independently (the conic of tools/proto/abort_polynomial.py, not the LGC's code): from R-446's own Fig. 8.5 injections (t_T, theta_f) the horizontal rendezvous meets the CSM 75, 88, 216 and 25 s later than R-446's t_A (150*, 250*, 354*, 459*), so R-446's aim points are not those conics either; from our flown injections 51, 293 and 88 s (150*, 354*, 459*). Not explained further."
    docs: "docs/lgc-abort.md#figures"
  - id: fig8_6.t250.t_ff_s
    r446: "Fig. 8.6, abort at 250 s (the descent stage used to 11,000 lb), t, the free-fall time"
    units: "-"
    r446_value: 5462
    measured: 5707.1
    difference: 245.1  # measured - r446_value; the check: check |ours - R-446| <= 60
    band: 0.00571
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value"
    run: "test_lgc_abort LgcAbort.Fig8_6PrecomputedAimPointTrajectories; scenarios/r446/abort_hohmann_*.yaml; recorded 2026-12-24; re-recorded 2026-12-24 (the polynomial carried to the hover, 460 s)"
    arithmetic: "flight (P63 and P70/P71 on the LGC's fixed point)"
    cause: "Fig. 8.6's t_A is R-446's polynomial's output; ours is tools/proto/abort_polynomial.py's cubic for the bench's own landing, carried to the hover (460 s; worst residual 100 s), with R-446 8.3.2's own estimate of the injection (the same time and central angle as the landing to the abort point): later than R-446's by 92 s (150 s), 218 s (250 s), 456 s (354 s) and 317 s (459 s), and the free fall and central angle with it. R-446 does not say how it estimated its injections. Independently (the conic of tools/proto/abort_polynomial.py, not the LGC's code): from R-446's own Fig. 8.5 injections (t_T, theta_f) the horizontal rendezvous meets the CSM 75, 88, 216 and 25 s later than R-446's t_A (150*, 250*, 354*, 459*), so R-446's aim points are not those conics either; from our flown injections 51, 293 and 88 s (150*, 354*, 459*). Not explained further."
    docs: "docs/lgc-abort.md#figures"
  - id: fig8_6.t354_staged.v1_fps
    r446: "Fig. 8.6, abort at 354 s (staged at the abort), V1, the injection velocity"
    units: "-"
    r446_value: 5618
    measured: 5634.454617
    difference: 16.454617  # measured - r446_value; the check: check |ours - R-446| <= 15
    band: 0.00563
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value"
    run: "test_lgc_abort LgcAbort.Fig8_6PrecomputedAimPointTrajectories; scenarios/r446/abort_hohmann_*.yaml; recorded 2026-12-24; re-recorded 2026-12-24 (the polynomial carried to the hover, 460 s)"
    arithmetic: "flight (P63 and P70/P71 on the LGC's fixed point)"
    cause: "Fig. 8.6's t_A is R-446's polynomial's output; ours is tools/proto/abort_polynomial.py's for the bench's own landing, with R-446 8.3.2's own estimate of the injection (the same time and central angle as the landing to the abort point): later by 100-470 s, and the free fall with it. R-446 does not say how it estimated its injections. Independently (the conic of tools/proto/abort_polynomial.py, not the LGC's code): from R-446's own Fig. 8.5 injections (t_T, theta_f) the horizontal rendezvous meets the CSM 75, 88, 216 and 25 s later than R-446's t_A (150*, 250*, 354*, 459*), so R-446's aim points are not those conics either; from our flown injections 51, 293 and 88 s (150*, 354*, 459*). Not explained further."
    docs: "docs/lgc-abort.md#figures"
  - id: fig8_6.t354_staged.t_a_s
    r446: "Fig. 8.6, abort at 354 s (staged at the abort), t_A, the time of arrival (from TIG)"
    units: "-"
    r446_value: 5480
    measured: 5936.01
    difference: 456.01  # measured - r446_value; the check: check |ours - R-446| <= 60
    band: 0.00594
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value"
    run: "test_lgc_abort LgcAbort.Fig8_6PrecomputedAimPointTrajectories; scenarios/r446/abort_hohmann_*.yaml; recorded 2026-12-24; re-recorded 2026-12-24 (the polynomial carried to the hover, 460 s)"
    arithmetic: "flight (P63 and P70/P71 on the LGC's fixed point)"
    cause: "Fig. 8.6's t_A is R-446's polynomial's output; ours is tools/proto/abort_polynomial.py's cubic for the bench's own landing, carried to the hover (460 s; worst residual 100 s), with R-446 8.3.2's own estimate of the injection (the same time and central angle as the landing to the abort point): later than R-446's by 92 s (150 s), 218 s (250 s), 456 s (354 s) and 317 s (459 s), and the free fall and central angle with it. R-446 does not say how it estimated its injections. Independently (the conic of tools/proto/abort_polynomial.py, not the LGC's code): from R-446's own Fig. 8.5 injections (t_T, theta_f) the horizontal rendezvous meets the CSM 75, 88, 216 and 25 s later than R-446's t_A (150*, 250*, 354*, 459*), so R-446's aim points are not those conics either; from our flown injections 51, 293 and 88 s (150*, 354*, 459*). Not explained further."
    docs: "docs/lgc-abort.md#figures"
  - id: fig8_6.t354_staged.phi_deg
    r446: "Fig. 8.6, abort at 354 s (staged at the abort), phi, the free-fall central angle (injection to the aim point; delta-phi is its unstaged-minus-staged difference)"
    units: "deg"
    r446_value: 236.8
    measured: 257.8087645
    difference: +21.00876  # measured - r446_value; the check: check |ours - R-446| <= 5
    band: 0.000258
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value"
    run: "test_lgc_abort LgcAbort.Fig8_6PrecomputedAimPointTrajectories; scenarios/r446/abort_hohmann_*.yaml; recorded 2026-12-24; re-recorded 2026-12-24 (the polynomial carried to the hover, 460 s); re-measured 2026-12-25 at branch fix912: compared with our phi_free_fall_deg (injection to the CSM at t_A), as R-446's phi is; before, with our phi_deg (abort point to the aim point, R-446's phi_T): no flown value moved"
    arithmetic: "flight (P63 and P70/P71 on the LGC's fixed point)"
    cause: "R-446's phi is the free fall's central angle, injection to the aim point: its delta-phi column is the unstaged row's phi less the staged row's (0.5, 1.9, 1.2, -0.7), 'the free fall trajectory central angle ... compared'; its phi_T (the same in both rows of a pair) is the powered and free-fall angle, abort point to the aim point (fig8_6.*.phi_t_deg; docs/lgc-abort.md). Ours is the same angle: Fig. 8.6's t_A is R-446's polynomial's output; ours is tools/proto/abort_polynomial.py's cubic for the bench's own landing, carried to the hover (460 s; worst residual 100 s), with R-446 8.3.2's own estimate of the injection (the same time and central angle as the landing to the abort point): later than R-446's by 92 s (150 s), 218 s (250 s), 456 s (354 s) and 317 s (459 s), and the free fall and central angle with it. R-446 does not say how it estimated its injections. Independently (the conic of tools/proto/abort_polynomial.py, not the LGC's code): from R-446's own Fig. 8.5 injections (t_T, theta_f) the horizontal rendezvous meets the CSM 75, 88, 216 and 25 s later than R-446's t_A (150*, 250*, 354*, 459*), so R-446's aim points are not those conics either; from our flown injections 51, 293 and 88 s (150*, 354*, 459*). Not explained further."
    docs: "docs/lgc-abort.md#figures"
  - id: fig8_6.t354_staged.phi_t_deg
    r446: "Fig. 8.6, abort at 354 s (staged at the abort), phi_T, the powered and free-fall central angle (abort point to the aim point; the same in both rows of a pair)"
    units: "deg"
    r446_value: 246
    measured: 267.0575557
    difference: +21.05756  # measured - r446_value; the check: check |ours - R-446| <= 5
    band: 0.000267
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value"
    run: "test_lgc_abort LgcAbort.Fig8_6PrecomputedAimPointTrajectories; scenarios/r446/abort_hohmann_*.yaml; recorded 2026-12-25 at branch fix912 (a new check: our phi_deg, abort point to the CSM at t_A, was compared with R-446's phi before)"
    arithmetic: "flight (P63 and P70/P71 on the LGC's fixed point)"
    cause: "Our t_A is 456 s later than R-446's (fig8_6.t354_staged.t_a_s), and the CSM turns 0.0488 deg/s: 22.3 deg of the 21.1. The aim point's cause: Fig. 8.6's t_A is R-446's polynomial's output; ours is tools/proto/abort_polynomial.py's cubic for the bench's own landing, carried to the hover (460 s; worst residual 100 s), with R-446 8.3.2's own estimate of the injection (the same time and central angle as the landing to the abort point): later than R-446's by 92 s (150 s), 218 s (250 s), 456 s (354 s) and 317 s (459 s), and the free fall and central angle with it. R-446 does not say how it estimated its injections. Independently (the conic of tools/proto/abort_polynomial.py, not the LGC's code): from R-446's own Fig. 8.5 injections (t_T, theta_f) the horizontal rendezvous meets the CSM 75, 88, 216 and 25 s later than R-446's t_A (150*, 250*, 354*, 459*), so R-446's aim points are not those conics either; from our flown injections 51, 293 and 88 s (150*, 354*, 459*). Not explained further."
    docs: "docs/lgc-abort.md#figures"
  - id: fig8_6.t354_staged.t_ff_s
    r446: "Fig. 8.6, abort at 354 s (staged at the abort), t, the free-fall time"
    units: "-"
    r446_value: 4802
    measured: 5276.49
    difference: 474.49  # measured - r446_value; the check: check |ours - R-446| <= 60
    band: 0.00528
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value"
    run: "test_lgc_abort LgcAbort.Fig8_6PrecomputedAimPointTrajectories; scenarios/r446/abort_hohmann_*.yaml; recorded 2026-12-24; re-recorded 2026-12-24 (the polynomial carried to the hover, 460 s)"
    arithmetic: "flight (P63 and P70/P71 on the LGC's fixed point)"
    cause: "Fig. 8.6's t_A is R-446's polynomial's output; ours is tools/proto/abort_polynomial.py's cubic for the bench's own landing, carried to the hover (460 s; worst residual 100 s), with R-446 8.3.2's own estimate of the injection (the same time and central angle as the landing to the abort point): later than R-446's by 92 s (150 s), 218 s (250 s), 456 s (354 s) and 317 s (459 s), and the free fall and central angle with it. R-446 does not say how it estimated its injections. Independently (the conic of tools/proto/abort_polynomial.py, not the LGC's code): from R-446's own Fig. 8.5 injections (t_T, theta_f) the horizontal rendezvous meets the CSM 75, 88, 216 and 25 s later than R-446's t_A (150*, 250*, 354*, 459*), so R-446's aim points are not those conics either; from our flown injections 51, 293 and 88 s (150*, 354*, 459*). Not explained further."
    docs: "docs/lgc-abort.md#figures"
  - id: fig8_6.t354_staged.dv2_fps
    r446: "Fig. 8.6, abort at 354 s (staged at the abort), Delta V2, the terminal rendezvous Delta V"
    units: "-"
    r446_value: 246
    measured: 291.7930368
    difference: 45.7930368  # measured - r446_value; the check: check |ours - R-446| <= 15
    band: 0.000292
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value"
    run: "test_lgc_abort LgcAbort.Fig8_6PrecomputedAimPointTrajectories; scenarios/r446/abort_hohmann_*.yaml; recorded 2026-12-24; re-recorded 2026-12-24 (the polynomial carried to the hover, 460 s)"
    arithmetic: "flight (P63 and P70/P71 on the LGC's fixed point)"
    cause: "Delta V2 follows the aim point: ours is 317-456 s later than R-446's (t_A 5,214 against 4,897 s at 459 s, 5,936 against 5,480 s at 354 s), and the rendezvous is made at another point of the CSM orbit."
    docs: "docs/lgc-abort.md#figures"
  - id: fig8_6.t354.t_a_s
    r446: "Fig. 8.6, abort at 354 s (the descent stage used to 11,000 lb), t_A, the time of arrival (from TIG)"
    units: "-"
    r446_value: 5480
    measured: 5936.01
    difference: 456.01  # measured - r446_value; the check: check |ours - R-446| <= 60
    band: 0.00594
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value"
    run: "test_lgc_abort LgcAbort.Fig8_6PrecomputedAimPointTrajectories; scenarios/r446/abort_hohmann_*.yaml; recorded 2026-12-24; re-recorded 2026-12-24 (the polynomial carried to the hover, 460 s)"
    arithmetic: "flight (P63 and P70/P71 on the LGC's fixed point)"
    cause: "Fig. 8.6's t_A is R-446's polynomial's output; ours is tools/proto/abort_polynomial.py's cubic for the bench's own landing, carried to the hover (460 s; worst residual 100 s), with R-446 8.3.2's own estimate of the injection (the same time and central angle as the landing to the abort point): later than R-446's by 92 s (150 s), 218 s (250 s), 456 s (354 s) and 317 s (459 s), and the free fall and central angle with it. R-446 does not say how it estimated its injections. Independently (the conic of tools/proto/abort_polynomial.py, not the LGC's code): from R-446's own Fig. 8.5 injections (t_T, theta_f) the horizontal rendezvous meets the CSM 75, 88, 216 and 25 s later than R-446's t_A (150*, 250*, 354*, 459*), so R-446's aim points are not those conics either; from our flown injections 51, 293 and 88 s (150*, 354*, 459*). Not explained further."
    docs: "docs/lgc-abort.md#figures"
  - id: fig8_6.t354.phi_deg
    r446: "Fig. 8.6, abort at 354 s (the descent stage used to 11,000 lb), phi, the free-fall central angle (injection to the aim point; delta-phi is its unstaged-minus-staged difference)"
    units: "deg"
    r446_value: 238
    measured: 258.3406976
    difference: +20.3407  # measured - r446_value; the check: check |ours - R-446| <= 5
    band: 0.000258
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value"
    run: "test_lgc_abort LgcAbort.Fig8_6PrecomputedAimPointTrajectories; scenarios/r446/abort_hohmann_*.yaml; recorded 2026-12-24; re-recorded 2026-12-24 (the polynomial carried to the hover, 460 s); re-measured 2026-12-25 at branch fix912: compared with our phi_free_fall_deg (injection to the CSM at t_A), as R-446's phi is; before, with our phi_deg (abort point to the aim point, R-446's phi_T): no flown value moved"
    arithmetic: "flight (P63 and P70/P71 on the LGC's fixed point)"
    cause: "R-446's phi is the free fall's central angle, injection to the aim point: its delta-phi column is the unstaged row's phi less the staged row's (0.5, 1.9, 1.2, -0.7), 'the free fall trajectory central angle ... compared'; its phi_T (the same in both rows of a pair) is the powered and free-fall angle, abort point to the aim point (fig8_6.*.phi_t_deg; docs/lgc-abort.md). Ours is the same angle: Fig. 8.6's t_A is R-446's polynomial's output; ours is tools/proto/abort_polynomial.py's cubic for the bench's own landing, carried to the hover (460 s; worst residual 100 s), with R-446 8.3.2's own estimate of the injection (the same time and central angle as the landing to the abort point): later than R-446's by 92 s (150 s), 218 s (250 s), 456 s (354 s) and 317 s (459 s), and the free fall and central angle with it. R-446 does not say how it estimated its injections. Independently (the conic of tools/proto/abort_polynomial.py, not the LGC's code): from R-446's own Fig. 8.5 injections (t_T, theta_f) the horizontal rendezvous meets the CSM 75, 88, 216 and 25 s later than R-446's t_A (150*, 250*, 354*, 459*), so R-446's aim points are not those conics either; from our flown injections 51, 293 and 88 s (150*, 354*, 459*). Not explained further."
    docs: "docs/lgc-abort.md#figures"
  - id: fig8_6.t354.phi_t_deg
    r446: "Fig. 8.6, abort at 354 s (the descent stage used to 11,000 lb), phi_T, the powered and free-fall central angle (abort point to the aim point; the same in both rows of a pair)"
    units: "deg"
    r446_value: 246
    measured: 267.0575566
    difference: +21.05756  # measured - r446_value; the check: check |ours - R-446| <= 5
    band: 0.000267
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value"
    run: "test_lgc_abort LgcAbort.Fig8_6PrecomputedAimPointTrajectories; scenarios/r446/abort_hohmann_*.yaml; recorded 2026-12-25 at branch fix912 (a new check: our phi_deg, abort point to the CSM at t_A, was compared with R-446's phi before)"
    arithmetic: "flight (P63 and P70/P71 on the LGC's fixed point)"
    cause: "Our t_A is 456 s later than R-446's (fig8_6.t354.t_a_s), and the CSM turns 0.0488 deg/s: 22.3 deg of the 21.1. The aim point's cause: Fig. 8.6's t_A is R-446's polynomial's output; ours is tools/proto/abort_polynomial.py's cubic for the bench's own landing, carried to the hover (460 s; worst residual 100 s), with R-446 8.3.2's own estimate of the injection (the same time and central angle as the landing to the abort point): later than R-446's by 92 s (150 s), 218 s (250 s), 456 s (354 s) and 317 s (459 s), and the free fall and central angle with it. R-446 does not say how it estimated its injections. Independently (the conic of tools/proto/abort_polynomial.py, not the LGC's code): from R-446's own Fig. 8.5 injections (t_T, theta_f) the horizontal rendezvous meets the CSM 75, 88, 216 and 25 s later than R-446's t_A (150*, 250*, 354*, 459*), so R-446's aim points are not those conics either; from our flown injections 51, 293 and 88 s (150*, 354*, 459*). Not explained further."
    docs: "docs/lgc-abort.md#figures"
  - id: fig8_6.t354.t_ff_s
    r446: "Fig. 8.6, abort at 354 s (the descent stage used to 11,000 lb), t, the free-fall time"
    units: "-"
    r446_value: 4880
    measured: 5331.18
    difference: 451.18  # measured - r446_value; the check: check |ours - R-446| <= 60
    band: 0.00533
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value"
    run: "test_lgc_abort LgcAbort.Fig8_6PrecomputedAimPointTrajectories; scenarios/r446/abort_hohmann_*.yaml; recorded 2026-12-24; re-recorded 2026-12-24 (the polynomial carried to the hover, 460 s)"
    arithmetic: "flight (P63 and P70/P71 on the LGC's fixed point)"
    cause: "Fig. 8.6's t_A is R-446's polynomial's output; ours is tools/proto/abort_polynomial.py's cubic for the bench's own landing, carried to the hover (460 s; worst residual 100 s), with R-446 8.3.2's own estimate of the injection (the same time and central angle as the landing to the abort point): later than R-446's by 92 s (150 s), 218 s (250 s), 456 s (354 s) and 317 s (459 s), and the free fall and central angle with it. R-446 does not say how it estimated its injections. Independently (the conic of tools/proto/abort_polynomial.py, not the LGC's code): from R-446's own Fig. 8.5 injections (t_T, theta_f) the horizontal rendezvous meets the CSM 75, 88, 216 and 25 s later than R-446's t_A (150*, 250*, 354*, 459*), so R-446's aim points are not those conics either; from our flown injections 51, 293 and 88 s (150*, 354*, 459*). Not explained further."
    docs: "docs/lgc-abort.md#figures"
  - id: fig8_6.t354.dv2_fps
    r446: "Fig. 8.6, abort at 354 s (the descent stage used to 11,000 lb), Delta V2, the terminal rendezvous Delta V"
    units: "-"
    r446_value: 275
    measured: 616.5209171
    difference: 341.5209171  # measured - r446_value; the check: check |ours - R-446| <= 15
    band: 0.000617
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value"
    run: "test_lgc_abort LgcAbort.Fig8_6PrecomputedAimPointTrajectories; scenarios/r446/abort_hohmann_*.yaml; recorded 2026-12-24; re-recorded 2026-12-24 (the polynomial carried to the hover, 460 s)"
    arithmetic: "flight (P63 and P70/P71 on the LGC's fixed point)"
    cause: "Delta V2 follows the aim point (ours 456 s later than R-446's), and this unstaged abort misses it: the LEM's conic passes 413,878 ft from the aim point at t_A (the staged 354 s abort: 470 ft; docs/lgc-abort.md 'Miss at t_A': the ascent engine's short burn after the staging at 11,000 lb, inside the 1/a_T filter's settling). With the aim point 2 s later than before the polynomial reached the hover, the miss grew from 77,675 ft and Delta V2 from 370 to 617 fps. Not fixed."
    docs: "docs/lgc-abort.md#figures"
  - id: fig8_2.lgc.row1.phi2
    r446: "Fig. 8.2, phi_1 28.9 deg, abort trajectory central angle phi_2, flown by P70 in the LGC"
    units: "deg"
    r446_value: 292
    measured: 185.0029758
    difference: -106.9970  # measured - r446_value; the check: |ours - R-446| <= 5
    band: 0.00019
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value, far above a compiler's reordering (~1e-12), far below any model change"
    run: "test_lgc_abort_coast Fig8_2/LgcAbortCoast.Fig8_2RowFlownByP70/row1; scenarios/r446/abort_coast_hohmann_28_9.yaml (seed 1, IMU perfect); recorded 2026-12-24 at main + the coast abort search"
    arithmetic: "flight fixed point on the bench (P70's search job in the LGC, charging MCTs)"
    cause: "The LGC's search, on its own navigated states and in fixed point, stops where the library's does (fig8_2.row1.phi2.flight: 185.03 deg): Delta V_T is flat along the vertical line and R-446's phi_2 lies on our trajectory family (test_abort_fig8_2 TrajectoryAtR446Phi2). The flown Delta V1, Delta V2 and perilune of this row reproduce R-446's."
    docs: "docs/lgc-abort.md#aborts-from-the-hohmann-coast-r-446-82s-search-in-the-lgc"
  - id: fig8_2.lgc.row2.phi2
    r446: "Fig. 8.2, phi_1 58.4 deg, abort trajectory central angle phi_2, flown by P70 in the LGC"
    units: "deg"
    r446_value: 295
    measured: 301.7256543
    difference: 6.7257  # measured - r446_value; the check: |ours - R-446| <= 5
    band: 0.0003
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value, far above a compiler's reordering (~1e-12), far below any model change"
    run: "test_lgc_abort_coast Fig8_2/LgcAbortCoast.Fig8_2RowFlownByP70/row2; scenarios/r446/abort_coast_hohmann_58_4.yaml (seed 1, IMU perfect); recorded 2026-12-24 at main + the coast abort search"
    arithmetic: "flight fixed point on the bench (P70's search job in the LGC, charging MCTs)"
    cause: "The LGC's search, on its own navigated states and in fixed point, stops where the library's does (fig8_2.row2.phi2.flight: 301.6 deg): Delta V_T is flat along the vertical line and R-446's phi_2 lies on our trajectory family (test_abort_fig8_2 TrajectoryAtR446Phi2). The flown Delta V1, Delta V2 and perilune of this row reproduce R-446's."
    docs: "docs/lgc-abort.md#aborts-from-the-hohmann-coast-r-446-82s-search-in-the-lgc"
  - id: fig6_13.delay_20s.dv2.lgc
    r446: "Fig. 6.13, launch delay 20 s, Delta V2"
    units: "fps"
    r446_value: 155
    measured: 171.4942324
    difference: 16.4942  # measured - r446_value; the check: check |ours - R-446| <= 15
    band: 0.00017
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value, far above a compiler's reordering (~1e-12), far below any model change"
    run: "test_lgc_ascent Rows/LgcAscentFig6_13.LaunchDelayRow/delay_20s; scenarios/r446/fig6_8.yaml (its seed) with ascent_case.launch_delay_s; recorded 2026-12-24 on r446causes (was reproduced under the 'wedge' reading of I0)"
    arithmetic: "the LGC on the bench (P12 and SERVICER in fixed point, IMU and CDU models; scenario seed)"
    cause: "I0 is read as R-446 defines it (Secs. 5.3-5.4, Fig. 5.2: the site's angular distance from the CSM orbit plane), with R'_LEM carried parallel to the CSM track (Fig. 5.5) and the ascent steering into the plane of R'_LEM and the aim point, the one geometry of lgc/targeting and tools/ground/ascent_case. Delta V2 then runs +13.8 to +15.0 fps above R-446 on every Fig. 6.13 row in the double harness (inside the 15 fps tolerance) and the LGC's, on its own navigation (miss at arrival 1.2-1.7 km), 0.1-1.6 fps above that (+14.6, +16.5, +15.0, +15.5, +15.3, +16.3 fps). R-446 inconsistency shown: tools/proto/i0_reading.py (two-body, textbook Lambert) fits, for each printed Delta V2, the out-of-plane offset k I0 of R'_LEM that gives it (theta_0 fitted to the printed alpha1): all of Chapter 5.4's and 6.4's I0 = 0.5 deg numbers (Fig. 6.8, Fig. 6.10, Fig. 5.7 point 5, every Fig. 6.13 row) give k = 0.80-0.82 (+/- 0.02 for the printed digits), while Fig. 7.26's 2.2 deg ascent (closing rate 319 fps) gives k = 0.989 +/- 0.003 and the full-I0 construction reproduces it (321.4 fps). No single reading of I0 makes both chapters hold; the bench keeps the one R-446's text defines."
    docs: "docs/lgc-ascent.md#the-i0-reading"
  - id: fig6_13.delay_60s.dv2.lgc
    r446: "Fig. 6.13, launch delay 60 s, Delta V2"
    units: "fps"
    r446_value: 200
    measured: 215.5448528
    difference: 15.5449  # measured - r446_value; the check: check |ours - R-446| <= 15
    band: 0.00022
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value, far above a compiler's reordering (~1e-12), far below any model change"
    run: "test_lgc_ascent Rows/LgcAscentFig6_13.LaunchDelayRow/delay_60s; scenarios/r446/fig6_8.yaml (its seed) with ascent_case.launch_delay_s; recorded 2026-12-24 on r446causes (was reproduced under the 'wedge' reading of I0)"
    arithmetic: "the LGC on the bench (P12 and SERVICER in fixed point, IMU and CDU models; scenario seed)"
    cause: "I0 is read as R-446 defines it (Secs. 5.3-5.4, Fig. 5.2: the site's angular distance from the CSM orbit plane), with R'_LEM carried parallel to the CSM track (Fig. 5.5) and the ascent steering into the plane of R'_LEM and the aim point, the one geometry of lgc/targeting and tools/ground/ascent_case. Delta V2 then runs +13.8 to +15.0 fps above R-446 on every Fig. 6.13 row in the double harness (inside the 15 fps tolerance) and the LGC's, on its own navigation (miss at arrival 1.2-1.7 km), 0.1-1.6 fps above that (+14.6, +16.5, +15.0, +15.5, +15.3, +16.3 fps). R-446 inconsistency shown: tools/proto/i0_reading.py (two-body, textbook Lambert) fits, for each printed Delta V2, the out-of-plane offset k I0 of R'_LEM that gives it (theta_0 fitted to the printed alpha1): all of Chapter 5.4's and 6.4's I0 = 0.5 deg numbers (Fig. 6.8, Fig. 6.10, Fig. 5.7 point 5, every Fig. 6.13 row) give k = 0.80-0.82 (+/- 0.02 for the printed digits), while Fig. 7.26's 2.2 deg ascent (closing rate 319 fps) gives k = 0.989 +/- 0.003 and the full-I0 construction reproduces it (321.4 fps). No single reading of I0 makes both chapters hold; the bench keeps the one R-446's text defines."
    docs: "docs/lgc-ascent.md#the-i0-reading"
  - id: fig6_13.delay_80s.dv2.lgc
    r446: "Fig. 6.13, launch delay 80 s, Delta V2"
    units: "fps"
    r446_value: 227
    measured: 242.3143598
    difference: 15.3144  # measured - r446_value; the check: check |ours - R-446| <= 15
    band: 0.00024
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value, far above a compiler's reordering (~1e-12), far below any model change"
    run: "test_lgc_ascent Rows/LgcAscentFig6_13.LaunchDelayRow/delay_80s; scenarios/r446/fig6_8.yaml (its seed) with ascent_case.launch_delay_s; recorded 2026-12-24 on r446causes (was reproduced under the 'wedge' reading of I0)"
    arithmetic: "the LGC on the bench (P12 and SERVICER in fixed point, IMU and CDU models; scenario seed)"
    cause: "I0 is read as R-446 defines it (Secs. 5.3-5.4, Fig. 5.2: the site's angular distance from the CSM orbit plane), with R'_LEM carried parallel to the CSM track (Fig. 5.5) and the ascent steering into the plane of R'_LEM and the aim point, the one geometry of lgc/targeting and tools/ground/ascent_case. Delta V2 then runs +13.8 to +15.0 fps above R-446 on every Fig. 6.13 row in the double harness (inside the 15 fps tolerance) and the LGC's, on its own navigation (miss at arrival 1.2-1.7 km), 0.1-1.6 fps above that (+14.6, +16.5, +15.0, +15.5, +15.3, +16.3 fps). R-446 inconsistency shown: tools/proto/i0_reading.py (two-body, textbook Lambert) fits, for each printed Delta V2, the out-of-plane offset k I0 of R'_LEM that gives it (theta_0 fitted to the printed alpha1): all of Chapter 5.4's and 6.4's I0 = 0.5 deg numbers (Fig. 6.8, Fig. 6.10, Fig. 5.7 point 5, every Fig. 6.13 row) give k = 0.80-0.82 (+/- 0.02 for the printed digits), while Fig. 7.26's 2.2 deg ascent (closing rate 319 fps) gives k = 0.989 +/- 0.003 and the full-I0 construction reproduces it (321.4 fps). No single reading of I0 makes both chapters hold; the bench keeps the one R-446's text defines."
    docs: "docs/lgc-ascent.md#the-i0-reading"
  - id: fig6_13.delay_100s.dv2.lgc
    r446: "Fig. 6.13, launch delay 100 s, Delta V2"
    units: "fps"
    r446_value: 255
    measured: 271.2808474
    difference: 16.2808  # measured - r446_value; the check: check |ours - R-446| <= 15
    band: 0.00027
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value, far above a compiler's reordering (~1e-12), far below any model change"
    run: "test_lgc_ascent Rows/LgcAscentFig6_13.LaunchDelayRow/delay_100s; scenarios/r446/fig6_8.yaml (its seed) with ascent_case.launch_delay_s; recorded 2026-12-24 on r446causes (was reproduced under the 'wedge' reading of I0)"
    arithmetic: "the LGC on the bench (P12 and SERVICER in fixed point, IMU and CDU models; scenario seed)"
    cause: "I0 is read as R-446 defines it (Secs. 5.3-5.4, Fig. 5.2: the site's angular distance from the CSM orbit plane), with R'_LEM carried parallel to the CSM track (Fig. 5.5) and the ascent steering into the plane of R'_LEM and the aim point, the one geometry of lgc/targeting and tools/ground/ascent_case. Delta V2 then runs +13.8 to +15.0 fps above R-446 on every Fig. 6.13 row in the double harness (inside the 15 fps tolerance) and the LGC's, on its own navigation (miss at arrival 1.2-1.7 km), 0.1-1.6 fps above that (+14.6, +16.5, +15.0, +15.5, +15.3, +16.3 fps). R-446 inconsistency shown: tools/proto/i0_reading.py (two-body, textbook Lambert) fits, for each printed Delta V2, the out-of-plane offset k I0 of R'_LEM that gives it (theta_0 fitted to the printed alpha1): all of Chapter 5.4's and 6.4's I0 = 0.5 deg numbers (Fig. 6.8, Fig. 6.10, Fig. 5.7 point 5, every Fig. 6.13 row) give k = 0.80-0.82 (+/- 0.02 for the printed digits), while Fig. 7.26's 2.2 deg ascent (closing rate 319 fps) gives k = 0.989 +/- 0.003 and the full-I0 construction reproduces it (321.4 fps). No single reading of I0 makes both chapters hold; the bench keeps the one R-446's text defines."
    docs: "docs/lgc-ascent.md#the-i0-reading"
  - id: fig8_6.t459_staged.t_a_s
    r446: "Fig. 8.6, abort at 459 s (staged at the abort), t_A, the time of arrival (from TIG)"
    units: "s"
    r446_value: 4897
    measured: 5213.77
    difference: 316.77  # measured - r446_value; the check: check |ours - R-446| <= 60
    band: 0.00521
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value"
    run: "test_lgc_abort LgcAbort.Fig8_6PrecomputedAimPointTrajectories; scenarios/r446/abort_hohmann_459*.yaml; recorded 2026-12-24 (the polynomial carried to the hover)"
    arithmetic: "flight (P63 and P70/P71 on the LGC's fixed point)"
    cause: "Fig. 8.6's t_A is R-446's polynomial's output; ours is tools/proto/abort_polynomial.py's cubic for the bench's own landing, carried to the hover (460 s; worst residual 100 s), with R-446 8.3.2's own estimate of the injection (the same time and central angle as the landing to the abort point): later than R-446's by 92 s (150 s), 218 s (250 s), 456 s (354 s) and 317 s (459 s), and the free fall and central angle with it. R-446 does not say how it estimated its injections. Independently (the conic of tools/proto/abort_polynomial.py, not the LGC's code): from R-446's own Fig. 8.5 injections (t_T, theta_f) the horizontal rendezvous meets the CSM 75, 88, 216 and 25 s later than R-446's t_A (150*, 250*, 354*, 459*), so R-446's aim points are not those conics either; from our flown injections 51, 293 and 88 s (150*, 354*, 459*). Not explained further."
    docs: "docs/lgc-abort.md#figures"
  - id: fig8_6.t459_staged.phi_deg
    r446: "Fig. 8.6, abort at 459 s (staged at the abort), phi, the free-fall central angle (injection to the aim point; delta-phi is its unstaged-minus-staged difference)"
    units: "deg"
    r446_value: 206.9
    measured: 222.9538893
    difference: +16.05389  # measured - r446_value; the check: check |ours - R-446| <= 5
    band: 0.000223
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value"
    run: "test_lgc_abort LgcAbort.Fig8_6PrecomputedAimPointTrajectories; scenarios/r446/abort_hohmann_459*.yaml; recorded 2026-12-24 (the polynomial carried to the hover); re-measured 2026-12-25 at branch fix912: compared with our phi_free_fall_deg (injection to the CSM at t_A), as R-446's phi is; before, with our phi_deg (abort point to the aim point, R-446's phi_T): no flown value moved"
    arithmetic: "flight (P63 and P70/P71 on the LGC's fixed point)"
    cause: "R-446's phi is the free fall's central angle, injection to the aim point: its delta-phi column is the unstaged row's phi less the staged row's (0.5, 1.9, 1.2, -0.7), 'the free fall trajectory central angle ... compared'; its phi_T (the same in both rows of a pair) is the powered and free-fall angle, abort point to the aim point (fig8_6.*.phi_t_deg; docs/lgc-abort.md). Ours is the same angle: Fig. 8.6's t_A is R-446's polynomial's output; ours is tools/proto/abort_polynomial.py's cubic for the bench's own landing, carried to the hover (460 s; worst residual 100 s), with R-446 8.3.2's own estimate of the injection (the same time and central angle as the landing to the abort point): later than R-446's by 92 s (150 s), 218 s (250 s), 456 s (354 s) and 317 s (459 s), and the free fall and central angle with it. R-446 does not say how it estimated its injections. Independently (the conic of tools/proto/abort_polynomial.py, not the LGC's code): from R-446's own Fig. 8.5 injections (t_T, theta_f) the horizontal rendezvous meets the CSM 75, 88, 216 and 25 s later than R-446's t_A (150*, 250*, 354*, 459*), so R-446's aim points are not those conics either; from our flown injections 51, 293 and 88 s (150*, 354*, 459*). Not explained further."
    docs: "docs/lgc-abort.md#figures"
  - id: fig8_6.t459_staged.phi_t_deg
    r446: "Fig. 8.6, abort at 459 s (staged at the abort), phi_T, the powered and free-fall central angle (abort point to the aim point; the same in both rows of a pair)"
    units: "deg"
    r446_value: 215
    measured: 231.339402
    difference: +16.3394  # measured - r446_value; the check: check |ours - R-446| <= 5
    band: 0.000231
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value"
    run: "test_lgc_abort LgcAbort.Fig8_6PrecomputedAimPointTrajectories; scenarios/r446/abort_hohmann_*.yaml; recorded 2026-12-25 at branch fix912 (a new check: our phi_deg, abort point to the CSM at t_A, was compared with R-446's phi before)"
    arithmetic: "flight (P63 and P70/P71 on the LGC's fixed point)"
    cause: "Our t_A is 317 s later than R-446's (fig8_6.t459_staged.t_a_s), and the CSM turns 0.0488 deg/s: 15.5 deg of the 16.3. The aim point's cause: Fig. 8.6's t_A is R-446's polynomial's output; ours is tools/proto/abort_polynomial.py's cubic for the bench's own landing, carried to the hover (460 s; worst residual 100 s), with R-446 8.3.2's own estimate of the injection (the same time and central angle as the landing to the abort point): later than R-446's by 92 s (150 s), 218 s (250 s), 456 s (354 s) and 317 s (459 s), and the free fall and central angle with it. R-446 does not say how it estimated its injections. Independently (the conic of tools/proto/abort_polynomial.py, not the LGC's code): from R-446's own Fig. 8.5 injections (t_T, theta_f) the horizontal rendezvous meets the CSM 75, 88, 216 and 25 s later than R-446's t_A (150*, 250*, 354*, 459*), so R-446's aim points are not those conics either; from our flown injections 51, 293 and 88 s (150*, 354*, 459*). Not explained further."
    docs: "docs/lgc-abort.md#figures"
  - id: fig8_6.t459_staged.t_ff_s
    r446: "Fig. 8.6, abort at 459 s (staged at the abort), t, the free-fall time"
    units: "s"
    r446_value: 4088
    measured: 4405.6
    difference: 317.6  # measured - r446_value; the check: check |ours - R-446| <= 60
    band: 0.00441
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value"
    run: "test_lgc_abort LgcAbort.Fig8_6PrecomputedAimPointTrajectories; scenarios/r446/abort_hohmann_459*.yaml; recorded 2026-12-24 (the polynomial carried to the hover)"
    arithmetic: "flight (P63 and P70/P71 on the LGC's fixed point)"
    cause: "Fig. 8.6's t_A is R-446's polynomial's output; ours is tools/proto/abort_polynomial.py's cubic for the bench's own landing, carried to the hover (460 s; worst residual 100 s), with R-446 8.3.2's own estimate of the injection (the same time and central angle as the landing to the abort point): later than R-446's by 92 s (150 s), 218 s (250 s), 456 s (354 s) and 317 s (459 s), and the free fall and central angle with it. R-446 does not say how it estimated its injections. Independently (the conic of tools/proto/abort_polynomial.py, not the LGC's code): from R-446's own Fig. 8.5 injections (t_T, theta_f) the horizontal rendezvous meets the CSM 75, 88, 216 and 25 s later than R-446's t_A (150*, 250*, 354*, 459*), so R-446's aim points are not those conics either; from our flown injections 51, 293 and 88 s (150*, 354*, 459*). Not explained further."
    docs: "docs/lgc-abort.md#figures"
  - id: fig8_6.t459_staged.dv2_fps
    r446: "Fig. 8.6, abort at 459 s (staged at the abort), Delta V2, the terminal rendezvous Delta V"
    units: "fps"
    r446_value: 145
    measured: 160.7992393
    difference: 15.7992393  # measured - r446_value; the check: check |ours - R-446| <= 15
    band: 0.000161
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value"
    run: "test_lgc_abort LgcAbort.Fig8_6PrecomputedAimPointTrajectories; scenarios/r446/abort_hohmann_459*.yaml; recorded 2026-12-24 (the polynomial carried to the hover)"
    arithmetic: "flight (P63 and P70/P71 on the LGC's fixed point)"
    cause: "Delta V2 follows the aim point: ours is 317-456 s later than R-446's (t_A 5,214 against 4,897 s at 459 s, 5,936 against 5,480 s at 354 s), and the rendezvous is made at another point of the CSM orbit."
    docs: "docs/lgc-abort.md#figures"
  - id: fig8_6.t459.t_a_s
    r446: "Fig. 8.6, abort at 459 s (the descent stage used to 11,000 lb), t_A, the time of arrival (from TIG)"
    units: "s"
    r446_value: 4897
    measured: 5213.77
    difference: 316.77  # measured - r446_value; the check: check |ours - R-446| <= 60
    band: 0.00521
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value"
    run: "test_lgc_abort LgcAbort.Fig8_6PrecomputedAimPointTrajectories; scenarios/r446/abort_hohmann_459*.yaml; recorded 2026-12-24 (the polynomial carried to the hover)"
    arithmetic: "flight (P63 and P70/P71 on the LGC's fixed point)"
    cause: "Fig. 8.6's t_A is R-446's polynomial's output; ours is tools/proto/abort_polynomial.py's cubic for the bench's own landing, carried to the hover (460 s; worst residual 100 s), with R-446 8.3.2's own estimate of the injection (the same time and central angle as the landing to the abort point): later than R-446's by 92 s (150 s), 218 s (250 s), 456 s (354 s) and 317 s (459 s), and the free fall and central angle with it. R-446 does not say how it estimated its injections. Independently (the conic of tools/proto/abort_polynomial.py, not the LGC's code): from R-446's own Fig. 8.5 injections (t_T, theta_f) the horizontal rendezvous meets the CSM 75, 88, 216 and 25 s later than R-446's t_A (150*, 250*, 354*, 459*), so R-446's aim points are not those conics either; from our flown injections 51, 293 and 88 s (150*, 354*, 459*). Not explained further."
    docs: "docs/lgc-abort.md#figures"
  - id: fig8_6.t459.phi_deg
    r446: "Fig. 8.6, abort at 459 s (the descent stage used to 11,000 lb), phi, the free-fall central angle (injection to the aim point; delta-phi is its unstaged-minus-staged difference)"
    units: "deg"
    r446_value: 206.2
    measured: 221.6022063
    difference: +15.40221  # measured - r446_value; the check: check |ours - R-446| <= 5
    band: 0.000222
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value"
    run: "test_lgc_abort LgcAbort.Fig8_6PrecomputedAimPointTrajectories; scenarios/r446/abort_hohmann_459*.yaml; recorded 2026-12-24 (the polynomial carried to the hover); re-measured 2026-12-25 at branch fix912: compared with our phi_free_fall_deg (injection to the CSM at t_A), as R-446's phi is; before, with our phi_deg (abort point to the aim point, R-446's phi_T): no flown value moved"
    arithmetic: "flight (P63 and P70/P71 on the LGC's fixed point)"
    cause: "R-446's phi is the free fall's central angle, injection to the aim point: its delta-phi column is the unstaged row's phi less the staged row's (0.5, 1.9, 1.2, -0.7), 'the free fall trajectory central angle ... compared'; its phi_T (the same in both rows of a pair) is the powered and free-fall angle, abort point to the aim point (fig8_6.*.phi_t_deg; docs/lgc-abort.md). Ours is the same angle: Fig. 8.6's t_A is R-446's polynomial's output; ours is tools/proto/abort_polynomial.py's cubic for the bench's own landing, carried to the hover (460 s; worst residual 100 s), with R-446 8.3.2's own estimate of the injection (the same time and central angle as the landing to the abort point): later than R-446's by 92 s (150 s), 218 s (250 s), 456 s (354 s) and 317 s (459 s), and the free fall and central angle with it. R-446 does not say how it estimated its injections. Independently (the conic of tools/proto/abort_polynomial.py, not the LGC's code): from R-446's own Fig. 8.5 injections (t_T, theta_f) the horizontal rendezvous meets the CSM 75, 88, 216 and 25 s later than R-446's t_A (150*, 250*, 354*, 459*), so R-446's aim points are not those conics either; from our flown injections 51, 293 and 88 s (150*, 354*, 459*). Not explained further."
    docs: "docs/lgc-abort.md#figures"
  - id: fig8_6.t459.phi_t_deg
    r446: "Fig. 8.6, abort at 459 s (the descent stage used to 11,000 lb), phi_T, the powered and free-fall central angle (abort point to the aim point; the same in both rows of a pair)"
    units: "deg"
    r446_value: 215
    measured: 231.3394019
    difference: +16.3394  # measured - r446_value; the check: check |ours - R-446| <= 5
    band: 0.000231
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value"
    run: "test_lgc_abort LgcAbort.Fig8_6PrecomputedAimPointTrajectories; scenarios/r446/abort_hohmann_*.yaml; recorded 2026-12-25 at branch fix912 (a new check: our phi_deg, abort point to the CSM at t_A, was compared with R-446's phi before)"
    arithmetic: "flight (P63 and P70/P71 on the LGC's fixed point)"
    cause: "Our t_A is 317 s later than R-446's (fig8_6.t459.t_a_s), and the CSM turns 0.0488 deg/s: 15.5 deg of the 16.3. The aim point's cause: Fig. 8.6's t_A is R-446's polynomial's output; ours is tools/proto/abort_polynomial.py's cubic for the bench's own landing, carried to the hover (460 s; worst residual 100 s), with R-446 8.3.2's own estimate of the injection (the same time and central angle as the landing to the abort point): later than R-446's by 92 s (150 s), 218 s (250 s), 456 s (354 s) and 317 s (459 s), and the free fall and central angle with it. R-446 does not say how it estimated its injections. Independently (the conic of tools/proto/abort_polynomial.py, not the LGC's code): from R-446's own Fig. 8.5 injections (t_T, theta_f) the horizontal rendezvous meets the CSM 75, 88, 216 and 25 s later than R-446's t_A (150*, 250*, 354*, 459*), so R-446's aim points are not those conics either; from our flown injections 51, 293 and 88 s (150*, 354*, 459*). Not explained further."
    docs: "docs/lgc-abort.md#figures"
  - id: fig8_6.t459.t_ff_s
    r446: "Fig. 8.6, abort at 459 s (the descent stage used to 11,000 lb), t, the free-fall time"
    units: "s"
    r446_value: 4136
    measured: 4428.75
    difference: 292.75  # measured - r446_value; the check: check |ours - R-446| <= 60
    band: 0.00443
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value"
    run: "test_lgc_abort LgcAbort.Fig8_6PrecomputedAimPointTrajectories; scenarios/r446/abort_hohmann_459*.yaml; recorded 2026-12-24 (the polynomial carried to the hover)"
    arithmetic: "flight (P63 and P70/P71 on the LGC's fixed point)"
    cause: "Fig. 8.6's t_A is R-446's polynomial's output; ours is tools/proto/abort_polynomial.py's cubic for the bench's own landing, carried to the hover (460 s; worst residual 100 s), with R-446 8.3.2's own estimate of the injection (the same time and central angle as the landing to the abort point): later than R-446's by 92 s (150 s), 218 s (250 s), 456 s (354 s) and 317 s (459 s), and the free fall and central angle with it. R-446 does not say how it estimated its injections. Independently (the conic of tools/proto/abort_polynomial.py, not the LGC's code): from R-446's own Fig. 8.5 injections (t_T, theta_f) the horizontal rendezvous meets the CSM 75, 88, 216 and 25 s later than R-446's t_A (150*, 250*, 354*, 459*), so R-446's aim points are not those conics either; from our flown injections 51, 293 and 88 s (150*, 354*, 459*). Not explained further."
    docs: "docs/lgc-abort.md#figures"
  - id: fig8_6.t459.h_per_nm
    r446: "Fig. 8.6, abort at 459 s (the descent stage used to 11,000 lb), the perilune of the abort trajectory"
    units: "nm"
    r446_value: 6.031814255
    measured: 8.077627305
    difference: 2.04581305  # measured - r446_value; the check: check |ours - R-446| <= 1
    band: 8.08e-06
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value"
    run: "test_lgc_abort LgcAbort.Fig8_6PrecomputedAimPointTrajectories; scenarios/r446/abort_hohmann_459*.yaml; recorded 2026-12-24 (the polynomial carried to the hover)"
    arithmetic: "flight (P63 and P70/P71 on the LGC's fixed point)"
    cause: "Unstated choice quantified, plus R-446's own numbers (tools/proto/fig8_3_t459_causes.py Part 3, two-body Lambert, independent of the bench; ctest fig8_3_t459_causes). R-446's 36,650 ft is not a horizontal injection: at 50,000 ft above circular speed a horizontal injection's perilune is the burnout itself (at 5596 fps it meets the 80 nm circle 222.6 deg on); 5596 fps with a 36,650 ft perilune needs a flight-path angle of +0.80 deg and meets the circle 206.3 deg and 4,144 s on, R-446's phi 206.2 and t 4136: its V1, phi, t and perilune fit together (the Lambert through its printed phi and t: V1 5595.3, Delta V2 185, 37,993 ft at +0.75 deg; all 8 Fig. 8.6 rows' V1 within 2 fps and Delta V2 within 5 fps this way). The perilune follows the aim point. From our own flown unstaged injection (theta_T 23.64 deg, t_T 785.0 s) the Lambert to our t_A 5213.8 s gives 49,077 ft (flown 49,081); to R-446's t_A 4897 s 43,335 ft: the aim point, 317 s later than R-446's (the polynomial's injection estimate, which R-446 does not state; fig8_6.t459.t_a_s), accounts for 5,742 of the 12,431 ft. R-446's own injection (theta_T 22.9, t_T 762) to its t_A: 42,005 ft (-1,329, the injection point). R-446's printed phi is 0.7 deg short of the angle at which its t_A puts the CSM (206.9 deg from its theta_T and the 9.41 deg lag at TIG; the staged row also -0.7, the other rows -0.7..+1.0): at the printed phi and t 37,993 ft (-4,012), so its phi and its t_A cannot both describe the rendezvous point unless its LEM arrived 0.7 deg from the aim point, which R-446 does not say. The last 1,343 ft to 36,650 exceeds the printed values' rounding (883 ft) and is not traced."
    docs: "docs/lgc-abort.md#figures"
  - id: abort_chain_hohmann_300.rdot_500ft_fps
    r446: "R-446 7.6 terminal schedule: -5 fps at 500 ft (the chain through an abort at 300 s)"
    units: "fps"
    r446_value: -5
    measured: -6.086466282
    difference: -1.086466282  # measured - r446_value; the check: check |ours - R-446| <= 1
    band: 6.09e-06
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value"
    run: "test_lgc_abort_chain LgcAbortChain.Hohmann300FromSeparationTo500Ft; scenarios/r446/abort_chain_hohmann_300.yaml; recorded 2026-12-24"
    arithmetic: "flight (the whole chain on the LGC's words)"
    cause: "The last thrust period (at 1,487 ft, from -22.70 fps) aims by Lambert at an intercept T_GO = R / 5 fps = 297 s on (R-446 Fig. 7.14), not at a range rate: it left -6.25 fps along the line of sight (16.44 fps sensed), and the coast to 500 ft -6.09 fps. The navigation is not the cause (velocity error 0.16 fps at the last mark). Before the polynomial reached the hover (an aim point 2 s later) the same chain ended at -5.9 fps. Seed 1; D-8 (-4.79) and D-2 (-4.89) end inside. Not fixed: R-446 7.6 gives the schedule, not a tolerance."
    docs: "docs/lgc-abort.md#rendezvous-after-the-abort-and-speed"
  - id: fig9_3.aco3_incl0.h_p1_nm
    r446: "Fig. 9.3, alpha_co 3 deg, INCL 0 deg, perilune after injection H_P1"
    units: "nm"
    r446_value: 3.5
    measured: -35.69328234
    difference: -39.1933  # measured - r446_value; the check: |ours - R-446| <= 1
    band: 3.6e-05
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value, far above a compiler's reordering (~1e-12), far below any model change"
    run: "test_backup_abort_fig9_3 BackupAbortFig9_3.InjectionOrbits; the injection and CSM states built in the test (profile r446), recorded at branch fig93"
    arithmetic: "double, closed form (the injection state's conic, in the test)"
    cause: "R-446 misprint shown (decimal point): Fig. 9.3 prints H_P1 3.5 nm where the same injection (H_co 50,000 ft, V_co 5,500 fps, this alpha_co and INCL) prints -35 in Fig. 9.4 (and Table 9.1 -36 / -85 nm at alpha_co 3 / 6); ours agrees with Fig. 9.4's within 0.7 nm (reproduced there). The check keeps R-446's printed value; no correction is applied."
    docs: "docs/emergency-launch.md#figs-9394-the-first-correction-from-the-csm"
  - id: fig9_3.aco6_incl0.h_p1_nm
    r446: "Fig. 9.3, alpha_co 6 deg, INCL 0 deg, perilune after injection H_P1"
    units: "nm"
    r446_value: -8.5
    measured: -85.33286814
    difference: -76.8329  # measured - r446_value; the check: |ours - R-446| <= 1
    band: 8.5e-05
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value, far above a compiler's reordering (~1e-12), far below any model change"
    run: "test_backup_abort_fig9_3 BackupAbortFig9_3.InjectionOrbits; the injection and CSM states built in the test (profile r446), recorded at branch fig93"
    arithmetic: "double, closed form (the injection state's conic, in the test)"
    cause: "R-446 misprint shown (decimal point): Fig. 9.3 prints H_P1 -8.5 nm where the same injection (H_co 50,000 ft, V_co 5,500 fps, this alpha_co and INCL) prints -85 in Fig. 9.4 (and Table 9.1 -36 / -85 nm at alpha_co 3 / 6); ours agrees with Fig. 9.4's within 0.7 nm (reproduced there). The check keeps R-446's printed value; no correction is applied."
    docs: "docs/emergency-launch.md#figs-9394-the-first-correction-from-the-csm"
  - id: fig9_3.aco6_incl2.h_p1_nm
    r446: "Fig. 9.3, alpha_co 6 deg, INCL 2 deg, perilune after injection H_P1"
    units: "nm"
    r446_value: -8.4
    measured: -84.30716317
    difference: -75.9072  # measured - r446_value; the check: |ours - R-446| <= 1
    band: 8.4e-05
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value, far above a compiler's reordering (~1e-12), far below any model change"
    run: "test_backup_abort_fig9_3 BackupAbortFig9_3.InjectionOrbits; the injection and CSM states built in the test (profile r446), recorded at branch fig93"
    arithmetic: "double, closed form (the injection state's conic, in the test)"
    cause: "R-446 misprint shown (decimal point): Fig. 9.3 prints H_P1 -8.4 nm where the same injection (H_co 50,000 ft, V_co 5,500 fps, this alpha_co and INCL) prints -84 in Fig. 9.4 (and Table 9.1 -36 / -85 nm at alpha_co 3 / 6); ours agrees with Fig. 9.4's within 0.7 nm (reproduced there). The check keeps R-446's printed value; no correction is applied."
    docs: "docs/emergency-launch.md#figs-9394-the-first-correction-from-the-csm"
  - id: fig9_3.aco3_incl0.h_p2_nm
    r446: "Fig. 9.3, alpha_co 3 deg, INCL 0 deg, perilune after Delta V1, H_P2"
    units: "nm"
    r446_value: 2.5
    measured: 26.2799695
    difference: +23.7800  # measured - r446_value; the check: |ours - R-446| <= 1
    band: 2.6e-05
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value, far above a compiler's reordering (~1e-12), far below any model change"
    run: "test_backup_abort_fig9_3 BackupAbortFig9_3.AimPointAtR446FirstCorrectionTime; the injection and CSM states built in the test (profile r446), recorded at branch fig93"
    arithmetic: "double harness (lgc/targeting abort_aimpoint, reference instance; the injection coast by a Kepler in the test)"
    cause: "Read as a decimal-point misprint of 25 nm, as the same figure's H_P1 column (3.5, -8.5, -8.4 for -35, -85, -84): R-446 9.2.3 states that the perilune after Delta V1 was held at or above 50,000 ft (8.2 nm), which 2.5 nm would break; at R-446's own (t_phi1, phi_2) our conic's perilune is 25.8 nm (tools/proto/fig9_3_backup_abort.py, and this test's Lambert), ours at the search's minimum 26.3 nm. The check keeps the printed value."
    docs: "docs/emergency-launch.md#figs-9394-the-first-correction-from-the-csm"
  - id: fig9_3.aco6_incl0.h_p2_nm
    r446: "Fig. 9.3, alpha_co 6 deg, INCL 0 deg, perilune after Delta V1, H_P2"
    units: "nm"
    r446_value: 5.4
    measured: 53.11351696
    difference: +47.7135  # measured - r446_value; the check: |ours - R-446| <= 1
    band: 5.3e-05
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value, far above a compiler's reordering (~1e-12), far below any model change"
    run: "test_backup_abort_fig9_3 BackupAbortFig9_3.AimPointAtR446FirstCorrectionTime; the injection and CSM states built in the test (profile r446), recorded at branch fig93"
    arithmetic: "double harness (lgc/targeting abort_aimpoint, reference instance; the injection coast by a Kepler in the test)"
    cause: "Read as a decimal-point misprint of 54 nm, as the same figure's H_P1 column (3.5, -8.5, -8.4 for -35, -85, -84): R-446 9.2.3 states that the perilune after Delta V1 was held at or above 50,000 ft (8.2 nm), which 5.4 nm would break; at R-446's own (t_phi1, phi_2) our conic's perilune is 53.0 nm (tools/proto/fig9_3_backup_abort.py, and this test's Lambert), ours at the search's minimum 53.1 nm. The check keeps the printed value."
    docs: "docs/emergency-launch.md#figs-9394-the-first-correction-from-the-csm"
  - id: fig9_3.aco6_incl2.h_p2_nm
    r446: "Fig. 9.3, alpha_co 6 deg, INCL 2 deg, perilune after Delta V1, H_P2"
    units: "nm"
    r446_value: 1.5
    measured: 31.95546928
    difference: +30.4555  # measured - r446_value; the check: |ours - R-446| <= 1
    band: 3.2e-05
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value, far above a compiler's reordering (~1e-12), far below any model change"
    run: "test_backup_abort_fig9_3 BackupAbortFig9_3.AimPointAtR446FirstCorrectionTime; the injection and CSM states built in the test (profile r446), recorded at branch fig93"
    arithmetic: "double harness (lgc/targeting abort_aimpoint, reference instance; the injection coast by a Kepler in the test)"
    cause: "Read as a decimal-point misprint of 15 nm, as the same figure's H_P1 column (3.5, -8.5, -8.4 for -35, -85, -84): R-446 9.2.3 states that the perilune after Delta V1 was held at or above 50,000 ft (8.2 nm), which 1.5 nm would break; at R-446's own (t_phi1, phi_2) our conic's perilune is 14.5 nm (tools/proto/fig9_3_backup_abort.py, and this test's Lambert), ours at the search's minimum 32.0 nm. Ours here is the search's minimum at phi_2 86 deg, not R-446's 52 deg (see fig9_3.aco6_incl2.phi_2_deg); at R-446's phi_2 it is 14.5 nm. The check keeps the printed value."
    docs: "docs/emergency-launch.md#figs-9394-the-first-correction-from-the-csm"
  - id: fig9_3.aco6_incl2.phi_2_deg
    r446: "Fig. 9.3, alpha_co 6 deg, INCL 2 deg, central angle Delta V1 to intercept, phi_2"
    units: "deg"
    r446_value: 52
    measured: 86.01763335
    difference: +34.0176  # measured - r446_value; the check: |ours - R-446| <= 5
    band: 8.6e-05
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value, far above a compiler's reordering (~1e-12), far below any model change"
    run: "test_backup_abort_fig9_3 BackupAbortFig9_3.AimPointAtR446FirstCorrectionTime; the injection and CSM states built in the test (profile r446), recorded at branch fig93"
    arithmetic: "double harness (lgc/targeting abort_aimpoint, reference instance; the injection coast by a Kepler in the test)"
    cause: "R-446 inconsistency shown (tools/proto/fig9_3_incl_phi2.py, two-body, independent of the bench; ctest fig9_3_incl_phi2). (1) The row's own numbers do not fit together: its H_P1 -84, H_A1 116, phi_1 31 deg, INCL 2 deg (node at the injection), phi_2 52 deg and H_P2 15 nm fix the transfer to the CSM's circle. Over every rounding interval that transfer needs Delta V1 409.6-417.8 and Delta V2 149.7-153.5 fps (Delta V_T 565.2), not the printed 431 / 132. Every other row of Figs. 9.3/9.4 holds its printed split within 1.4 fps. (2) phi_2 52 deg is the least Delta V_T at t_phi1 600 s only for a search that does not see the LEM's out-of-plane state: with that state dropped the search gives 52.1 deg, and the exact transfer there gives R-446's other cells (Delta V_T 564.9, H_P2 14.6, H_A2 80.6). With the state seen (the bench, either INCL reading) the minimum is 86.0 deg, 533.7 fps. The same blind search puts Fig. 9.4's INCL row at 326 deg / 618 fps against R-446's 311 / 578, which the exact search reproduces (312.0 / 577.5). With the LEM's out-of-plane position and velocity scaled by 0-1.25, no scaling reproduces both rows' phi_2 within 5 deg (Fig. 9.3's needs at most 0.25 of the position, Fig. 9.4's at least 0.75). Also tested on all 8 rows and excluded: CSM behind, position projected (R-446 7.4), least Delta V1, least Delta V2, earliest intercept within the limits, the sequencer's first acceptable trial walking t_A down, a cap on t_A; the perilune limit and the 630 fps budget do not bind; tracking does not separate 52 from 86 deg (greatest range 25.8 nm, line of sight clear). R-446 gives no lighting data. So R-446's two INCL rows were not computed the same way. The bench keeps the rule that reproduces the other seven rows."
    docs: "docs/emergency-launch.md#figs-9394-the-first-correction-from-the-csm"
  - id: fig9_3.aco6_incl2.dvt_fps
    r446: "Fig. 9.3, alpha_co 6 deg, INCL 2 deg, Delta V_T = Delta V1 + Delta V2"
    units: "fps"
    r446_value: 563
    measured: 533.7219753
    difference: -29.2780  # measured - r446_value; the check: |ours - R-446| <= 15
    band: 0.00053
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value, far above a compiler's reordering (~1e-12), far below any model change"
    run: "test_backup_abort_fig9_3 BackupAbortFig9_3.AimPointAtR446FirstCorrectionTime; the injection and CSM states built in the test (profile r446), recorded at branch fig93"
    arithmetic: "double harness (lgc/targeting abort_aimpoint, reference instance; the injection coast by a Kepler in the test)"
    cause: "R-446 inconsistency shown (tools/proto/fig9_3_incl_phi2.py, two-body, independent of the bench; ctest fig9_3_incl_phi2). (1) The row's own numbers do not fit together: its H_P1 -84, H_A1 116, phi_1 31 deg, INCL 2 deg (node at the injection), phi_2 52 deg and H_P2 15 nm fix the transfer to the CSM's circle. Over every rounding interval that transfer needs Delta V1 409.6-417.8 and Delta V2 149.7-153.5 fps (Delta V_T 565.2), not the printed 431 / 132. Every other row of Figs. 9.3/9.4 holds its printed split within 1.4 fps. (2) phi_2 52 deg is the least Delta V_T at t_phi1 600 s only for a search that does not see the LEM's out-of-plane state: with that state dropped the search gives 52.1 deg, and the exact transfer there gives R-446's other cells (Delta V_T 564.9, H_P2 14.6, H_A2 80.6). With the state seen (the bench, either INCL reading) the minimum is 86.0 deg, 533.7 fps. The same blind search puts Fig. 9.4's INCL row at 326 deg / 618 fps against R-446's 311 / 578, which the exact search reproduces (312.0 / 577.5). With the LEM's out-of-plane position and velocity scaled by 0-1.25, no scaling reproduces both rows' phi_2 within 5 deg (Fig. 9.3's needs at most 0.25 of the position, Fig. 9.4's at least 0.75). Also tested on all 8 rows and excluded: CSM behind, position projected (R-446 7.4), least Delta V1, least Delta V2, earliest intercept within the limits, the sequencer's first acceptable trial walking t_A down, a cap on t_A; the perilune limit and the 630 fps budget do not bind; tracking does not separate 52 from 86 deg (greatest range 25.8 nm, line of sight clear). R-446 gives no lighting data. So R-446's two INCL rows were not computed the same way. The bench keeps the rule that reproduces the other seven rows. Ours, 533.7 fps, is the exact minimum at 86.0 deg; R-446's 563 is the exact transfer's Delta V_T at its own 52 deg (565.2)."
    docs: "docs/emergency-launch.md#figs-9394-the-first-correction-from-the-csm"
  - id: fig9_4.aco6_incl2.h_a2_nm
    r446: "Fig. 9.4, alpha_co 6 deg, INCL 2 deg, apolune after Delta V1, H_A2"
    units: "nm"
    r446_value: 109
    measured: 100.8823965
    difference: -8.1176  # measured - r446_value; the check: |ours - R-446| <= 1
    band: 0.0001
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value, far above a compiler's reordering (~1e-12), far below any model change"
    run: "test_backup_abort_fig9_3 BackupAbortFig9_3.AimPointAtR446FirstCorrectionTime; the injection and CSM states built in the test (profile r446), recorded at branch fig93"
    arithmetic: "double harness (lgc/targeting abort_aimpoint, reference instance; the injection coast by a Kepler in the test)"
    cause: "R-446 inconsistency shown: the row's own numbers imply H_A2 99.6-102.0 nm, not 109. tools/proto/fig9_4_ha2_geometry.py (two-body, independent of the bench; ctest fig9_4_ha2_geometry) takes the burn point from the row's H_P1 -84, H_A1 116 and phi_1 59 deg (100.3 nm) and the intercept on the CSM's 80 nm circle phi_2 311 deg on: with the printed H_P2 15 nm the only conic has H_A2 100.7 nm, 99.6-102.0 over every number's rounding interval. The same calculation gives every other row of Figs. 9.3-9.4 its printed H_A2 (Fig. 9.3 with its H_P1/H_P2 decimal misprints read). Ours, 100.9 nm at R-446's own (t_phi1 1200 s, phi_2 311 deg), with Delta V1, H_P2 and Delta V_T agreeing (286.8 / 14.5 / 577.6 against 286 / 15 / 578), is what R-446's row implies."
    docs: "docs/emergency-launch.md#figs-9394-the-first-correction-from-the-csm"
  - id: fig9_3.aco0_incl0.min_over_t1.t_phi1_s
    r446: "Fig. 9.3, alpha_co 0 deg, INCL 0 deg, t_phi1 against the least-Delta V_T t1"
    units: "s"
    r446_value: 780
    measured: 600
    difference: -180.0000  # measured - r446_value; the check: |ours - R-446| <= 60
    band: 0.0006
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value, far above a compiler's reordering (~1e-12), far below any model change"
    run: "test_backup_abort_fig9_3 BackupAbortFig9_3.FirstCorrectionTimeIsNotTheLeastDeltaVT; the injection and CSM states built in the test (profile r446), recorded at branch fig93"
    arithmetic: "double harness (lgc/targeting abort_aimpoint, reference instance; the injection coast by a Kepler in the test)"
    cause: "R-446 does not say how t_phi1 was chosen (9.2.3: at least 10 min of tracking, Delta V_T within 630 fps). Our least Delta V_T over t1 (600-3600 s on the 60 s radar-measurement grid, the Secs. 5.4/8.2 search at each t1, perilune >= 50,000 ft, budget 630 fps) is at 600 s: 430.4 fps, phi_2 240.2 deg, against 444.8 fps at R-446's 780 s (14.4 fps more; R-446 prints 450). At R-446's t_phi1 the same search reproduces the row (ids fig9_3.aco0_incl0.*). No criterion tried reproduces all eight t_phi1 (tools/proto/fig9_3_backup_abort.py: least Delta V_T with t1 on 60, 100, 200 or 600 s grids, perilune limit none / 0 / 30,000 / 50,000 ft, the earliest t1 with Delta V_T <= 630 or <= 610 fps); the 600 s grid gives 2 of 8 (Fig. 9.4 alpha_co 3 and 6 / INCL 2)."
    docs: "docs/emergency-launch.md#figs-9394-the-first-correction-from-the-csm"
  - id: fig9_3.aco3_incl0.min_over_t1.t_phi1_s
    r446: "Fig. 9.3, alpha_co 3 deg, INCL 0 deg, t_phi1 against the least-Delta V_T t1"
    units: "s"
    r446_value: 1200
    measured: 1740
    difference: +540.0000  # measured - r446_value; the check: |ours - R-446| <= 60
    band: 0.0017
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value, far above a compiler's reordering (~1e-12), far below any model change"
    run: "test_backup_abort_fig9_3 BackupAbortFig9_3.FirstCorrectionTimeIsNotTheLeastDeltaVT; the injection and CSM states built in the test (profile r446), recorded at branch fig93"
    arithmetic: "double harness (lgc/targeting abort_aimpoint, reference instance; the injection coast by a Kepler in the test)"
    cause: "R-446 does not say how t_phi1 was chosen (9.2.3: at least 10 min of tracking, Delta V_T within 630 fps). Our least Delta V_T over t1 (600-3600 s on the 60 s radar-measurement grid, the Secs. 5.4/8.2 search at each t1, perilune >= 50,000 ft, budget 630 fps) is at 1740 s: 258.5 fps, phi_2 231.9 deg, against 268.7 fps at R-446's 1200 s (10.2 fps more; R-446 prints 275). At R-446's t_phi1 the same search reproduces the row (ids fig9_3.aco3_incl0.*). No criterion tried reproduces all eight t_phi1 (tools/proto/fig9_3_backup_abort.py: least Delta V_T with t1 on 60, 100, 200 or 600 s grids, perilune limit none / 0 / 30,000 / 50,000 ft, the earliest t1 with Delta V_T <= 630 or <= 610 fps); the 600 s grid gives 2 of 8 (Fig. 9.4 alpha_co 3 and 6 / INCL 2)."
    docs: "docs/emergency-launch.md#figs-9394-the-first-correction-from-the-csm"
  - id: fig9_3.aco6_incl0.min_over_t1.t_phi1_s
    r446: "Fig. 9.3, alpha_co 6 deg, INCL 0 deg, t_phi1 against the least-Delta V_T t1"
    units: "s"
    r446_value: 1200
    measured: 1860
    difference: +660.0000  # measured - r446_value; the check: |ours - R-446| <= 60
    band: 0.0019
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value, far above a compiler's reordering (~1e-12), far below any model change"
    run: "test_backup_abort_fig9_3 BackupAbortFig9_3.FirstCorrectionTimeIsNotTheLeastDeltaVT; the injection and CSM states built in the test (profile r446), recorded at branch fig93"
    arithmetic: "double harness (lgc/targeting abort_aimpoint, reference instance; the injection coast by a Kepler in the test)"
    cause: "R-446 does not say how t_phi1 was chosen (9.2.3: at least 10 min of tracking, Delta V_T within 630 fps). Our least Delta V_T over t1 (600-3600 s on the 60 s radar-measurement grid, the Secs. 5.4/8.2 search at each t1, perilune >= 50,000 ft, budget 630 fps) is at 1860 s: 370.3 fps, phi_2 266.8 deg, against 407.5 fps at R-446's 1200 s (37.2 fps more; R-446 prints 408). At R-446's t_phi1 the same search reproduces the row (ids fig9_3.aco6_incl0.*). No criterion tried reproduces all eight t_phi1 (tools/proto/fig9_3_backup_abort.py: least Delta V_T with t1 on 60, 100, 200 or 600 s grids, perilune limit none / 0 / 30,000 / 50,000 ft, the earliest t1 with Delta V_T <= 630 or <= 610 fps); the 600 s grid gives 2 of 8 (Fig. 9.4 alpha_co 3 and 6 / INCL 2)."
    docs: "docs/emergency-launch.md#figs-9394-the-first-correction-from-the-csm"
  - id: fig9_3.aco6_incl2.min_over_t1.t_phi1_s
    r446: "Fig. 9.3, alpha_co 6 deg, INCL 2 deg, t_phi1 against the least-Delta V_T t1"
    units: "s"
    r446_value: 600
    measured: 1860
    difference: +1260.0000  # measured - r446_value; the check: |ours - R-446| <= 60
    band: 0.0019
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value, far above a compiler's reordering (~1e-12), far below any model change"
    run: "test_backup_abort_fig9_3 BackupAbortFig9_3.FirstCorrectionTimeIsNotTheLeastDeltaVT; the injection and CSM states built in the test (profile r446), recorded at branch fig93"
    arithmetic: "double harness (lgc/targeting abort_aimpoint, reference instance; the injection coast by a Kepler in the test)"
    cause: "R-446 does not say how t_phi1 was chosen (9.2.3: at least 10 min of tracking, Delta V_T within 630 fps). Our least Delta V_T over t1 (600-3600 s on the 60 s radar-measurement grid, the Secs. 5.4/8.2 search at each t1, perilune >= 50,000 ft, budget 630 fps) is at 1860 s: 449.5 fps, phi_2 270.8 deg, against 533.7 fps at R-446's 600 s (84.2 fps more; R-446 prints 563). At R-446's t_phi1 the same search reproduces the row (ids fig9_3.aco6_incl2.*). No criterion tried reproduces all eight t_phi1 (tools/proto/fig9_3_backup_abort.py: least Delta V_T with t1 on 60, 100, 200 or 600 s grids, perilune limit none / 0 / 30,000 / 50,000 ft, the earliest t1 with Delta V_T <= 630 or <= 610 fps); the 600 s grid gives 2 of 8 (Fig. 9.4 alpha_co 3 and 6 / INCL 2)."
    docs: "docs/emergency-launch.md#figs-9394-the-first-correction-from-the-csm"
  - id: fig9_4.aco0_incl0.min_over_t1.t_phi1_s
    r446: "Fig. 9.4, alpha_co 0 deg, INCL 0 deg, t_phi1 against the least-Delta V_T t1"
    units: "s"
    r446_value: 1380
    measured: 1020
    difference: -360.0000  # measured - r446_value; the check: |ours - R-446| <= 60
    band: 0.001
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value, far above a compiler's reordering (~1e-12), far below any model change"
    run: "test_backup_abort_fig9_3 BackupAbortFig9_3.FirstCorrectionTimeIsNotTheLeastDeltaVT; the injection and CSM states built in the test (profile r446), recorded at branch fig93"
    arithmetic: "double harness (lgc/targeting abort_aimpoint, reference instance; the injection coast by a Kepler in the test)"
    cause: "R-446 does not say how t_phi1 was chosen (9.2.3: at least 10 min of tracking, Delta V_T within 630 fps). Our least Delta V_T over t1 (600-3600 s on the 60 s radar-measurement grid, the Secs. 5.4/8.2 search at each t1, perilune >= 50,000 ft, budget 630 fps) is at 1020 s: 177.7 fps, phi_2 170.9 deg, against 192.0 fps at R-446's 1380 s (14.3 fps more; R-446 prints 189). At R-446's t_phi1 the same search reproduces the row (ids fig9_4.aco0_incl0.*). No criterion tried reproduces all eight t_phi1 (tools/proto/fig9_3_backup_abort.py: least Delta V_T with t1 on 60, 100, 200 or 600 s grids, perilune limit none / 0 / 30,000 / 50,000 ft, the earliest t1 with Delta V_T <= 630 or <= 610 fps); the 600 s grid gives 2 of 8 (Fig. 9.4 alpha_co 3 and 6 / INCL 2)."
    docs: "docs/emergency-launch.md#figs-9394-the-first-correction-from-the-csm"
  - id: fig9_4.aco3_incl0.min_over_t1.t_phi1_s
    r446: "Fig. 9.4, alpha_co 3 deg, INCL 0 deg, t_phi1 against the least-Delta V_T t1"
    units: "s"
    r446_value: 2400
    measured: 2280
    difference: -120.0000  # measured - r446_value; the check: |ours - R-446| <= 60
    band: 0.0023
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value, far above a compiler's reordering (~1e-12), far below any model change"
    run: "test_backup_abort_fig9_3 BackupAbortFig9_3.FirstCorrectionTimeIsNotTheLeastDeltaVT; the injection and CSM states built in the test (profile r446), recorded at branch fig93"
    arithmetic: "double harness (lgc/targeting abort_aimpoint, reference instance; the injection coast by a Kepler in the test)"
    cause: "R-446 does not say how t_phi1 was chosen (9.2.3: at least 10 min of tracking, Delta V_T within 630 fps). Our least Delta V_T over t1 (600-3600 s on the 60 s radar-measurement grid, the Secs. 5.4/8.2 search at each t1, perilune >= 50,000 ft, budget 630 fps) is at 2280 s: 181.5 fps, phi_2 276.6 deg, against 182.8 fps at R-446's 2400 s (1.3 fps more; R-446 prints 184). At R-446's t_phi1 the same search reproduces the row (ids fig9_4.aco3_incl0.*). No criterion tried reproduces all eight t_phi1 (tools/proto/fig9_3_backup_abort.py: least Delta V_T with t1 on 60, 100, 200 or 600 s grids, perilune limit none / 0 / 30,000 / 50,000 ft, the earliest t1 with Delta V_T <= 630 or <= 610 fps); the 600 s grid gives 2 of 8 (Fig. 9.4 alpha_co 3 and 6 / INCL 2)."
    docs: "docs/emergency-launch.md#figs-9394-the-first-correction-from-the-csm"
  - id: fig9_4.aco6_incl0.min_over_t1.t_phi1_s
    r446: "Fig. 9.4, alpha_co 6 deg, INCL 0 deg, t_phi1 against the least-Delta V_T t1"
    units: "s"
    r446_value: 800
    measured: 1140
    difference: +340.0000  # measured - r446_value; the check: |ours - R-446| <= 60
    band: 0.0011
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value, far above a compiler's reordering (~1e-12), far below any model change"
    run: "test_backup_abort_fig9_3 BackupAbortFig9_3.FirstCorrectionTimeIsNotTheLeastDeltaVT; the injection and CSM states built in the test (profile r446), recorded at branch fig93"
    arithmetic: "double harness (lgc/targeting abort_aimpoint, reference instance; the injection coast by a Kepler in the test)"
    cause: "R-446 does not say how t_phi1 was chosen (9.2.3: at least 10 min of tracking, Delta V_T within 630 fps). Our least Delta V_T over t1 (600-3600 s on the 60 s radar-measurement grid, the Secs. 5.4/8.2 search at each t1, perilune >= 50,000 ft, budget 630 fps) is at 1140 s: 443.4 fps, phi_2 332.0 deg, against 568.1 fps at R-446's 800 s (124.7 fps more; R-446 prints 568). At R-446's t_phi1 the same search reproduces the row (ids fig9_4.aco6_incl0.*). No criterion tried reproduces all eight t_phi1 (tools/proto/fig9_3_backup_abort.py: least Delta V_T with t1 on 60, 100, 200 or 600 s grids, perilune limit none / 0 / 30,000 / 50,000 ft, the earliest t1 with Delta V_T <= 630 or <= 610 fps); the 600 s grid gives 2 of 8 (Fig. 9.4 alpha_co 3 and 6 / INCL 2)."
    docs: "docs/emergency-launch.md#figs-9394-the-first-correction-from-the-csm"
  - id: fig9_4.aco6_incl2.min_over_t1.t_phi1_s
    r446: "Fig. 9.4, alpha_co 6 deg, INCL 2 deg, t_phi1 against the least-Delta V_T t1"
    units: "s"
    r446_value: 1200
    measured: 1380
    difference: +180.0000  # measured - r446_value; the check: |ours - R-446| <= 60
    band: 0.0014
    noise: deterministic
    band_why: "no random draw: the same code gives the same bytes; 1e-6 of the value, far above a compiler's reordering (~1e-12), far below any model change"
    run: "test_backup_abort_fig9_3 BackupAbortFig9_3.FirstCorrectionTimeIsNotTheLeastDeltaVT; the injection and CSM states built in the test (profile r446), recorded at branch fig93"
    arithmetic: "double harness (lgc/targeting abort_aimpoint, reference instance; the injection coast by a Kepler in the test)"
    cause: "R-446 does not say how t_phi1 was chosen (9.2.3: at least 10 min of tracking, Delta V_T within 630 fps). Our least Delta V_T over t1 (600-3600 s on the 60 s radar-measurement grid, the Secs. 5.4/8.2 search at each t1, perilune >= 50,000 ft, budget 630 fps) is at 1380 s: 549.2 fps, phi_2 302.0 deg, against 577.5 fps at R-446's 1200 s (28.3 fps more; R-446 prints 578). At R-446's t_phi1 the same search reproduces the row (ids fig9_4.aco6_incl2.*). No criterion tried reproduces all eight t_phi1 (tools/proto/fig9_3_backup_abort.py: least Delta V_T with t1 on 60, 100, 200 or 600 s grids, perilune limit none / 0 / 30,000 / 50,000 ft, the earliest t1 with Delta V_T <= 630 or <= 610 fps); the 600 s grid gives 2 of 8 (Fig. 9.4 alpha_co 3 and 6 / INCL 2)."
    docs: "docs/emergency-launch.md#figs-9394-the-first-correction-from-the-csm"
  - id: fig9_3.aco0_incl0.flown_dvt_fps.loop
    r446: "Fig. 9.3, alpha_co 0 deg, INCL 0 deg, Delta V_T flown: the sensed Delta V1 plus the truth LEM-CSM velocity difference at the CMC's t_A, in the loop"
    units: "fps"
    r446_value: 450
    measured: 433.1152079
    difference: -16.8848  # measured - r446_value; the check: |ours - R-446| <= 15
    band: 0.0043
    noise: deterministic
    band_why: "seeded (seed 1: the RR's noise of R-446 9.2.3): the same code gives the same bytes (test BackupAbortFig9_3LoopRuns.Deterministic); 1e-5 of the value, far above a compiler's reordering, far below any model change"
    run: "test_backup_abort_fig9_3_loop Rows/BackupAbortFig9_3Loop.FirstCorrectionFromTheCsm; scenarios/r446/backup_abort_fig9_9.yaml with R-446's alpha_co, INCL, t_phi1 set, recorded at branch cmc93"
    arithmetic: "flight (the CMC's cmc_monitor and cmc_backup_targeting on its words; the truth and the back-up G&N in double)"
    cause: "The flown Delta V_T is the sensed Delta V1 plus the truth's LEM-CSM velocity difference at the CMC's t_A, where the LEM misses the CSM by 2.80 nm (the CMC's navigation error at its pad, R-446 9.2.3.1's 3-4 nm): the velocity difference there is not the planned Delta V2 (planned 299.6 fps, found 286.8). R-446's later corrections for such a miss (16.9 fps for its 3.9 nm, 9.2.3.1) are not flown. The CMC's own Delta V_T (fig9_3.aco0_incl0.dvt_fps.loop) is within tolerance."
    docs: "docs/emergency-launch.md#figs-9394-in-the-loop"
  - id: fig9_3.aco3_incl0.h_p2_nm.loop
    r446: "Fig. 9.3, alpha_co 3 deg, INCL 0 deg, perilune after Delta V1, H_P2 (the truth after the back-up G&N's burn), in the loop"
    units: "nm"
    r446_value: 2.5
    measured: 26.61502067
    difference: +24.1150  # measured - r446_value; the check: |ours - R-446| <= 1
    band: 0.00027
    noise: deterministic
    band_why: "seeded (seed 1: the RR's noise of R-446 9.2.3): the same code gives the same bytes (test BackupAbortFig9_3LoopRuns.Deterministic); 1e-5 of the value, far above a compiler's reordering, far below any model change"
    run: "test_backup_abort_fig9_3_loop Rows/BackupAbortFig9_3Loop.FirstCorrectionFromTheCsm; scenarios/r446/backup_abort_fig9_9.yaml with R-446's alpha_co, INCL, t_phi1 set, recorded at branch cmc93"
    arithmetic: "flight (the CMC's cmc_monitor and cmc_backup_targeting on its words; the truth and the back-up G&N in double)"
    cause: "Read as a decimal-point misprint (25, 54, 15 nm; see fig9_3.aco3_incl0.h_p2_nm, the double harness's entry): R-446 9.2.3 holds the perilune after Delta V1 at or above 50,000 ft (8.2 nm). In the loop ours is the harness's 26.28 nm moved by the CMC's navigation error at its pad (its LEM at t1 978 ft, 1.1 fps off the exact coast)."
    docs: "docs/emergency-launch.md#figs-9394-in-the-loop"
  - id: fig9_3.aco6_incl0.h_p2_nm.loop
    r446: "Fig. 9.3, alpha_co 6 deg, INCL 0 deg, perilune after Delta V1, H_P2 (the truth after the back-up G&N's burn), in the loop"
    units: "nm"
    r446_value: 5.4
    measured: 53.54520913
    difference: +48.1452  # measured - r446_value; the check: |ours - R-446| <= 1
    band: 0.00054
    noise: deterministic
    band_why: "seeded (seed 1: the RR's noise of R-446 9.2.3): the same code gives the same bytes (test BackupAbortFig9_3LoopRuns.Deterministic); 1e-5 of the value, far above a compiler's reordering, far below any model change"
    run: "test_backup_abort_fig9_3_loop Rows/BackupAbortFig9_3Loop.FirstCorrectionFromTheCsm; scenarios/r446/backup_abort_fig9_9.yaml with R-446's alpha_co, INCL, t_phi1 set, recorded at branch cmc93"
    arithmetic: "flight (the CMC's cmc_monitor and cmc_backup_targeting on its words; the truth and the back-up G&N in double)"
    cause: "Read as a decimal-point misprint (25, 54, 15 nm; see fig9_3.aco6_incl0.h_p2_nm, the double harness's entry): R-446 9.2.3 holds the perilune after Delta V1 at or above 50,000 ft (8.2 nm). In the loop ours is the harness's 53.11 nm moved by the CMC's navigation error at its pad (its LEM at t1 616 ft, 0.7 fps off the exact coast)."
    docs: "docs/emergency-launch.md#figs-9394-in-the-loop"
  - id: fig9_3.aco6_incl0.flown_dvt_fps.loop
    r446: "Fig. 9.3, alpha_co 6 deg, INCL 0 deg, Delta V_T flown: the sensed Delta V1 plus the truth LEM-CSM velocity difference at the CMC's t_A, in the loop"
    units: "fps"
    r446_value: 408
    measured: 424.5867349
    difference: +16.5867  # measured - r446_value; the check: |ours - R-446| <= 15
    band: 0.0042
    noise: deterministic
    band_why: "seeded (seed 1: the RR's noise of R-446 9.2.3): the same code gives the same bytes (test BackupAbortFig9_3LoopRuns.Deterministic); 1e-5 of the value, far above a compiler's reordering, far below any model change"
    run: "test_backup_abort_fig9_3_loop Rows/BackupAbortFig9_3Loop.FirstCorrectionFromTheCsm; scenarios/r446/backup_abort_fig9_9.yaml with R-446's alpha_co, INCL, t_phi1 set, recorded at branch cmc93"
    arithmetic: "flight (the CMC's cmc_monitor and cmc_backup_targeting on its words; the truth and the back-up G&N in double)"
    cause: "The flown Delta V_T is the sensed Delta V1 plus the truth's LEM-CSM velocity difference at the CMC's t_A, where the LEM misses the CSM by 3.44 nm (the CMC's navigation error at its pad, R-446 9.2.3.1's 3-4 nm): the velocity difference there is not the planned Delta V2 (planned 138.5 fps, found 155.6). R-446's later corrections for such a miss (16.9 fps for its 3.9 nm, 9.2.3.1) are not flown. The CMC's own Delta V_T (fig9_3.aco6_incl0.dvt_fps.loop) is within tolerance."
    docs: "docs/emergency-launch.md#figs-9394-in-the-loop"
  - id: fig9_3.aco6_incl2.h_p2_nm.loop
    r446: "Fig. 9.3, alpha_co 6 deg, INCL 2 deg, perilune after Delta V1, H_P2 (the truth after the back-up G&N's burn), in the loop"
    units: "nm"
    r446_value: 1.5
    measured: 34.26767327
    difference: +32.7677  # measured - r446_value; the check: |ours - R-446| <= 1
    band: 0.00034
    noise: deterministic
    band_why: "seeded (seed 1: the RR's noise of R-446 9.2.3): the same code gives the same bytes (test BackupAbortFig9_3LoopRuns.Deterministic); 1e-5 of the value, far above a compiler's reordering, far below any model change"
    run: "test_backup_abort_fig9_3_loop Rows/BackupAbortFig9_3Loop.FirstCorrectionFromTheCsm; scenarios/r446/backup_abort_fig9_9.yaml with R-446's alpha_co, INCL, t_phi1 set, recorded at branch cmc93"
    arithmetic: "flight (the CMC's cmc_monitor and cmc_backup_targeting on its words; the truth and the back-up G&N in double)"
    cause: "Read as a decimal-point misprint (25, 54, 15 nm; see fig9_3.aco6_incl2.h_p2_nm, the double harness's entry): R-446 9.2.3 holds the perilune after Delta V1 at or above 50,000 ft (8.2 nm). In the loop ours is the harness's 31.96 nm moved by the CMC's navigation error at its pad (its LEM at t1 3,654 ft, 6.1 fps off the exact coast). Ours is also the search's minimum at phi_2 86 deg, not R-446's 52 (fig9_3.aco6_incl2.phi_2_deg)."
    docs: "docs/emergency-launch.md#figs-9394-in-the-loop"
  - id: fig9_3.aco6_incl2.h_a2_nm.loop
    r446: "Fig. 9.3, alpha_co 6 deg, INCL 2 deg, apolune after Delta V1, H_A2 (the truth after the back-up G&N's burn), in the loop"
    units: "nm"
    r446_value: 81
    measured: 79.13026075
    difference: -1.8697  # measured - r446_value; the check: |ours - R-446| <= 1
    band: 0.00079
    noise: deterministic
    band_why: "seeded (seed 1: the RR's noise of R-446 9.2.3): the same code gives the same bytes (test BackupAbortFig9_3LoopRuns.Deterministic); 1e-5 of the value, far above a compiler's reordering, far below any model change"
    run: "test_backup_abort_fig9_3_loop Rows/BackupAbortFig9_3Loop.FirstCorrectionFromTheCsm; scenarios/r446/backup_abort_fig9_9.yaml with R-446's alpha_co, INCL, t_phi1 set, recorded at branch cmc93"
    arithmetic: "flight (the CMC's cmc_monitor and cmc_backup_targeting on its words; the truth and the back-up G&N in double)"
    cause: "At R-446's t_phi1 600 s the CMC's pad is computed at 100 s (the search needs ~330 s of the CMC's cycles, lead_s 500) from one mark (60.6 s): its LEM at t1 is 3,654 ft / 6.1 fps off the exact coast, and its Delta V1 8.2 fps above the double harness's (417.5). The orbit after it has H_A2 79.1 nm against the harness's 80.4 (reproduced there, fig9_3.aco6_incl2.h_a2_nm)."
    docs: "docs/emergency-launch.md#figs-9394-in-the-loop"
  - id: fig9_3.aco6_incl2.phi_2_deg.loop
    r446: "Fig. 9.3, alpha_co 6 deg, INCL 2 deg, central angle Delta V1 to intercept, phi_2 (the CMC's pad), in the loop"
    units: "deg"
    r446_value: 52
    measured: 86.43942654
    difference: +34.4394  # measured - r446_value; the check: |ours - R-446| <= 5
    band: 0.00086
    noise: deterministic
    band_why: "seeded (seed 1: the RR's noise of R-446 9.2.3): the same code gives the same bytes (test BackupAbortFig9_3LoopRuns.Deterministic); 1e-5 of the value, far above a compiler's reordering, far below any model change"
    run: "test_backup_abort_fig9_3_loop Rows/BackupAbortFig9_3Loop.FirstCorrectionFromTheCsm; scenarios/r446/backup_abort_fig9_9.yaml with R-446's alpha_co, INCL, t_phi1 set, recorded at branch cmc93"
    arithmetic: "flight (the CMC's cmc_monitor and cmc_backup_targeting on its words; the truth and the back-up G&N in double)"
    cause: "At R-446's t_phi1 600 s the CMC's pad is computed at 100 s (the search needs ~330 s of the CMC's cycles, lead_s 500) from one mark (60.6 s): its LEM at t1 is 3,654 ft / 6.1 fps off the exact coast, and its Delta V1 8.2 fps above the double harness's (417.5). phi_2 itself is the harness's (86.0 deg against R-446's 52). R-446 inconsistency shown (see fig9_3.aco6_incl2.phi_2_deg, tools/proto/fig9_3_incl_phi2.py): the row's printed Delta V1/Delta V2 (431/132) do not fit its own geometry, which needs 409.6-417.8 / 149.7-153.5 fps. Its 52 deg is the minimum only of a search that does not see the LEM's out-of-plane state. That search breaks Fig. 9.4's INCL row (326 deg against 311), which the exact search reproduces."
    docs: "docs/emergency-launch.md#figs-9394-in-the-loop"
  - id: fig9_3.aco6_incl2.dvt_fps.loop
    r446: "Fig. 9.3, alpha_co 6 deg, INCL 2 deg, Delta V_T = Delta V1 + Delta V2 (the CMC's pad), in the loop"
    units: "fps"
    r446_value: 563
    measured: 540.1612267
    difference: -22.8388  # measured - r446_value; the check: |ours - R-446| <= 15
    band: 0.0054
    noise: deterministic
    band_why: "seeded (seed 1: the RR's noise of R-446 9.2.3): the same code gives the same bytes (test BackupAbortFig9_3LoopRuns.Deterministic); 1e-5 of the value, far above a compiler's reordering, far below any model change"
    run: "test_backup_abort_fig9_3_loop Rows/BackupAbortFig9_3Loop.FirstCorrectionFromTheCsm; scenarios/r446/backup_abort_fig9_9.yaml with R-446's alpha_co, INCL, t_phi1 set, recorded at branch cmc93"
    arithmetic: "flight (the CMC's cmc_monitor and cmc_backup_targeting on its words; the truth and the back-up G&N in double)"
    cause: "At R-446's t_phi1 600 s the CMC's pad is computed at 100 s (the search needs ~330 s of the CMC's cycles, lead_s 500) from one mark (60.6 s): its LEM at t1 is 3,654 ft / 6.1 fps off the exact coast, and its Delta V1 8.2 fps above the double harness's (417.5). Delta V_T 540.2 against the harness's 533.7, itself 29 fps below R-446's 563. R-446 inconsistency shown (see fig9_3.aco6_incl2.phi_2_deg, tools/proto/fig9_3_incl_phi2.py): R-446's 563 is the exact transfer's at its own phi_2 52 deg (565.2). That angle is the minimum only of a search that does not see the LEM's out-of-plane state; the same search breaks Fig. 9.4's INCL row. The row's printed split 431/132 does not fit its own geometry (409.6-417.8 / 149.7-153.5 fps)."
    docs: "docs/emergency-launch.md#figs-9394-in-the-loop"
  - id: fig9_3.aco6_incl2.flown_dvt_fps.loop
    r446: "Fig. 9.3, alpha_co 6 deg, INCL 2 deg, Delta V_T flown: the sensed Delta V1 plus the truth LEM-CSM velocity difference at the CMC's t_A, in the loop"
    units: "fps"
    r446_value: 563
    measured: 541.820618
    difference: -21.1794  # measured - r446_value; the check: |ours - R-446| <= 15
    band: 0.0054
    noise: deterministic
    band_why: "seeded (seed 1: the RR's noise of R-446 9.2.3): the same code gives the same bytes (test BackupAbortFig9_3LoopRuns.Deterministic); 1e-5 of the value, far above a compiler's reordering, far below any model change"
    run: "test_backup_abort_fig9_3_loop Rows/BackupAbortFig9_3Loop.FirstCorrectionFromTheCsm; scenarios/r446/backup_abort_fig9_9.yaml with R-446's alpha_co, INCL, t_phi1 set, recorded at branch cmc93"
    arithmetic: "flight (the CMC's cmc_monitor and cmc_backup_targeting on its words; the truth and the back-up G&N in double)"
    cause: "At R-446's t_phi1 600 s the CMC's pad is computed at 100 s (the search needs ~330 s of the CMC's cycles, lead_s 500) from one mark (60.6 s): its LEM at t1 is 3,654 ft / 6.1 fps off the exact coast, and its Delta V1 8.2 fps above the double harness's (417.5). The CMC's Delta V_T (540.2) is below R-446's as the harness's is (533.7, fig9_3.aco6_incl2.dvt_fps), and the flown one adds the truth's velocity difference at t_A with a 3.4 nm miss."
    docs: "docs/emergency-launch.md#figs-9394-in-the-loop"
  - id: fig9_4.aco6_incl2.h_p2_nm.loop
    r446: "Fig. 9.4, alpha_co 6 deg, INCL 2 deg, perilune after Delta V1, H_P2 (the truth after the back-up G&N's burn), in the loop"
    units: "nm"
    r446_value: 15
    measured: 13.89350414
    difference: -1.1065  # measured - r446_value; the check: |ours - R-446| <= 1
    band: 0.00014
    noise: deterministic
    band_why: "seeded (seed 1: the RR's noise of R-446 9.2.3): the same code gives the same bytes (test BackupAbortFig9_3LoopRuns.Deterministic); 1e-5 of the value, far above a compiler's reordering, far below any model change"
    run: "test_backup_abort_fig9_3_loop Rows/BackupAbortFig9_3Loop.FirstCorrectionFromTheCsm; scenarios/r446/backup_abort_fig9_9.yaml with R-446's alpha_co, INCL, t_phi1 set, recorded at branch cmc93"
    arithmetic: "flight (the CMC's cmc_monitor and cmc_backup_targeting on its words; the truth and the back-up G&N in double)"
    cause: "The double harness gives 14.24 nm (within R-446's 15 +/- 1, fig9_4.aco6_incl2.h_p2_nm reproduced); the loop's CMC computes its pad from a LEM 1,838 ft / 0.7 fps off the exact coast at t1, and its Delta V1 vector 0.8 fps from the double search on its own state (the flat minimum): the perilune after the burn moves 0.35 nm, to 13.89."
    docs: "docs/emergency-launch.md#figs-9394-in-the-loop"
  - id: fig9_4.aco6_incl2.h_a2_nm.loop
    r446: "Fig. 9.4, alpha_co 6 deg, INCL 2 deg, apolune after Delta V1, H_A2 (the truth after the back-up G&N's burn), in the loop"
    units: "nm"
    r446_value: 109
    measured: 100.867859
    difference: -8.1321  # measured - r446_value; the check: |ours - R-446| <= 1
    band: 0.001
    noise: deterministic
    band_why: "seeded (seed 1: the RR's noise of R-446 9.2.3): the same code gives the same bytes (test BackupAbortFig9_3LoopRuns.Deterministic); 1e-5 of the value, far above a compiler's reordering, far below any model change"
    run: "test_backup_abort_fig9_3_loop Rows/BackupAbortFig9_3Loop.FirstCorrectionFromTheCsm; scenarios/r446/backup_abort_fig9_9.yaml with R-446's alpha_co, INCL, t_phi1 set, recorded at branch cmc93"
    arithmetic: "flight (the CMC's cmc_monitor and cmc_backup_targeting on its words; the truth and the back-up G&N in double)"
    cause: "R-446 inconsistency shown (see fig9_4.aco6_incl2.h_a2_nm, the double harness's entry: the row's own H_P1, H_A1, phi_1, H_P2 and phi_2 imply H_A2 99.6-102.0 nm, tools/proto/fig9_4_ha2_geometry.py); the loop gives the double harness's 100.88 nm to 0.02 nm."
    docs: "docs/emergency-launch.md#figs-9394-in-the-loop"
  - id: sec9_3_2.time_5nm_to_500ft_s
    r446: "Sec. 9.3.2, CSM retrieval after a normal ascent: 'CSM terminal rendezvous maneuvers require approximately half the time (5 to 6 minutes) from 5 nm to 500 feet' (330 +/- 30 s)"
    units: "s"
    r446_value: 330.0
    measured: 479.14
    difference: +149.14  # measured - r446_value; the check: |ours - R-446| <= 30
    band: 0.005
    noise: deterministic
    band_why: "seeded (seed 1: the CSM RR's noise of R-446 9.2.3, the SPS cutoff impulse): the same code gives the same bytes (test CsmRetrieval.Deterministic); 1e-5 of the value, below one 10 ms frame"
    run: "test_csm_retrieval CsmRetrieval.StandardAscentFig9_7; scenarios/r446/retrieval_standard_ascent.yaml, recorded at branch retrieval; moved 2026-12-25 when the terminal phase took the CMC's mass estimate RTMASS (it had used the configured 36,000 lb)"
    arithmetic: "flight (the CMC's cmc_monitor and cmc_retrieval on its words; the truth in double)"
    cause: "R-446's own figures for this case do not add to 5-6 minutes: after the first thrust period the CSM closes at 80 fps from 5 nm (30,380 ft) to the second thrust point (the 7.2.4 schedule's 0.25 nm, 1519 ft, or 9.3.2's own 1000-1500 ft), 361-367 s of coast alone, and then at -5 fps over the last 500-1000 ft, 100-200 s: 7.8-9.4 min. Ours is that arithmetic (the test's second method, the schedule's own sum from the flown burns, 482.6 s against 479.1 s flown; coast at 78.9 fps 328.4 s, then 620 ft at 4.64 fps 133.6 s). R-446's 5-6 minutes matches the time from 5 nm to the second thrust period (ours 341.2 s, 5.7 min)."
    docs: "docs/csm-computer.md#csm-retrieval-after-a-normal-ascent-932"
  - id: sec9_3_2_fig9_9.dv1_fps
    r446: "Sec. 9.3.2, Fig. 9.9: 'An initial velocity correction of 220 fps was required to establish this trajectory' (the truth's SPS Delta V)"
    units: "fps"
    r446_value: 220.0
    measured: 161.458133
    difference: -58.5419  # measured - r446_value; the check: |ours - R-446| <= 10
    band: 0.0016
    noise: deterministic
    band_why: "seeded (seed 1: the CSM RR's noise of R-446 9.2.3, the SPS cutoff impulse): the same code gives the same bytes (test CsmRetrievalFig9_9.Deterministic); 1e-5 of the value"
    run: "test_csm_retrieval_fig9_9 CsmRetrievalFig9_9.AimPointRetrieval; scenarios/r446/retrieval_fig9_9.yaml, recorded 2026-12-24 at branch retrieval_aim"
    arithmetic: "flight (the CMC's cmc_monitor and cmc_retrieval with its aim-point search on its words; the truth in double; the test's own two-body RK4)"
    cause: "Our 8.2 search (the CMC's, on its words) finds the minimum Delta V_T on our trajectory at a 332 deg transfer: Delta V1 161.9, Delta V2 163.0, Delta V_T 324.9 fps. Delta V_T is flat there: lgc-calc abortaim (reference) on the two-body states at C gives 296.5 deg 258.8 + 87.1 = 345.9 fps (perilune 14.6 nm, D at 47.8 nm), 304 deg 246.2 + 93.7 = 339.9, 314.6 deg 224.0 + 108.4 = 332.4, 321.9 deg 203.6 + 124.5 = 328.1, 331.7 deg 163.7 + 161.3 = 325.0. At R-446's 297 deg our total (346 fps) is R-446's (350: 220 + 130), but our split is 259 + 87: R-446's trajectory is not ours at the same angle, and R-446's search stopped 35 deg (25 fps of Delta V_T) short of the minimum we find. R-446 prints neither its point C nor its LEM ascent state ('launched with an out-of-plane condition of 2.2 deg'; ours is the Fig. 7.28 injection state, 2.98 deg to the CSM plane), so which of the two moves its minimum is not resolved."
    docs: "docs/csm-computer.md#csm-retrieval-by-the-csms-own-aim-point-932-fig-99"
  - id: sec9_3_2_fig9_9.central_angle_deg
    r446: "Sec. 9.3.2, Fig. 9.9: 'This new CSM trajectory covered a central angle of 297 degrees' (the CSM truth at ignition to the test's RK4 closest approach)"
    units: "deg"
    r446_value: 297.0
    measured: 331.6574067
    difference: +34.6574  # measured - r446_value; the check: |ours - R-446| <= 3
    band: 0.0033
    noise: deterministic
    band_why: "seeded (seed 1: the CSM RR's noise of R-446 9.2.3, the SPS cutoff impulse): the same code gives the same bytes (test CsmRetrievalFig9_9.Deterministic); 1e-5 of the value"
    run: "test_csm_retrieval_fig9_9 CsmRetrievalFig9_9.AimPointRetrieval; scenarios/r446/retrieval_fig9_9.yaml, recorded 2026-12-24 at branch retrieval_aim"
    arithmetic: "flight (the CMC's cmc_monitor and cmc_retrieval with its aim-point search on its words; the truth in double; the test's own two-body RK4)"
    cause: "Our 8.2 search (the CMC's, on its words) finds the minimum Delta V_T on our trajectory at a 332 deg transfer: Delta V1 161.9, Delta V2 163.0, Delta V_T 324.9 fps. Delta V_T is flat there: lgc-calc abortaim (reference) on the two-body states at C gives 296.5 deg 258.8 + 87.1 = 345.9 fps (perilune 14.6 nm, D at 47.8 nm), 304 deg 246.2 + 93.7 = 339.9, 314.6 deg 224.0 + 108.4 = 332.4, 321.9 deg 203.6 + 124.5 = 328.1, 331.7 deg 163.7 + 161.3 = 325.0. At R-446's 297 deg our total (346 fps) is R-446's (350: 220 + 130), but our split is 259 + 87: R-446's trajectory is not ours at the same angle, and R-446's search stopped 35 deg (25 fps of Delta V_T) short of the minimum we find. R-446 prints neither its point C nor its LEM ascent state ('launched with an out-of-plane condition of 2.2 deg'; ours is the Fig. 7.28 injection state, 2.98 deg to the CSM plane), so which of the two moves its minimum is not resolved."
    docs: "docs/csm-computer.md#csm-retrieval-by-the-csms-own-aim-point-932-fig-99"
  - id: sec9_3_2_fig9_9.closing_fps
    r446: "Sec. 9.3.2, Fig. 9.9: 'a terminal closing velocity of 130 fps at point D' (relative speed at the test's RK4 closest approach after Delta V1)"
    units: "fps"
    r446_value: 130.0
    measured: 166.0052943
    difference: +36.0053  # measured - r446_value; the check: |ours - R-446| <= 10
    band: 0.0017
    noise: deterministic
    band_why: "seeded (seed 1: the CSM RR's noise of R-446 9.2.3, the SPS cutoff impulse): the same code gives the same bytes (test CsmRetrievalFig9_9.Deterministic); 1e-5 of the value"
    run: "test_csm_retrieval_fig9_9 CsmRetrievalFig9_9.AimPointRetrieval; scenarios/r446/retrieval_fig9_9.yaml, recorded 2026-12-24 at branch retrieval_aim"
    arithmetic: "flight (the CMC's cmc_monitor and cmc_retrieval with its aim-point search on its words; the truth in double; the test's own two-body RK4)"
    cause: "Delta V2 of our minimum-Delta V_T transfer (332 deg, the CMC's Delta V2 163.0 fps). The aim point's cause: see sec9_3_2_fig9_9.dv1_fps."
    docs: "docs/csm-computer.md#csm-retrieval-by-the-csms-own-aim-point-932-fig-99"
  - id: sec9_3_2_fig9_9.rdot_5nm_fps
    r446: "Sec. 9.3.2, Fig. 9.9: 'a terminal closing velocity of 130 fps' (the truth at 5 nm)"
    units: "fps"
    r446_value: 130.0
    measured: 161.1278183
    difference: +31.1278  # measured - r446_value; the check: |ours - R-446| <= 10
    band: 0.0016
    noise: deterministic
    band_why: "seeded (seed 1: the CSM RR's noise of R-446 9.2.3, the SPS cutoff impulse): the same code gives the same bytes (test CsmRetrievalFig9_9.Deterministic); 1e-5 of the value"
    run: "test_csm_retrieval_fig9_9 CsmRetrievalFig9_9.AimPointRetrieval; scenarios/r446/retrieval_fig9_9.yaml, recorded 2026-12-24 at branch retrieval_aim"
    arithmetic: "flight (the CMC's cmc_monitor and cmc_retrieval with its aim-point search on its words; the truth in double; the test's own two-body RK4)"
    cause: "Delta V2 of our minimum-Delta V_T transfer (332 deg). The aim point's cause: see sec9_3_2_fig9_9.dv1_fps."
    docs: "docs/csm-computer.md#csm-retrieval-by-the-csms-own-aim-point-932-fig-99"
  - id: sec9_3_2_fig9_9.d_altitude_nm
    r446: "Sec. 9.3.2, Fig. 9.9: 'point D on the LEM ascent trajectory of 53.9 nm altitude' (the LEM at the test's RK4 closest approach, above 1741.6 km)"
    units: "nm"
    r446_value: 53.9
    measured: 72.33818601
    difference: +18.4382  # measured - r446_value; the check: |ours - R-446| <= 1
    band: 0.00072
    noise: deterministic
    band_why: "seeded (seed 1: the CSM RR's noise of R-446 9.2.3, the SPS cutoff impulse): the same code gives the same bytes (test CsmRetrievalFig9_9.Deterministic); 1e-5 of the value"
    run: "test_csm_retrieval_fig9_9 CsmRetrievalFig9_9.AimPointRetrieval; scenarios/r446/retrieval_fig9_9.yaml, recorded 2026-12-24 at branch retrieval_aim"
    arithmetic: "flight (the CMC's cmc_monitor and cmc_retrieval with its aim-point search on its words; the truth in double; the test's own two-body RK4)"
    cause: "D follows the transfer angle along the LEM's descending branch: 72.3 nm at our 332 deg; at 297 deg the same LEM orbit is at 47.8 nm. The aim point's cause: see sec9_3_2_fig9_9.dv1_fps."
    docs: "docs/csm-computer.md#csm-retrieval-by-the-csms-own-aim-point-932-fig-99"
  - id: sec9_3_2_fig9_9.max_range_nm
    r446: "Sec. 9.3.2, Fig. 9.10: 'the two vehicles never separated in range over 38 nm' (the truth after Delta V1)"
    units: "nm"
    r446_value: 38.0
    measured: 53.80875581
    difference: +15.8088  # measured - r446_value; the check: |ours - R-446| <= 2
    band: 0.00054
    noise: deterministic
    band_why: "seeded (seed 1: the CSM RR's noise of R-446 9.2.3, the SPS cutoff impulse): the same code gives the same bytes (test CsmRetrievalFig9_9.Deterministic); 1e-5 of the value"
    run: "test_csm_retrieval_fig9_9 CsmRetrievalFig9_9.AimPointRetrieval; scenarios/r446/retrieval_fig9_9.yaml, recorded 2026-12-24 at branch retrieval_aim"
    arithmetic: "flight (the CMC's cmc_monitor and cmc_retrieval with its aim-point search on its words; the truth in double; the test's own two-body RK4)"
    cause: "Our transfer is 35 deg longer than R-446's (332 against 297 deg) with a higher perilune: the CSM stays ahead of the LEM longer. The aim point's cause: see sec9_3_2_fig9_9.dv1_fps."
    docs: "docs/csm-computer.md#csm-retrieval-by-the-csms-own-aim-point-932-fig-99"
  - id: sec9_3_3_1_fig9_12.apolune_nm
    r446: "Sec. 9.3.3.1, Fig. 9.12: the direct retrieval orbit from C 'had an apolune (h_ap) of 12.3 nm' (the test's conic of the CSM truth 1 s after Delta V1, above 1741.6 km)"
    units: "nm"
    r446_value: 12.3
    measured: 13.98000345
    difference: +1.68  # measured - r446_value; the check: |ours - R-446| <= 1
    band: 0.00014
    noise: deterministic
    band_why: "seeded (seed 1: the CSM RR's noise of R-446 9.2.3, the SPS cutoff impulse): the same code gives the same bytes (test CsmRetrievalFig9_12.Deterministic); 1e-5 of the value"
    run: "test_csm_retrieval_fig9_12 CsmRetrievalFig9_12.CatchUpOrbitRetrieval; scenarios/r446/retrieval_fig9_12.yaml, recorded 2026-12-24 at branch catchup"
    arithmetic: "flight (the CMC's cmc_monitor and cmc_retrieval with its catch-up injection and its aim-point search on its words; the truth in double; the test's own two-body RK4)"
    cause: "Bench bug, the same as sec9_3_3_1_fig9_12.start_c_minus_600s_found (tools/proto/fig9_12_early_start.py, two-body, independent; ctest fig9_12_early_start): at C the 340 -> 185 deg walk ends on its first trial (Point 1, timed from the LEM's apolune rate, carries the LEM past a revolution: 5.1 deg, outside the band), so only the mirror family is searched: 161.9 deg, Delta V_T 216.4 fps, T_A 500 s before the LEM's perilune, D on its rising branch at 11.4 nm, the orbit 13.98 x 4.47 nm. The above-180 family holds R-446's transfer: at C its least Delta V_T is 185.0 deg, Delta V1 100.8, Delta V2 98.6, 12.27 x 4.65 nm, D at 8.33 nm, total with the catch-up 296.6 fps (R-446 101 fps, 12.3 x 4.6 nm, D 8.37 nm, 298 fps). The bench with --set csm.cmc.retrieval.aim_point.search.phi_start_deg=320 (lead_s 600) finds 186.6 deg, Delta V1 100.9, Delta V_T 200.3, on the 4.60 nm limit; the truth's orbit after Delta V1 12.01 x 4.43 nm, the LEM at 8.27 nm at T_A. So the catch-up perilune (50,000 ft) is not the cause. Not fixed: with 320 the flown terminal phase does not close (the CSM passes at 1,775 ft, outside the 0.25 nm second period; not traced)."
    docs: "docs/csm-computer.md#fig-912-the-catch-up-orbit-9331"
  - id: sec9_3_3_1_fig9_12.d_altitude_nm
    r446: "Sec. 9.3.3.1, Fig. 9.12: 'The final rendezvous was made at Point D on the LEM orbit (altitude of 8.37 nm)' (the LEM at the test's RK4 closest approach after Delta V1)"
    units: "nm"
    r446_value: 8.37
    measured: 11.44540595
    difference: +3.07541  # measured - r446_value; the check: |ours - R-446| <= 1
    band: 0.00011
    noise: deterministic
    band_why: "seeded (seed 1: the CSM RR's noise of R-446 9.2.3, the SPS cutoff impulse): the same code gives the same bytes (test CsmRetrievalFig9_12.Deterministic); 1e-5 of the value"
    run: "test_csm_retrieval_fig9_12 CsmRetrievalFig9_12.CatchUpOrbitRetrieval; scenarios/r446/retrieval_fig9_12.yaml, recorded 2026-12-24 at branch catchup"
    arithmetic: "flight (the CMC's cmc_monitor and cmc_retrieval with its catch-up injection and its aim-point search on its words; the truth in double; the test's own two-body RK4)"
    cause: "Bench bug, the same as sec9_3_3_1_fig9_12.start_c_minus_600s_found (tools/proto/fig9_12_early_start.py, two-body, independent; ctest fig9_12_early_start): at C the 340 -> 185 deg walk ends on its first trial (Point 1, timed from the LEM's apolune rate, carries the LEM past a revolution: 5.1 deg, outside the band), so only the mirror family is searched: 161.9 deg, Delta V_T 216.4 fps, T_A 500 s before the LEM's perilune, D on its rising branch at 11.4 nm, the orbit 13.98 x 4.47 nm. The above-180 family holds R-446's transfer: at C its least Delta V_T is 185.0 deg, Delta V1 100.8, Delta V2 98.6, 12.27 x 4.65 nm, D at 8.33 nm, total with the catch-up 296.6 fps (R-446 101 fps, 12.3 x 4.6 nm, D 8.37 nm, 298 fps). The bench with --set csm.cmc.retrieval.aim_point.search.phi_start_deg=320 (lead_s 600) finds 186.6 deg, Delta V1 100.9, Delta V_T 200.3, on the 4.60 nm limit; the truth's orbit after Delta V1 12.01 x 4.43 nm, the LEM at 8.27 nm at T_A. So the catch-up perilune (50,000 ft) is not the cause. Not fixed: with 320 the flown terminal phase does not close (the CSM passes at 1,775 ft, outside the 0.25 nm second period; not traced)."
    docs: "docs/csm-computer.md#fig-912-the-catch-up-orbit-9331"
  - id: sec9_3_3_1_fig9_12.start_c_minus_600s_found
    r446: "Sec. 9.3.3.1, Fig. 9.12: 'the CSM retrieval orbit could have been initiated prior to the perilune Point C within a time interval of 10 minutes and still have kept the total Delta V requirement below 455 fps' (1: the CMC's search finds a retrieval orbit with t1 600 s before C)"
    units: "-"
    r446_value: 1.0
    measured: 0.0
    difference: -1  # measured - r446_value; the check: |ours - R-446| <= 0
    band: 0.0
    noise: deterministic
    band_why: "no random quantity: found or not (seeded, same bytes: CsmRetrievalFig9_12.Deterministic)"
    run: "test_csm_retrieval_fig9_12 CsmRetrievalFig9_12.StartTenMinutesBeforeC; scenarios/r446/retrieval_fig9_12.yaml with aim_point.t_ignition_s 6385.4, recorded 2026-12-24 at branch catchup"
    arithmetic: "flight (the CMC's cmc_monitor and cmc_retrieval with its catch-up injection and its aim-point search on its words; the truth in double; the test's own two-body RK4)"
    cause: "Bench bug in the search's configuration (scenarios/r446/retrieval_fig9_12.yaml phi_start_deg 340; Fig. 9.9 met the same walk behaviour and starts at 320), shown by tools/proto/fig9_12_early_start.py (two-body, independent of the bench; ctest fig9_12_early_start) and by the bench with one --set. Retrieval orbits exist 10 minutes before C: at t1 = C - 600 s the least Delta V_T of the 185-340 deg family is 228.8 deg, Delta V1 139.5 + Delta V2 93.2 = 232.7 fps, perilune 6.86 nm (free of the 4.6 nm limit), total with the 97.2 fps catch-up 329.9 fps (371 at C - 900 s, 442 at C - 1200 s). Neither the windows nor the perilune limit excludes it. The walk never reaches it: Point 1 is timed from the LEM's angular rate at t1 (0.04839 deg/s near its apolune, below its mean), so the 340 deg start's t_A, 6,743 s, carries the LEM past a revolution; the first trial's angle wraps to 1.9 deg, outside the band (phi > 185), and the walk ends on it (C - 300 s: 4.3 deg; C: 5.1 deg). The mirror walk 10 -> 175 starts one revolution late whenever theta_0 > 10 deg (13.70 at C - 600 s: its first trial at 7,362 s) and finds nothing within the limits. From 330 or 320 deg the walk finds 228.6 deg, 232.7 fps. The bench: with --set csm.cmc.retrieval.aim_point.search.phi_start_deg=320 the CMC's search at C - 600 s finds 228.6 deg, Delta V1 140.0, Delta V_T 233.4 fps, perilune 6.73 nm (258 trials, done 54 s after t1 with lead_s 400; in time with lead_s 600). Not fixed: with 320 the flown chain does not close (the CSM passes the LEM at 3,120 ft, outside the 0.25 nm second terminal period; not traced)."
    docs: "docs/csm-computer.md#fig-912-the-catch-up-orbit-9331"
  - id: sec9_3_2_fig9_9.total_dv_fps
    r446: "Sec. 9.3.2, Fig. 9.9: 'The total Delta V requirement for the retrieval case of Fig. 9.9 was 350 fps' (the truth's SPS burns)"
    units: "fps"
    r446_value: 350.0
    measured: 326.812777
    difference: -23.1872  # measured - r446_value; the check: |ours - R-446| <= 20
    band: 0.0033
    noise: deterministic
    band_why: "seeded (seed 1: the CSM RR's noise of R-446 9.2.3, the SPS cutoff impulse): the same code gives the same bytes (test CsmRetrievalFig9_9.Deterministic); 1e-5 of the value"
    run: "test_csm_retrieval_fig9_9 CsmRetrievalFig9_9.AimPointRetrieval; scenarios/r446/retrieval_fig9_9.yaml, recorded 2026-12-24 at branch retrieval_aim; moved 2026-12-24 with burn.countdown_from_sensed (the second thrust period had been cut off at 47 fps); moved 2026-12-25 when the terminal phase took the CMC's mass estimate RTMASS (it had used the configured 36,000 lb)"
    arithmetic: "flight (the CMC's cmc_monitor and cmc_retrieval with its aim-point search on its words; the truth in double; the test's own two-body RK4)"
    cause: "Delta V1 161.5 + terminal 165.3 fps: our minimum-Delta V_T transfer is 25 fps below R-446's 350 (see sec9_3_2_fig9_9.dv1_fps; at R-446's 297 deg our conics give 346 fps)."
    docs: "docs/csm-computer.md#csm-retrieval-by-the-csms-own-aim-point-932-fig-99"
  - id: sec9_3_2_fig9_9.c24.dv1_fps
    r446: "Sec. 9.3.2, Fig. 9.9, point C read as the 24 nm range (on our trajectory 460 s after B, not five minutes): 'An initial velocity correction of 220 fps'"
    units: "fps"
    r446_value: 220.0
    measured: 138.2156687
    difference: -81.7843  # measured - r446_value; the check: |ours - R-446| <= 10
    band: 0.0014
    noise: deterministic
    band_why: "seeded (seed 1: the CSM RR's noise of R-446 9.2.3, the SPS cutoff impulse): the same code gives the same bytes (test CsmRetrievalFig9_9.Deterministic); 1e-5 of the value"
    run: "test_csm_retrieval_fig9_9 CsmRetrievalFig9_9.PointCAt24Nm; scenarios/r446/retrieval_fig9_9.yaml with aim_point.t_ignition_s 3000, lead_s 460, recorded 2026-12-24 at branch retrieval_aim"
    arithmetic: "flight (the CMC's cmc_monitor and cmc_retrieval with its aim-point search on its words; the truth in double; the test's own two-body RK4)"
    cause: "C at 24 nm is 160 s later than B + 5 min: the CSM is further ahead and the minimum-Delta V_T transfer is shorter (324 deg, Delta V1 137 + Delta V2 192 fps = 329 fps, lgc-calc abortaim on the two-body states). The aim point's cause: see sec9_3_2_fig9_9.dv1_fps."
    docs: "docs/csm-computer.md#csm-retrieval-by-the-csms-own-aim-point-932-fig-99"
  - id: sec9_3_2_fig9_9.c24.central_angle_deg
    r446: "Sec. 9.3.2, Fig. 9.9, point C at 24 nm: 'covered a central angle of 297 degrees' (the CMC's search)"
    units: "deg"
    r446_value: 297.0
    measured: 323.629742
    difference: +26.6297  # measured - r446_value; the check: |ours - R-446| <= 3
    band: 0.0032
    noise: deterministic
    band_why: "seeded (seed 1: the CSM RR's noise of R-446 9.2.3, the SPS cutoff impulse): the same code gives the same bytes (test CsmRetrievalFig9_9.Deterministic); 1e-5 of the value"
    run: "test_csm_retrieval_fig9_9 CsmRetrievalFig9_9.PointCAt24Nm; scenarios/r446/retrieval_fig9_9.yaml with aim_point.t_ignition_s 3000, lead_s 460, recorded 2026-12-24 at branch retrieval_aim"
    arithmetic: "flight (the CMC's cmc_monitor and cmc_retrieval with its aim-point search on its words; the truth in double; the test's own two-body RK4)"
    cause: "See sec9_3_2_fig9_9.c24.dv1_fps. The aim point's cause: see sec9_3_2_fig9_9.dv1_fps."
    docs: "docs/csm-computer.md#csm-retrieval-by-the-csms-own-aim-point-932-fig-99"
  - id: sec9_3_2_fig9_9.c24.perilune_nm
    r446: "Sec. 9.3.2, Fig. 9.9, point C at 24 nm: 'perilune altitudes of ... 17.25 nm' (the test's conic of the CSM truth after Delta V1)"
    units: "nm"
    r446_value: 17.25
    measured: 19.44135883
    difference: +2.1914  # measured - r446_value; the check: |ours - R-446| <= 2
    band: 0.00019
    noise: deterministic
    band_why: "seeded (seed 1: the CSM RR's noise of R-446 9.2.3, the SPS cutoff impulse): the same code gives the same bytes (test CsmRetrievalFig9_9.Deterministic); 1e-5 of the value"
    run: "test_csm_retrieval_fig9_9 CsmRetrievalFig9_9.PointCAt24Nm; scenarios/r446/retrieval_fig9_9.yaml with aim_point.t_ignition_s 3000, lead_s 460, recorded 2026-12-24 at branch retrieval_aim"
    arithmetic: "flight (the CMC's cmc_monitor and cmc_retrieval with its aim-point search on its words; the truth in double; the test's own two-body RK4)"
    cause: "A smaller Delta V1 (138 fps) lowers the perilune less. The aim point's cause: see sec9_3_2_fig9_9.dv1_fps."
    docs: "docs/csm-computer.md#csm-retrieval-by-the-csms-own-aim-point-932-fig-99"
  - id: sec9_3_3_3_fig9_13.uncorrected_miss_nm
    r446: "Sec. 9.3.3.3, Fig. 9.13-9.15: 'The uncorrected point of closest approach for this trajectory was 7.7 nm' (the test's two-body RK4 of both truths from 1 s after Delta V1)"
    units: "nm"
    r446_value: 7.7
    measured: 6.201596139
    difference: -1.498  # measured - r446_value; the check: |ours - R-446| <= 1
    band: 6.2e-05
    noise: deterministic
    band_why: "seeded (seed 1: the CSM RR's noise of R-446 9.2.3, the SPS cutoff impulse): the same code gives the same bytes (test CsmRetrievalFig9_13.Deterministic); 1e-5 of the value"
    run: "test_csm_retrieval_fig9_13 CsmRetrievalFig9_13.ParkingOrbitRetrieval; scenarios/r446/retrieval_fig9_13.yaml, recorded 2026-12-24 at branch parking"
    arithmetic: "flight (the CMC's cmc_monitor and cmc_retrieval with its aim-point search on its words; the truth in double; the test's own two-body RK4)"
    cause: "One draw of R-446's 10 fps: the CMC's LEM load is 10 fps off radially (towards the Moon), the direction its RR marks before Point 1 (60 and 120 s; range rate along the in-track line of sight) do not see. R-446 gives neither its error's direction nor its tracking before Point 1. The same 10 fps flown along the other directions misses by 1.3 nm (in-track: one range-rate mark takes it out), 3.1 (out of plane), 3.5 (radial, up), 1.4 (up and out of plane), 2.3-2.4 (10 fps on each axis): 7.7 nm needs an error the CMC had not reduced, or more than 10 fps."
    docs: "docs/csm-computer.md#fig-913-the-lem-in-a-low-parking-orbit-2-deg-out-of-plane-9333"
  - id: sec9_3_3_3_fig9_13.midcourse_corrections
    r446: "Sec. 9.3.3.3, Figs. 9.14/9.15: 'Two CSM midcourse corrections were required' (none below the SPS's 10 fps)"
    units: "corrections"
    r446_value: 2.0
    measured: 1.0
    difference: -1  # measured - r446_value; the check: |ours - R-446| <= 0
    band: 1e-05
    noise: deterministic
    band_why: "seeded (seed 1: the CSM RR's noise of R-446 9.2.3, the SPS cutoff impulse): the same code gives the same bytes (test CsmRetrievalFig9_13.Deterministic); 1e-5 of the value"
    run: "test_csm_retrieval_fig9_13 CsmRetrievalFig9_13.ParkingOrbitRetrieval; scenarios/r446/retrieval_fig9_13.yaml, recorded 2026-12-24 at branch parking"
    arithmetic: "flight (the CMC's cmc_monitor and cmc_retrieval with its aim-point search on its words; the truth in double; the test's own two-body RK4)"
    cause: "Our miss (6.2 nm, see sec9_3_3_3_fig9_13.uncorrected_miss_nm) is taken out by one correction: 27.0 fps at the SVC logic's first test (mark 1320.6 s, ignition 1349.8 s); the later calls, 2.7-5.5 fps, are held below the SPS's 10 fps. Each of our seven draws (10 fps in one direction, or on each axis) made one correction (10.6-27.0 fps flown). R-446's second correction follows from its own draw, which it does not print."
    docs: "docs/csm-computer.md#fig-913-the-lem-in-a-low-parking-orbit-2-deg-out-of-plane-9333"
  - id: sec9_3_3_3_fig9_13.perilune_ft
    r446: "Sec. 9.3.3.3, Fig. 9.13: 'The perilune altitude of this retrieval orbit is very low (3400 feet)' (the test's conic of the CSM truth 1 s after Delta V1, above 1741.6 km)"
    units: "ft"
    r446_value: 3400.0
    measured: 13915.77655
    difference: +10516  # measured - r446_value; the check: |ours - R-446| <= 2000
    band: 0.14
    noise: deterministic
    band_why: "seeded (seed 1: the CSM RR's noise of R-446 9.2.3, the SPS cutoff impulse): the same code gives the same bytes (test CsmRetrievalFig9_13.Deterministic); 1e-5 of the value"
    run: "test_csm_retrieval_fig9_13 CsmRetrievalFig9_13.ParkingOrbitRetrieval; scenarios/r446/retrieval_fig9_13.yaml, recorded 2026-12-24 at branch parking"
    arithmetic: "flight (the CMC's cmc_monitor and cmc_retrieval with its aim-point search on its words; the truth in double; the test's own two-body RK4)"
    cause: "The scenario's LEM orientation (not in R-446) puts the minimum-Delta V_T transfer on the true conics at 3449 ft (tools/proto/fig9_13_parking_retrieval.py). The CMC searches on its own LEM estimate, still about 10 fps off radially at the search: its minimum is at 14,516 ft (Delta V1 120.1, Delta V2 282.7 fps, 121.4 deg), flown to 13,916 ft. The perilune is the one figure of this case that moves with the unknowns: 25,700 ft to below the surface over the LEM's orientation, 12-13,900 ft over the 10 fps draws; Delta V1 (120.2 fps), the intercept (12.0 deg beyond the node) and the total (429.5 fps) stay R-446's."
    docs: "docs/csm-computer.md#fig-913-the-lem-in-a-low-parking-orbit-2-deg-out-of-plane-9333"
  - id: sec9_3_3_3_fig9_13.terminal5_alt_nm
    r446: "Sec. 9.3.3.3, Fig. 9.13: 'the CSM achieved the terminal rendezvous at Points 4 and 5 ... at an altitude of 15.1 nm' (the LEM at the second terminal thrust period's ignition, the test's RK4)"
    units: "nm"
    r446_value: 15.1
    measured: 14.59606866
    difference: -0.5039  # measured - r446_value; the check: |ours - R-446| <= 0.3
    band: 0.00015
    noise: deterministic
    band_why: "seeded (seed 1: the CSM RR's noise of R-446 9.2.3, the SPS cutoff impulse): the same code gives the same bytes (test CsmRetrievalFig9_13.Deterministic); 1e-5 of the value"
    run: "test_csm_retrieval_fig9_13 CsmRetrievalFig9_13.ParkingOrbitRetrieval; scenarios/r446/retrieval_fig9_13.yaml, recorded 2026-12-24 at branch parking; moved 2026-12-25 when the terminal phase took the CMC's mass estimate RTMASS (it had used the configured 36,000 lb)"
    arithmetic: "flight (the CMC's cmc_monitor and cmc_retrieval with its aim-point search on its words; the truth in double; the test's own two-body RK4)"
    cause: "Point 4 (the first thrust period, at 5 nm) is at 15.14 nm, R-446's. Point 5 (the second, at the Fig. 9.8 schedule's 0.25 nm) comes 339 s later, the CSM closing at 80 fps: the LEM has gone 18 deg on (6.6 to 24.8 deg beyond the node, 8 to 26 deg past its apolune) and descended 0.56 nm. R-446's one altitude for both points cannot hold over that coast on this orbit (its slope there is 0.03 nm per deg)."
    docs: "docs/csm-computer.md#fig-913-the-lem-in-a-low-parking-orbit-2-deg-out-of-plane-9333"
reproduced:
  - id: fig8_6.t150.phi_t_deg
    r446: "Fig. 8.6, abort at 150 s (the descent stage used to 11,000 lb), phi_T, the powered and free-fall central angle (abort point to the aim point; the same in both rows of a pair)"
  - id: fig8_6.t150_staged.phi_t_deg
    r446: "Fig. 8.6, abort at 150 s (staged at the abort), phi_T, the powered and free-fall central angle (abort point to the aim point; the same in both rows of a pair)"
  - id: fig8_6.t459.dv2_fps
    r446: "Fig. 8.6, abort at 459 s (the descent stage used to 11,000 lb), Delta V2, the terminal rendezvous Delta V"
  - id: fig8_6.t459.v1_fps
    r446: "Fig. 8.6, abort at 459 s (the descent stage used to 11,000 lb), V1, the injection velocity"
  - id: fig8_6.t459_staged.v1_fps
    r446: "Fig. 8.6, abort at 459 s (staged at the abort), V1, the injection velocity"
  - id: fig6_13.delay_0s.dv2.lgc
    r446: "Fig. 6.13, launch delay 0 s, Delta V2"
  - id: fig6_8.dv2.lgc
    r446: "Fig. 6.8, Delta V2"
  - id: fig6_13.delay_0s.dv2.ref
    r446: "Fig. 6.13, launch delay 0 s, Delta V2"
  - id: fig6_8.dv2.flight
    r446: "Fig. 6.8, Delta V2"
  - id: fig6_8.dv2.ref
    r446: "Fig. 6.8, Delta V2"
  - id: fig6_10.dv2.flight
    r446: "Fig. 6.10, Delta V2"
  - id: fig6_10.dv2.lgc
    r446: "Fig. 6.10, Delta V2"
  - id: fig6_10.dv2.ref
    r446: "Fig. 6.10, Delta V2"
  - id: fig6_10.h_perilune.lgc
    r446: "Fig. 6.10, perilune altitude"
  - id: fig6_13.delay_0s.h_perilune.lgc
    r446: "Fig. 6.13, launch delay 0 s, perilune altitude"
  - id: fig6_13.delay_0s.h_perilune.ref
    r446: "Fig. 6.13, launch delay 0 s, perilune altitude"
  - id: fig6_13.delay_100s.dv2.ref
    r446: "Fig. 6.13, launch delay 100 s, Delta V2"
  - id: fig6_13.delay_20s.dv2.ref
    r446: "Fig. 6.13, launch delay 20 s, Delta V2"
  - id: fig6_13.delay_20s.h_perilune.lgc
    r446: "Fig. 6.13, launch delay 20 s, perilune altitude"
  - id: fig6_13.delay_20s.h_perilune.ref
    r446: "Fig. 6.13, launch delay 20 s, perilune altitude"
  - id: fig6_13.delay_40s.dv2.lgc
    r446: "Fig. 6.13, launch delay 40 s, Delta V2"
  - id: fig6_13.delay_40s.dv2.ref
    r446: "Fig. 6.13, launch delay 40 s, Delta V2"
  - id: fig6_13.delay_40s.h_perilune.lgc
    r446: "Fig. 6.13, launch delay 40 s, perilune altitude"
  - id: fig6_13.delay_40s.h_perilune.ref
    r446: "Fig. 6.13, launch delay 40 s, perilune altitude"
  - id: fig6_13.delay_60s.dv2.ref
    r446: "Fig. 6.13, launch delay 60 s, Delta V2"
  - id: fig6_13.delay_60s.h_perilune.lgc
    r446: "Fig. 6.13, launch delay 60 s, perilune altitude"
  - id: fig6_13.delay_60s.h_perilune.ref
    r446: "Fig. 6.13, launch delay 60 s, perilune altitude"
  - id: fig6_13.delay_80s.dv2.ref
    r446: "Fig. 6.13, launch delay 80 s, Delta V2"
  - id: fig6_14.perilune_35000ft_delay
    r446: "Fig. 6.14 / Sec. 6.4, delay at which the perilune reaches 35,000 ft ('about 90 seconds')"
  - id: fig6_8.h_perilune.lgc
    r446: "Fig. 6.8, perilune altitude"
  - id: fig7_30_7_32.final_miss.mean_rank
    r446: "Figs. 7.30/7.32, cases 1-2 and 4-14, final miss: mean rank of R-446's value in our ensembles"
  - id: fig7_30_case01.corrections
    r446: "Fig. 7.30, case 1, number of corrections"
  - id: fig7_30_case01.final_miss
    r446: "Fig. 7.30, case 1, final miss"
  - id: fig7_30_case01.total_dv
    r446: "Fig. 7.30, case 1, total Delta-V"
  - id: fig7_30_case01.uncorrected_miss
    r446: "Fig. 7.30, case 1, uncorrected miss"
  - id: fig7_30_case02.corrections
    r446: "Fig. 7.30, case 2, number of corrections"
  - id: fig7_30_case02.final_miss
    r446: "Fig. 7.30, case 2, final miss"
  - id: fig7_30_case02.total_dv
    r446: "Fig. 7.30, case 2, total Delta-V"
  - id: fig7_30_case02.uncorrected_miss
    r446: "Fig. 7.30, case 2, uncorrected miss"
  - id: fig7_30_case03.uncorrected_miss
    r446: "Fig. 7.30, case 3, uncorrected miss"
  - id: fig7_30_case04.corrections
    r446: "Fig. 7.30, case 4, number of corrections"
  - id: fig7_30_case04.final_miss
    r446: "Fig. 7.30, case 4, final miss"
  - id: fig7_30_case04.total_dv
    r446: "Fig. 7.30, case 4, total Delta-V"
  - id: fig7_30_case04.uncorrected_miss
    r446: "Fig. 7.30, case 4, uncorrected miss"
  - id: fig7_30_case05.corrections
    r446: "Fig. 7.30, case 5, number of corrections"
  - id: fig7_30_case05.final_miss
    r446: "Fig. 7.30, case 5, final miss"
  - id: fig7_30_case05.total_dv
    r446: "Fig. 7.30, case 5, total Delta-V"
  - id: fig7_30_case05.uncorrected_miss
    r446: "Fig. 7.30, case 5, uncorrected miss"
  - id: fig7_30_case06.corrections
    r446: "Fig. 7.30, case 6, number of corrections"
  - id: fig7_30_case06.final_miss
    r446: "Fig. 7.30, case 6, final miss"
  - id: fig7_30_case06.uncorrected_miss
    r446: "Fig. 7.30, case 6, uncorrected miss"
  - id: fig7_30_case07.corrections
    r446: "Fig. 7.30, case 7, number of corrections"
  - id: fig7_30_case07.final_miss
    r446: "Fig. 7.30, case 7, final miss"
  - id: fig7_30_case07.total_dv
    r446: "Fig. 7.30, case 7, total Delta-V"
  - id: fig7_30_case07.uncorrected_miss
    r446: "Fig. 7.30, case 7, uncorrected miss"
  - id: fig7_30_case08.corrections
    r446: "Fig. 7.30, case 8, number of corrections"
  - id: fig7_30_case08.final_miss
    r446: "Fig. 7.30, case 8, final miss"
  - id: fig7_30_case08.total_dv
    r446: "Fig. 7.30, case 8, total Delta-V"
  - id: fig7_30_case08.uncorrected_miss
    r446: "Fig. 7.30, case 8, uncorrected miss"
  - id: fig7_30_case09.corrections
    r446: "Fig. 7.30, case 9, number of corrections"
  - id: fig7_30_case09.final_miss
    r446: "Fig. 7.30, case 9, final miss"
  - id: fig7_30_case09.total_dv
    r446: "Fig. 7.30, case 9, total Delta-V"
  - id: fig7_30_case09.uncorrected_miss
    r446: "Fig. 7.30, case 9, uncorrected miss"
  - id: fig7_32_case10.corrections
    r446: "Fig. 7.32, case 10, number of corrections"
  - id: fig7_32_case10.final_miss
    r446: "Fig. 7.32, case 10, final miss"
  - id: fig7_32_case10.total_dv
    r446: "Fig. 7.32, case 10, total Delta-V"
  - id: fig7_32_case10.uncorrected_miss
    r446: "Fig. 7.32, case 10, uncorrected miss"
  - id: fig7_32_case11.corrections
    r446: "Fig. 7.32, case 11, number of corrections"
  - id: fig7_32_case11.final_miss
    r446: "Fig. 7.32, case 11, final miss"
  - id: fig7_32_case11.total_dv
    r446: "Fig. 7.32, case 11, total Delta-V"
  - id: fig7_32_case11.uncorrected_miss
    r446: "Fig. 7.32, case 11, uncorrected miss"
  - id: fig7_32_case12.corrections
    r446: "Fig. 7.32, case 12, number of corrections"
  - id: fig7_32_case12.final_miss
    r446: "Fig. 7.32, case 12, final miss"
  - id: fig7_32_case12.total_dv
    r446: "Fig. 7.32, case 12, total Delta-V"
  - id: fig7_32_case12.uncorrected_miss
    r446: "Fig. 7.32, case 12, uncorrected miss"
  - id: fig7_32_case13.corrections
    r446: "Fig. 7.32, case 13, number of corrections"
  - id: fig7_32_case13.final_miss
    r446: "Fig. 7.32, case 13, final miss"
  - id: fig7_32_case13.total_dv
    r446: "Fig. 7.32, case 13, total Delta-V"
  - id: fig7_32_case13.uncorrected_miss
    r446: "Fig. 7.32, case 13, uncorrected miss"
  - id: fig7_32_case14.corrections
    r446: "Fig. 7.32, case 14, number of corrections"
  - id: fig7_32_case14.final_miss
    r446: "Fig. 7.32, case 14, final miss"
  - id: fig7_32_case14.total_dv
    r446: "Fig. 7.32, case 14, total Delta-V"
  - id: fig7_32_case14.uncorrected_miss
    r446: "Fig. 7.32, case 14, uncorrected miss"
  - id: fig7_40.item1_SVC.last_rms
    r446: "Fig. 7.40, item 1 SVC, rms of the last (25 nm) correction"
  - id: fig7_40.item1_TC_5_20.last_rms
    r446: "Fig. 7.40, item 1 TC 5 20, rms of the last (25 nm) correction"
  - id: table5_2.case1.pos_overhead
    r446: "Table 5.2, case 1, position RSS overhead at launch"
  - id: table5_2.case1.vel_overhead
    r446: "Table 5.2, case 1, velocity RSS overhead at launch"
  - id: table5_2.case2.pos_overhead
    r446: "Table 5.2, case 2, position RSS overhead at launch"
  - id: table5_2.case3.pos_overhead
    r446: "Table 5.2, case 3, position RSS overhead at launch"
  - id: table5_2.case4.pos_overhead
    r446: "Table 5.2, case 4, position RSS overhead at launch"
  - id: table5_2.case5.pos1
    r446: "Table 5.2, case 5, position RSS at the end of the first tracking sector"
  - id: table5_2.case6.pos1
    r446: "Table 5.2, case 6, position RSS at the end of the first tracking sector"
  - id: table5_2.case6.pos_overhead
    r446: "Table 5.2, case 6, position RSS overhead at launch"
  - id: fig8_4.hover_s.lgc
    r446: "Fig. 8.4, time the hover is reached (the LGC flies P63-P66)"
  - id: fig8_4.altitude_150s.lgc
    r446: "Fig. 8.4, altitude at 150 s (the LGC flies P63-P66)"
  - id: fig8_4.range_150s.lgc
    r446: "Fig. 8.4, range from the ignition point at 150 s (the LGC flies P63-P66)"
  - id: fig8_4.altitude_300s.lgc
    r446: "Fig. 8.4, altitude at 300 s (the LGC flies P63-P66)"
  - id: fig8_4.range_300s.lgc
    r446: "Fig. 8.4, range at 300 s (the LGC flies P63-P66)"
  - id: fig8_4.altitude_hover.lgc
    r446: "Fig. 8.4, altitude at the hover (the LGC flies P63-P66)"
  - id: fig8_4.range_hover.lgc
    r446: "Fig. 8.4, range at the hover (the LGC flies P63-P66)"
  - id: fig8_12.hover_s.lgc
    r446: "Fig. 8.12, time the hover is reached (the LGC flies P63-P66)"
  - id: fig8_12.altitude_150s.lgc
    r446: "Fig. 8.12, altitude at 150 s (the LGC flies P63-P66)"
  - id: fig8_12.range_150s.lgc
    r446: "Fig. 8.12, range from the ignition point at 150 s (the LGC flies P63-P66)"
  - id: fig8_12.altitude_300s.lgc
    r446: "Fig. 8.12, altitude at 300 s (the LGC flies P63-P66)"
  - id: fig8_12.range_300s.lgc
    r446: "Fig. 8.12, range at 300 s (the LGC flies P63-P66)"
  - id: fig8_12.altitude_hover.lgc
    r446: "Fig. 8.12, altitude at the hover (the LGC flies P63-P66)"
  - id: fig8_12.range_hover.lgc
    r446: "Fig. 8.12, range at the hover (the LGC flies P63-P66)"
  - id: descent_hohmann.h_perilune.lgc
    r446: "Ch. 8 (8.2, 8.3.1), Hohmann descent orbit, 50,000 ft perilune after the LGC's DOI"
  - id: descent_equal_period.h_perilune.lgc
    r446: "Ch. 8 (8.2, 8.4), equal-period descent orbit, 50,000 ft perilune after the LGC's DOI"
  - id: fig8_4.from_doi.hover_s.lgc
    r446: "Fig. 8.4, time the hover is reached (the LGC flies the DOI, the coast and P63-P66 with the LR)"
  - id: fig8_4.from_doi.altitude_150s.lgc
    r446: "Fig. 8.4, altitude at 150 s (the LGC flies the DOI, the coast and P63-P66 with the LR)"
  - id: fig8_4.from_doi.range_150s.lgc
    r446: "Fig. 8.4, range from the ignition point at 150 s (the LGC flies the DOI, the coast and P63-P66 with the LR)"
  - id: fig8_4.from_doi.altitude_300s.lgc
    r446: "Fig. 8.4, altitude at 300 s (the LGC flies the DOI, the coast and P63-P66 with the LR)"
  - id: fig8_4.from_doi.range_300s.lgc
    r446: "Fig. 8.4, range at 300 s (the LGC flies the DOI, the coast and P63-P66 with the LR)"
  - id: fig8_4.from_doi.altitude_hover.lgc
    r446: "Fig. 8.4, altitude at the hover (the LGC flies the DOI, the coast and P63-P66 with the LR)"
  - id: fig8_4.from_doi.range_hover.lgc
    r446: "Fig. 8.4, range at the hover (the LGC flies the DOI, the coast and P63-P66 with the LR)"
  - id: fig8_12.from_doi.hover_s.lgc
    r446: "Fig. 8.12, time the hover is reached (the LGC flies the DOI, the coast and P63-P66 with the LR)"
  - id: fig8_12.from_doi.altitude_150s.lgc
    r446: "Fig. 8.12, altitude at 150 s (the LGC flies the DOI, the coast and P63-P66 with the LR)"
  - id: fig8_12.from_doi.range_150s.lgc
    r446: "Fig. 8.12, range from the ignition point at 150 s (the LGC flies the DOI, the coast and P63-P66 with the LR)"
  - id: fig8_12.from_doi.altitude_300s.lgc
    r446: "Fig. 8.12, altitude at 300 s (the LGC flies the DOI, the coast and P63-P66 with the LR)"
  - id: fig8_12.from_doi.range_300s.lgc
    r446: "Fig. 8.12, range at 300 s (the LGC flies the DOI, the coast and P63-P66 with the LR)"
  - id: fig8_12.from_doi.altitude_hover.lgc
    r446: "Fig. 8.12, altitude at the hover (the LGC flies the DOI, the coast and P63-P66 with the LR)"
  - id: fig8_12.from_doi.range_hover.lgc
    r446: "Fig. 8.12, range at the hover (the LGC flies the DOI, the coast and P63-P66 with the LR)"
  - id: fig8_4.case2.theta_t_deg
    r446: "Fig. 8.4 case2, theta_T, the central angle from ignition to injection"
  - id: fig8_4.case2.theta_f_deg
    r446: "Fig. 8.4 case2, theta_f, the CSM ahead of the LEM at injection"
  - id: fig8_4.case3.theta_t_deg
    r446: "Fig. 8.4 case3, theta_T, the central angle from ignition to injection"
  - id: fig8_4.case3.t_t_s
    r446: "Fig. 8.4 case3, t_T, landing and abort time to injection"
  - id: fig8_4.case4.dh_ft
    r446: "Fig. 8.4 case4, Delta h, the altitude loss after the abort"
  - id: fig8_4.case4.theta_t_deg
    r446: "Fig. 8.4 case4, theta_T, the central angle from ignition to injection"
  - id: fig8_4.case4.t_t_s
    r446: "Fig. 8.4 case4, t_T, landing and abort time to injection"
  - id: fig8_4.case4.theta_f_deg
    r446: "Fig. 8.4 case4, theta_f, the CSM ahead of the LEM at injection"
  - id: fig8_4.case5.dh_ft
    r446: "Fig. 8.4 case5, Delta h, the altitude loss after the abort"
  - id: fig8_4.case5.theta_t_deg
    r446: "Fig. 8.4 case5, theta_T, the central angle from ignition to injection"
  - id: fig8_4.case5.t_t_s
    r446: "Fig. 8.4 case5, t_T, landing and abort time to injection"
  - id: fig8_4.case5.theta_f_deg
    r446: "Fig. 8.4 case5, theta_f, the CSM ahead of the LEM at injection"
  - id: fig8_5.t354_staged.dh_ft
    r446: "Fig. 8.5 t354_staged, Delta h, the altitude loss after the abort"
  - id: fig8_5.t354_staged.theta_t_deg
    r446: "Fig. 8.5 t354_staged, theta_T, the central angle from ignition to injection"
  - id: fig8_5.t354_staged.t_t_s
    r446: "Fig. 8.5 t354_staged, t_T, landing and abort time to injection"
  - id: fig8_5.t150.dh_ft
    r446: "Fig. 8.5 t150, Delta h, the altitude loss after the abort"
  - id: fig8_5.t150.theta_t_deg
    r446: "Fig. 8.5 t150, theta_T, the central angle from ignition to injection"
  - id: fig8_5.t150.theta_f_deg
    r446: "Fig. 8.5 t150, theta_f, the CSM ahead of the LEM at injection"
  - id: fig8_5.t250.dh_ft
    r446: "Fig. 8.5 t250, Delta h, the altitude loss after the abort"
  - id: fig8_5.t250.theta_t_deg
    r446: "Fig. 8.5 t250, theta_T, the central angle from ignition to injection"
  - id: fig8_5.t250.t_t_s
    r446: "Fig. 8.5 t250, t_T, landing and abort time to injection"
  - id: fig8_5.t250.theta_f_deg
    r446: "Fig. 8.5 t250, theta_f, the CSM ahead of the LEM at injection"
  - id: fig8_5.t354.dh_ft
    r446: "Fig. 8.5 t354, Delta h, the altitude loss after the abort"
  - id: fig8_5.t354.theta_t_deg
    r446: "Fig. 8.5 t354, theta_T, the central angle from ignition to injection"
  - id: fig8_5.t354.t_t_s
    r446: "Fig. 8.5 t354, t_T, landing and abort time to injection"
  - id: fig8_5.t354.theta_f_deg
    r446: "Fig. 8.5 t354, theta_f, the CSM ahead of the LEM at injection"
  - id: fig8_5.t459.dh_ft
    r446: "Fig. 8.5 t459, Delta h, the altitude loss after the abort"
  - id: fig8_5.t459.theta_t_deg
    r446: "Fig. 8.5 t459, theta_T, the central angle from ignition to injection"
  - id: fig8_5.t459.t_t_s
    r446: "Fig. 8.5 t459, t_T, landing and abort time to injection"
  - id: fig8_5.t459.theta_f_deg
    r446: "Fig. 8.5 t459, theta_f, the CSM ahead of the LEM at injection"
  - id: fig8_4.case1.dh_ft
    r446: "Fig. 8.4 case1, Delta h, the altitude loss after the abort"
  - id: fig8_4.case1.theta_t_deg
    r446: "Fig. 8.4 case1, theta_T, the central angle from ignition to injection"
  - id: fig8_4.case1.t_t_s
    r446: "Fig. 8.4 case1, t_T, landing and abort time to injection"
  - id: fig8_4.case1.theta_f_deg
    r446: "Fig. 8.4 case1, theta_f, the CSM ahead of the LEM at injection"
  - id: fig8_12.case2.dh_ft
    r446: "Fig. 8.12 case2, Delta h, the altitude loss after the abort"
  - id: fig8_12.case2.theta_t_deg
    r446: "Fig. 8.12 case2, theta_T, the central angle from ignition to injection"
  - id: fig8_12.case2.t_t_s
    r446: "Fig. 8.12 case2, t_T, landing and abort time to injection"
  - id: fig8_12.case2.theta_f_deg
    r446: "Fig. 8.12 case2, theta_f, the CSM ahead of the LEM at injection"
  - id: fig8_12.case3.dh_ft
    r446: "Fig. 8.12 case3, Delta h, the altitude loss after the abort"
  - id: fig8_12.case3.theta_t_deg
    r446: "Fig. 8.12 case3, theta_T, the central angle from ignition to injection"
  - id: fig8_12.case3.t_t_s
    r446: "Fig. 8.12 case3, t_T, landing and abort time to injection"
  - id: fig8_12.case3.theta_f_deg
    r446: "Fig. 8.12 case3, theta_f, the CSM ahead of the LEM at injection"
  - id: fig8_12.case4.dh_ft
    r446: "Fig. 8.12 case4, Delta h, the altitude loss after the abort"
  - id: fig8_12.case4.theta_t_deg
    r446: "Fig. 8.12 case4, theta_T, the central angle from ignition to injection"
  - id: fig8_12.case4.t_t_s
    r446: "Fig. 8.12 case4, t_T, landing and abort time to injection"
  - id: fig8_12.case4.theta_f_deg
    r446: "Fig. 8.12 case4, theta_f, the CSM ahead of the LEM at injection"
  - id: fig8_12.case5.dh_ft
    r446: "Fig. 8.12 case5, Delta h, the altitude loss after the abort"
  - id: fig8_12.case5.theta_t_deg
    r446: "Fig. 8.12 case5, theta_T, the central angle from ignition to injection"
  - id: fig8_12.case5.t_t_s
    r446: "Fig. 8.12 case5, t_T, landing and abort time to injection"
  - id: fig8_12.case5.theta_f_deg
    r446: "Fig. 8.12 case5, theta_f, the CSM ahead of the LEM at injection"
  - id: fig7_23.row1.final_s
    r446: "Fig. 7.23 (D-8), 0.33% Rdot 1 mr, time of the 25 nm correction (2520 s)"
  - id: fig7_40.item4_SVC.rms2
    r446: "Fig. 7.40, item 4 (abort D-8) SVC, rms of correction 2"
  - id: fig7_40.item4_SVC.rms3
    r446: "Fig. 7.40, item 4 (abort D-8) SVC, rms of correction 3"
  - id: fig7_40.item4_SVC.t1_min
    r446: "Fig. 7.40, item 4 (abort D-8) SVC, time of SVC correction 1"
  - id: fig7_40.item4_TC_5_20_40.rms3
    r446: "Fig. 7.40, item 4 (abort D-8) TC 5/20/40, rms of correction 3"
  - id: fig7_40.item5.tc10_not_below_svc
    r446: "Fig. 7.40 / 7.5.3, item 5 (D-2): TC 10/25 improvement 'not noted' (1 = TC not below SVC)"
  - id: fig7_40.item5_TC_5_20_40_60.rms2
    r446: "Fig. 7.40, item 5 (abort D-2) TC 5/20/40/60, rms of correction 2"
  - id: fig8_17.closing_velocity_5nm
    r446: "Sec. 8.5 / Fig. 8.17 (D-2), closing velocity at the terminal phase (336 fps)"
  - id: fig8_17.final_miss_below_500ft
    r446: "Sec. 8.5 / Fig. 8.17 (D-2), miss below 500 ft"
  - id: fig8_18.closing_velocity_5nm_below_100
    r446: "Sec. 8.5 / Fig. 8.18 (D-8), closing velocity below 100 fps at the terminal phase"
  - id: fig8_6.abort150_staged.dv2
    r446: "Fig. 8.6, abort at 150 s (staged), Delta V2"
  - id: fig8_6.abort150_staged.hper
    r446: "Fig. 8.6, abort at 150 s (staged), h_per"
  - id: fig8_6.abort150_staged.v1
    r446: "Fig. 8.6, abort at 150 s (staged), V1"
  - id: fig8_6.abort250_staged.dv2
    r446: "Fig. 8.6, abort at 250 s (staged), Delta V2"
  - id: fig8_6.abort250_staged.hper
    r446: "Fig. 8.6, abort at 250 s (staged), h_per"
  - id: fig8_6.abort250_staged.v1
    r446: "Fig. 8.6, abort at 250 s (staged), V1"
  - id: fig8_6.abort354_staged.dv2
    r446: "Fig. 8.6, abort at 354 s (staged), Delta V2"
  - id: fig8_6.abort354_staged.hper
    r446: "Fig. 8.6, abort at 354 s (staged), h_per"
  - id: fig8_6.abort354_staged.v1
    r446: "Fig. 8.6, abort at 354 s (staged), V1"
  - id: fig8_6.abort459_staged.dv2
    r446: "Fig. 8.6, abort at 459 s (staged), Delta V2"
  - id: fig8_6.abort459_staged.hper
    r446: "Fig. 8.6, abort at 459 s (staged), h_per"
  - id: fig8_6.abort459_staged.v1
    r446: "Fig. 8.6, abort at 459 s (staged), V1"
  - id: fig8_2.row1.theta0
    r446: "Fig. 8.2, phi_1 28.9 deg, phase angle theta_0 at B"
  - id: fig8_2.row2.theta0
    r446: "Fig. 8.2, phi_1 58.4 deg, phase angle theta_0 at B"
  - id: fig8_2.row3.theta0
    r446: "Fig. 8.2, phi_1 88.9 deg, phase angle theta_0 at B"
  - id: fig8_2.row4.theta0
    r446: "Fig. 8.2, phi_1 120.5 deg, phase angle theta_0 at B"
  - id: fig8_2.row5.theta0
    r446: "Fig. 8.2, phi_1 153.3 deg, phase angle theta_0 at B"
  - id: fig8_2.row6.theta0
    r446: "Fig. 8.2, phi_1 175.5 deg, phase angle theta_0 at B"
  - id: fig8_2.row1.dv1.ref
    r446: "Fig. 8.2, phi_1 28.9 deg, Delta V1 (double)"
  - id: fig8_2.row1.dv2.ref
    r446: "Fig. 8.2, phi_1 28.9 deg, Delta V2 (double)"
  - id: fig8_2.row1.h_per.ref
    r446: "Fig. 8.2, phi_1 28.9 deg, perilune altitude h_per (double)"
  - id: fig8_2.row2.dv1.ref
    r446: "Fig. 8.2, phi_1 58.4 deg, Delta V1 (double)"
  - id: fig8_2.row2.dv2.ref
    r446: "Fig. 8.2, phi_1 58.4 deg, Delta V2 (double)"
  - id: fig8_2.row2.h_per.ref
    r446: "Fig. 8.2, phi_1 58.4 deg, perilune altitude h_per (double)"
  - id: fig8_2.row3.phi2.ref
    r446: "Fig. 8.2, phi_1 88.9 deg, abort trajectory central angle phi_2 (double)"
  - id: fig8_2.row3.dv1.ref
    r446: "Fig. 8.2, phi_1 88.9 deg, Delta V1 (double)"
  - id: fig8_2.row3.dv2.ref
    r446: "Fig. 8.2, phi_1 88.9 deg, Delta V2 (double)"
  - id: fig8_2.row3.h_per.ref
    r446: "Fig. 8.2, phi_1 88.9 deg, perilune altitude h_per (double)"
  - id: fig8_2.row4.phi2.ref
    r446: "Fig. 8.2, phi_1 120.5 deg, abort trajectory central angle phi_2 (double)"
  - id: fig8_2.row4.dv1.ref
    r446: "Fig. 8.2, phi_1 120.5 deg, Delta V1 (double)"
  - id: fig8_2.row4.dv2.ref
    r446: "Fig. 8.2, phi_1 120.5 deg, Delta V2 (double)"
  - id: fig8_2.row4.h_per.ref
    r446: "Fig. 8.2, phi_1 120.5 deg, perilune altitude h_per (double)"
  - id: fig8_2.row5.phi2.ref
    r446: "Fig. 8.2, phi_1 153.3 deg, abort trajectory central angle phi_2 (double)"
  - id: fig8_2.row5.dv1.ref
    r446: "Fig. 8.2, phi_1 153.3 deg, Delta V1 (double)"
  - id: fig8_2.row5.dv2.ref
    r446: "Fig. 8.2, phi_1 153.3 deg, Delta V2 (double)"
  - id: fig8_2.row5.h_per.ref
    r446: "Fig. 8.2, phi_1 153.3 deg, perilune altitude h_per (double)"
  - id: fig8_2.row6.phi2.ref
    r446: "Fig. 8.2, phi_1 175.5 deg, abort trajectory central angle phi_2 (double)"
  - id: fig8_2.row6.dv1.ref
    r446: "Fig. 8.2, phi_1 175.5 deg, Delta V1 (double)"
  - id: fig8_2.row6.dv2.ref
    r446: "Fig. 8.2, phi_1 175.5 deg, Delta V2 (double)"
  - id: fig8_2.row6.h_per.ref
    r446: "Fig. 8.2, phi_1 175.5 deg, perilune altitude h_per (double)"
  - id: fig8_2.row1.dv1.flight
    r446: "Fig. 8.2, phi_1 28.9 deg, Delta V1 (flight fixed point)"
  - id: fig8_2.row1.dv2.flight
    r446: "Fig. 8.2, phi_1 28.9 deg, Delta V2 (flight fixed point)"
  - id: fig8_2.row1.h_per.flight
    r446: "Fig. 8.2, phi_1 28.9 deg, perilune altitude h_per (flight fixed point)"
  - id: fig8_2.row2.dv1.flight
    r446: "Fig. 8.2, phi_1 58.4 deg, Delta V1 (flight fixed point)"
  - id: fig8_2.row2.dv2.flight
    r446: "Fig. 8.2, phi_1 58.4 deg, Delta V2 (flight fixed point)"
  - id: fig8_2.row2.h_per.flight
    r446: "Fig. 8.2, phi_1 58.4 deg, perilune altitude h_per (flight fixed point)"
  - id: fig8_2.row3.phi2.flight
    r446: "Fig. 8.2, phi_1 88.9 deg, abort trajectory central angle phi_2 (flight fixed point)"
  - id: fig8_2.row3.dv1.flight
    r446: "Fig. 8.2, phi_1 88.9 deg, Delta V1 (flight fixed point)"
  - id: fig8_2.row3.dv2.flight
    r446: "Fig. 8.2, phi_1 88.9 deg, Delta V2 (flight fixed point)"
  - id: fig8_2.row3.h_per.flight
    r446: "Fig. 8.2, phi_1 88.9 deg, perilune altitude h_per (flight fixed point)"
  - id: fig8_2.row4.phi2.flight
    r446: "Fig. 8.2, phi_1 120.5 deg, abort trajectory central angle phi_2 (flight fixed point)"
  - id: fig8_2.row4.dv1.flight
    r446: "Fig. 8.2, phi_1 120.5 deg, Delta V1 (flight fixed point)"
  - id: fig8_2.row4.dv2.flight
    r446: "Fig. 8.2, phi_1 120.5 deg, Delta V2 (flight fixed point)"
  - id: fig8_2.row4.h_per.flight
    r446: "Fig. 8.2, phi_1 120.5 deg, perilune altitude h_per (flight fixed point)"
  - id: fig8_2.row5.phi2.flight
    r446: "Fig. 8.2, phi_1 153.3 deg, abort trajectory central angle phi_2 (flight fixed point)"
  - id: fig8_2.row5.dv1.flight
    r446: "Fig. 8.2, phi_1 153.3 deg, Delta V1 (flight fixed point)"
  - id: fig8_2.row5.dv2.flight
    r446: "Fig. 8.2, phi_1 153.3 deg, Delta V2 (flight fixed point)"
  - id: fig8_2.row5.h_per.flight
    r446: "Fig. 8.2, phi_1 153.3 deg, perilune altitude h_per (flight fixed point)"
  - id: fig8_2.row6.phi2.flight
    r446: "Fig. 8.2, phi_1 175.5 deg, abort trajectory central angle phi_2 (flight fixed point)"
  - id: fig8_2.row6.dv1.flight
    r446: "Fig. 8.2, phi_1 175.5 deg, Delta V1 (flight fixed point)"
  - id: fig8_2.row6.dv2.flight
    r446: "Fig. 8.2, phi_1 175.5 deg, Delta V2 (flight fixed point)"
  - id: fig8_2.row6.h_per.flight
    r446: "Fig. 8.2, phi_1 175.5 deg, perilune altitude h_per (flight fixed point)"
  - id: fig8_2.row1.at_r446_phi2.dv1.ref
    r446: "Fig. 8.2, phi_1 28.9 deg, Delta V1 (our trajectory at R-446's phi_2)"
  - id: fig8_2.row1.at_r446_phi2.dv2.ref
    r446: "Fig. 8.2, phi_1 28.9 deg, Delta V2 (our trajectory at R-446's phi_2)"
  - id: fig8_2.row1.at_r446_phi2.h_per.ref
    r446: "Fig. 8.2, phi_1 28.9 deg, perilune altitude h_per (our trajectory at R-446's phi_2)"
  - id: fig8_2.row2.at_r446_phi2.dv1.ref
    r446: "Fig. 8.2, phi_1 58.4 deg, Delta V1 (our trajectory at R-446's phi_2)"
  - id: fig8_2.row2.at_r446_phi2.dv2.ref
    r446: "Fig. 8.2, phi_1 58.4 deg, Delta V2 (our trajectory at R-446's phi_2)"
  - id: fig8_2.row2.at_r446_phi2.h_per.ref
    r446: "Fig. 8.2, phi_1 58.4 deg, perilune altitude h_per (our trajectory at R-446's phi_2)"
  - id: fig8_2.row3.at_r446_phi2.dv1.ref
    r446: "Fig. 8.2, phi_1 88.9 deg, Delta V1 (our trajectory at R-446's phi_2)"
  - id: fig8_2.row3.at_r446_phi2.dv2.ref
    r446: "Fig. 8.2, phi_1 88.9 deg, Delta V2 (our trajectory at R-446's phi_2)"
  - id: fig8_2.row3.at_r446_phi2.h_per.ref
    r446: "Fig. 8.2, phi_1 88.9 deg, perilune altitude h_per (our trajectory at R-446's phi_2)"
  - id: fig8_2.row4.at_r446_phi2.dv1.ref
    r446: "Fig. 8.2, phi_1 120.5 deg, Delta V1 (our trajectory at R-446's phi_2)"
  - id: fig8_2.row4.at_r446_phi2.dv2.ref
    r446: "Fig. 8.2, phi_1 120.5 deg, Delta V2 (our trajectory at R-446's phi_2)"
  - id: fig8_2.row4.at_r446_phi2.h_per.ref
    r446: "Fig. 8.2, phi_1 120.5 deg, perilune altitude h_per (our trajectory at R-446's phi_2)"
  - id: fig8_2.row5.at_r446_phi2.dv1.ref
    r446: "Fig. 8.2, phi_1 153.3 deg, Delta V1 (our trajectory at R-446's phi_2)"
  - id: fig8_2.row5.at_r446_phi2.dv2.ref
    r446: "Fig. 8.2, phi_1 153.3 deg, Delta V2 (our trajectory at R-446's phi_2)"
  - id: fig8_2.row5.at_r446_phi2.h_per.ref
    r446: "Fig. 8.2, phi_1 153.3 deg, perilune altitude h_per (our trajectory at R-446's phi_2)"
  - id: fig8_2.row6.at_r446_phi2.dv1.ref
    r446: "Fig. 8.2, phi_1 175.5 deg, Delta V1 (our trajectory at R-446's phi_2)"
  - id: fig8_2.row6.at_r446_phi2.dv2.ref
    r446: "Fig. 8.2, phi_1 175.5 deg, Delta V2 (our trajectory at R-446's phi_2)"
  - id: fig8_2.row6.at_r446_phi2.h_per.ref
    r446: "Fig. 8.2, phi_1 175.5 deg, perilune altitude h_per (our trajectory at R-446's phi_2)"
  - id: fig8_3.t0.phi_deg
    r446: "Fig. 8.3 abort at 0 s, phi, the abort trajectory central angle"
  - id: fig8_3.t0.v_co_fps
    r446: "Fig. 8.3 abort at 0 s, required V_co"
  - id: fig8_3.t0.dv2_fps
    r446: "Fig. 8.3 abort at 0 s, Delta V2, the terminal rendezvous Delta V"
  - id: fig8_3.t0.h_per_nm
    r446: "Fig. 8.3 abort at 0 s, the abort trajectory perilune"
  - id: fig8_3.t100.phi_deg
    r446: "Fig. 8.3 abort at 100 s, phi, the abort trajectory central angle"
  - id: fig8_3.t100.v_co_fps
    r446: "Fig. 8.3 abort at 100 s, required V_co"
  - id: fig8_3.t100.dv2_fps
    r446: "Fig. 8.3 abort at 100 s, Delta V2, the terminal rendezvous Delta V"
  - id: fig8_3.t100.h_per_nm
    r446: "Fig. 8.3 abort at 100 s, the abort trajectory perilune"
  - id: fig8_3.t300.phi_deg
    r446: "Fig. 8.3 abort at 300 s, phi, the abort trajectory central angle"
  - id: fig8_3.t300.v_co_fps
    r446: "Fig. 8.3 abort at 300 s, required V_co"
  - id: fig8_3.t300.dv2_fps
    r446: "Fig. 8.3 abort at 300 s, Delta V2, the terminal rendezvous Delta V"
  - id: fig8_3.t300.h_per_nm
    r446: "Fig. 8.3 abort at 300 s, the abort trajectory perilune"
  - id: fig8_3.t459.v_co_fps
    r446: "Fig. 8.3 abort at 459 s, required V_co"
  - id: fig8_3.t459.dv2_fps
    r446: "Fig. 8.3 abort at 459 s, Delta V2, the terminal rendezvous Delta V"
  - id: fig8_3.t519.phi_deg
    r446: "Fig. 8.3 abort at 519 s, phi, the abort trajectory central angle"
  - id: fig8_3.t519.v_co_fps
    r446: "Fig. 8.3 abort at 519 s, required V_co"
  - id: fig8_3.t519.dv2_fps
    r446: "Fig. 8.3 abort at 519 s, Delta V2, the terminal rendezvous Delta V"
  - id: fig8_3.t519.h_per_nm
    r446: "Fig. 8.3 abort at 519 s, the abort trajectory perilune"
  - id: fig8_6.t150_staged.v1_fps
    r446: "Fig. 8.6, abort at 150 s (staged at the abort), V1, the injection velocity"
  - id: fig8_6.t150_staged.h_per_nm
    r446: "Fig. 8.6, abort at 150 s (staged at the abort), the perilune of the abort trajectory"
  - id: fig8_6.t150_staged.dv2_fps
    r446: "Fig. 8.6, abort at 150 s (staged at the abort), Delta V2, the terminal rendezvous Delta V"
  - id: fig8_6.t150.v1_fps
    r446: "Fig. 8.6, abort at 150 s (the descent stage used to 11,000 lb), V1, the injection velocity"
  - id: fig8_6.t150.h_per_nm
    r446: "Fig. 8.6, abort at 150 s (the descent stage used to 11,000 lb), the perilune of the abort trajectory"
  - id: fig8_6.t150.dv2_fps
    r446: "Fig. 8.6, abort at 150 s (the descent stage used to 11,000 lb), Delta V2, the terminal rendezvous Delta V"
  - id: fig8_6.t250.v1_fps
    r446: "Fig. 8.6, abort at 250 s (the descent stage used to 11,000 lb), V1, the injection velocity"
  - id: fig8_6.t250.h_per_nm
    r446: "Fig. 8.6, abort at 250 s (the descent stage used to 11,000 lb), the perilune of the abort trajectory"
  - id: fig8_6.t250.dv2_fps
    r446: "Fig. 8.6, abort at 250 s (the descent stage used to 11,000 lb), Delta V2, the terminal rendezvous Delta V"
  - id: fig8_6.t354_staged.h_per_nm
    r446: "Fig. 8.6, abort at 354 s (staged at the abort), the perilune of the abort trajectory"
  - id: fig8_6.t354.v1_fps
    r446: "Fig. 8.6, abort at 354 s (the descent stage used to 11,000 lb), V1, the injection velocity"
  - id: fig8_6.t354.h_per_nm
    r446: "Fig. 8.6, abort at 354 s (the descent stage used to 11,000 lb), the perilune of the abort trajectory"
  - id: fig8_6.t459_staged.h_per_nm
    r446: "Fig. 8.6, abort at 459 s (staged at the abort), the perilune of the abort trajectory"
  - id: fig8_2.lgc.row1.dv1
    r446: "Fig. 8.2, phi_1 28.9 deg, injection Delta V1 (flown burn), P70 in the LGC"
  - id: fig8_2.lgc.row1.dv2
    r446: "Fig. 8.2, phi_1 28.9 deg, terminal rendezvous Delta V2 (the LGC's plan), P70 in the LGC"
  - id: fig8_2.lgc.row1.h_per
    r446: "Fig. 8.2, phi_1 28.9 deg, perilune altitude (flown), P70 in the LGC"
  - id: fig8_2.lgc.row2.dv1
    r446: "Fig. 8.2, phi_1 58.4 deg, injection Delta V1 (flown burn), P70 in the LGC"
  - id: fig8_2.lgc.row2.dv2
    r446: "Fig. 8.2, phi_1 58.4 deg, terminal rendezvous Delta V2 (the LGC's plan), P70 in the LGC"
  - id: fig8_2.lgc.row2.h_per
    r446: "Fig. 8.2, phi_1 58.4 deg, perilune altitude (flown), P70 in the LGC"
  - id: fig8_2.lgc.row3.phi2
    r446: "Fig. 8.2, phi_1 88.9 deg, abort trajectory central angle phi_2 from B (flown), P70 in the LGC"
  - id: fig8_2.lgc.row3.dv1
    r446: "Fig. 8.2, phi_1 88.9 deg, injection Delta V1 (flown burn), P70 in the LGC"
  - id: fig8_2.lgc.row3.dv2
    r446: "Fig. 8.2, phi_1 88.9 deg, terminal rendezvous Delta V2 (the LGC's plan), P70 in the LGC"
  - id: fig8_2.lgc.row3.h_per
    r446: "Fig. 8.2, phi_1 88.9 deg, perilune altitude (flown), P70 in the LGC"
  - id: fig8_2.lgc.row4.phi2
    r446: "Fig. 8.2, phi_1 120.5 deg, abort trajectory central angle phi_2 from B (flown), P70 in the LGC"
  - id: fig8_2.lgc.row4.dv1
    r446: "Fig. 8.2, phi_1 120.5 deg, injection Delta V1 (flown burn), P70 in the LGC"
  - id: fig8_2.lgc.row4.dv2
    r446: "Fig. 8.2, phi_1 120.5 deg, terminal rendezvous Delta V2 (the LGC's plan), P70 in the LGC"
  - id: fig8_2.lgc.row4.h_per
    r446: "Fig. 8.2, phi_1 120.5 deg, perilune altitude (flown), P70 in the LGC"
  - id: fig8_2.lgc.row5.phi2
    r446: "Fig. 8.2, phi_1 153.3 deg, abort trajectory central angle phi_2 from B (flown), P70 in the LGC"
  - id: fig8_2.lgc.row5.dv1
    r446: "Fig. 8.2, phi_1 153.3 deg, injection Delta V1 (flown burn), P70 in the LGC"
  - id: fig8_2.lgc.row5.dv2
    r446: "Fig. 8.2, phi_1 153.3 deg, terminal rendezvous Delta V2 (the LGC's plan), P70 in the LGC"
  - id: fig8_2.lgc.row5.h_per
    r446: "Fig. 8.2, phi_1 153.3 deg, perilune altitude (flown), P70 in the LGC"
  - id: fig8_2.lgc.row6.phi2
    r446: "Fig. 8.2, phi_1 175.5 deg, abort trajectory central angle phi_2 from B (flown), P70 in the LGC"
  - id: fig8_2.lgc.row6.dv1
    r446: "Fig. 8.2, phi_1 175.5 deg, injection Delta V1 (flown burn), P70 in the LGC"
  - id: fig8_2.lgc.row6.dv2
    r446: "Fig. 8.2, phi_1 175.5 deg, terminal rendezvous Delta V2 (the LGC's plan), P70 in the LGC"
  - id: fig8_2.lgc.row6.h_per
    r446: "Fig. 8.2, phi_1 175.5 deg, perilune altitude (flown), P70 in the LGC"
  - id: abort_chain_hohmann_coast.rdot_500ft_fps
    r446: "R-446 7.6 terminal schedule, closing rate at 500 ft after a Hohmann coast abort (8.2) and P20"
  - id: table9_1.t_equals_apolune_time_aco8_s
    r446: "Table 9.1 / 9.2.2, t = 1865 s equals the injection-to-apolune time at alpha_co 8 deg (the back-up G&N on the bench, truth)"
  - id: table9_1.aco8.h_p1_nm
    r446: "Table 9.1, alpha_co 8 deg, H_P1, perilune after injection (the back-up G&N on the bench, truth)"
  - id: table9_1.aco8.h_a1_nm
    r446: "Table 9.1, alpha_co 8 deg, H_A1, apolune after injection (the back-up G&N on the bench, truth)"
  - id: table9_1.aco8.phi_1_deg
    r446: "Table 9.1, alpha_co 8 deg, phi_1, injection to the Delta V_1 point (the back-up G&N on the bench, truth)"
  - id: table9_1.aco8.h_dv1_nm
    r446: "Table 9.1, alpha_co 8 deg, H_dV1, altitude at Delta V_1 (the back-up G&N on the bench, truth)"
  - id: table9_1.aco8_a10.alpha_1_deg
    r446: "Table 9.1, alpha_co 8 deg, alpha_1 0 deg, alpha_1, the Delta V_1 direction above the horizontal (the flown burn) (the back-up G&N on the bench, truth)"
  - id: table9_1.aco8_a10.h_p2_nm
    r446: "Table 9.1, alpha_co 8 deg, alpha_1 0 deg, H_P2, perilune after Delta V_1 (the back-up G&N on the bench, truth)"
  - id: table9_1.aco8_a10.h_a2_nm
    r446: "Table 9.1, alpha_co 8 deg, alpha_1 0 deg, H_A2, apolune after Delta V_1 (the back-up G&N on the bench, truth)"
  - id: table9_1.aco8_a10.phi_a2_deg
    r446: "Table 9.1, alpha_co 8 deg, alpha_1 0 deg, phi_A2, Delta V_1 point to the new apolune (mod 360) (the back-up G&N on the bench, truth)"
  - id: table9_1.aco7.h_p1_nm
    r446: "Table 9.1, alpha_co 7 deg, H_P1, perilune after injection (the back-up G&N on the bench, truth)"
  - id: table9_1.aco7.h_a1_nm
    r446: "Table 9.1, alpha_co 7 deg, H_A1, apolune after injection (the back-up G&N on the bench, truth)"
  - id: table9_1.aco7.phi_1_deg
    r446: "Table 9.1, alpha_co 7 deg, phi_1, injection to the Delta V_1 point (the back-up G&N on the bench, truth)"
  - id: table9_1.aco7.h_dv1_nm
    r446: "Table 9.1, alpha_co 7 deg, H_dV1, altitude at Delta V_1 (the back-up G&N on the bench, truth)"
  - id: table9_1.aco7_a1m5.alpha_1_deg
    r446: "Table 9.1, alpha_co 7 deg, alpha_1 -5 deg, alpha_1, the Delta V_1 direction above the horizontal (the flown burn) (the back-up G&N on the bench, truth)"
  - id: table9_1.aco7_a1m5.h_p2_nm
    r446: "Table 9.1, alpha_co 7 deg, alpha_1 -5 deg, H_P2, perilune after Delta V_1 (the back-up G&N on the bench, truth)"
  - id: table9_1.aco7_a1m5.h_a2_nm
    r446: "Table 9.1, alpha_co 7 deg, alpha_1 -5 deg, H_A2, apolune after Delta V_1 (the back-up G&N on the bench, truth)"
  - id: table9_1.aco7_a1m5.phi_a2_deg
    r446: "Table 9.1, alpha_co 7 deg, alpha_1 -5 deg, phi_A2, Delta V_1 point to the new apolune (mod 360) (the back-up G&N on the bench, truth)"
  - id: table9_1.aco7_a1p5.alpha_1_deg
    r446: "Table 9.1, alpha_co 7 deg, alpha_1 +5 deg, alpha_1, the Delta V_1 direction above the horizontal (the flown burn) (the back-up G&N on the bench, truth)"
  - id: table9_1.aco7_a1p5.h_p2_nm
    r446: "Table 9.1, alpha_co 7 deg, alpha_1 +5 deg, H_P2, perilune after Delta V_1 (the back-up G&N on the bench, truth)"
  - id: table9_1.aco7_a1p5.h_a2_nm
    r446: "Table 9.1, alpha_co 7 deg, alpha_1 +5 deg, H_A2, apolune after Delta V_1 (the back-up G&N on the bench, truth)"
  - id: table9_1.aco7_a1p5.phi_a2_deg
    r446: "Table 9.1, alpha_co 7 deg, alpha_1 +5 deg, phi_A2, Delta V_1 point to the new apolune (mod 360) (the back-up G&N on the bench, truth)"
  - id: table9_1.aco6.h_p1_nm
    r446: "Table 9.1, alpha_co 6 deg, H_P1, perilune after injection (the back-up G&N on the bench, truth)"
  - id: table9_1.aco6.h_a1_nm
    r446: "Table 9.1, alpha_co 6 deg, H_A1, apolune after injection (the back-up G&N on the bench, truth)"
  - id: table9_1.aco6.phi_1_deg
    r446: "Table 9.1, alpha_co 6 deg, phi_1, injection to the Delta V_1 point (the back-up G&N on the bench, truth)"
  - id: table9_1.aco6.h_dv1_nm
    r446: "Table 9.1, alpha_co 6 deg, H_dV1, altitude at Delta V_1 (the back-up G&N on the bench, truth)"
  - id: table9_1.aco6_a1m5.alpha_1_deg
    r446: "Table 9.1, alpha_co 6 deg, alpha_1 -5 deg, alpha_1, the Delta V_1 direction above the horizontal (the flown burn) (the back-up G&N on the bench, truth)"
  - id: table9_1.aco6_a1m5.h_p2_nm
    r446: "Table 9.1, alpha_co 6 deg, alpha_1 -5 deg, H_P2, perilune after Delta V_1 (the back-up G&N on the bench, truth)"
  - id: table9_1.aco6_a1m5.h_a2_nm
    r446: "Table 9.1, alpha_co 6 deg, alpha_1 -5 deg, H_A2, apolune after Delta V_1 (the back-up G&N on the bench, truth)"
  - id: table9_1.aco6_a1m5.phi_a2_deg
    r446: "Table 9.1, alpha_co 6 deg, alpha_1 -5 deg, phi_A2, Delta V_1 point to the new apolune (mod 360) (the back-up G&N on the bench, truth)"
  - id: table9_1.aco6_a1p5.alpha_1_deg
    r446: "Table 9.1, alpha_co 6 deg, alpha_1 +5 deg, alpha_1, the Delta V_1 direction above the horizontal (the flown burn) (the back-up G&N on the bench, truth)"
  - id: table9_1.aco6_a1p5.h_p2_nm
    r446: "Table 9.1, alpha_co 6 deg, alpha_1 +5 deg, H_P2, perilune after Delta V_1 (the back-up G&N on the bench, truth)"
  - id: table9_1.aco6_a1p5.h_a2_nm
    r446: "Table 9.1, alpha_co 6 deg, alpha_1 +5 deg, H_A2, apolune after Delta V_1 (the back-up G&N on the bench, truth)"
  - id: table9_1.aco6_a1p5.phi_a2_deg
    r446: "Table 9.1, alpha_co 6 deg, alpha_1 +5 deg, phi_A2, Delta V_1 point to the new apolune (mod 360) (the back-up G&N on the bench, truth)"
  - id: table9_1.aco5.h_p1_nm
    r446: "Table 9.1, alpha_co 5 deg, H_P1, perilune after injection (the back-up G&N on the bench, truth)"
  - id: table9_1.aco5.h_a1_nm
    r446: "Table 9.1, alpha_co 5 deg, H_A1, apolune after injection (the back-up G&N on the bench, truth)"
  - id: table9_1.aco5.phi_1_deg
    r446: "Table 9.1, alpha_co 5 deg, phi_1, injection to the Delta V_1 point (the back-up G&N on the bench, truth)"
  - id: table9_1.aco5.h_dv1_nm
    r446: "Table 9.1, alpha_co 5 deg, H_dV1, altitude at Delta V_1 (the back-up G&N on the bench, truth)"
  - id: table9_1.aco5_a1m5.alpha_1_deg
    r446: "Table 9.1, alpha_co 5 deg, alpha_1 -5 deg, alpha_1, the Delta V_1 direction above the horizontal (the flown burn) (the back-up G&N on the bench, truth)"
  - id: table9_1.aco5_a1m5.h_p2_nm
    r446: "Table 9.1, alpha_co 5 deg, alpha_1 -5 deg, H_P2, perilune after Delta V_1 (the back-up G&N on the bench, truth)"
  - id: table9_1.aco5_a1m5.h_a2_nm
    r446: "Table 9.1, alpha_co 5 deg, alpha_1 -5 deg, H_A2, apolune after Delta V_1 (the back-up G&N on the bench, truth)"
  - id: table9_1.aco5_a1m5.phi_a2_deg
    r446: "Table 9.1, alpha_co 5 deg, alpha_1 -5 deg, phi_A2, Delta V_1 point to the new apolune (mod 360) (the back-up G&N on the bench, truth)"
  - id: table9_1.aco5_a1p5.alpha_1_deg
    r446: "Table 9.1, alpha_co 5 deg, alpha_1 +5 deg, alpha_1, the Delta V_1 direction above the horizontal (the flown burn) (the back-up G&N on the bench, truth)"
  - id: table9_1.aco5_a1p5.h_p2_nm
    r446: "Table 9.1, alpha_co 5 deg, alpha_1 +5 deg, H_P2, perilune after Delta V_1 (the back-up G&N on the bench, truth)"
  - id: table9_1.aco5_a1p5.h_a2_nm
    r446: "Table 9.1, alpha_co 5 deg, alpha_1 +5 deg, H_A2, apolune after Delta V_1 (the back-up G&N on the bench, truth)"
  - id: table9_1.aco5_a1p5.phi_a2_deg
    r446: "Table 9.1, alpha_co 5 deg, alpha_1 +5 deg, phi_A2, Delta V_1 point to the new apolune (mod 360) (the back-up G&N on the bench, truth)"
  - id: table9_1.aco4.h_p1_nm
    r446: "Table 9.1, alpha_co 4 deg, H_P1, perilune after injection (the back-up G&N on the bench, truth)"
  - id: table9_1.aco4.h_a1_nm
    r446: "Table 9.1, alpha_co 4 deg, H_A1, apolune after injection (the back-up G&N on the bench, truth)"
  - id: table9_1.aco4.phi_1_deg
    r446: "Table 9.1, alpha_co 4 deg, phi_1, injection to the Delta V_1 point (the back-up G&N on the bench, truth)"
  - id: table9_1.aco4.h_dv1_nm
    r446: "Table 9.1, alpha_co 4 deg, H_dV1, altitude at Delta V_1 (the back-up G&N on the bench, truth)"
  - id: table9_1.aco4_a1m5.alpha_1_deg
    r446: "Table 9.1, alpha_co 4 deg, alpha_1 -5 deg, alpha_1, the Delta V_1 direction above the horizontal (the flown burn) (the back-up G&N on the bench, truth)"
  - id: table9_1.aco4_a1m5.h_p2_nm
    r446: "Table 9.1, alpha_co 4 deg, alpha_1 -5 deg, H_P2, perilune after Delta V_1 (the back-up G&N on the bench, truth)"
  - id: table9_1.aco4_a1m5.h_a2_nm
    r446: "Table 9.1, alpha_co 4 deg, alpha_1 -5 deg, H_A2, apolune after Delta V_1 (the back-up G&N on the bench, truth)"
  - id: table9_1.aco4_a1m5.phi_a2_deg
    r446: "Table 9.1, alpha_co 4 deg, alpha_1 -5 deg, phi_A2, Delta V_1 point to the new apolune (mod 360) (the back-up G&N on the bench, truth)"
  - id: table9_1.aco4_a1p5.alpha_1_deg
    r446: "Table 9.1, alpha_co 4 deg, alpha_1 +5 deg, alpha_1, the Delta V_1 direction above the horizontal (the flown burn) (the back-up G&N on the bench, truth)"
  - id: table9_1.aco4_a1p5.h_p2_nm
    r446: "Table 9.1, alpha_co 4 deg, alpha_1 +5 deg, H_P2, perilune after Delta V_1 (the back-up G&N on the bench, truth)"
  - id: table9_1.aco4_a1p5.h_a2_nm
    r446: "Table 9.1, alpha_co 4 deg, alpha_1 +5 deg, H_A2, apolune after Delta V_1 (the back-up G&N on the bench, truth)"
  - id: table9_1.aco4_a1p5.phi_a2_deg
    r446: "Table 9.1, alpha_co 4 deg, alpha_1 +5 deg, phi_A2, Delta V_1 point to the new apolune (mod 360) (the back-up G&N on the bench, truth)"
  - id: table9_1.aco3.h_p1_nm
    r446: "Table 9.1, alpha_co 3 deg, H_P1, perilune after injection (the back-up G&N on the bench, truth)"
  - id: table9_1.aco3.h_a1_nm
    r446: "Table 9.1, alpha_co 3 deg, H_A1, apolune after injection (the back-up G&N on the bench, truth)"
  - id: table9_1.aco3.phi_1_deg
    r446: "Table 9.1, alpha_co 3 deg, phi_1, injection to the Delta V_1 point (the back-up G&N on the bench, truth)"
  - id: table9_1.aco3.h_dv1_nm
    r446: "Table 9.1, alpha_co 3 deg, H_dV1, altitude at Delta V_1 (the back-up G&N on the bench, truth)"
  - id: table9_1.aco3_a1m5.alpha_1_deg
    r446: "Table 9.1, alpha_co 3 deg, alpha_1 -5 deg, alpha_1, the Delta V_1 direction above the horizontal (the flown burn) (the back-up G&N on the bench, truth)"
  - id: table9_1.aco3_a1m5.h_p2_nm
    r446: "Table 9.1, alpha_co 3 deg, alpha_1 -5 deg, H_P2, perilune after Delta V_1 (the back-up G&N on the bench, truth)"
  - id: table9_1.aco3_a1m5.h_a2_nm
    r446: "Table 9.1, alpha_co 3 deg, alpha_1 -5 deg, H_A2, apolune after Delta V_1 (the back-up G&N on the bench, truth)"
  - id: table9_1.aco3_a1m5.phi_a2_deg
    r446: "Table 9.1, alpha_co 3 deg, alpha_1 -5 deg, phi_A2, Delta V_1 point to the new apolune (mod 360) (the back-up G&N on the bench, truth)"
  - id: table9_1.aco3_a1p5.alpha_1_deg
    r446: "Table 9.1, alpha_co 3 deg, alpha_1 +5 deg, alpha_1, the Delta V_1 direction above the horizontal (the flown burn) (the back-up G&N on the bench, truth)"
  - id: table9_1.aco3_a1p5.h_p2_nm
    r446: "Table 9.1, alpha_co 3 deg, alpha_1 +5 deg, H_P2, perilune after Delta V_1 (the back-up G&N on the bench, truth)"
  - id: table9_1.aco3_a1p5.h_a2_nm
    r446: "Table 9.1, alpha_co 3 deg, alpha_1 +5 deg, H_A2, apolune after Delta V_1 (the back-up G&N on the bench, truth)"
  - id: table9_1.aco3_a1p5.phi_a2_deg
    r446: "Table 9.1, alpha_co 3 deg, alpha_1 +5 deg, phi_A2, Delta V_1 point to the new apolune (mod 360) (the back-up G&N on the bench, truth)"
  - id: table9_1.aco2.h_p1_nm
    r446: "Table 9.1, alpha_co 2 deg, H_P1, perilune after injection (the back-up G&N on the bench, truth)"
  - id: table9_1.aco2.h_a1_nm
    r446: "Table 9.1, alpha_co 2 deg, H_A1, apolune after injection (the back-up G&N on the bench, truth)"
  - id: table9_1.aco2.phi_1_deg
    r446: "Table 9.1, alpha_co 2 deg, phi_1, injection to the Delta V_1 point (the back-up G&N on the bench, truth)"
  - id: table9_1.aco2.h_dv1_nm
    r446: "Table 9.1, alpha_co 2 deg, H_dV1, altitude at Delta V_1 (the back-up G&N on the bench, truth)"
  - id: table9_1.aco2_a1m5.alpha_1_deg
    r446: "Table 9.1, alpha_co 2 deg, alpha_1 -5 deg, alpha_1, the Delta V_1 direction above the horizontal (the flown burn) (the back-up G&N on the bench, truth)"
  - id: table9_1.aco2_a1m5.h_p2_nm
    r446: "Table 9.1, alpha_co 2 deg, alpha_1 -5 deg, H_P2, perilune after Delta V_1 (the back-up G&N on the bench, truth)"
  - id: table9_1.aco2_a1m5.h_a2_nm
    r446: "Table 9.1, alpha_co 2 deg, alpha_1 -5 deg, H_A2, apolune after Delta V_1 (the back-up G&N on the bench, truth)"
  - id: table9_1.aco2_a1m5.phi_a2_deg
    r446: "Table 9.1, alpha_co 2 deg, alpha_1 -5 deg, phi_A2, Delta V_1 point to the new apolune (mod 360) (the back-up G&N on the bench, truth)"
  - id: table9_1.aco2_a1p5.alpha_1_deg
    r446: "Table 9.1, alpha_co 2 deg, alpha_1 +5 deg, alpha_1, the Delta V_1 direction above the horizontal (the flown burn) (the back-up G&N on the bench, truth)"
  - id: table9_1.aco2_a1p5.h_p2_nm
    r446: "Table 9.1, alpha_co 2 deg, alpha_1 +5 deg, H_P2, perilune after Delta V_1 (the back-up G&N on the bench, truth)"
  - id: table9_1.aco2_a1p5.h_a2_nm
    r446: "Table 9.1, alpha_co 2 deg, alpha_1 +5 deg, H_A2, apolune after Delta V_1 (the back-up G&N on the bench, truth)"
  - id: table9_1.aco2_a1p5.phi_a2_deg
    r446: "Table 9.1, alpha_co 2 deg, alpha_1 +5 deg, phi_A2, Delta V_1 point to the new apolune (mod 360) (the back-up G&N on the bench, truth)"
  - id: table9_1.aco1.h_p1_nm
    r446: "Table 9.1, alpha_co 1 deg, H_P1, perilune after injection (the back-up G&N on the bench, truth)"
  - id: table9_1.aco1.h_a1_nm
    r446: "Table 9.1, alpha_co 1 deg, H_A1, apolune after injection (the back-up G&N on the bench, truth)"
  - id: table9_1.aco1.phi_1_deg
    r446: "Table 9.1, alpha_co 1 deg, phi_1, injection to the Delta V_1 point (the back-up G&N on the bench, truth)"
  - id: table9_1.aco1.h_dv1_nm
    r446: "Table 9.1, alpha_co 1 deg, H_dV1, altitude at Delta V_1 (the back-up G&N on the bench, truth)"
  - id: table9_1.aco1_a1m5.alpha_1_deg
    r446: "Table 9.1, alpha_co 1 deg, alpha_1 -5 deg, alpha_1, the Delta V_1 direction above the horizontal (the flown burn) (the back-up G&N on the bench, truth)"
  - id: table9_1.aco1_a1m5.h_p2_nm
    r446: "Table 9.1, alpha_co 1 deg, alpha_1 -5 deg, H_P2, perilune after Delta V_1 (the back-up G&N on the bench, truth)"
  - id: table9_1.aco1_a1m5.h_a2_nm
    r446: "Table 9.1, alpha_co 1 deg, alpha_1 -5 deg, H_A2, apolune after Delta V_1 (the back-up G&N on the bench, truth)"
  - id: table9_1.aco1_a1m5.phi_a2_deg
    r446: "Table 9.1, alpha_co 1 deg, alpha_1 -5 deg, phi_A2, Delta V_1 point to the new apolune (mod 360) (the back-up G&N on the bench, truth)"
  - id: table9_1.aco1_a1p5.alpha_1_deg
    r446: "Table 9.1, alpha_co 1 deg, alpha_1 +5 deg, alpha_1, the Delta V_1 direction above the horizontal (the flown burn) (the back-up G&N on the bench, truth)"
  - id: table9_1.aco1_a1p5.h_p2_nm
    r446: "Table 9.1, alpha_co 1 deg, alpha_1 +5 deg, H_P2, perilune after Delta V_1 (the back-up G&N on the bench, truth)"
  - id: table9_1.aco1_a1p5.h_a2_nm
    r446: "Table 9.1, alpha_co 1 deg, alpha_1 +5 deg, H_A2, apolune after Delta V_1 (the back-up G&N on the bench, truth)"
  - id: table9_1.aco1_a1p5.phi_a2_deg
    r446: "Table 9.1, alpha_co 1 deg, alpha_1 +5 deg, phi_A2, Delta V_1 point to the new apolune (mod 360) (the back-up G&N on the bench, truth)"
  - id: table9_1.aco0.h_p1_nm
    r446: "Table 9.1, alpha_co 0 deg, H_P1, perilune after injection (the back-up G&N on the bench, truth)"
  - id: table9_1.aco0.h_a1_nm
    r446: "Table 9.1, alpha_co 0 deg, H_A1, apolune after injection (the back-up G&N on the bench, truth)"
  - id: table9_1.aco0.phi_1_deg
    r446: "Table 9.1, alpha_co 0 deg, phi_1, injection to the Delta V_1 point (the back-up G&N on the bench, truth)"
  - id: table9_1.aco0.h_dv1_nm
    r446: "Table 9.1, alpha_co 0 deg, H_dV1, altitude at Delta V_1 (the back-up G&N on the bench, truth)"
  - id: table9_1.aco0_a1m5.alpha_1_deg
    r446: "Table 9.1, alpha_co 0 deg, alpha_1 -5 deg, alpha_1, the Delta V_1 direction above the horizontal (the flown burn) (the back-up G&N on the bench, truth)"
  - id: table9_1.aco0_a1m5.h_p2_nm
    r446: "Table 9.1, alpha_co 0 deg, alpha_1 -5 deg, H_P2, perilune after Delta V_1 (the back-up G&N on the bench, truth)"
  - id: table9_1.aco0_a1m5.h_a2_nm
    r446: "Table 9.1, alpha_co 0 deg, alpha_1 -5 deg, H_A2, apolune after Delta V_1 (the back-up G&N on the bench, truth)"
  - id: table9_1.aco0_a1m5.phi_a2_deg
    r446: "Table 9.1, alpha_co 0 deg, alpha_1 -5 deg, phi_A2, Delta V_1 point to the new apolune (mod 360) (the back-up G&N on the bench, truth)"
  - id: table9_1.aco0_a1p5.alpha_1_deg
    r446: "Table 9.1, alpha_co 0 deg, alpha_1 +5 deg, alpha_1, the Delta V_1 direction above the horizontal (the flown burn) (the back-up G&N on the bench, truth)"
  - id: table9_1.aco0_a1p5.h_p2_nm
    r446: "Table 9.1, alpha_co 0 deg, alpha_1 +5 deg, H_P2, perilune after Delta V_1 (the back-up G&N on the bench, truth)"
  - id: table9_1.aco0_a1p5.h_a2_nm
    r446: "Table 9.1, alpha_co 0 deg, alpha_1 +5 deg, H_A2, apolune after Delta V_1 (the back-up G&N on the bench, truth)"
  - id: table9_1.aco0_a1p5.phi_a2_deg
    r446: "Table 9.1, alpha_co 0 deg, alpha_1 +5 deg, phi_A2, Delta V_1 point to the new apolune (mod 360) (the back-up G&N on the bench, truth)"
  - id: table9_2.t_equals_apolune_time_aco8_s
    r446: "Table 9.2 / 9.2.2, t = 2261 s equals the injection-to-apolune time at alpha_co 8 deg (the back-up G&N on the bench, truth)"
  - id: abort_chain_equal_period_150.rdot_500ft_fps
    r446: "R-446 7.6 terminal schedule, closing rate at 500 ft after Fig. 8.17's D-2 abort (336-360 fps at 5 nm, the ascent engine's first braking)"
  - id: abort_chain_hohmann_459.rdot_500ft_fps
    r446: "R-446 7.6 terminal schedule, closing rate at 500 ft after Fig. 8.18's D-8 abort (the hover abort at 459 s, from separation; the RCS brakes)"
  - id: fig9_3.aco0_incl0.h_p1_nm
    r446: "Fig. 9.3, alpha_co 0 deg, INCL 0 deg, perilune after injection H_P1"
  - id: fig9_3.aco0_incl0.h_a1_nm
    r446: "Fig. 9.3, alpha_co 0 deg, INCL 0 deg, apolune after injection H_A1"
  - id: fig9_3.aco3_incl0.h_a1_nm
    r446: "Fig. 9.3, alpha_co 3 deg, INCL 0 deg, apolune after injection H_A1"
  - id: fig9_3.aco6_incl0.h_a1_nm
    r446: "Fig. 9.3, alpha_co 6 deg, INCL 0 deg, apolune after injection H_A1"
  - id: fig9_3.aco6_incl2.h_a1_nm
    r446: "Fig. 9.3, alpha_co 6 deg, INCL 2 deg, apolune after injection H_A1"
  - id: fig9_4.aco0_incl0.h_p1_nm
    r446: "Fig. 9.4, alpha_co 0 deg, INCL 0 deg, perilune after injection H_P1"
  - id: fig9_4.aco0_incl0.h_a1_nm
    r446: "Fig. 9.4, alpha_co 0 deg, INCL 0 deg, apolune after injection H_A1"
  - id: fig9_4.aco3_incl0.h_p1_nm
    r446: "Fig. 9.4, alpha_co 3 deg, INCL 0 deg, perilune after injection H_P1"
  - id: fig9_4.aco3_incl0.h_a1_nm
    r446: "Fig. 9.4, alpha_co 3 deg, INCL 0 deg, apolune after injection H_A1"
  - id: fig9_4.aco6_incl0.h_p1_nm
    r446: "Fig. 9.4, alpha_co 6 deg, INCL 0 deg, perilune after injection H_P1"
  - id: fig9_4.aco6_incl0.h_a1_nm
    r446: "Fig. 9.4, alpha_co 6 deg, INCL 0 deg, apolune after injection H_A1"
  - id: fig9_4.aco6_incl2.h_p1_nm
    r446: "Fig. 9.4, alpha_co 6 deg, INCL 2 deg, perilune after injection H_P1"
  - id: fig9_4.aco6_incl2.h_a1_nm
    r446: "Fig. 9.4, alpha_co 6 deg, INCL 2 deg, apolune after injection H_A1"
  - id: fig9_3.aco0_incl0.phi_1_deg
    r446: "Fig. 9.3, alpha_co 0 deg, INCL 0 deg, central angle injection to Delta V1, phi_1"
  - id: fig9_3.aco0_incl0.dv1_fps
    r446: "Fig. 9.3, alpha_co 0 deg, INCL 0 deg, first midcourse correction Delta V1"
  - id: fig9_3.aco0_incl0.h_p2_nm
    r446: "Fig. 9.3, alpha_co 0 deg, INCL 0 deg, perilune after Delta V1, H_P2"
  - id: fig9_3.aco0_incl0.h_a2_nm
    r446: "Fig. 9.3, alpha_co 0 deg, INCL 0 deg, apolune after Delta V1, H_A2"
  - id: fig9_3.aco0_incl0.phi_2_deg
    r446: "Fig. 9.3, alpha_co 0 deg, INCL 0 deg, central angle Delta V1 to intercept, phi_2"
  - id: fig9_3.aco0_incl0.dvt_fps
    r446: "Fig. 9.3, alpha_co 0 deg, INCL 0 deg, Delta V_T = Delta V1 + Delta V2"
  - id: fig9_3.aco3_incl0.phi_1_deg
    r446: "Fig. 9.3, alpha_co 3 deg, INCL 0 deg, central angle injection to Delta V1, phi_1"
  - id: fig9_3.aco3_incl0.dv1_fps
    r446: "Fig. 9.3, alpha_co 3 deg, INCL 0 deg, first midcourse correction Delta V1"
  - id: fig9_3.aco3_incl0.h_a2_nm
    r446: "Fig. 9.3, alpha_co 3 deg, INCL 0 deg, apolune after Delta V1, H_A2"
  - id: fig9_3.aco3_incl0.phi_2_deg
    r446: "Fig. 9.3, alpha_co 3 deg, INCL 0 deg, central angle Delta V1 to intercept, phi_2"
  - id: fig9_3.aco3_incl0.dvt_fps
    r446: "Fig. 9.3, alpha_co 3 deg, INCL 0 deg, Delta V_T = Delta V1 + Delta V2"
  - id: fig9_3.aco6_incl0.phi_1_deg
    r446: "Fig. 9.3, alpha_co 6 deg, INCL 0 deg, central angle injection to Delta V1, phi_1"
  - id: fig9_3.aco6_incl0.dv1_fps
    r446: "Fig. 9.3, alpha_co 6 deg, INCL 0 deg, first midcourse correction Delta V1"
  - id: fig9_3.aco6_incl0.h_a2_nm
    r446: "Fig. 9.3, alpha_co 6 deg, INCL 0 deg, apolune after Delta V1, H_A2"
  - id: fig9_3.aco6_incl0.phi_2_deg
    r446: "Fig. 9.3, alpha_co 6 deg, INCL 0 deg, central angle Delta V1 to intercept, phi_2"
  - id: fig9_3.aco6_incl0.dvt_fps
    r446: "Fig. 9.3, alpha_co 6 deg, INCL 0 deg, Delta V_T = Delta V1 + Delta V2"
  - id: fig9_3.aco6_incl2.phi_1_deg
    r446: "Fig. 9.3, alpha_co 6 deg, INCL 2 deg, central angle injection to Delta V1, phi_1"
  - id: fig9_3.aco6_incl2.dv1_fps
    r446: "Fig. 9.3, alpha_co 6 deg, INCL 2 deg, first midcourse correction Delta V1"
  - id: fig9_3.aco6_incl2.h_a2_nm
    r446: "Fig. 9.3, alpha_co 6 deg, INCL 2 deg, apolune after Delta V1, H_A2"
  - id: fig9_4.aco0_incl0.phi_1_deg
    r446: "Fig. 9.4, alpha_co 0 deg, INCL 0 deg, central angle injection to Delta V1, phi_1"
  - id: fig9_4.aco0_incl0.dv1_fps
    r446: "Fig. 9.4, alpha_co 0 deg, INCL 0 deg, first midcourse correction Delta V1"
  - id: fig9_4.aco0_incl0.h_p2_nm
    r446: "Fig. 9.4, alpha_co 0 deg, INCL 0 deg, perilune after Delta V1, H_P2"
  - id: fig9_4.aco0_incl0.h_a2_nm
    r446: "Fig. 9.4, alpha_co 0 deg, INCL 0 deg, apolune after Delta V1, H_A2"
  - id: fig9_4.aco0_incl0.phi_2_deg
    r446: "Fig. 9.4, alpha_co 0 deg, INCL 0 deg, central angle Delta V1 to intercept, phi_2"
  - id: fig9_4.aco0_incl0.dvt_fps
    r446: "Fig. 9.4, alpha_co 0 deg, INCL 0 deg, Delta V_T = Delta V1 + Delta V2"
  - id: fig9_4.aco3_incl0.phi_1_deg
    r446: "Fig. 9.4, alpha_co 3 deg, INCL 0 deg, central angle injection to Delta V1, phi_1"
  - id: fig9_4.aco3_incl0.dv1_fps
    r446: "Fig. 9.4, alpha_co 3 deg, INCL 0 deg, first midcourse correction Delta V1"
  - id: fig9_4.aco3_incl0.h_p2_nm
    r446: "Fig. 9.4, alpha_co 3 deg, INCL 0 deg, perilune after Delta V1, H_P2"
  - id: fig9_4.aco3_incl0.h_a2_nm
    r446: "Fig. 9.4, alpha_co 3 deg, INCL 0 deg, apolune after Delta V1, H_A2"
  - id: fig9_4.aco3_incl0.phi_2_deg
    r446: "Fig. 9.4, alpha_co 3 deg, INCL 0 deg, central angle Delta V1 to intercept, phi_2"
  - id: fig9_4.aco3_incl0.dvt_fps
    r446: "Fig. 9.4, alpha_co 3 deg, INCL 0 deg, Delta V_T = Delta V1 + Delta V2"
  - id: fig9_4.aco6_incl0.phi_1_deg
    r446: "Fig. 9.4, alpha_co 6 deg, INCL 0 deg, central angle injection to Delta V1, phi_1"
  - id: fig9_4.aco6_incl0.dv1_fps
    r446: "Fig. 9.4, alpha_co 6 deg, INCL 0 deg, first midcourse correction Delta V1"
  - id: fig9_4.aco6_incl0.h_p2_nm
    r446: "Fig. 9.4, alpha_co 6 deg, INCL 0 deg, perilune after Delta V1, H_P2"
  - id: fig9_4.aco6_incl0.h_a2_nm
    r446: "Fig. 9.4, alpha_co 6 deg, INCL 0 deg, apolune after Delta V1, H_A2"
  - id: fig9_4.aco6_incl0.phi_2_deg
    r446: "Fig. 9.4, alpha_co 6 deg, INCL 0 deg, central angle Delta V1 to intercept, phi_2"
  - id: fig9_4.aco6_incl0.dvt_fps
    r446: "Fig. 9.4, alpha_co 6 deg, INCL 0 deg, Delta V_T = Delta V1 + Delta V2"
  - id: fig9_4.aco6_incl2.phi_1_deg
    r446: "Fig. 9.4, alpha_co 6 deg, INCL 2 deg, central angle injection to Delta V1, phi_1"
  - id: fig9_4.aco6_incl2.dv1_fps
    r446: "Fig. 9.4, alpha_co 6 deg, INCL 2 deg, first midcourse correction Delta V1"
  - id: fig9_4.aco6_incl2.h_p2_nm
    r446: "Fig. 9.4, alpha_co 6 deg, INCL 2 deg, perilune after Delta V1, H_P2"
  - id: fig9_4.aco6_incl2.phi_2_deg
    r446: "Fig. 9.4, alpha_co 6 deg, INCL 2 deg, central angle Delta V1 to intercept, phi_2"
  - id: fig9_4.aco6_incl2.dvt_fps
    r446: "Fig. 9.4, alpha_co 6 deg, INCL 2 deg, Delta V_T = Delta V1 + Delta V2"
  - id: fig9_3.aco0_incl0.at_r446_point.dvt_fps
    r446: "Fig. 9.3, alpha_co 0 deg, INCL 0 deg, Delta V_T at R-446's own (t_phi1, phi_2), CSM ahead"
  - id: fig9_3.aco3_incl0.at_r446_point.dvt_fps
    r446: "Fig. 9.3, alpha_co 3 deg, INCL 0 deg, Delta V_T at R-446's own (t_phi1, phi_2), CSM ahead"
  - id: fig9_3.aco6_incl0.at_r446_point.dvt_fps
    r446: "Fig. 9.3, alpha_co 6 deg, INCL 0 deg, Delta V_T at R-446's own (t_phi1, phi_2), CSM ahead"
  - id: fig9_3.aco6_incl2.at_r446_point.dvt_fps
    r446: "Fig. 9.3, alpha_co 6 deg, INCL 2 deg, Delta V_T at R-446's own (t_phi1, phi_2), CSM ahead"
  - id: fig9_4.aco0_incl0.at_r446_point.dvt_fps
    r446: "Fig. 9.4, alpha_co 0 deg, INCL 0 deg, Delta V_T at R-446's own (t_phi1, phi_2), CSM ahead"
  - id: fig9_4.aco3_incl0.at_r446_point.dvt_fps
    r446: "Fig. 9.4, alpha_co 3 deg, INCL 0 deg, Delta V_T at R-446's own (t_phi1, phi_2), CSM ahead"
  - id: fig9_4.aco6_incl0.at_r446_point.dvt_fps
    r446: "Fig. 9.4, alpha_co 6 deg, INCL 0 deg, Delta V_T at R-446's own (t_phi1, phi_2), CSM ahead"
  - id: fig9_4.aco6_incl2.at_r446_point.dvt_fps
    r446: "Fig. 9.4, alpha_co 6 deg, INCL 2 deg, Delta V_T at R-446's own (t_phi1, phi_2), CSM ahead"
  - id: fig9_3.aco0_incl0.phi_1_deg.loop
    r446: "Fig. 9.3, alpha_co 0 deg, INCL 0 deg, central angle injection to Delta V1, phi_1 (the truth), in the loop"
  - id: fig9_3.aco0_incl0.dv1_fps.loop
    r446: "Fig. 9.3, alpha_co 0 deg, INCL 0 deg, first midcourse correction Delta V1 (the CMC's pad), in the loop"
  - id: fig9_3.aco0_incl0.h_p2_nm.loop
    r446: "Fig. 9.3, alpha_co 0 deg, INCL 0 deg, perilune after Delta V1, H_P2 (the truth after the back-up G&N's burn), in the loop"
  - id: fig9_3.aco0_incl0.h_a2_nm.loop
    r446: "Fig. 9.3, alpha_co 0 deg, INCL 0 deg, apolune after Delta V1, H_A2 (the truth after the back-up G&N's burn), in the loop"
  - id: fig9_3.aco0_incl0.phi_2_deg.loop
    r446: "Fig. 9.3, alpha_co 0 deg, INCL 0 deg, central angle Delta V1 to intercept, phi_2 (the CMC's pad), in the loop"
  - id: fig9_3.aco0_incl0.dvt_fps.loop
    r446: "Fig. 9.3, alpha_co 0 deg, INCL 0 deg, Delta V_T = Delta V1 + Delta V2 (the CMC's pad), in the loop"
  - id: fig9_3.aco0_incl0.miss_at_t_a_nm.loop
    r446: "Fig. 9.3, alpha_co 0 deg, INCL 0 deg, miss at t_A after Delta V1 against R-446 9.2.3.1's 'maximum miss distances ... about 3 to 4 nm' (0 +/- 4), in the loop"
  - id: fig9_3.aco3_incl0.phi_1_deg.loop
    r446: "Fig. 9.3, alpha_co 3 deg, INCL 0 deg, central angle injection to Delta V1, phi_1 (the truth), in the loop"
  - id: fig9_3.aco3_incl0.dv1_fps.loop
    r446: "Fig. 9.3, alpha_co 3 deg, INCL 0 deg, first midcourse correction Delta V1 (the CMC's pad), in the loop"
  - id: fig9_3.aco3_incl0.h_a2_nm.loop
    r446: "Fig. 9.3, alpha_co 3 deg, INCL 0 deg, apolune after Delta V1, H_A2 (the truth after the back-up G&N's burn), in the loop"
  - id: fig9_3.aco3_incl0.phi_2_deg.loop
    r446: "Fig. 9.3, alpha_co 3 deg, INCL 0 deg, central angle Delta V1 to intercept, phi_2 (the CMC's pad), in the loop"
  - id: fig9_3.aco3_incl0.dvt_fps.loop
    r446: "Fig. 9.3, alpha_co 3 deg, INCL 0 deg, Delta V_T = Delta V1 + Delta V2 (the CMC's pad), in the loop"
  - id: fig9_3.aco3_incl0.flown_dvt_fps.loop
    r446: "Fig. 9.3, alpha_co 3 deg, INCL 0 deg, Delta V_T flown: the sensed Delta V1 plus the truth LEM-CSM velocity difference at the CMC's t_A, in the loop"
  - id: fig9_3.aco3_incl0.miss_at_t_a_nm.loop
    r446: "Fig. 9.3, alpha_co 3 deg, INCL 0 deg, miss at t_A after Delta V1 against R-446 9.2.3.1's 'maximum miss distances ... about 3 to 4 nm' (0 +/- 4), in the loop"
  - id: fig9_3.aco6_incl0.phi_1_deg.loop
    r446: "Fig. 9.3, alpha_co 6 deg, INCL 0 deg, central angle injection to Delta V1, phi_1 (the truth), in the loop"
  - id: fig9_3.aco6_incl0.dv1_fps.loop
    r446: "Fig. 9.3, alpha_co 6 deg, INCL 0 deg, first midcourse correction Delta V1 (the CMC's pad), in the loop"
  - id: fig9_3.aco6_incl0.h_a2_nm.loop
    r446: "Fig. 9.3, alpha_co 6 deg, INCL 0 deg, apolune after Delta V1, H_A2 (the truth after the back-up G&N's burn), in the loop"
  - id: fig9_3.aco6_incl0.phi_2_deg.loop
    r446: "Fig. 9.3, alpha_co 6 deg, INCL 0 deg, central angle Delta V1 to intercept, phi_2 (the CMC's pad), in the loop"
  - id: fig9_3.aco6_incl0.dvt_fps.loop
    r446: "Fig. 9.3, alpha_co 6 deg, INCL 0 deg, Delta V_T = Delta V1 + Delta V2 (the CMC's pad), in the loop"
  - id: fig9_3.aco6_incl0.miss_at_t_a_nm.loop
    r446: "Fig. 9.3, alpha_co 6 deg, INCL 0 deg, miss at t_A after Delta V1 against R-446 9.2.3.1's 'maximum miss distances ... about 3 to 4 nm' (0 +/- 4), in the loop"
  - id: fig9_3.aco6_incl2.phi_1_deg.loop
    r446: "Fig. 9.3, alpha_co 6 deg, INCL 2 deg, central angle injection to Delta V1, phi_1 (the truth), in the loop"
  - id: fig9_3.aco6_incl2.dv1_fps.loop
    r446: "Fig. 9.3, alpha_co 6 deg, INCL 2 deg, first midcourse correction Delta V1 (the CMC's pad), in the loop"
  - id: fig9_3.aco6_incl2.miss_at_t_a_nm.loop
    r446: "Fig. 9.3, alpha_co 6 deg, INCL 2 deg, miss at t_A after Delta V1 against R-446 9.2.3.1's 'maximum miss distances ... about 3 to 4 nm' (0 +/- 4), in the loop"
  - id: fig9_4.aco0_incl0.phi_1_deg.loop
    r446: "Fig. 9.4, alpha_co 0 deg, INCL 0 deg, central angle injection to Delta V1, phi_1 (the truth), in the loop"
  - id: fig9_4.aco0_incl0.dv1_fps.loop
    r446: "Fig. 9.4, alpha_co 0 deg, INCL 0 deg, first midcourse correction Delta V1 (the CMC's pad), in the loop"
  - id: fig9_4.aco0_incl0.h_p2_nm.loop
    r446: "Fig. 9.4, alpha_co 0 deg, INCL 0 deg, perilune after Delta V1, H_P2 (the truth after the back-up G&N's burn), in the loop"
  - id: fig9_4.aco0_incl0.h_a2_nm.loop
    r446: "Fig. 9.4, alpha_co 0 deg, INCL 0 deg, apolune after Delta V1, H_A2 (the truth after the back-up G&N's burn), in the loop"
  - id: fig9_4.aco0_incl0.phi_2_deg.loop
    r446: "Fig. 9.4, alpha_co 0 deg, INCL 0 deg, central angle Delta V1 to intercept, phi_2 (the CMC's pad), in the loop"
  - id: fig9_4.aco0_incl0.dvt_fps.loop
    r446: "Fig. 9.4, alpha_co 0 deg, INCL 0 deg, Delta V_T = Delta V1 + Delta V2 (the CMC's pad), in the loop"
  - id: fig9_4.aco0_incl0.flown_dvt_fps.loop
    r446: "Fig. 9.4, alpha_co 0 deg, INCL 0 deg, Delta V_T flown: the sensed Delta V1 plus the truth LEM-CSM velocity difference at the CMC's t_A, in the loop"
  - id: fig9_4.aco0_incl0.miss_at_t_a_nm.loop
    r446: "Fig. 9.4, alpha_co 0 deg, INCL 0 deg, miss at t_A after Delta V1 against R-446 9.2.3.1's 'maximum miss distances ... about 3 to 4 nm' (0 +/- 4), in the loop"
  - id: fig9_4.aco3_incl0.phi_1_deg.loop
    r446: "Fig. 9.4, alpha_co 3 deg, INCL 0 deg, central angle injection to Delta V1, phi_1 (the truth), in the loop"
  - id: fig9_4.aco3_incl0.dv1_fps.loop
    r446: "Fig. 9.4, alpha_co 3 deg, INCL 0 deg, first midcourse correction Delta V1 (the CMC's pad), in the loop"
  - id: fig9_4.aco3_incl0.h_p2_nm.loop
    r446: "Fig. 9.4, alpha_co 3 deg, INCL 0 deg, perilune after Delta V1, H_P2 (the truth after the back-up G&N's burn), in the loop"
  - id: fig9_4.aco3_incl0.h_a2_nm.loop
    r446: "Fig. 9.4, alpha_co 3 deg, INCL 0 deg, apolune after Delta V1, H_A2 (the truth after the back-up G&N's burn), in the loop"
  - id: fig9_4.aco3_incl0.phi_2_deg.loop
    r446: "Fig. 9.4, alpha_co 3 deg, INCL 0 deg, central angle Delta V1 to intercept, phi_2 (the CMC's pad), in the loop"
  - id: fig9_4.aco3_incl0.dvt_fps.loop
    r446: "Fig. 9.4, alpha_co 3 deg, INCL 0 deg, Delta V_T = Delta V1 + Delta V2 (the CMC's pad), in the loop"
  - id: fig9_4.aco3_incl0.flown_dvt_fps.loop
    r446: "Fig. 9.4, alpha_co 3 deg, INCL 0 deg, Delta V_T flown: the sensed Delta V1 plus the truth LEM-CSM velocity difference at the CMC's t_A, in the loop"
  - id: fig9_4.aco3_incl0.miss_at_t_a_nm.loop
    r446: "Fig. 9.4, alpha_co 3 deg, INCL 0 deg, miss at t_A after Delta V1 against R-446 9.2.3.1's 'maximum miss distances ... about 3 to 4 nm' (0 +/- 4), in the loop"
  - id: fig9_4.aco6_incl0.phi_1_deg.loop
    r446: "Fig. 9.4, alpha_co 6 deg, INCL 0 deg, central angle injection to Delta V1, phi_1 (the truth), in the loop"
  - id: fig9_4.aco6_incl0.dv1_fps.loop
    r446: "Fig. 9.4, alpha_co 6 deg, INCL 0 deg, first midcourse correction Delta V1 (the CMC's pad), in the loop"
  - id: fig9_4.aco6_incl0.h_p2_nm.loop
    r446: "Fig. 9.4, alpha_co 6 deg, INCL 0 deg, perilune after Delta V1, H_P2 (the truth after the back-up G&N's burn), in the loop"
  - id: fig9_4.aco6_incl0.h_a2_nm.loop
    r446: "Fig. 9.4, alpha_co 6 deg, INCL 0 deg, apolune after Delta V1, H_A2 (the truth after the back-up G&N's burn), in the loop"
  - id: fig9_4.aco6_incl0.phi_2_deg.loop
    r446: "Fig. 9.4, alpha_co 6 deg, INCL 0 deg, central angle Delta V1 to intercept, phi_2 (the CMC's pad), in the loop"
  - id: fig9_4.aco6_incl0.dvt_fps.loop
    r446: "Fig. 9.4, alpha_co 6 deg, INCL 0 deg, Delta V_T = Delta V1 + Delta V2 (the CMC's pad), in the loop"
  - id: fig9_4.aco6_incl0.flown_dvt_fps.loop
    r446: "Fig. 9.4, alpha_co 6 deg, INCL 0 deg, Delta V_T flown: the sensed Delta V1 plus the truth LEM-CSM velocity difference at the CMC's t_A, in the loop"
  - id: fig9_4.aco6_incl0.miss_at_t_a_nm.loop
    r446: "Fig. 9.4, alpha_co 6 deg, INCL 0 deg, miss at t_A after Delta V1 against R-446 9.2.3.1's 'maximum miss distances ... about 3 to 4 nm' (0 +/- 4), in the loop"
  - id: fig9_4.aco6_incl2.phi_1_deg.loop
    r446: "Fig. 9.4, alpha_co 6 deg, INCL 2 deg, central angle injection to Delta V1, phi_1 (the truth), in the loop"
  - id: fig9_4.aco6_incl2.dv1_fps.loop
    r446: "Fig. 9.4, alpha_co 6 deg, INCL 2 deg, first midcourse correction Delta V1 (the CMC's pad), in the loop"
  - id: fig9_4.aco6_incl2.phi_2_deg.loop
    r446: "Fig. 9.4, alpha_co 6 deg, INCL 2 deg, central angle Delta V1 to intercept, phi_2 (the CMC's pad), in the loop"
  - id: fig9_4.aco6_incl2.dvt_fps.loop
    r446: "Fig. 9.4, alpha_co 6 deg, INCL 2 deg, Delta V_T = Delta V1 + Delta V2 (the CMC's pad), in the loop"
  - id: fig9_4.aco6_incl2.flown_dvt_fps.loop
    r446: "Fig. 9.4, alpha_co 6 deg, INCL 2 deg, Delta V_T flown: the sensed Delta V1 plus the truth LEM-CSM velocity difference at the CMC's t_A, in the loop"
  - id: fig9_4.aco6_incl2.miss_at_t_a_nm.loop
    r446: "Fig. 9.4, alpha_co 6 deg, INCL 2 deg, miss at t_A after Delta V1 against R-446 9.2.3.1's 'maximum miss distances ... about 3 to 4 nm' (0 +/- 4), in the loop"
  - id: sec9_3_2.uncorrected_miss_nm
    r446: "Sec. 9.3.2, the standard ascent's injection with Fig. 7.24's errors: uncorrected closest approach 8.4 nm (Point A'), the test's two-body RK4 of the injection states"
  - id: sec9_3_2.midcourse_corrections
    r446: "Sec. 9.3.2, CSM retrieval after a normal ascent: 'two CSM midcourse corrections were required' (none below the SPS's 10 fps)"
  - id: sec9_3_2.midcourse_dv_fps
    r446: "Sec. 9.3.2: 'The two midcourse corrections required a total velocity of 28 fps' (the truth's SPS Delta V)"
  - id: sec9_3_2.rdot_5nm_fps
    r446: "Sec. 9.3.2: 'The terminal rendezvous initial closing velocity for this trajectory was 319 fps' (the truth at 5 nm)"
  - id: sec9_3_2.terminal1_closing_after_fps
    r446: "Sec. 9.3.2, Fig. 9.8: 'The first velocity correction reduced the closing velocity to 80 fps' (the truth 1 s after the SPS cutoff)"
  - id: sec9_3_2.terminal2_dv_fps
    r446: "Sec. 9.3.2, Fig. 9.8: the second velocity correction 'purposely kept in the range of 75 fps' (the truth's SPS Delta V)"
  - id: sec9_3_2.terminal2_range_after_ft
    r446: "Sec. 9.3.2, Fig. 9.8: the second correction 'reduced the relative velocity to -5 fps at a range of 1000 to 1500 feet' (range, 1250 +/- 250 ft, the truth 1 s after the cutoff)"
  - id: sec9_3_2.terminal2_rdot_after_fps
    r446: "Sec. 9.3.2, Fig. 9.8: the second correction to -5 fps (range rate, the truth 1 s after the cutoff)"
  - id: sec9_3_2.rdot_500ft_fps
    r446: "Sec. 9.3.2 / 7.6.1: the CSM's terminal phase to 500 ft at -5 +/- 1 fps (the truth at 500 ft)"
  - id: sec9_3_2.total_dv_fps
    r446: "Sec. 9.3.2: the retrieval's total SPS Delta V against R-446's figures summed, 28 + (319 - 80) + 75 = 342 fps (within the 455 fps budget)"
  - id: sec9_3_2_fig9_9.apolune_nm
    r446: "Sec. 9.3.2, Fig. 9.9: the new CSM trajectory's 'apolune ... altitudes of 81.4 nm' (the test's conic of the CSM truth 1 s after Delta V1, above 1741.6 km)"
  - id: sec9_3_2_fig9_9.perilune_nm
    r446: "Sec. 9.3.2, Fig. 9.9: the new CSM trajectory's 'perilune altitudes of ... 17.25 nm' (the test's conic of the CSM truth 1 s after Delta V1)"
  - id: sec9_3_3_1_fig9_11.dv1_fps
    r446: "Sec. 9.3.3.1, Fig. 9.11: 'the retrieval trajectory required a 106.5 fps initial CSM velocity maneuver' (the truth's SPS Delta V at B')"
  - id: sec9_3_3_1_fig9_11.apolune_nm
    r446: "Sec. 9.3.3.1, Fig. 9.11: 'an apolune of 81.5 nm' (the test's conic of the CSM truth 1 s after Delta V1, above 1741.6 km)"
  - id: sec9_3_3_1_fig9_11.perilune_nm
    r446: "Sec. 9.3.3.1, Fig. 9.11: 'a perilune of 10.7 nm' (the test's conic of the CSM truth 1 s after Delta V1)"
  - id: sec9_3_3_1_fig9_11.central_angle_deg
    r446: "Sec. 9.3.3.1, Fig. 9.11: 'a trajectory that covered 280 deg' (the CSM truth at ignition to the test's RK4 closest approach)"
  - id: sec9_3_3_1_fig9_11.closing_fps
    r446: "Sec. 9.3.3.1, Fig. 9.11: 'require 346 fps terminal maneuver Delta V' (the relative speed at the test's RK4 closest approach after Delta V1: the closing the terminal phase must remove)"
  - id: sec9_3_3_1_fig9_11.terminal_dv_fps
    r446: "Sec. 9.3.3.1, Fig. 9.11: 'The terminal rendezvous would occur at Point C and require 346 fps terminal maneuver Delta V' (the truth's terminal SPS burns, two thrust periods)"
  - id: sec9_3_3_1_fig9_11.rdot_500ft_fps
    r446: "Sec. 9.3.3.1 / 9.3.2: the terminal rendezvous by 7.6 with Fig. 9.8's modifications (-5 +/- 1 fps at 500 ft, 7.6.1; the truth at 500 ft)"
  - id: sec9_3_3_1_fig9_11.total_dv_fps
    r446: "Sec. 9.3.3.1, Fig. 9.11: 'The total CSM Delta V for this retrieval case was very close to the 455 fps limit' (R-446's figures summed, 106.5 + 346 = 452.5 fps; the truth's SPS burns)"
  - id: sec9_3_3_1_fig9_12.dv_c_fps
    r446: "Sec. 9.3.3.1, Fig. 9.12: 'At Point C, the CSM initiated its direct retrieval orbit (Delta V = 101 fps)' (the truth's SPS Delta V at C, after the CMC's own catch-up injection)"
  - id: sec9_3_3_1_fig9_12.perilune_nm
    r446: "Sec. 9.3.3.1, Fig. 9.12: 'perilune (h_per) of 4.6 nm which is the minimum perilune altitude allowed by the aim point determination program' (the test's conic of the CSM truth 1 s after Delta V1)"
  - id: sec9_3_3_1_fig9_12.total_dv_fps
    r446: "Sec. 9.3.3.1, Fig. 9.12: 'for a total Delta V requirement of 298 fps independent of nominal midcourse corrections' (the truth's SPS burns: the catch-up injection, Delta V1, the terminal phase)"
  - id: sec9_3_2_fig9_9.midcourse_corrections
    r446: "Sec. 9.3.2, Fig. 9.10: 'no mid-course correction was required' (low uncertainties after tracking A to C, the SPS's 10 fps minimum)"
  - id: sec9_3_3_3_fig9_13.dv1_fps
    r446: "Sec. 9.3.3.3, Fig. 9.13: 'A retrieval trajectory was initiated at Point 1 ... with a velocity correction of 121 fps' (the truth's SPS Delta V at Point 1)"
  - id: sec9_3_3_3_fig9_13.intercept_beyond_node_deg
    r446: "Sec. 9.3.3.3, Fig. 9.13: 'the CSM retrieval orbit ... does not intersect the LEM orbit at its node with the original CSM orbit, but 13 degrees beyond this point' (the LEM truth at the CMC's T_A, from its plane's ascending node on the CSM's original plane)"
  - id: sec9_3_3_3_fig9_13.terminal4_alt_nm
    r446: "Sec. 9.3.3.3, Fig. 9.13: the terminal rendezvous 'at Points 4 and 5 ... at an altitude of 15.1 nm' (the LEM at the first terminal thrust period's ignition, the test's RK4)"
  - id: sec9_3_3_3_fig9_13.terminal_thrust_periods
    r446: "Sec. 9.3.3.3, Fig. 9.13: 'The final terminal rendezvous maneuver ... involved two thrust periods (#4 and #5 of the overall retrieval operation)'"
  - id: sec9_3_3_3_fig9_13.total_dv_fps
    r446: "Sec. 9.3.3.3, Fig. 9.13: 'The overall retrieval Delta V requirement was 434 fps' (the truth's SPS burns: Delta V1, midcourse, terminal)"
  - id: sec9_3_3_1_fig9_6_case1a.midcourse_corrections
    r446: "Sec. 9.3.3.1, Fig. 9.6 case 1a: 'In the case of equiperiod descent orbits, the CSM merely waits one period' (no CSM midcourse correction; the SPS's 10 fps minimum)"
  - id: sec9_3_3_1_fig9_6_case1a.rdot_500ft_fps
    r446: "Sec. 9.3.3.1, Fig. 9.6 case 1a: the CSM 'then performs a terminal rendezvous maneuver' (7.6 with Fig. 9.8's modifications: -5 +/- 1 fps at 500 ft, 7.6.1; the truth at 500 ft)"
  - id: sec9_3_2_fig9_9.rdot_500ft_fps
    r446: "Sec. 9.3.2, Fig. 9.9: 'The terminal rendezvous would be performed by the technique presented in Section 7.6, with the modifications described for Fig. 9.8' (-5 +/- 1 fps at 500 ft, 7.6.1; the truth at 500 ft)"
  - id: sec9_3_3_1_fig9_12.rdot_500ft_fps
    r446: "Sec. 9.3.3.1 / 9.3.2: the terminal rendezvous by 7.6 with Fig. 9.8's modifications (-5 +/- 1 fps at 500 ft, 7.6.1; the truth at 500 ft)"
  - id: sec9_3_3_3_fig9_13.rdot_500ft_fps
    r446: "Sec. 9.3.3.3 / 9.3.2: the terminal rendezvous by 7.6 with Fig. 9.8's modifications (-5 +/- 1 fps at 500 ft, 7.6.1; the truth at 500 ft)"
