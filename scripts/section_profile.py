#!/usr/bin/env python3
"""The flow section of a run (DIR/sections/section_z*.csv) binned by the distance r from each
bore's axis: the fluid's mean angular speed v_theta / r (rad/s) and axial speed v_z (mm/s) per
bin, the bores at x = +-CX mm (20.125 for the paper's geometry: R_t + R_r + g = 40.25 mm apart;
0 for an annulus about z). Used by docs/physics.md and docs/trends.md, "The walls slip".

usage: scripts/section_profile.py SECTIONS_DIR [CX_MM] [BIN_MM]
"""
import collections
import csv
import math
import os
import sys


def main():
    d = sys.argv[1]
    cx = float(sys.argv[2]) if len(sys.argv) > 2 else 20.125
    width = float(sys.argv[3]) if len(sys.argv) > 3 else 2.0
    name = [f for f in os.listdir(d) if f.endswith('.csv')][0]
    rows = list(csv.reader(open(os.path.join(d, name))))[2:]  # a comment line, then the header
    bins = collections.defaultdict(list)
    for r in rows:
        if r[2] == '':
            continue  # outside the fluid
        x, y, vx, vy, vz = (float(v) for v in r[:5])
        c = cx if x > 0 else -cx
        dx, dy = x - c, y
        rad = math.hypot(dx, dy)
        bins[math.floor(rad / width) * width].append(((dx * vy - dy * vx) / rad / rad, vz))
    for lo in sorted(bins):
        v = bins[lo]
        print('r %5.2f-%5.2f mm  cells %4d  v_theta/r %.3f rad/s  v_z %.2f mm/s' % (
            lo, lo + width, len(v), sum(a for a, _ in v) / len(v), sum(b for _, b in v) / len(v)))


if __name__ == '__main__':
    main()
