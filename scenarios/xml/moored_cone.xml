<?xml version="1.0"?>
<!--
  moored_cone — a moored conical platform (Kulluk-like downward-breaking cone, waterline radius 35 m, built-in
  "cone" hull) held by a spread of 4 catenary lines in managed ice drifting at 0.4 m/s: 80 % concentration,
  floes 10-40 m, 1.2 m thick. The mooring load goes through the external-load path and is written to the
  mooring channel; the ice load to the contact-load channel.
-->
<scenario>
  <description>Moored conical platform in drifting managed ice</description>
  <simulation>
    <time_step_s>0.05</time_step_s>
    <duration_s>100</duration_s>
    <seed>3</seed>
  </simulation>
  <scene>
    <vessel>
      <builtin_hull type="cone" waterline_radius_m="35" cone_angle_deg="45" draft_m="11" depth_m="18"/>
      <initial_position_m x="500" y="0" z="-2"/>
    </vessel>
    <tank>
      <length_m>800</length_m>
      <width_m>400</width_m>
      <depth_m>60</depth_m>
    </tank>
    <ice>
      <thickness_m>1.2</thickness_m>
      <flexural_strength_Pa>500000</flexural_strength_Pa>
      <compressive_strength_Pa>2000000</compressive_strength_Pa>
      <!-- full scale: the paper's model-scale fracture thresholds scaled by 40 -->
      <geometric_scale>40</geometric_scale>
    </ice>
    <fluid>
      <current_mps x="0.4" y="0" z="0"/>
      <ice_initial_velocity_mps x="0.4" y="0" z="0"/>
    </fluid>
    <ice_field kind="dense">
      <x_min_m>60</x_min_m>
      <x_max_m>440</x_max_m>
      <y_min_m>-190</y_min_m>
      <y_max_m>190</y_max_m>
      <concentration>0.8</concentration>
      <seed>9</seed>
      <d_min_m>10</d_min_m>
      <d_max_m>40</d_max_m>
      <margin_b_m>2</margin_b_m>
    </ice_field>
    <simulation_type kind="moored">
      <mooring>
        <line>
          <anchor_m x="900" y="0" z="-60"/>
          <fairlead_body_m x="30" y="0" z="-5"/>
          <model>catenary</model>
          <weight_per_length_Npm>1500</weight_per_length_Npm>
          <length_m>420</length_m>
        </line>
        <line>
          <anchor_m x="100" y="0" z="-60"/>
          <fairlead_body_m x="-30" y="0" z="-5"/>
          <model>catenary</model>
          <weight_per_length_Npm>1500</weight_per_length_Npm>
          <length_m>420</length_m>
        </line>
        <line>
          <anchor_m x="500" y="400" z="-60"/>
          <fairlead_body_m x="0" y="30" z="-5"/>
          <model>catenary</model>
          <weight_per_length_Npm>1500</weight_per_length_Npm>
          <length_m>420</length_m>
        </line>
        <line>
          <anchor_m x="500" y="-400" z="-60"/>
          <fairlead_body_m x="0" y="-30" z="-5"/>
          <model>catenary</model>
          <weight_per_length_Npm>1500</weight_per_length_Npm>
          <length_m>420</length_m>
        </line>
      </mooring>
    </simulation_type>
  </scene>
  <output>
    <directory>icetank-out/moored_cone</directory>
    <snapshot_interval_steps>40</snapshot_interval_steps>
  </output>
</scenario>
