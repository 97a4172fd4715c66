#!/usr/bin/python3
"""The Python module `icetank` (issue 18), with Debian's python3 and numpy.

usage: test_python_module.py ICETANK_BINARY   (the module is found through PYTHONPATH, set by CTest)

Oracles: the command line's state hash for the same scenario (determinism across the two front ends); the
C++ DP test's tolerances for a PID written in Python (test_simulation_types: within 1 % of the length and
1 degree after 600 s under a current); the floe buffers against their own invariants (offsets, unit
quaternions) and against the mass of a prism (rho * area * h); error paths against the documented messages.
"""
import math
import re
import subprocess
import sys

import numpy as np

import icetank

ICETANK = sys.argv[1]
failures = []


def check(ok, what):
    print(("ok: " if ok else "FAIL: ") + what, flush=True)
    if not ok:
        failures.append(what)


# ---- the same bits as `icetank run` ----
cli = subprocess.run([ICETANK, "run", "default", "--steps", "100", "--quiet", "--out", "py_cli_out"],
                     capture_output=True, text=True, check=True).stdout
cli_hash = int(re.search(r"state hash: 0x([0-9a-f]+)", cli).group(1), 16)
sim = icetank.Simulation(icetank.load_scenario("default"), steps=100)
sim.run()
check(sim.steps_done == 100 and abs(sim.time_s - 1.0) < 1e-9, "100 steps of 0.01 s run to t = 1 s")
check(sim.state_hash == cli_hash, f"the default scenario from Python ends with the CLI's hash ({sim.state_hash:#x})")

# ---- numpy views: shapes, dtypes, read-only, and what they hold ----
f = sim.floes
n = f["id"].shape[0]
check(n > 200, f"{n} floes")
shapes = {k: v.shape for k, v in f.items()}
check(shapes["position_m"] == (n, 3) and shapes["orientation_xyzw"] == (n, 4) and shapes["velocity_mps"] == (n, 3)
      and shapes["angular_velocity_radps"] == (n, 3) and shapes["thickness_m"] == (n,)
      and shapes["vertex_offset"] == (n + 1,) and shapes["vertices_m"][1] == 2, "view shapes")
check(f["position_m"].dtype == np.float64 and f["id"].dtype == np.uint64 and f["vertex_offset"].dtype == np.uint32
      and f["generation"].dtype == np.uint16, "view dtypes")
check(all(not v.flags.writeable for v in f.values()), "every view is read-only")
try:
    f["position_m"][0, 0] = 1.0
    check(False, "writing into a view raises")
except ValueError:
    check(True, "writing into a view raises ValueError")
check(np.allclose(np.linalg.norm(f["orientation_xyzw"], axis=1), 1.0, atol=1e-12), "orientations are unit quaternions")
off = f["vertex_offset"]
check(off[0] == 0 and np.all(np.diff(off.astype(np.int64)) >= 3) and off[-1] == f["vertices_m"].shape[0],
      "vertex offsets: from 0, at least 3 vertices per floe, ending at the vertex count")
# Mass of each floe against rho_i * area * h (prisms; the default ice density 900 kg/m^3).
check(np.allclose(f["mass_kg"], 900.0 * f["area_m2"] * f["thickness_m"], rtol=1e-9), "mass = rho * A * h per floe")
# The polygon area of floe 0 from its outline (shoelace) equals its stored area.
v = f["vertices_m"][off[0]:off[1]]
shoelace = 0.5 * np.sum(v[:, 0] * np.roll(v[:, 1], -1) - np.roll(v[:, 0], -1) * v[:, 1])
check(abs(shoelace - f["area_m2"][0]) < 1e-9 * f["area_m2"][0], "outline of floe 0 encloses its area (CCW)")
loads = sim.loads
check(loads["contact_force_N"].shape == (3,) and loads["solver_iterations"] >= 0 and "solver_residual_mps" in loads,
      "loads of the last step with the solver's figures")
check(sim.vessel["position_m"].shape == (3,) and sim.vessel["mass_kg"] > 1000, "vessel state")

