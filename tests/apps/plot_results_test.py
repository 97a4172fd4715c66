#!/usr/bin/python3
"""tools/plot_results.py on a synthetic result (issue 17, item 3): the default statistics window runs from the
first vessel contact to the braking start, so a stop spike after it and the static load before it stay out;
--tare subtracts the pre-contact mean; `exceedance` is printed only with --threshold. Oracle: hand-computed
means and maxima of the synthetic channels.

usage: plot_results_test.py SOURCE_DIR WORK_DIR
"""
import os
import subprocess
import sys

import h5py
import numpy as np

src, work = sys.argv[1], sys.argv[2]
os.makedirs(work, exist_ok=True)
path = os.path.join(work, "synthetic.h5")
# 1001 steps, t = 0 .. 10 s. Contact from t = 2 s; braking starts at t = 8 s.
t = np.linspace(0.0, 10.0, 1001)
jf = np.zeros((t.size, 3))
jf[:, 1] = 50.0                      # a static side load all the time (an untrimmed model)
jf[t >= 2.0, 0] = 100.0              # the ice load: 100 N in x while in the ice
jf[t > 8.0, 0] = -5000.0             # the stop: outside the default window
contacts = (t >= 2.0).astype(np.int64)
with h5py.File(path, "w") as f:
    f["/timeseries/time_s"] = t
    f["/timeseries/joint_force_N"] = jf
    f["/timeseries/joint_force_N"].attrs["units"] = "N"
    f["/counters/vessel_contacts"] = contacts
    f.create_group("/towing").attrs["braking_start_time_s"] = 8.0

failures = 0


def run(*args):
    r = subprocess.run(["/usr/bin/python3", os.path.join(src, "tools/plot_results.py"), path, "--no-plots", *args],
                       capture_output=True, text=True)
    if r.returncode != 0:
        print(r.stdout, r.stderr)
    return r.returncode, r.stdout


def row(out, channel, comp):
    for line in out.splitlines():
        p = line.split()
        if len(p) >= 6 and p[0] == channel and p[1] == comp:
            return p
    return None


def check(cond, what):
    global failures
    print(("ok: " if cond else "FAIL: ") + what)
    failures += 0 if cond else 1


rc, out = run()
check(rc == 0, "default run exits 0")
check("window 2 s (first contact) .. 8 s (end of steady tow), 601 steps" in out, "default window from the data")
x = row(out, "joint_force_N", "x")
check(x is not None and len(x) == 6, "no exceedance column without a threshold")
check(x is not None and float(x[3]) == 100.0 and float(x[5]) == 100.0, "x: mean and max |F| 100 N, the spike left out")
y = row(out, "joint_force_N", "y")
check(y is not None and float(y[3]) == 50.0, "y: the static 50 N untared")

rc, out = run("--tare")
y = row(out, "joint_force_N", "y")
x = row(out, "joint_force_N", "x")
check(rc == 0 and y is not None and abs(float(y[3])) < 1e-9, "--tare: y mean 0")
check(x is not None and float(x[3]) == 100.0, "--tare: x keeps the ice load (0 before contact)")

rc, out = run("--threshold", "80", "--from", "0", "--to", "10")
x = row(out, "joint_force_N", "x")
check(rc == 0 and "exceedance" in out.splitlines()[1], "exceedance header with a threshold")
# |x| > 80 for t >= 2: 801 of 1001 steps; the whole run's max |x| is the stop's 5000 N.
check(x is not None and len(x) == 7 and abs(float(x[6]) - 801 / 1001) < 1e-5 and float(x[5]) == 5000.0,
      "exceedance 801/1001 and max 5000 N over the whole run")

rc, _ = run("--from", "9", "--to", "3")
check(rc == 2, "an empty window is refused")

print(f"{failures} failure(s)")
sys.exit(1 if failures else 0)
