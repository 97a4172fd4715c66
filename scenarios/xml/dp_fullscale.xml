<?xml version="1.0"?>
<!--
  dp_fullscale — a full-scale drillship (228 x 42 x 12 m, built-in "ship" hull) on dynamic positioning in
  drifting managed ice: 90 % concentration, floes 5-30 m, 1.5 m thick, drifting at 0.5 m/s against the bow
  and turning slowly (curvilinear drift). The built-in DP controller (PID with reference filter and thrust
  limits per DOF) holds the start position and heading; the thrust it applies is the thruster channel.
-->
<scenario>
  <description>Full-scale DP drillship in drifting managed ice (90 %)</description>
  <simulation>
    <time_step_s>0.05</time_step_s>
    <duration_s>120</duration_s>
    <seed>11</seed>
  </simulation>
  <scene>
    <vessel>
      <builtin_hull type="ship" length_m="228" beam_m="42" draft_m="12" depth_m="19" stem_angle_deg="30"
                    entrance_half_angle_deg="35"/>
      <initial_position_m x="700" y="0" z="-2"/>
    </vessel>
    <tank>
      <length_m>1000</length_m>
      <width_m>400</width_m>
      <depth_m>60</depth_m>
    </tank>
    <ice>
      <thickness_m>1.5</thickness_m>
      <flexural_strength_Pa>500000</flexural_strength_Pa>
      <compressive_strength_Pa>2000000</compressive_strength_Pa>
      <youngs_modulus_Pa>5e9</youngs_modulus_Pa>
      <!-- full scale: the paper's model-scale fracture thresholds scaled by 40 -->
      <geometric_scale>40</geometric_scale>
    </ice>
    <fluid>
      <current_mps x="0.5" y="0" z="0"/>
      <current_turn_rate_radps>0.001</current_turn_rate_radps>
      <ice_initial_velocity_mps x="0.5" y="0" z="0"/>
    </fluid>
    <ice_field kind="dense">
      <x_min_m>100</x_min_m>
      <x_max_m>560</x_max_m>
      <y_min_m>-190</y_min_m>
      <y_max_m>190</y_max_m>
      <concentration>0.9</concentration>
      <seed>5</seed>
      <d_min_m>5</d_min_m>
      <d_max_m>30</d_max_m>
      <margin_b_m>2</margin_b_m>
    </ice_field>
    <simulation_type kind="dp">
      <dp>
        <setpoint x_m="700" y_m="0" heading_rad="0"/>
        <kp surge="2e6" sway="2e6" yaw="2e9"/>
        <ki surge="2e4" sway="2e4" yaw="2e7"/>
        <kd surge="4e7" sway="4e7" yaw="4e10"/>
        <max_thrust surge_N="3e6" sway_N="2e6" yaw_Nm="2e8"/>
        <reference_filter_period_s>60</reference_filter_period_s>
      </dp>
    </simulation_type>
  </scene>
  <output>
    <directory>icetank-out/dp_fullscale</directory>
    <snapshot_interval_steps>40</snapshot_interval_steps>
  </output>
</scenario>
