#!/usr/bin/python3
"""DP capability polar plot from an `icetank sweep` summary (docs/sweep.md).

    tools/plot_capability.py OUT/summary.h5 [--out capability.png] [--angle NAME] [--curve NAME]
                             [--quantity utilisation|surge|sway|yaw|load] [--channel contact_force_N]
                             [--stat max|percentile|mean|std] [--component magnitude|x|y|z]

Draws one curve per value of the curve parameter (drift speed, concentration, thickness, ...) of a quantity
against the drift direction: by default the largest thrust utilisation over surge, sway and yaw
(max |thrust| / max_thrust; 1 = the DP system is saturated), or a hull-load statistic with --quantity load.
Failed runs (status != 0) are left out. Needs Debian's python3-h5py and python3-matplotlib; headless (Agg).
"""
import argparse
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

STATS = ["mean", "std", "max", "percentile"]
COMPONENTS = ["x", "y", "z", "magnitude"]


def parameters(f):
    """name -> (values, attrs) of every swept parameter."""
    out = {}
    for key in f["/parameters"]:
        ds = f["/parameters"][key]
        out[ds.attrs.get("name", key)] = (ds[...], dict(ds.attrs))
    return out


def decode(v):
    return v.decode() if isinstance(v, bytes) else str(v)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("summary")
    ap.add_argument("--out", default="capability.png")
    ap.add_argument("--angle", help="direction parameter [deg] (default: the one of kind direction)")
    ap.add_argument("--curve", help="parameter giving one curve per value (default: the first other one)")
    ap.add_argument("--quantity", default=None, choices=["utilisation", "surge", "sway", "yaw", "load"],
                    help="default: utilisation for DP sweeps, load otherwise")
    ap.add_argument("--channel", default="contact_force_N")
    ap.add_argument("--stat", default="max", choices=STATS)
    ap.add_argument("--component", default="magnitude", choices=COMPONENTS)
    a = ap.parse_args(argv)

    with h5py.File(a.summary, "r") as f:
        params = parameters(f)
        status = f["/runs/status"][...]
        angle_name = a.angle or next((n for n, (_, at) in params.items() if decode(at.get("kind", "")) == "direction"), None)
        if angle_name is None or angle_name not in params:
            sys.exit("plot_capability: no direction parameter in %s (give --angle NAME; have: %s)" % (a.summary, ", ".join(params)))
        others = [n for n in params if n != angle_name]
        curve_name = a.curve or (others[0] if others else None)
        if curve_name is not None and curve_name not in params:
            sys.exit("plot_capability: no parameter '%s' (have: %s)" % (curve_name, ", ".join(params)))
        quantity = a.quantity or ("utilisation" if "/dp" in f else "load")
        if quantity != "load":
            if "/dp/thrust_utilisation" not in f:
                sys.exit("plot_capability: %s has no /dp group (not a DP sweep); use --quantity load" % a.summary)
            u = f["/dp/thrust_utilisation"][...]
            value = u.max(axis=1) if quantity == "utilisation" else u[:, ["surge", "sway", "yaw"].index(quantity)]
            label = "thrust utilisation" + ("" if quantity == "utilisation" else " (%s)" % quantity) + " [-]"
        else:
            path = "/loads/%s/%s" % (a.channel, a.stat)
            if path not in f:
                sys.exit("plot_capability: %s has no %s" % (a.summary, path))
            value = f[path][:, COMPONENTS.index(a.component)]
            label = "%s %s %s [N]" % (a.channel, a.stat, a.component)
    angle = np.asarray(params[angle_name][0], dtype=float)
    curve = np.asarray(params[curve_name][0]) if curve_name else np.zeros_like(angle)
    ok = (status == 0) & np.isfinite(value)

    fig = plt.figure(figsize=(6, 6))
    ax = fig.add_subplot(projection="polar")
    ax.set_theta_zero_location("E")   # 0 deg: drift along +x; counter-clockwise like the sweep's angles
    for c in np.unique(curve[ok]):
        sel = ok & (curve == c)
        order = np.argsort(angle[sel])
        th, r = np.radians(angle[sel][order]), value[sel][order]
        if len(th) > 2 and np.isclose((angle[sel].max() - angle[sel].min()), 360.0 - np.diff(np.sort(angle[sel])).min()):
            th, r = np.append(th, th[0]), np.append(r, r[0])   # a full circle: close the curve
        ax.plot(th, r, marker="o", label="%s = %s" % (curve_name, c) if curve_name else None)
    ax.set_title("%s against drift direction (%s)" % (label, angle_name), fontsize=10)
    if curve_name:
        ax.legend(loc="lower left", bbox_to_anchor=(0.85, -0.1), fontsize=8)
    fig.savefig(a.out, dpi=120, bbox_inches="tight")
    print("plot_capability: %d of %d runs plotted into %s" % (int(ok.sum()), len(ok), a.out))
    return 0


if __name__ == "__main__":
    sys.exit(main())
