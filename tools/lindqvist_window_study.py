#!/usr/bin/env python3
"""Steady-window study of the level-ice validation (docs/validation.md, "Steady window and run length").

    tools/lindqvist_window_study.py ICE_SWEEP_DIR        (runs of scenarios/sweeps/lindqvist.xml to >= 1.5 L)

For each case (h, v) of the sweep: the ensemble mean of R = -mean(contact_force_x) over the windows
1.0-1.5 L and 1.0-1.25 L of bow penetration (the rule of tools/validate_lindqvist.py), the seed-to-seed
standard deviation, the standard error of the ensemble mean (sd / sqrt(seeds)), the change of the mean, and
the share of the run's stage time (/timings, all stages) spent after 1.25 L: what ending the runs there saves.
The runs must reach 1.5 L, i.e. come from a sweep with the durations used before 17 Dec 2026 (156 / 78 / 52 s).
"""
import csv
import math
import sys

import h5py
import numpy as np

L_m = 100.0   # the level_icebreaker hull's length


def main():
    d = sys.argv[1]
    cases = {}
    for r in csv.DictReader(open(f"{d}/summary.csv")):
        with h5py.File(f"{d}/run_{int(r['run']):04d}/result.h5", "r") as f:
            cf = f["/timeseries/contact_force_N"][...]
            x = f["/timeseries/position_m"][:, 0]
            stage_s = sum(f["timings"][k][...] for k in f["timings"])
        first = np.nonzero(np.linalg.norm(cf, axis=1) > 0)[0][0]   # the bow meets the ice
        pen_m = x - x[first]
        if pen_m[-1] < 1.5 * L_m:
            raise SystemExit(f"{d}: run {r['run']} reaches only {pen_m[-1]:.1f} m; the study needs 1.5 L")
        long_kN = -cf[(pen_m >= L_m) & (pen_m <= 1.5 * L_m), 0].mean() / 1e3
        short_kN = -cf[(pen_m >= L_m) & (pen_m <= 1.25 * L_m), 0].mean() / 1e3
        saved = stage_s[pen_m > 1.25 * L_m].sum() / stage_s.sum()
        key = (float(r["scene/ice/thickness_m"]), float(r["scene/simulation_type/towing/speed_mps"]))
        cases.setdefault(key, []).append((long_kN, short_kN, saved))
    print("| h [m] | v [m/s] | R 1.0–1.5 L [kN] | sd | SE | R 1.0–1.25 L [kN] | sd | SE | change | cost after 1.25 L |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for key in sorted(cases):
        a = np.array(cases[key])
        n = len(a)
        m1, m2 = a[:, 0].mean(), a[:, 1].mean()
        s1, s2 = a[:, 0].std(ddof=1), a[:, 1].std(ddof=1)
        e1, e2 = s1 / math.sqrt(n), s2 / math.sqrt(n)
        print(f"| {key[0]} | {key[1]:g} | {m1:.0f} | {s1:.1f} | {e1:.1f} ({100 * e1 / m1:.1f} %) | {m2:.0f} | {s2:.1f} "
              f"| {e2:.1f} ({100 * e2 / m2:.1f} %) | {100 * (m2 / m1 - 1):+.1f} % | {100 * a[:, 2].mean():.0f} % |")


if __name__ == "__main__":
    main()
