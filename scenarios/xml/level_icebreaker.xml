<?xml version="1.0"?>
<!--
  level_icebreaker — an icebreaker (built-in "ship" hull, 100 x 20 x 7 m, stem angle 25 deg, waterline entrance
  half-angle 30 deg) towed by the carriage at a constant 2 m/s into level ice 0.8 m thick. Towing (Sec. 4.2)
  holds the speed, so the mean ice load on the hull over the steady part is the level-ice resistance; it is
  compared with the Lindqvist (1989) formula of PHYSICS.md §4 in docs/validation.md over several thicknesses
  and speeds (scenarios/sweeps/lindqvist.xml, tools/validate_lindqvist.sh).

  The waterline stem is 54.6 m ahead of the centre of mass, so the bow meets the ice edge (x = 120 m) after
  5.4 m; 78 s at 2 m/s take the bow 150 m = 1.5 L into the ice. The validation sweep (scenarios/sweeps/
  lindqvist.xml) runs its own durations, to 1.25 L: its steady window is 1.0 .. 1.25 L (docs/validation.md). Angular drag: the default quadratic "viscous" model (Sec. 5.3.1,
  second option; C_a = 0.1), written out so that the validated set-up does not move with a default. This
  file used Catto's model while the drag was explicit: with the explicit viscous torque, small wedges
  (< 1 m^2 at h = 0.5 m) spinning against the hull made every 0.5 m run diverge within 17 s; with the
  linearly implicit drag they run to the end (docs/validation.md, "Stability"). Crushing: the default
  contact-area model (docs/crushing.md), also written out.
-->
<scenario>
  <description>Icebreaker towed at constant speed through level ice (Lindqvist comparison)</description>
  <simulation>
    <time_step_s>0.02</time_step_s>
    <duration_s>78</duration_s>
    <seed>19</seed>
  </simulation>
  <scene>
    <vessel>
      <builtin_hull type="ship" length_m="100" beam_m="20" draft_m="7" depth_m="12" stem_angle_deg="25"
                    entrance_half_angle_deg="30"/>
      <initial_position_m x="60" y="0" z="-1"/>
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
      <crushing_area_model>contact</crushing_area_model>
    </ice>
    <fluid>
      <angular_drag_model>viscous</angular_drag_model>
      <angular_drag_coefficient>0.1</angular_drag_coefficient>
    </fluid>
    <contact>
      <ice_structure><static_friction>0.1</static_friction><kinetic_friction>0.1</kinetic_friction></ice_structure>
    </contact>
    <ice_field kind="level">
      <x_min_m>120</x_min_m>
      <x_max_m>590</x_max_m>
      <y_min_m>-39</y_min_m>
      <y_max_m>39</y_max_m>
    </ice_field>
    <simulation_type kind="towing">
      <towing><speed_mps>2</speed_mps></towing>
    </simulation_type>
  </scene>
  <output>
    <directory>icetank-out/level_icebreaker</directory>
    <snapshot_interval_steps>250</snapshot_interval_steps>
  </output>
</scenario>
