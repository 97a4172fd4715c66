#!/usr/bin/python3
"""Long runs survive (issue 16): kill -9, restart, and read a result while it is written.

usage: checkpoint_kill_test.py ICETANK_BINARY WORK_DIR

1. The default scenario for 3000 steps without a stop, on 2 threads: the oracle (its state hash and files).
2. The same run with a checkpoint every 5 s of simulated time. While it runs, Debian's h5py opens its result
   twice and must see the step count grow (live reading). After its second checkpoint it is killed with
   SIGKILL; `icetank run --restart` on 1 thread must end with the oracle's hash, and the result must hold
   every step exactly once with the oracle's values (loads, motion, counters, fracture events).
3. SIGTERM (a cluster's time limit) and SIGINT (Ctrl-C) must end a run with exit status 143 and 130 after
   writing a checkpoint, and the SIGTERM'd run restarted must end with the oracle's hash too.
"""
import os
import re
import shutil
import signal
import subprocess
import sys
import time

import h5py
import numpy as np

ICETANK, WORK = sys.argv[1], sys.argv[2]
STEPS = "3000"
failures = []


def check(ok, what):
    print(("ok: " if ok else "FAIL: ") + what, flush=True)
    if not ok:
        failures.append(what)


def state_hash(text):
    m = re.search(r"state hash: (0x[0-9a-f]+)", text)
    return m.group(1) if m else None


def run(*args):
    p = subprocess.run([ICETANK, "run", *args], capture_output=True, text=True, timeout=600)
    return p.returncode, p.stdout + p.stderr


def start(out, *extra):
    return subprocess.Popen([ICETANK, "run", "default", "--steps", STEPS, "--out", out, "--threads", "2",
                             "--quiet", *extra], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)


def steps_in(path):
    """Rows of /timeseries/step of a result that may be being written (None while it cannot be read)."""
    try:
        with h5py.File(path, "r") as f:
            return int(f["/timeseries/step"].shape[0])
    except (OSError, KeyError):
        return None


def wait_for(predicate, seconds, what):
    end = time.time() + seconds
    while time.time() < end:
        if predicate():
            return True
        time.sleep(0.02)
    check(False, "timed out waiting for " + what)
    return False


def same_results(a_dir, b_dir, label):
    with h5py.File(os.path.join(a_dir, "result.h5"), "r") as a, h5py.File(os.path.join(b_dir, "result.h5"), "r") as b:
        step = b["/timeseries/step"][:]
        check(np.array_equal(step, np.arange(1, int(STEPS) + 1)), label + ": every step exactly once")
        for group in ("/timeseries", "/counters", "/events/fracture"):
            for name in a[group]:
                check(np.array_equal(a[group][name][:], b[group][name][:]), f"{label}: {group}/{name} identical")
        check(sorted(a["/snapshots"]) == sorted(b["/snapshots"]), label + ": the same snapshots")
        check(b["/summary"].attrs["status"] == "completed", label + ": summary says completed")


shutil.rmtree(WORK, ignore_errors=True)   # a result left by an earlier run would be read as this run's
os.makedirs(WORK)
whole, killed, termed = (os.path.join(WORK, d) for d in ("whole", "killed", "termed"))

# 1. The oracle.
rc, out = run("default", "--steps", STEPS, "--out", whole, "--threads", "2", "--quiet", "--checkpoint-every", "0")
oracle = state_hash(out)
check(rc == 0 and oracle is not None, "uninterrupted run ends with a state hash")

# 2. SIGKILL after the second checkpoint, with live reading on the way.
ckpt = os.path.join(killed, "checkpoint.ckpt")
result = os.path.join(killed, "result.h5")
p = start(killed, "--checkpoint-every-sim", "5")
first = None
if wait_for(lambda: (steps_in(result) or 0) > 0, 60, "the running result to hold steps"):
    first = steps_in(result)
    wait_for(lambda: (steps_in(result) or 0) > first, 60, "the running result to grow")
    second = steps_in(result)
    check(second is not None and second > first, f"a reader sees the running result grow ({first} -> {second} steps)")
wait_for(lambda: os.path.exists(ckpt) and (steps_in(result) or 0) > 1000, 120, "the second checkpoint")
p.send_signal(signal.SIGKILL)
p.wait()
check(p.returncode == -signal.SIGKILL, "the run was killed by SIGKILL")
after_kill = steps_in(result)
check(after_kill is not None and 1000 < after_kill < int(STEPS), f"the killed run's result opens ({after_kill} steps)")
rc, out = run("--restart", ckpt, "--threads", "1", "--quiet")
check(rc == 0, "restart after SIGKILL exits 0")
m = re.search(r"restarted from .* at step (\d+)", out)
check(m is not None and int(m.group(1)) >= 1000 and int(m.group(1)) % 500 == 0,
      "restart continues from the last checkpoint before the kill (step %s)" % (m.group(1) if m else "?"))
check(state_hash(out) == oracle, f"restart (1 thread) ends with the oracle's hash ({state_hash(out)} vs {oracle})")
same_results(whole, killed, "after SIGKILL")

# 3. SIGTERM and SIGINT write a checkpoint and exit 128 + signal.
for sig, code, out_dir in ((signal.SIGTERM, 143, termed), (signal.SIGINT, 130, os.path.join(WORK, "interrupted"))):
    p = start(out_dir)
    r = os.path.join(out_dir, "result.h5")
    wait_for(lambda: (steps_in(r) or 0) > 300, 60, "steps before " + sig.name)
    p.send_signal(sig)
    text = p.communicate(timeout=120)[0]
    check(p.returncode == code, f"{sig.name} ends the run with exit status {code} (got {p.returncode})")
    check("checkpoint " in text and os.path.exists(os.path.join(out_dir, "checkpoint.ckpt")),
          sig.name + " writes a checkpoint and says so")
rc, out = run("--restart", os.path.join(termed, "checkpoint.ckpt"), "--quiet")
check(rc == 0 and state_hash(out) == oracle, "the SIGTERM'd run restarted ends with the oracle's hash")
same_results(whole, termed, "after SIGTERM")

print(f"{len(failures)} failure(s)")
sys.exit(1 if failures else 0)
