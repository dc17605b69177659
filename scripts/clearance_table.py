#!/usr/bin/env python3
"""The clearance ladder's table (docs/trends.md, "The clearance ladder") from a results database.

    python3 scripts/clearance_table.py tips.db [STUDY_NAME]

Reads what a user's SQL would: `runs` (scene, status, counts, diagnostics), the run's result.json
for its error indicators, and `curves` for <M>(t). k is the fitted rate of docs/trends.md
("Rules"): the least-squares slope through the origin of -ln((1 - M) / (1 - M0)) against t - t0,
over the samples after the first up to the first above 0.95 (orchestrator/trends/trends_data.cpp).
"""
import json
import math
import os
import sqlite3
import sys

RATE_CEILING = 0.95


def fitted_rate(samples):
    if len(samples) < 3 or samples[0][1] >= 1:
        return None
    t0, m0 = samples[0]
    sty = stt = 0.0
    n = 0
    for t, m in samples[1:]:
        if m > RATE_CEILING:
            break
        y = -math.log((1 - m) / (1 - m0))
        sty += (t - t0) * y
        stt += (t - t0) ** 2
        n += 1
    return sty / stt if n >= 2 and stt > 0 else None


def fmt(x, digits=3):
    if x is None:
        return "-"
    return f"{x:.{digits}g}"


def main():
    db = sys.argv[1]
    study = sys.argv[2] if len(sys.argv) > 2 else "clearance_tips"
    con = sqlite3.connect(f"file:{db}?mode=ro", uri=True)
    rows = con.execute(
        "SELECT r.run_id, r.scene_json, r.status, r.particles_fluid, r.steps, r.wall_seconds,"
        " r.diagnostics_json FROM runs r JOIN study_runs sr ON sr.run_id = r.run_id"
        " JOIN studies s ON s.study_id = sr.study_id WHERE s.name = ? ORDER BY sr.point",
        (study,)).fetchall()
    print("| element | dp mm | wall | status | fluid | steps | wall s | max density dev | max inside solid"
          " | tip fluid fraction mean | bore changes to right, left per s | over tips ahead, behind per s"
          " | k V1 1/s | k V2 1/s | <M>(0) V1 | <M>(end) V1 |")
    print("|" + "---|" * 16)
    for run_id, scene_json, status, fluid, steps, wall_s, diagnostics_json in rows:
        scene = json.loads(scene_json)
        diag = json.loads(diagnostics_json or "{}")
        c = diag.get("clearances", {})
        result_path = os.path.join(db + ".runs", run_id, "result.json")
        errors = {}
        if os.path.exists(result_path):
            with open(result_path) as f:
                errors = json.load(f).get("error_indicators", {})
        curves = {}
        for volume in ("one", "two"):
            curves[volume] = [(t, m) for t, m in con.execute(
                "SELECT t_s, m FROM curves WHERE run_id = ? AND volume = ? ORDER BY idx",
                (run_id, volume)) if m is not None]
        tips = c.get("tip_fluid_fraction") or []
        one = curves["one"]
        print("| " + " | ".join([
            scene["geometry"]["element"], fmt(scene["resolution"]["dp_mm"]), scene["wall"]["model"],
            status, str(fluid), str(steps), fmt(wall_s, 4),
            fmt(errors.get("max_density_deviation")), str(errors.get("max_particles_inside_solid", "-")),
            fmt(sum(tips) / len(tips) if tips else None),
            f"{fmt(c.get('bore_changes_to_right_per_s'))}, {fmt(c.get('bore_changes_to_left_per_s'))}",
            f"{fmt(c.get('over_tips_ahead_per_s'))}, {fmt(c.get('over_tips_behind_per_s'))}",
            fmt(fitted_rate(one)), fmt(fitted_rate(curves["two"])),
            fmt(one[0][1] if one else None), fmt(one[-1][1] if one else None)]) + " |")


if __name__ == "__main__":
    main()
