<?xml version="1.0"?>
<!-- Dynamic positioning of a built-in hull in a floe field read from a file; free-running thrust is not
     used here (see scenario_free.xml). -->
<scenario>
  <scene>
    <vessel>
      <builtin_hull type="ship" length_m="90" beam_m="20" draft_m="8" depth_m="14"/>
      <initial_position_m x="50" y="0" z="0"/>
    </vessel>
    <tank><length_m>200</length_m><width_m>100</width_m></tank>
    <ice_field kind="file"><floe_file>field.floes</floe_file></ice_field>
    <simulation_type kind="dp">
      <dp>
        <setpoint x_m="50" y_m="1" heading_rad="0.1"/>
        <kp surge="1e5" sway="2e5" yaw="3e7"/>
        <ki surge="10" sway="20" yaw="30"/>
        <kd surge="1e6" sway="2e6" yaw="3e8"/>
        <max_thrust surge_N="1e6" sway_N="5e5" yaw_Nm="1e8"/>
        <reference_filter_period_s>20</reference_filter_period_s>
      </dp>
    </simulation_type>
  </scene>
</scenario>
