<?xml version="1.0"?>
<!-- Model sensitivity of the level-ice resistance (docs/validation.md, "What moved the numbers"): three cases
     of lindqvist.xml re-run with the other crushing-area model (docs/crushing.md) or the other angular drag
     model (Sec. 5.3.1), one switch at a time against the validated set-up (contact + viscous, lindqvist.xml):
       run 0: 0.5 m, 2 m/s  contact + catto       run 3: 1.1 m, 3 m/s  paper + catto
       run 1: 0.8 m, 2 m/s  paper + catto         run 4: 1.1 m, 3 m/s  paper + viscous
       run 2: 0.8 m, 2 m/s  contact + catto       run 5: 1.1 m, 3 m/s  contact + catto
     About 4 min at one thread.
     Run:  icetank sweep scenarios/sweeps/lindqvist_models.xml --out DIR --jobs 1
           tools/validate_lindqvist.py DIR -->
<sweep>
  <base>../xml/level_icebreaker.xml</base>
  <parameter path="scene/ice/thickness_m">
    <values>0.5 0.8 0.8 1.1 1.1 1.1</values>
  </parameter>
  <parameter path="scene/simulation_type/towing/speed_mps">
    <values>2 2 2 3 3 3</values>
  </parameter>
  <parameter path="simulation/duration_s">
    <values>78 78 78 52 52 52</values>
  </parameter>
  <parameter path="scene/ice/crushing_area_model">
    <values>contact paper contact paper paper contact</values>
  </parameter>
  <parameter path="scene/fluid/angular_drag_model">
    <values>catto catto catto catto viscous catto</values>
  </parameter>
  <parameter path="output/snapshot_interval_steps">
    <values>0 0 0 0 0 0</values>
  </parameter>
  <combine>zip</combine>
  <threads_per_run>1</threads_per_run>
</sweep>
