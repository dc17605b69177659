#!/usr/bin/env python3
"""Where a Lagrangian volume is: the fraction of its particles inside an axial span, per snapshot.

Reads a run's HDF5 snapshots (DIR/snapshots/particles_*.h5: `position` in m, `kind` 0 for fluid,
`volume_one` / `volume_two` flags) and prints, for each snapshot time, the fraction of the
volume's fluid particles with z (wrapped into the period) in [Z0, Z1) mm. Used by docs/trends.md
("The combined impeller at dp 1.0 mm", reading 1): how much of Volume Two has entered the
kneading block (66.67 <= z < 204.20 mm) by 2.5 and 5 s. Needs h5py and numpy
(/usr/bin/python3 on Debian with python3-h5py).

usage: scripts/volume_in_section.py RUN_DIR Z0_MM Z1_MM PERIOD_MM [volume_one|volume_two]
"""
import glob
import os
import sys

import h5py
import numpy as np


def main():
    run_dir, z0, z1, period = sys.argv[1], *map(float, sys.argv[2:5])
    volume = sys.argv[5] if len(sys.argv) > 5 else 'volume_two'
    for path in sorted(glob.glob(os.path.join(run_dir, 'snapshots', 'particles_*.h5'))):
        with h5py.File(path, 'r') as f:
            fluid = f['kind'][:].ravel() == 0
            member = (f[volume][:].ravel() > 0.5) & fluid
            z_mm = np.mod(f['position'][:, 2] * 1e3, period)
            inside = member & (z_mm >= z0) & (z_mm < z1)
            print(f"t = {f.attrs['time_s']:g} s: {member.sum()} particles of {volume}, "
                  f"{inside.sum() / member.sum():.3f} of them in [{z0:g}, {z1:g}) mm, "
                  f"mean z {z_mm[member].mean():.1f} mm")


if __name__ == '__main__':
    main()
