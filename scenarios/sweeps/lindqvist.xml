<?xml version="1.0"?>
<!-- Level-ice resistance against Lindqvist (1989) and Riska et al. (1997), docs/validation.md: the towed
     icebreaker of scenarios/xml/level_icebreaker.xml at 3 thicknesses x 3 speeds x 3 seeds (runs 0..26,
     zipped: runs 9 s + k are case k with seed 19 + s). Each speed gets its own duration: the bow always
     travels at least 125 m = 1.25 L into the ice, plus the 5.4 m approach (the steady window is 1.0 .. 1.25 L,
     docs/validation.md "Steady window"). The seed draws the crushing factor gamma of
     every patch and the wedge count of every break (docs/crushing.md, docs/fracture.md), so each seed breaks
     the sheet differently. No floe snapshots (the script needs only the time series).
     Run:  tools/validate_lindqvist.sh   (or: icetank sweep scenarios/sweeps/lindqvist.xml --out DIR --jobs 2) -->
<sweep>
  <base>../xml/level_icebreaker.xml</base>
  <parameter path="scene/ice/thickness_m">
    <values>0.5 0.5 0.5 0.8 0.8 0.8 1.1 1.1 1.1
              0.5 0.5 0.5 0.8 0.8 0.8 1.1 1.1 1.1
              0.5 0.5 0.5 0.8 0.8 0.8 1.1 1.1 1.1</values>
  </parameter>
  <parameter path="scene/simulation_type/towing/speed_mps">
    <values>1 2 3 1 2 3 1 2 3
              1 2 3 1 2 3 1 2 3
              1 2 3 1 2 3 1 2 3</values>
  </parameter>
  <parameter path="simulation/duration_s">
    <values>131 66 44 131 66 44 131 66 44
              131 66 44 131 66 44 131 66 44
              131 66 44 131 66 44 131 66 44</values>
  </parameter>
  <parameter path="simulation/seed">
    <values>19 19 19 19 19 19 19 19 19
              20 20 20 20 20 20 20 20 20
              21 21 21 21 21 21 21 21 21</values>
  </parameter>
  <parameter path="output/snapshot_interval_steps">
    <values>0 0 0 0 0 0 0 0 0
              0 0 0 0 0 0 0 0 0
              0 0 0 0 0 0 0 0 0</values>
  </parameter>
  <combine>zip</combine>
  <threads_per_run>1</threads_per_run>
</sweep>
