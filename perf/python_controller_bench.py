#!/usr/bin/python3
"""Overhead of a controller written in Python (issue 18) on a 50 000-floe DP scene, side by side with the
built-in C++ DP controller in the same process.

usage: PYTHONPATH=build/apps/python /usr/bin/python3 perf/python_controller_bench.py [--steps N] [--reps R]

Scene: dp_fullscale with its drifting field made of 2-5 m floes over 460 x 1080 m (about 5*10^4 floes).
Variants, each from a fresh Simulation, WARM steps untimed, then N timed steps, R alternating repetitions:
  cpp     the scenario's built-in DpController (C++)
  python  the same PID law in Python (numpy), called once per step through the bridged VesselController
  const   a Python controller that returns a constant (the pure cost of the call and its argument dict)
Prints one machine-readable line per variant and the per-step overhead against `cpp` (median of the reps).
Wall times on a shared machine cannot resolve tens of microseconds in a 30-50 ms step; the figure in
perf/RESULTS.md counts instructions instead: each variant alone (--only V --steps 10 --reps 1) under
valgrind --tool=callgrind --collect-atstart=no --toggle-collect='icetank::Simulation::step()'.
"""
import argparse
import math
import statistics
import time

import numpy as np

import icetank

p = argparse.ArgumentParser()
p.add_argument("--steps", type=int, default=200)
p.add_argument("--reps", type=int, default=3)
p.add_argument("--only", choices=["cpp", "python", "const"], help="one variant (for callgrind, see perf/RESULTS.md)")
args = p.parse_args()
WARM = 10

OVERRIDES = {"scene/tank/width_m": 1100, "scene/ice_field/y_min_m": -540, "scene/ice_field/y_max_m": 540,
             "scene/ice_field/d_min_m": 2, "scene/ice_field/d_max_m": 5}
scenario = icetank.load_scenario("dp_fullscale", OVERRIDES)
setpoint = np.array([700.0, 0.0, 0.0])
kp, ki, kd = np.array([2e6, 2e6, 2e9]), np.array([2e4, 2e4, 2e7]), np.array([4e7, 4e7, 4e10])
limit = np.array([3e6, 2e6, 2e8])


def make_pid():
    integral = np.zeros(3)

    def pid(m):
        nonlocal integral
        yaw = m["rpy_rad"][2]
        c, s = math.cos(yaw), math.sin(yaw)
        e = setpoint[:2] - m["position_m"][:2]
        err = np.array([c * e[0] + s * e[1], -s * e[0] + c * e[1], math.remainder(setpoint[2] - yaw, 2 * math.pi)])
        v = m["velocity_mps"]
        derr = -np.array([c * v[0] + s * v[1], -s * v[0] + c * v[1], m["angular_velocity_radps"][2]])
        integral += m["dt_s"] * err
        return tuple(np.clip(kp * err + ki * integral + kd * derr, -limit, limit))
    return pid


def timed(variant):
    sim = icetank.Simulation(scenario, steps=WARM + args.steps)
    if variant == "python":
        sim.set_controller(make_pid())
    elif variant == "const":
        sim.set_controller(lambda m: (0.0, 0.0, 0.0))
    sim.step(WARM)
    t0 = time.perf_counter()
    sim.step(args.steps)
    dt = (time.perf_counter() - t0) / args.steps
    return dt, sim.floes["id"].shape[0]


times = {v: [] for v in (["cpp", "python", "const"] if not args.only else [args.only])}
floes = 0
for _ in range(args.reps):
    for v in times:
        dt, floes = timed(v)
        times[v].append(dt)
med = {v: statistics.median(t) for v, t in times.items()}
print(f"# {floes} floes, {icetank.threads()} thread(s), {args.steps} steps x {args.reps} reps, {icetank.execution_space()}")
for v, t in med.items():
    base = med.get("cpp", t)
    print(f"python_controller_bench variant={v} floes={floes} ms_per_step={1e3 * t:.3f} "
          f"ratio_to_cpp={t / base:.4f} overhead_us_per_step={1e6 * (t - base):.1f}")
