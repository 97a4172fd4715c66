#!/usr/bin/env python3
"""Load-convergence study of the contact solver (docs/solver.md, "Convergence study").

Reads the runs of one or more sweep folders (scenarios/sweeps/convergence_*.xml, run by
tools/solver_convergence.sh), groups them by solver setting (solver, tolerance or fixed iteration count) and
prints, per scenario and setting, the ensemble over seeds of the statistics of the horizontal hull ice load
|F_h| = |(F_x, F_y)| of /timeseries/contact_force_N after the start-up window: mean, std, p99 and max (each as
the mean over seeds, with the spread min..max over seeds), the solver residual (median / p95 over steps,
m/s), iterations (mean / p95), the share of steps that hit the iteration cap, and solve time per step.

Criterion (issue 13): a tolerance is converged when halving it moves the ensemble mean by < 2 % and the
ensemble p99 by < 5 %. The script prints that check for every consecutive pair of tolerances, with the
standard error of the move from the paired seeds (the same seed at both tolerances: the scatter of the
per-seed differences), so that a move is told apart from chaos.

Chaos yardstick: a sweep folder whose name ends in "_twin" holds runs of one setting with a physically
irrelevant perturbation (scenarios/sweeps/ensemble_default_twin.xml: the model 1 micrometre further along);
its runs form their own group, and the script prints how far that perturbation moves the loads, seed by
seed paired with the unperturbed runs: the floor below which no tolerance change can be resolved.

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
        # The hull's rows alone (written since 17 Dec 2026; older files: nan).
        vres = (f["/counters/solver_vessel_residual_mps"][:] if "/counters/solver_vessel_residual_mps" in f
                else np.full_like(res, np.nan))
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
        "vres_med": np.median(vres[keep]), "vres_p95": np.percentile(vres[keep], 95),
        "it_mean": it[keep].mean(), "it_p95": np.percentile(it[keep], 95),
        "capped": 1.0 - conv[keep].mean(), "solve_ms": 1e3 * solve[keep].mean(),
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("dirs", nargs="+")
    ap.add_argument("--skip-s", type=float, default=2.0, help="start-up window left out [s]")
    ap.add_argument("--markdown", action="store_true")
    a = ap.parse_args()

    groups = {}   # (desc, solver, tol, cap, twin) -> list of stats (each with its seed)
    for d in a.dirs:
        twin = os.path.basename(os.path.normpath(d)).endswith("_twin")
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
            s["seed"] = seed
            groups.setdefault((desc, solver, tol, cap, twin), []).append(s)

    def ens(runs, key):
        v = np.array([r[key] for r in runs])
        return v.mean(), v.min(), v.max()

    scenarios = sorted({k[0] for k in groups})
    for desc in scenarios:
        keys = sorted((k for k in groups if k[0] == desc),
                      key=lambda k: (k[1], k[2] == 0, -k[2] if k[2] else k[3], k[4]))
        print(f"\n### {desc}\n")
        print("| solver | tolerance | seeds | mean [kN] | std [kN] | p99 [kN] | max [kN] | residual median / p95 [m/s] "
              "| hull residual median / p95 [m/s] | iterations mean / p95 | capped | solve [ms/step] |")
        print("|---|---|---|---|---|---|---|---|---|---|---|---|")
        for k in keys:
            runs = groups[k]
            cells = []
            for q in ("mean", "std", "p99", "max"):
                m, lo, hi = ens(runs, q)
                cells.append(f"{m/1e3:.4g} ({lo/1e3:.4g}..{hi/1e3:.4g})")
            tol = f"{k[2]:g} (cap {k[3]})" if k[2] > 0 else f"fixed {k[3]} it"
            if k[4]:
                tol += ", twin"
            print(f"| {k[1]} | {tol} | {len(runs)} | " + " | ".join(cells) +
                  f" | {ens(runs, 'res_med')[0]:.2e} / {ens(runs, 'res_p95')[0]:.2e}"
                  f" | {ens(runs, 'vres_med')[0]:.2e} / {ens(runs, 'vres_p95')[0]:.2e}"
                  f" | {ens(runs, 'it_mean')[0]:.1f} / {ens(runs, 'it_p95')[0]:.0f}"
                  f" | {100*ens(runs, 'capped')[0]:.2f} % | {ens(runs, 'solve_ms')[0]:.3g} |")
        # Halving criterion between consecutive tolerances of each solver, and the twin's chaos floor.
        for solver in sorted({k[1] for k in keys}):
            tols = sorted({k[2] for k in keys if k[1] == solver and k[2] > 0 and not k[4]}, reverse=True)
            key_of = {t: next(k for k in keys if k[1] == solver and k[2] == t and not k[4]) for t in tols}
            for t_coarse, t_fine in zip(tols, tols[1:]):
                kc, kf = key_of[t_coarse], key_of[t_fine]
                dm, se_m, n = paired_move(groups[kc], groups[kf], "mean")
                dp, se_p, _ = paired_move(groups[kc], groups[kf], "p99")
                ok = "meets" if abs(dm) < 0.02 and abs(dp) < 0.05 else "FAILS"
                print(f"\n{solver}: tolerance {t_coarse:g} vs {t_fine:g} ({n} paired seeds): mean moves "
                      f"{100*dm:+.2f} % (paired standard error {100*se_m:.1f} %), p99 {100*dp:+.2f} % "
                      f"(standard error {100*se_p:.1f} %) -> {ok} the criterion (< 2 %, < 5 %)"
                      f"{chaos_note(dm, se_m, dp, se_p)}")
            for kt in (k for k in keys if k[1] == solver and k[4] and k[2] in key_of):
                dm, se_m, n = paired_move(groups[kt], groups[key_of[kt[2]]], "mean")
                dp, se_p, _ = paired_move(groups[kt], groups[key_of[kt[2]]], "p99")
                print(f"\n{solver}: chaos floor at tolerance {kt[2]:g} (twin vs unperturbed, {n} paired seeds): "
                      f"mean moves {100*dm:+.2f} % (standard error {100*se_m:.1f} %), p99 {100*dp:+.2f} % "
                      f"(standard error {100*se_p:.1f} %)")


def paired_move(runs_a, runs_b, q):
    """Relative move of the ensemble statistic q from runs_b to runs_a over the seeds both have, and its
    standard error from the scatter of the per-seed differences (chaos and field effects shared by a seed's
    two runs cancel in the difference)."""
    b_by_seed = {r["seed"]: r[q] for r in runs_b}
    pairs = [(r[q], b_by_seed[r["seed"]]) for r in runs_a if r["seed"] in b_by_seed]
    if not pairs:
        return float("nan"), float("nan"), 0
    a, b = np.array(pairs).T
    move = a.mean() / b.mean() - 1
    se = (a - b).std(ddof=1) / np.sqrt(len(a)) / b.mean() if len(a) > 1 else float("nan")
    return move, se, len(a)


def chaos_note(dm, se_m, dp, se_p):
    """Whether a failed move is resolved at all: within 2 standard errors it cannot be told from chaos."""
    if abs(dm) < 0.02 and abs(dp) < 0.05:
        return ""
    if abs(dm) <= 2 * se_m and abs(dp) <= 2 * se_p:
        return "; both moves are within 2 standard errors of zero: not resolved from chaos by this ensemble"
    return ""


if __name__ == "__main__":
    main()
