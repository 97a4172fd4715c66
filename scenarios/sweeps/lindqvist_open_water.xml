<?xml version="1.0"?>
<!-- Open-water resistance of the towed icebreaker of scenarios/xml/level_icebreaker.xml at the speeds of
     lindqvist.xml (no ice field): the towing force in open water, which tools/validate_lindqvist.py subtracts
     from the towing force in ice (docs/validation.md). The drag law has no memory, so 10 s are steady. -->
<sweep>
  <base>../xml/level_icebreaker.xml</base>
  <parameter path="scene/ice_field@kind">
    <values>none</values>
  </parameter>
  <parameter path="scene/simulation_type/towing/speed_mps">
    <values>1 2 3</values>
  </parameter>
  <parameter path="output/snapshot_interval_steps">
    <values>0</values>
  </parameter>
  <steps>500</steps>
  <threads_per_run>1</threads_per_run>
</sweep>
