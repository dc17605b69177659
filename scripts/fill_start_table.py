#!/usr/bin/env python3
"""The partial fills' start-or-flow table (docs/trends.md, "The screws' partial fills: the start
or the flow?") from a results database holding fig15's reduced tier and its lattice-start copy.

    python3 scripts/fill_start_table.py f15.db

For each run with a result.json in <db>.runs/: the fill, the start (settled when
resolution.settle_s > 0 and the fill is partial), status, counts, the largest density deviation,
<M>(0) and the fitted rate k of both volumes (docs/trends.md, "Rules"; clearance_table.py's), the
gains at the end and from 2 s on, and the bore changes per second (analysis.clearances), also
per fluid particle over the full fill's.
"""
import json
import os
import sqlite3
import sys

from clearance_table import fitted_rate  # the checker's k, over [(t, <M>)]


def gain_from(t, m, t0):
    i = min(range(len(t)), key=lambda j: abs(t[j] - t0))
    return m[-1] - m[i]


def main(db_path):
    runs_root = db_path + ".runs"
    rows = {}
    for (run_id,) in sqlite3.connect(db_path).execute("SELECT run_id FROM runs"):
        path = os.path.join(runs_root, run_id, "result.json")
        if not os.path.exists(path):
            continue
        r = json.load(open(path))
        fill = r["scene"]["fluid"]["fill_fraction"]
        partial = fill < 1
        start = ("settled" if r["scene"]["resolution"]["settle_s"] > 0 else "lattice") if partial else "none"
        c = r["curves"]
        t, v1, v2 = c["t_s"], c["volume_one"], c["volume_two"]
        cl = r["diagnostics"]["clearances"]
        left, right = cl["bore_changes_to_left_per_s"], cl["bore_changes_to_right_per_s"]
        rows[(fill, start)] = dict(
            status=r["status"], fluid=r["particles"]["fluid"], steps=r["steps"], wall=r["wall_seconds"],
            dens=r["error_indicators"]["max_density_deviation"],
            inside=r["error_indicators"]["max_particles_inside_solid"], m0=v1[0],
            k1=fitted_rate([p for p in zip(t, v1) if p[1] is not None]),
            k2=fitted_rate([p for p in zip(t, v2) if p[1] is not None]), g1=v1[-1] - v1[0], g2=v2[-1] - v2[0],
            g1_2=gain_from(t, v1, 2.0), g2_2=gain_from(t, v2, 2.0), left=left, right=right,
            per_particle=(left + right) / r["particles"]["fluid"])
    full = rows.get((1.0, "none"))
    if not full:
        sys.exit("no full fill (fluid.fill_fraction 1) with a result in " + runs_root)
    print("| fill | start | status | fluid | steps, wall s | largest density dev. | inside (max) | <M>(0) V1 "
          "| V1 k (1/s) | V2 k (1/s) | V1 gain | V2 gain | V1 gain 2 s -> end | V2 gain 2 s -> end "
          "| V1 k / full's | bore changes per s, to left / to right | per fluid particle, / full's |")
    print("|" + "---|" * 17)
    for (fill, start), o in sorted(rows.items()):
        print(f"| {fill:g} | {start} | {o['status']} | {o['fluid']} | {o['steps']}, {o['wall']:.0f} "
              f"| {100 * o['dens']:.2f} % | {o['inside']} | {o['m0']:.3f} | {o['k1']:.3g} | {o['k2']:.3g} "
              f"| {o['g1']:.4f} | {o['g2']:.4f} | {o['g1_2']:+.4f} | {o['g2_2']:+.4f} "
              f"| {o['k1'] / full['k1']:.3f} | {o['left']:.2f} / {o['right']:.2f} "
              f"| {o['per_particle'] / full['per_particle']:.3f} |")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
