#!/usr/bin/env python3
"""Spin-up of the fluid between coaxial cylinders, the inner one (R1) turning at omega(t) with the
studies' half-cosine ramp over T_UP (drive.spin_up_s), the outer (R2) at rest:
u_t = nu (u_rr + u_r / r - u / r^2), u(R1) = omega(t) R1, u(R2) = 0, from rest. Explicit finite
differences (200 intervals, pure Python); prints the mean of u / r over bins of BIN_MM from R1, as
scripts/section_profile.py bins a run's section, for docs/physics.md ("What the wall background
pressure does to the no-slip walls"). The impulsive start (T_UP -> 0) agrees with the analytic
series of solver/validation/analytic.h to 1e-5 at 10 s.

usage: scripts/spin_up_reference.py T_S [T_UP_S (1)] [R1_MM (13.75)] [R2_MM (26.5)] [NU (8.9e-7)] [BIN_MM (2)]
"""
import math
import sys


def spin_up(R1, R2, nu, omega, t_up, t_end, n=200):
    h = (R2 - R1) / n
    r = [R1 + i * h for i in range(n + 1)]
    steps = int(math.ceil(t_end / (0.2 * h * h / nu)))
    dt = t_end / steps
    u = [0.0] * (n + 1)
    for k in range(steps):
        t = (k + 1) * dt
        w = omega * (0.5 - 0.5 * math.cos(math.pi * t / t_up)) if t < t_up else omega
        new = u[:]
        for i in range(1, n):
            new[i] = u[i] + dt * nu * ((u[i + 1] - 2 * u[i] + u[i - 1]) / h ** 2 +
                                       (u[i + 1] - u[i - 1]) / (2 * h * r[i]) - u[i] / r[i] ** 2)
        new[0], new[n] = w * R1, 0.0
        u = new
    return r, u


def interp(r, u, x):
    for i in range(len(r) - 1):
        if r[i] <= x <= r[i + 1]:
            f = (x - r[i]) / (r[i + 1] - r[i])
            return u[i] * (1 - f) + u[i + 1] * f
    return float('nan')


def main():
    a = sys.argv[1:] + [None] * 6
    t = float(a[0])
    t_up = float(a[1] or 1.0)
    R1, R2 = float(a[2] or 13.75) * 1e-3, float(a[3] or 26.5) * 1e-3
    nu, width = float(a[4] or 8.9e-7), float(a[5] or 2.0)
    r, u = spin_up(R1, R2, nu, 1.0, t_up, t)
    lo = math.floor(R1 * 1e3 / width) * width
    while lo < R2 * 1e3:
        xs = [lo + width * (j + 0.5) / 20 for j in range(20)]
        vals = [interp(r, u, x * 1e-3) / (x * 1e-3) for x in xs if R1 * 1e3 <= x <= R2 * 1e3]
        if vals:
            print('r %5.2f-%5.2f mm  u/r %.3f rad/s' % (lo, lo + width, sum(vals) / len(vals)))
        lo += width


if __name__ == '__main__':
    main()
