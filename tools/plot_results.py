#!/usr/bin/python3
"""Plots and load statistics of an icetank result file (layout: docs/output.md).

    tools/plot_results.py RESULT.h5 [--out DIR] [--threshold N] [--skip S] [--no-plots]

Writes hull_loads.png (contact, joint and hull-load channels), thrust.png and motion.png (position, attitude,
velocities) into DIR (default: beside the result), and prints one statistics line per load channel and
component: mean, standard deviation, maximum |value|, and the fraction of steps whose |value| exceeds
--threshold (in the channel's unit; N for forces, N m for torques). --skip S drops the first S seconds
(the start-up transient) from the statistics. Headless: uses matplotlib's Agg backend.

Needs only Debian packages: python3-h5py, python3-matplotlib, python3-numpy (run with /usr/bin/python3).
"""
import argparse
import os
import sys

import h5py
import numpy as np

LOAD_CHANNELS = [
    ("contact_force_N", "contact force"),
    ("contact_torque_Nm", "contact torque"),
    ("joint_force_N", "joint force"),
    ("joint_torque_Nm", "joint torque (about the joint)"),
    ("hull_torque_Nm", "hull torque (about the CoM)"),
    ("thrust_force_N", "thrust force"),
    ("thrust_torque_Nm", "thrust torque"),
    ("mooring_force_N", "mooring force"),
]
MOTION_CHANNELS = [
    ("position_m", "position", ("x", "y", "z")),
    ("rpy_rad", "attitude", ("roll", "pitch", "yaw")),
    ("velocity_mps", "velocity", ("x", "y", "z")),
    ("angular_velocity_radps", "angular velocity", ("x", "y", "z")),
]


def load_series(h5, name):
    """(values n x 3, units) of /timeseries/<name>, or (None, None) when absent."""
    path = "/timeseries/" + name
    if path not in h5:
        return None, None
    ds = h5[path]
    units = ds.attrs.get("units", "")
    if isinstance(units, bytes):
        units = units.decode()
    return np.asarray(ds[...], dtype=float), str(units)


def statistics(values, threshold):
    """mean, standard deviation, max |value| and exceedance fraction of one component."""
    if values.size == 0:
        return float("nan"), float("nan"), float("nan"), float("nan")
    a = np.abs(values)
    exceed = float(np.mean(a > threshold)) if threshold is not None else float("nan")
    return float(np.mean(values)), float(np.std(values)), float(np.max(a)), exceed


def print_statistics(h5, t, keep, threshold):
    print("channel component units mean std max_abs exceedance")
    for name, _ in LOAD_CHANNELS:
        v, units = load_series(h5, name)
        if v is None:
            continue
        for k, comp in enumerate("xyz"):
            mean, std, mx, ex = statistics(v[keep, k], threshold)
            print(f"{name} {comp} {units.replace(' ', '')} {mean:.6g} {std:.6g} {mx:.6g} {ex:.6g}")


def plot_group(plt, h5, t, channels, title, path):
    rows = [c for c in channels if ("/timeseries/" + c[0]) in h5]
    if not rows:
        return None
    fig, axes = plt.subplots(len(rows), 1, figsize=(10, 2.6 * len(rows)), sharex=True, squeeze=False)
    for ax, ch in zip(axes[:, 0], rows):
        name, label = ch[0], ch[1]
        comps = ch[2] if len(ch) > 2 else ("x", "y", "z")
        v, units = load_series(h5, name)
        for k, comp in enumerate(comps):
            ax.plot(t, v[:, k], lw=0.8, label=comp)
        ax.set_ylabel(f"{label}\n[{units}]")
        ax.grid(alpha=0.3)
        ax.legend(loc="upper right", fontsize="small", ncol=3)
    axes[-1, 0].set_xlabel("time [s]")
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("result", help="icetank result .h5")
    p.add_argument("--out", help="folder for the PNGs (default: beside the result)")
    p.add_argument("--threshold", type=float, default=None, help="exceedance threshold (channel unit)")
    p.add_argument("--skip", type=float, default=0.0, help="seconds dropped from the statistics")
    p.add_argument("--no-plots", action="store_true", help="statistics only")
    args = p.parse_args(argv)

    try:
        h5 = h5py.File(args.result, "r")
    except OSError as e:
        print(f"plot_results: cannot open '{args.result}' as HDF5: {e}", file=sys.stderr)
        return 1
    with h5:
        if "/timeseries/time_s" not in h5:
            print(f"plot_results: '{args.result}' has no /timeseries/time_s (not an icetank result?)",
                  file=sys.stderr)
            return 1
        t = np.asarray(h5["/timeseries/time_s"][...], dtype=float)
        keep = t >= (t[0] + args.skip if t.size else 0.0)
        print(f"# {args.result}: {t.size} steps, t = {t[0] if t.size else 0:.6g} .. {t[-1] if t.size else 0:.6g} s"
              + (f", threshold {args.threshold:g}" if args.threshold is not None else ""))
        print_statistics(h5, t, keep, args.threshold)
        if args.no_plots or t.size == 0:
            return 0
        import matplotlib
        matplotlib.use("Agg")   # headless: no display needed
        import matplotlib.pyplot as plt
        out = args.out or os.path.dirname(os.path.abspath(args.result))
        os.makedirs(out, exist_ok=True)
        written = [
            plot_group(plt, h5, t, [c for c in LOAD_CHANNELS if not c[0].startswith(("thrust", "mooring"))],
                       "Hull loads (world frame)", os.path.join(out, "hull_loads.png")),
            plot_group(plt, h5, t, [c for c in LOAD_CHANNELS if c[0].startswith(("thrust", "mooring"))],
                       "Thrust and mooring", os.path.join(out, "thrust.png")),
            plot_group(plt, h5, t, MOTION_CHANNELS, "Vessel motion", os.path.join(out, "motion.png")),
        ]
        for w in written:
            if w:
                print(f"# wrote {w}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
