<?xml version="1.0"?>
<!-- Stability of the viscous angular drag (docs/validation.md, "Stability"): the towed icebreaker of
     level_icebreaker.xml at 2 m/s in 0.5 m ice, 30 s (past the 17 s by which every such run with the explicit
     viscous drag had diverged), at the settings that diverged then: 10 and 30 solver iterations at
     dt = 0.02 s, and dt = 0.01 s; run 3 repeats run 0 with Catto's model. Runs 0 and 3 write floe snapshots
     every 5 steps for the largest floe angular speed. About 50 s at one thread.
     Run:  icetank sweep scenarios/sweeps/viscous_stability.xml --out DIR --jobs 1
           tools/validate_lindqvist.py DIR --spin -->
<sweep>
  <base>../xml/level_icebreaker.xml</base>
  <parameter path="scene/ice/thickness_m">
    <values>0.5 0.5 0.5 0.5</values>
  </parameter>
  <parameter path="simulation/solver_iterations">
    <values>10 30 20 10</values>
  </parameter>
  <parameter path="simulation/time_step_s">
    <values>0.02 0.02 0.01 0.02</values>
  </parameter>
  <parameter path="scene/fluid/angular_drag_model">
    <values>viscous viscous viscous catto</values>
  </parameter>
  <parameter path="simulation/duration_s">
    <values>30 30 30 30</values>
  </parameter>
  <parameter path="output/snapshot_interval_steps">
    <values>5 0 0 5</values>
  </parameter>
  <combine>zip</combine>
  <threads_per_run>1</threads_per_run>
</sweep>
