<?xml version="1.0"?>
<!-- Six runs of tiny_dp.xml zipped together: drift directions 0/90/180 deg at 0.2 and 0.4 m/s; run 4 gets a
     negative ice thickness, which the scenario reader rejects, so it must fail alone. -->
<sweep>
  <base>default</base>
  <parameter kind="value" name="drift_speed_mps">
    <values>0.2 0.2 0.2 0.4 0.4 0.4</values>
  </parameter>
  <parameter kind="direction" name="drift_direction_deg" speed="drift_speed_mps">
    <values>0 90 180 0 90 180</values>
  </parameter>
  <parameter path="scene/ice/thickness_m">
    <values>0.05 0.05 0.05 0.05 -0.05 0.05</values>
  </parameter>
  <combine>zip</combine>
  <seed rule="base_plus_index" base="10"/>
  <steps>25</steps>
  <threads_per_run>1</threads_per_run>
  <percentile>95</percentile>
</sweep>
