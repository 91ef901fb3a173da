"""R-446 Fig. 7.33: the closest approach of the reference (nominal) ascent trajectory to the actual
CSM, when the CSM's ephemeris is in error by Case 11's printed errors (Fig. 7.32: dX -8700 ft,
dY -790 ft, dZ -1750 ft, dX' -0.7, dY' -7.6, dZ' -2.9 fps; "9000 ft and 8.2 fps"), with Case 10's
lunar mu error (mu_act = 0.999 mu_est) or without it. R-446 prints 6.5 nm. Independent of the
bench: two-body RK4 in numpy, the nominal injection from a textbook Lambert (tools/proto/
i0_reading.py) for Fig. 7.26's ascent (I 2.2 deg, phi 132.5 deg, theta 8.5 deg, h 50,600 ft).

R-446 does not say which way its X (along track) and Z (orbit normal) axes point, nor whether an
error is actual - estimated or the reverse; the script flies every such reading (the signs of X
and Z, and the error's sense) and prints the closest approach of the reference trajectory to the
actual CSM, the time of it, and the distance at T_A.

    .venv/bin/python tools/proto/fig7_33_reference_miss.py
"""
import itertools
import math

import numpy as np

import i0_reading as ir

FT, NM, DEG = ir.FT, ir.NM, ir.DEG


def rk4(state, dt, mu, steps):
    def f(s):
        r = s[:3]
        return np.concatenate([s[3:], -mu * r / np.linalg.norm(r) ** 3])
    out = [state]
    s = state
    for _ in range(steps):
        k1 = f(s)
        k2 = f(s + 0.5 * dt * k1)
        k3 = f(s + 0.5 * dt * k2)
        k4 = f(s + dt * k3)
        s = s + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        out.append(s)
    return np.array(out)


def main():
    R, mu = 1741.6e3, 4.904e12
    r_csm = R + 80 * NM
    n = math.sqrt(mu / r_csm**3)
    vc = math.sqrt(mu / r_csm)
    i0, phi, th0, h = 2.2 * DEG, 132.5 * DEG, 8.5, 50600
    # The construction of tools/ground/ascent_case (R-446 5.3-5.4): CSM plane x-y.
    r1 = (R + h * FT) * ir.unit(0.0, i0)
    lam = math.acos(math.cos(phi) / math.cos(i0))
    tff = (lam - th0 * DEG) / n
    r2 = r_csm * ir.unit(lam, 0.0)
    v1, _ = ir.lambert(r1, r2, tff, mu, False)
    lem0 = np.concatenate([r1, v1])
    u0 = th0 * DEG
    csm_r = r_csm * ir.unit(u0, 0.0)
    csm_v = vc * np.array([-math.sin(u0), math.cos(u0), 0.0])
    # CSM local axes at t = 0: X along track, Y up, Z along the orbit normal (R-446 Fig. 7.27's
    # convention as the bench reads it); the readings below flip X and Z and the error's sense.
    up = csm_r / np.linalg.norm(csm_r)
    along = csm_v / np.linalg.norm(csm_v)
    normal = np.cross(up, along)
    d_pos = np.array([-8700.0, -790.0, -1750.0]) * FT
    d_vel = np.array([-0.7, -7.6, -2.9]) * FT
    dt = 1.0
    steps = int((tff + 600) / dt)
    # mu readings: none; the actual CSM in mu_act while the reference trajectory is the one the
    # LGC predicts (mu_est); both flown in mu_act (the reference trajectory as the LEM would fly it
    # without its own injection errors, targeted with mu_est).
    for mu_err, lem_mu, label in ((False, mu, "without Case 10's mu error"),
                                  (True, mu, "mu error: the actual CSM in 0.999 mu, the reference in mu_est"),
                                  (True, 0.999 * mu, "mu error: both in 0.999 mu (targeted with mu_est)")):
        mu_act = mu * (0.999 if mu_err else 1.0)
        lem = rk4(lem0, dt, lem_mu, steps)
        print(f"\n{label}; T_A = {tff:.1f} s after injection")
        for sx, sz, sense in itertools.product((1, -1), (1, -1), (1, -1)):
            e = sense * (d_pos[0] * sx * along + d_pos[1] * up + d_pos[2] * sz * normal)
            ev = sense * (d_vel[0] * sx * along + d_vel[1] * up + d_vel[2] * sz * normal)
            csm = rk4(np.concatenate([csm_r + e, csm_v + ev]), dt, mu_act, steps)
            d = np.linalg.norm(lem[:, :3] - csm[:, :3], axis=1)
            k = int(np.argmin(d))
            k_a = int(round(tff / dt))
            print(f"  X {'+' if sx > 0 else '-'}along, Z {'+' if sz > 0 else '-'}normal, error "
                  f"{'actual - estimated' if sense > 0 else 'estimated - actual'}: closest {d[k] / NM:5.2f} nm at "
                  f"T_A {k * dt - tff:+6.0f} s; at T_A {d[k_a] / NM:5.2f} nm")
    print("\nR-446 Fig. 7.33: 6.5 nm (reference trajectory to the actual CSM)")


if __name__ == "__main__":
    main()
