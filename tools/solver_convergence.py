#!/usr/bin/env python3
"""Load-convergence study of the contact solver (docs/solver.md, "Convergence study").

Reads the runs of one or more sweep folders (scenarios/sweeps/convergence_*.xml, run by
tools/solver_convergence.sh), groups them by solver setting (solver, tolerance or fixed iteration count) and
prints, per scenario and setting, the ensemble over seeds of the statistics of the horizontal hull ice load
|F_h| = |(F_x, F_y)| of /timeseries/contact_force_N after the start-up window: mean, std, p99 and max (each as
the mean over seeds, with the spread min..max over seeds), the solver residual (median / p95 over steps,
m/s), iterations (mean / p95), the share of steps that hit the iteration cap, and solve time per step.

Criterion (issue 13): a tolerance is converged when halving it moves the ensemble mean by < 2 % and the
ensemble p99 by < 5 %. The script prints that check for every consecutive pair of tolerances.

Usage: tools/solver_convergence.py DIR [DIR ...] [--skip-s 2] [--markdown]
"""
import argparse
import glob
import os
import sys
import xml.etree.ElementTree as ET

import h5py
import numpy as np


def run_setting(xml_text):
    """(scenario description, solver, tolerance, max iterations, seed) from the run's scenario text."""
    root = ET.fromstring(xml_text)
    sim = root.find("simulation")

    def get(name, default):
        e = sim.find(name) if sim is not None else None
        return e.text.strip() if e is not None and e.text else default

    solver = get("solver", "pgs")
    fixed = get("solver_iterations", None)
    tol = 0.0 if fixed is not None else float(get("solver_tolerance", "nan"))
    cap = int(fixed) if fixed is not None else int(get("solver_max_iterations", "2000"))
    desc = root.findtext("description", "").strip()
    return desc, solver, tol, cap, int(get("seed", "1"))


def run_stats(path, skip_s):
    with h5py.File(path, "r") as f:
        t = f["/timeseries/time_s"][:]
        fc = f["/timeseries/contact_force_N"][:]
        res = f["/counters/solver_residual_mps"][:]
        it = f["/counters/solver_iterations"][:]
        conv = f["/counters/solver_converged"][:] if "/counters/solver_converged" in f else np.ones_like(it)
        solve = f["/timings/solve_s"][:]
        xml_text = f.attrs["scenario_xml"]
        if isinstance(xml_text, bytes):
            xml_text = xml_text.decode()
        status = f["/summary"].attrs.get("status", b"?") if "/summary" in f else b"unfinished"
        if isinstance(status, bytes):
            status = status.decode()
    keep = t > skip_s
    fh = np.hypot(fc[keep, 0], fc[keep, 1])
    return xml_text, status, {
        "mean": fh.mean(), "std": fh.std(), "p99": np.percentile(fh, 99), "max": fh.max(),
        "res_med": np.median(res[keep]), "res_p95": np.percentile(res[keep], 95),
        "it_mean": it[keep].mean(), "it_p95": np.percentile(it[keep], 95),
        "capped": 1.0 - conv[keep].mean(), "solve_ms": 1e3 * solve[keep].mean(),
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("dirs", nargs="+")
    ap.add_argument("--skip-s", type=float, default=2.0, help="start-up window left out [s]")
    ap.add_argument("--markdown", action="store_true")
    a = ap.parse_args()

    groups = {}   # (desc, solver, tol, cap) -> list of stats
    for d in a.dirs:
        for path in sorted(glob.glob(os.path.join(d, "run_*", "result.h5"))):
            try:
                xml_text, status, s = run_stats(path, a.skip_s)
            except (OSError, KeyError) as e:
                print(f"skipping {path}: {e}", file=sys.stderr)
                continue
            if status != "completed":
                print(f"skipping {path}: {status}", file=sys.stderr)
                continue
            desc, solver, tol, cap, seed = run_setting(xml_text)
            groups.setdefault((desc, solver, tol, cap), []).append(s)

    def ens(runs, key):
        v = np.array([r[key] for r in runs])
        return v.mean(), v.min(), v.max()

    scenarios = sorted({k[0] for k in groups})
    for desc in scenarios:
        keys = sorted((k for k in groups if k[0] == desc), key=lambda k: (k[1], k[2] == 0, -k[2] if k[2] else k[3]))
        print(f"\n### {desc}\n")
        print("| solver | tolerance | seeds | mean [kN] | std [kN] | p99 [kN] | max [kN] | residual median / p95 [m/s] "
              "| iterations mean / p95 | capped | solve [ms/step] |")
        print("|---|---|---|---|---|---|---|---|---|---|---|")
        for k in keys:
            runs = groups[k]
            cells = []
            for q in ("mean", "std", "p99", "max"):
                m, lo, hi = ens(runs, q)
                cells.append(f"{m/1e3:.4g} ({lo/1e3:.4g}..{hi/1e3:.4g})")
            tol = f"{k[2]:g} (cap {k[3]})" if k[2] > 0 else f"fixed {k[3]} it"
            print(f"| {k[1]} | {tol} | {len(runs)} | " + " | ".join(cells) +
                  f" | {ens(runs, 'res_med')[0]:.2e} / {ens(runs, 'res_p95')[0]:.2e}"
                  f" | {ens(runs, 'it_mean')[0]:.1f} / {ens(runs, 'it_p95')[0]:.0f}"
                  f" | {100*ens(runs, 'capped')[0]:.2f} % | {ens(runs, 'solve_ms')[0]:.3g} |")
        # Halving criterion between consecutive tolerances of each solver.
        for solver in sorted({k[1] for k in keys}):
            tols = sorted({k[2] for k in keys if k[1] == solver and k[2] > 0}, reverse=True)
            for t_coarse, t_fine in zip(tols, tols[1:]):
                kc = next(k for k in keys if k[1] == solver and k[2] == t_coarse)
                kf = next(k for k in keys if k[1] == solver and k[2] == t_fine)
                dm = abs(ens(groups[kc], "mean")[0] / ens(groups[kf], "mean")[0] - 1)
                dp = abs(ens(groups[kc], "p99")[0] / ens(groups[kf], "p99")[0] - 1)
                ok = "meets" if dm < 0.02 and dp < 0.05 else "FAILS"
                # Chaos: the seed-to-seed scatter. The standard error of the difference of two ensemble means
                # (relative); a move below about 2 of them cannot be told from the scatter.
                def rel_se(q):
                    out = 0.0
                    for k in (kc, kf):
                        v = np.array([r[q] for r in groups[k]])
                        if len(v) > 1:
                            out += (v.std(ddof=1) / np.sqrt(len(v)) / v.mean()) ** 2
                    return np.sqrt(out)
                print(f"\n{solver}: tolerance {t_coarse:g} vs {t_fine:g}: mean moves {100*dm:.2f} % "
                      f"(seed scatter: standard error {100*rel_se('mean'):.1f} %), p99 {100*dp:.2f} % "
                      f"(standard error {100*rel_se('p99'):.1f} %) -> {ok} the criterion (< 2 %, < 5 %)")


if __name__ == "__main__":
    main()
