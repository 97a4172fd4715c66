<?xml version="1.0"?>
<!-- tiny_dp: the base scenario of the sweep tests (tests/apps/test_sweep.sh). A 2 m box barge on DP with a
     handful of floes just ahead of its bow; 30 steps of 0.02 s, so one run takes well under a second. -->
<scenario>
  <simulation>
    <time_step_s>0.02</time_step_s>
    <steps>30</steps>
    <seed>3</seed>
  </simulation>
  <scene>
    <vessel>
      <builtin_hull type="box" length_m="2" beam_m="0.6" draft_m="0.15" depth_m="0.3"/>
      <initial_position_m x="5" y="0" z="0"/>
    </vessel>
    <tank>
      <length_m>12</length_m>
      <width_m>6</width_m>
      <depth_m>2</depth_m>
    </tank>
    <ice>
      <thickness_m>0.05</thickness_m>
      <flexural_strength_Pa>30000</flexural_strength_Pa>
      <compressive_strength_Pa>60000</compressive_strength_Pa>
      <youngs_modulus_Pa>6e7</youngs_modulus_Pa>
      <geometric_scale>0.05</geometric_scale>
    </ice>
    <fluid>
      <density_kgpm3>1000</density_kgpm3>
      <current_mps x="-0.3" y="0" z="0"/>
      <ice_initial_velocity_mps x="-0.3" y="0" z="0"/>
    </fluid>
    <ice_field kind="grid">
      <x_min_m>6.05</x_min_m>
      <x_max_m>7.6</x_max_m>
      <y_min_m>-0.8</y_min_m>
      <y_max_m>0.8</y_max_m>
      <concentration>0.6</concentration>
      <seed>5</seed>
      <d_min_m>0.3</d_min_m>
      <d_max_m>0.5</d_max_m>
      <margin_b_m>0.02</margin_b_m>
    </ice_field>
    <simulation_type kind="dp">
      <dp>
        <setpoint x_m="5" y_m="0" heading_rad="0"/>
        <kp surge="2000" sway="2000" yaw="2000"/>
        <ki surge="10" sway="10" yaw="10"/>
        <kd surge="2000" sway="2000" yaw="1000"/>
        <max_thrust surge_N="400" sway_N="300" yaw_Nm="200"/>
        <reference_filter_period_s>5</reference_filter_period_s>
      </dp>
    </simulation_type>
  </scene>
  <output>
    <directory>icetank-out/tiny_dp</directory>
    <csv_file></csv_file>
    <snapshot_interval_steps>0</snapshot_interval_steps>
  </output>
</scenario>
