#!/usr/bin/python3
"""Overhead of a controller written in Python (issue 18) on a 50 000-floe DP scene, side by side with the
built-in C++ DP controller in the same process.

usage: PYTHONPATH=build/apps/python /usr/bin/python3 perf/python_controller_bench.py [--steps N] [--reps R]

Scene: dp_fullscale with its drifting field made of 2-4.5 m floes over 460 x 1100 m (5.0*10^4 floes).
Variants, each from a fresh Simulation, WARM steps untimed, then N timed steps, R alternating repetitions:
  cpp     the scenario's built-in DpController (C++)
  python  the same PID law in Python (numpy), called once per step through the bridged VesselController
  const   a Python controller that returns a constant (the pure cost of the call and its argument dict)
Prints one machine-readable line per variant and the per-step overhead against `cpp` (median of the reps).

Wall times on a shared machine cannot resolve tens of microseconds inside a 30-50 ms step, and the cost of
the call does not depend on the floes (the controller gets the vessel state only). So the bench also times
the three variants on an open-water box hull (no floes, ~0.1 ms per step), SMALL steps each, alternating,
where the difference is resolved, and states it as a share of the 50 000-floe step.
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

OVERRIDES = {"scene/tank/width_m": 1140, "scene/ice_field/y_min_m": -550, "scene/ice_field/y_max_m": 550,
             "scene/ice_field/d_min_m": 2, "scene/ice_field/d_max_m": 4.5}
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
BOX = """<scenario><simulation><time_step_s>0.1</time_step_s></simulation><scene>
  <vessel><builtin_hull type="box" length_m="100" beam_m="20" draft_m="8" depth_m="14"/>
          <initial_position_m x="500" y="0" z="-1"/></vessel>
  <tank><length_m>4000</length_m><width_m>400</width_m><depth_m>40</depth_m></tank>
  <ice><breakable>false</breakable></ice><fluid><current_mps x="0.3" y="0.15" z="0"/></fluid>
  <simulation_type kind="dp"><dp><setpoint x_m="500" y_m="0" heading_rad="0"/>
    <kp surge="4.1e4" sway="4.1e4" yaw="3.5e7"/><ki surge="2e2" sway="2e2" yaw="1.7e5"/>
    <kd surge="1.5e6" sway="1.5e6" yaw="1.3e9"/></dp></simulation_type>
</scene></scenario>"""
SMALL = 4000
box = icetank.Scenario.from_xml(BOX)


def timed_small(variant):
    sim = icetank.Simulation(box, steps=WARM + SMALL)
    if variant == "python":
        sim.set_controller(make_pid())
    elif variant == "const":
        sim.set_controller(lambda m: (0.0, 0.0, 0.0))
    sim.step(WARM)
    t0 = time.perf_counter()
    sim.step(SMALL)
    return (time.perf_counter() - t0) / SMALL


small = {v: [] for v in times}
for _ in range(max(5, args.reps)):
    for v in small:
        small[v].append(timed_small(v))
small_med = {v: statistics.median(t) for v, t in small.items()}
print(f"# {floes} floes, {icetank.threads()} thread(s), {args.steps} steps x {args.reps} reps, {icetank.execution_space()}")
for v, t in med.items():
    base = med.get("cpp", t)
    print(f"python_controller_bench variant={v} floes={floes} ms_per_step={1e3 * t:.3f} "
          f"ratio_to_cpp={t / base:.4f} overhead_us_per_step={1e6 * (t - base):.1f}")
for v, t in small_med.items():
    base = small_med.get("cpp", t)
    big = med.get("cpp", med[v])
    print(f"python_controller_bench scene=open_water_box variant={v} us_per_step={1e6 * t:.2f} "
          f"overhead_us_per_step={1e6 * (t - base):.2f} "
          f"overhead_share_of_{floes}_floe_step={(t - base) / big:.2e}")
