<?xml version="1.0"?>
<!--
  level_icebreaker — an icebreaker (built-in "ship" hull, 100 x 20 x 7 m, stem angle 25 deg, waterline entrance
  half-angle 30 deg) running free into level ice 0.8 m thick under constant thrust. The mean resistance over
  the steady part is compared with the Lindqvist (1989) formula of PHYSICS.md §4 in docs/validation.md, over
  several thicknesses and speeds (vary <thickness_m> and <thrust_force_N>, or use a sweep).
-->
<scenario>
  <description>Icebreaker running free in level ice</description>
  <simulation>
    <time_step_s>0.02</time_step_s>
    <duration_s>60</duration_s>
    <seed>19</seed>
  </simulation>
  <scene>
    <vessel>
      <builtin_hull type="ship" length_m="100" beam_m="20" draft_m="7" depth_m="12" stem_angle_deg="25"
                    entrance_half_angle_deg="30"/>
      <initial_position_m x="60" y="0" z="-1"/>
      <initial_velocity_mps x="2" y="0" z="0"/>
    </vessel>
    <tank>
      <length_m>600</length_m>
      <width_m>80</width_m>
      <depth_m>40</depth_m>
    </tank>
    <ice>
      <thickness_m>0.8</thickness_m>
      <flexural_strength_Pa>500000</flexural_strength_Pa>
      <compressive_strength_Pa>2000000</compressive_strength_Pa>
      <youngs_modulus_Pa>5e9</youngs_modulus_Pa>
      <!-- full scale: the paper's model-scale fracture thresholds scaled by 40 -->
      <geometric_scale>40</geometric_scale>
    </ice>
    <contact>
      <ice_structure><static_friction>0.1</static_friction><kinetic_friction>0.1</kinetic_friction></ice_structure>
    </contact>
    <ice_field kind="level">
      <x_min_m>115</x_min_m>
      <x_max_m>590</x_max_m>
      <y_min_m>-39</y_min_m>
      <y_max_m>39</y_max_m>
    </ice_field>
    <simulation_type kind="free_running">
      <thrust_force_N x="1.5e6" y="0" z="0"/>
    </simulation_type>
  </scene>
  <output>
    <directory>icetank-out/level_icebreaker</directory>
    <snapshot_interval_steps>50</snapshot_interval_steps>
  </output>
</scenario>
