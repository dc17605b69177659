#!/usr/bin/env python3
"""What the width of the SPH interpolation alone does to a flow section's peak in-plane speed.

Reads a fine run's section (DIR/sections/section_z*.csv, a grid of spacing dp over the fluid) and
interpolates its in-plane velocity again with the cubic-spline kernel of a smoothing length h
(2D, over the fluid cells, normalised by the kernel sum like the section sampler of
docs/analysis.md), for each h given; prints the peak and 99th percentile of the speed. Used by
docs/trends.md ("The kneading block's peak at the smoke tier"): a dp 1.0 mm field seen with
the h of dp 2.5 and 3 mm (3.75 and 4.5 mm) against the coarse runs' own peaks. A model of the
smoothing only: the coarse run's flow itself, and the kernel's width along z, are not in it.

usage: scripts/section_smoothing.py SECTION_CSV H_MM [H_MM ...]
"""
import csv
import math
import sys


def cubic_spline(q):
    """The cubic spline's shape (the solver's kernel), unnormalised: the sum normalises it."""
    if q < 1:
        return 1 - 1.5 * q * q + 0.75 * q ** 3
    if q < 2:
        return 0.25 * (2 - q) ** 3
    return 0.0


def percentile(values, p):
    s = sorted(values)
    return s[min(len(s) - 1, max(0, math.ceil(p / 100 * len(s)) - 1))]  # nearest rank


def main():
    path = sys.argv[1]
    widths = [float(h) for h in sys.argv[2:]]
    rows = list(csv.reader(line for line in open(path) if not line.startswith('#')))[1:]
    cells = [tuple(float(v) for v in r[:4]) for r in rows if r[2] != '']
    speed = [math.hypot(vx, vy) for _, _, vx, vy in cells]
    print(f"{path}: {len(cells)} fluid cells, peak {max(speed):.2f} mm/s, "
          f"99th percentile {percentile(speed, 99):.2f} mm/s")
    for h in widths:
        smoothed = []
        for xi, yi, _, _ in cells:
            sw = swx = swy = 0.0
            for xj, yj, vx, vy in cells:
                w = cubic_spline(math.hypot(xj - xi, yj - yi) / h)
                if w > 0:
                    sw += w
                    swx += w * vx
                    swy += w * vy
            smoothed.append(math.hypot(swx / sw, swy / sw))
        print(f"h {h:g} mm: peak {max(smoothed):.2f} mm/s, "
              f"99th percentile {percentile(smoothed, 99):.2f} mm/s")


if __name__ == '__main__':
    main()