# ---- a PID written in Python holds position under a current (the C++ DP test's case and tolerances) ----
BOX = """<scenario><simulation><time_step_s>0.1</time_step_s><steps>6000</steps></simulation>
<scene>
  <vessel><builtin_hull type="box" length_m="100" beam_m="20" draft_m="8" depth_m="14"/>
          <initial_position_m x="500" y="0" z="-1"/></vessel>
  <tank><length_m>4000</length_m><width_m>400</width_m><depth_m>40</depth_m></tank>
  <ice><breakable>false</breakable></ice>
  <fluid><current_mps x="0.3" y="0.15" z="0"/></fluid>
</scene></scenario>"""
KP, KD, KI = np.array([4.1e4, 4.1e4, 3.5e7]), np.array([1.5e6, 1.5e6, 1.3e9]), np.array([2e2, 2e2, 1.7e5])
LIMIT = np.array([2e6, 2e6, 2e9])
SETPOINT = np.array([500.0, 0.0, 0.0])
integral = np.zeros(3)


def pid(m):
    """Vessel-frame PID on (x, y, heading); returns (surge_N, sway_N, yaw_Nm)."""
    global integral
    yaw = m["rpy_rad"][2]
    c, s = math.cos(yaw), math.sin(yaw)
    e = SETPOINT[:2] - m["position_m"][:2]
    err = np.array([c * e[0] + s * e[1], -s * e[0] + c * e[1], math.remainder(SETPOINT[2] - yaw, 2 * math.pi)])
    vel = m["velocity_mps"]
    derr = -np.array([c * vel[0] + s * vel[1], -s * vel[0] + c * vel[1], m["angular_velocity_radps"][2]])
    integral += m["dt_s"] * err
    return tuple(np.clip(KP * err + KI * integral + KD * derr, -LIMIT, LIMIT))


dp = icetank.Simulation(icetank.Scenario.from_xml(BOX))
dp.set_controller(pid)
calls = []
dp.run(progress=lambda step, total: calls.append(step))
end = dp.vessel
check(len(calls) == 6000 and calls[-1] == 6000, "progress is called after every step")
check(math.hypot(end["position_m"][0] - 500, end["position_m"][1]) < 0.01 * 100,
      f"Python PID holds position within 1 % of the length ({end['position_m'][:2]})")
check(abs(end["rpy_rad"][2]) < math.pi / 180, f"Python PID holds heading within 1 degree ({end['rpy_rad'][2]:.2e} rad)")
check(dp.loads["thrust_force_N"][0] < 0, "the thrusters push against the current")

# ---- errors ----
try:
    icetank.load_scenario("default", {"scene/ice/thickness_m": -0.1})
    check(False, "a negative thickness raises ScenarioError")
except icetank.ScenarioError as e:
    check(e.element == "/scenario/scene/ice/thickness_m" and e.file == "builtin:default" and "> 0" in str(e),
          f"ScenarioError names file, element and the range: {e}")
try:
    icetank.load_scenario("default", {"scene/ice/thicknes_m": 1})
    check(False, "a misspelt override raises ScenarioError")
except icetank.ScenarioError as e:
    check("thicknes_m" in str(e), f"a misspelt element is named: {e.element}")
try:
    icetank.load_scenario("/nonexistent/scenario.xml")
    check(False, "a missing file raises ScenarioError")
except icetank.ScenarioError as e:
    check(e.file == "/nonexistent/scenario.xml", "a missing file is named")
check(issubclass(icetank.ScenarioError, ValueError) and issubclass(icetank.DivergenceError, RuntimeError),
      "exception classes derive from ValueError / RuntimeError")


def bad_controller(m):
    return (1.0, 2.0)


s2 = icetank.Simulation(icetank.Scenario.from_xml(BOX), steps=5)
s2.set_controller(bad_controller)
try:
    s2.step()
    check(False, "a controller returning two numbers raises")
except ValueError as e:
    check("surge_N, sway_N, yaw_Nm" in str(e), f"a wrong controller return value is explained: {e}")
# Blow-up: a vessel pushed with 1e15 N runs past the divergence guard's speed limit.
s3 = icetank.Simulation(icetank.Scenario.from_xml(BOX), steps=50)
s3.set_thrust(surge_N=1e15)
try:
    s3.run()
    check(False, "a run that blows up raises DivergenceError")
except icetank.DivergenceError as e:
    check("diverged" in str(e), f"DivergenceError: {str(e)[:80]}...")

print(f"{len(failures)} failure(s)")
sys.exit(1 if failures else 0)
