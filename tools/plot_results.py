#!/usr/bin/python3
"""Plots and load statistics of an icetank result file (layout: docs/output.md).

    tools/plot_results.py RESULT.h5 [--out DIR] [--from T0] [--to T1] [--threshold N] [--tare] [--no-plots]

Writes hull_loads.png (contact, joint and hull-load channels), thrust.png and motion.png (position, attitude,
velocities) into DIR (default: beside the result), and prints one statistics line per load channel and
component over a time window: mean, standard deviation, maximum |value|, and, only when --threshold is given,
the fraction of steps whose |value| exceeds it (in the channel's unit; N for forces, N m for torques).

The window is [T0, T1]: by default from the first vessel contact (/counters/vessel_contacts > 0) to the end
of the steady tow (/towing@braking_start_time_s: the carriage then brakes) or of the run; the plots shade it.
--tare subtracts from the joint and hull channels their mean before the first contact, as a model basin zeroes
its dynamometer before the run: what remains is the load the ice adds (docs/output.md, "Static joint loads").
Headless: uses matplotlib's Agg backend.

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


TARED_CHANNELS = ("joint_force_N", "joint_torque_Nm", "hull_force_N", "hull_torque_Nm")


def statistics(values, threshold):
    """mean, standard deviation, max |value| and (with a threshold) the exceedance fraction of one component."""
    if values.size == 0:
        return float("nan"), float("nan"), float("nan"), None
    a = np.abs(values)
    exceed = float(np.mean(a > threshold)) if threshold is not None else None
    return float(np.mean(values)), float(np.std(values)), float(np.max(a)), exceed


def first_contact_time(h5, t):
    """Time of the first step with a vessel contact, or None."""
    if "/counters/vessel_contacts" not in h5 or t.size == 0:
        return None
    touching = np.flatnonzero(np.asarray(h5["/counters/vessel_contacts"][...]).reshape(-1) > 0)
    return float(t[touching[0]]) if touching.size else None


def default_window(h5, t):
    """(T0, T1, why): first vessel contact .. end of the steady tow (braking start) or of the run."""
    t_contact = first_contact_time(h5, t)
    t0 = t_contact if t_contact is not None else float(t[0])
    t1, why1 = float(t[-1]), "end of run"
    if "/towing" in h5 and "braking_start_time_s" in h5["/towing"].attrs:
        t1, why1 = min(t1, float(h5["/towing"].attrs["braking_start_time_s"])), "end of steady tow"
    return t0, t1, ("first contact" if t_contact is not None else "start of run"), why1


def tare_offsets(h5, t, t_contact):
    """Mean of each tared channel before the first contact (n x 3 rows), or {} without such steps."""
    before = t < t_contact if t_contact is not None else np.zeros(t.size, dtype=bool)
    if not before.any():
        return {}
    out = {}
    for name in TARED_CHANNELS:
        v, _ = load_series(h5, name)
        if v is not None:
            out[name] = v[before].mean(axis=0)
    return out


def print_statistics(h5, keep, threshold, tare):
    print("channel component units mean std max_abs" + (" exceedance" if threshold is not None else ""))
    for name, _ in LOAD_CHANNELS:
        v, units = load_series(h5, name)
        if v is None:
            continue
        if name in tare:
            v = v - tare[name]
        for k, comp in enumerate("xyz"):
            mean, std, mx, ex = statistics(v[keep, k], threshold)
            line = f"{name} {comp} {units.replace(' ', '')} {mean:.6g} {std:.6g} {mx:.6g}"
            print(line + (f" {ex:.6g}" if ex is not None else ""))


def plot_group(plt, h5, t, channels, title, path, window=None, tare=None):
    rows = [c for c in channels if ("/timeseries/" + c[0]) in h5]
    if not rows:
        return None
    fig, axes = plt.subplots(len(rows), 1, figsize=(10, 2.6 * len(rows)), sharex=True, squeeze=False)
    for ax, ch in zip(axes[:, 0], rows):
        name, label = ch[0], ch[1]
        comps = ch[2] if len(ch) > 2 else ("x", "y", "z")
        v, units = load_series(h5, name)
        if tare and name in tare:
            v = v - tare[name]
        for k, comp in enumerate(comps):
            ax.plot(t, v[:, k], lw=0.8, label=comp)
        if window is not None:
            ax.axvspan(window[0], window[1], color="0.85", zorder=0, lw=0)   # the statistics window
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
    p.add_argument("--from", dest="t_from", type=float, default=None,
                   help="start of the statistics window [s] (default: first vessel contact)")
    p.add_argument("--to", dest="t_to", type=float, default=None,
                   help="end of the statistics window [s] (default: end of the steady tow, or of the run)")
    p.add_argument("--tare", action="store_true",
                   help="subtract the joint and hull loads' mean before the first contact")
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
        if t.size == 0:
            print(f"# {args.result}: no steps")
            return 0
        t0, t1, why0, why1 = default_window(h5, t)
        if args.t_from is not None:
            t0, why0 = args.t_from, "--from"
        if args.t_to is not None:
            t1, why1 = args.t_to, "--to"
        if not t0 <= t1:
            print(f"plot_results: empty window: from {t0:g} s ({why0}) to {t1:g} s ({why1})", file=sys.stderr)
            return 2
        keep = (t >= t0) & (t <= t1)
        tare = tare_offsets(h5, t, first_contact_time(h5, t)) if args.tare else {}
        if args.tare and not tare:
            print("plot_results: --tare needs steps before the first vessel contact; none found", file=sys.stderr)
            return 2
        print(f"# {args.result}: {t.size} steps, t = {t[0]:.6g} .. {t[-1]:.6g} s; window {t0:.6g} s ({why0}) .. "
              f"{t1:.6g} s ({why1}), {int(keep.sum())} steps"
              + (f", threshold {args.threshold:g}" if args.threshold is not None else "")
              + (", tared" if tare else ""))
        for name, offset in tare.items():
            print(f"# tare {name}: " + " ".join(f"{x:.6g}" for x in offset))
        print_statistics(h5, keep, args.threshold, tare)
        if args.no_plots:
            return 0
        import matplotlib
        matplotlib.use("Agg")   # headless: no display needed
        import matplotlib.pyplot as plt
        out = args.out or os.path.dirname(os.path.abspath(args.result))
        os.makedirs(out, exist_ok=True)
        written = [
            plot_group(plt, h5, t, [c for c in LOAD_CHANNELS if not c[0].startswith(("thrust", "mooring"))],
                       "Hull loads on the vessel (world frame)" + (", tared" if tare else ""),
                       os.path.join(out, "hull_loads.png"), (t0, t1), tare),
            plot_group(plt, h5, t, [c for c in LOAD_CHANNELS if c[0].startswith(("thrust", "mooring"))],
                       "Thrust and mooring", os.path.join(out, "thrust.png"), (t0, t1)),
            plot_group(plt, h5, t, MOTION_CHANNELS, "Vessel motion", os.path.join(out, "motion.png"), (t0, t1)),
        ]
        for w in written:
            if w:
                print(f"# wrote {w}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
