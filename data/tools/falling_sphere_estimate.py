#!/usr/bin/env python3
"""The viscosity of verify/cases/vortex-falling.toml (paper section 5.4, Figs. 25-26).

A sphere (rho_p/rho_f = 7.8/0.935, our choice) is released on the axis with
its centre 5 d above a wall at Re 510 and falls under gravity; the paper has
Re 865 at the contact. Units d = g = rho_f = 1 (tau' = 1). The quasi-steady
estimate: (rho_p + 1/2) dU/dt = (rho_p - 1) - 3/4 C_D(Re) U^2 (added mass 1/2,
Schiller-Naumann C_D = 24/Re (1 + 0.15 Re^0.687)), U(0) = 510 nu, from gap
4.5 d to gap h_min; nu solved for Re 865 at the end. Then the calibration
once against the CFD: the same ODE with the CFD's impulsive start (the
sphere shares its momentum with its added mass at t = 0+: U -> U0 rho_p /
(rho_p + 1/2)) and the drag scaled by k, k fitted to the CFD's Re at the
contact at the first nu, nu solved again. Also U(t) with the Basset history
force added (the sanity check of the CFD's fall, case file header).
Usage: python3 data/tools/falling_sphere_estimate.py [RE_CFD [NU_CFD]]
  (RE_CFD: the CFD's Re at the contact at NU_CFD, default the estimate's nu).
"""
import math
import sys

RHO = 7.8 / 0.935
H_MIN = 9.8e-4


def c_d(re):
    return 24 / re * (1 + 0.15 * re**0.687)


def fall(nu, k=1.0, impulsive=False, basset=False, dt=2e-4):
    """Falls from gap 4.5 to h_min; returns the final Re, the time and U(t) samples."""
    u = 510 * nu * (RHO / (RHO + 0.5) if impulsive else 1.0)
    z, t, jumps, samples = 5.0, 0.0, [(0.0, u)], []
    while z - 0.5 > H_MIN:
        def acc(u_):
            hist = 0.0
            if basset:  # 9 sqrt(nu/pi) int U'(s) / sqrt(t - s) ds per unit volume, the start's jump included
                hist = 9 * math.sqrt(nu / math.pi) * sum(du / math.sqrt(t + 0.5 * dt - s) for s, du in jumps)
            return ((RHO - 1) - k * 0.75 * c_d(u_ / nu) * u_ * u_ - hist) / (RHO + 0.5)
        if basset:  # explicit Euler: the history sum holds the past increments
            a = acc(u)
            u += a * dt
            jumps.append((t + 0.5 * dt, a * dt))
        else:
            k1 = acc(u); k2 = acc(u + 0.5 * dt * k1); k3 = acc(u + 0.5 * dt * k2); k4 = acc(u + dt * k3)
            u += dt * (k1 + 2 * k2 + 2 * k3 + k4) / 6
        z -= u * dt
        t += dt
        samples.append((t, u))
    return u / nu, t, samples


def solve(f, target, lo, hi):
    """f decreasing in its argument: the argument where f = target (bisection)."""
    for _ in range(60):
        m = 0.5 * (lo + hi)
        lo, hi = (m, hi) if f(m) > target else (lo, m)
    return 0.5 * (lo + hi)


nu0 = solve(lambda nu: fall(nu)[0], 865, 1e-3, 1e-2)
print(f"quasi-steady: nu = {nu0:.8g} (1/{1 / nu0:.4g}), U0 = 510 nu = {510 * nu0:.5g}, fall {fall(nu0)[1]:.3f} tau'")
if len(sys.argv) > 1:
    re_cfd = float(sys.argv[1])
    nu_cfd = float(sys.argv[2]) if len(sys.argv) > 2 else nu0
    k = solve(lambda k: fall(nu_cfd, k, impulsive=True)[0], re_cfd, 0.3, 5)
    nu1 = solve(lambda nu: fall(nu, k, impulsive=True)[0], 865, 1e-3, 1e-2)
    print(f"CFD Re {re_cfd:g} at nu {nu_cfd:.8g}: drag factor k = {k:.4g}; nu for Re 865 = {nu1:.8g} (1/{1 / nu1:.4g}), "
          f"U0 = {510 * nu1:.5g}")
    nu_b = nu_cfd
    _, _, qs = fall(nu_b, impulsive=True, dt=1e-3)
    _, _, bs = fall(nu_b, impulsive=True, basset=True, dt=1e-3)
    for tt in (0.05, 0.2, 0.5, 1.0, 1.5, 2.0):
        q = next(u for t, u in qs if t >= tt)
        b = next(u for t, u in bs if t >= tt)
        print(f"  nu {nu_b:.6g}, t = {tt:4.2f}: U quasi-steady {q:.4f}, with Basset {b:.4f}")
