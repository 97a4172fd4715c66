<?xml version="1.0"?>
<!--
  field_100k — a large full-scale field of about 10^5 floes for performance work: floes 5-25 m, 1 m thick,
  85 % concentration, over a 4.5 x 4.5 km region, no vessel (pure floe-floe dynamics under a 0.3 m/s current
  that turns slowly). perf/step_bench runs it for a few steps; `icetank run field_100k --steps 20` too.
-->
<scenario>
  <description>Full-scale field of 10^5 floes (performance)</description>
  <simulation>
    <time_step_s>0.05</time_step_s>
    <steps>200</steps>
    <seed>100000</seed>
  </simulation>
  <scene>
    <tank>
      <length_m>4600</length_m>
      <width_m>4600</width_m>
      <depth_m>50</depth_m>
    </tank>
    <ice>
      <thickness_m>1.0</thickness_m>
    </ice>
    <fluid>
      <current_mps x="0.3" y="0.1" z="0"/>
      <current_turn_rate_radps>0.0005</current_turn_rate_radps>
    </fluid>
    <ice_field kind="dense">
      <x_min_m>50</x_min_m>
      <x_max_m>4550</x_max_m>
      <y_min_m>-2250</y_min_m>
      <y_max_m>2250</y_max_m>
      <concentration>0.85</concentration>
      <seed>1</seed>
      <d_min_m>5</d_min_m>
      <d_max_m>25</d_max_m>
      <margin_b_m>5</margin_b_m>
    </ice_field>
  </scene>
  <output>
    <directory>icetank-out/field_100k</directory>
    <snapshot_interval_steps>50</snapshot_interval_steps>
  </output>
</scenario>
