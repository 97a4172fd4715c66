<?xml version="1.0"?>
<!--
  default — the README's quick-start case: an oblique towing test of a model-scale drillship in managed ice.

  A 1:40 model of a 228 m drillship with an ice-breaking bow (built-in "ship" hull, 5.7 x 1.05 x 0.3 m at
  model scale) is towed by the carriage at 0.3 m/s along the tank at a 10 degree heading, through a field of
  broken model ice: 75 % concentration, floes 0.5-2 m (20-80 m full scale), 3.75 cm thick (1.5 m full
  scale), model-ice strengths (sigma_f 30 kPa, sigma_c 60 kPa, E 60 MPa). Fracture is on: the bow crushes,
  splits and bends floes. Results: icetank-out/ (result.h5 with the loads, snapshots and fracture events;
  timeseries.csv; result.xmf for ParaView); tools/run-default.sh also draws a picture of the final state.
-->
<scenario>
  <description>Oblique towing of a model-scale drillship in managed ice (75 %), fracture on</description>
  <simulation>
    <time_step_s>0.01</time_step_s>
    <duration_s>30</duration_s>
    <seed>2014</seed>
  </simulation>
  <scene>
    <vessel>
      <builtin_hull type="ship" length_m="228" beam_m="42" draft_m="12" depth_m="19" stem_angle_deg="30"
                    entrance_half_angle_deg="35"/>
      <scale>0.025</scale>
      <initial_position_m x="4.5" y="0" z="-0.05"/>
      <initial_rpy_rad roll="0" pitch="0" yaw="0.1745"/>
    </vessel>
    <tank>
      <length_m>40</length_m>
      <width_m>10</width_m>
      <depth_m>2.5</depth_m>
    </tank>
    <ice>
      <density_kgpm3>900</density_kgpm3>
      <thickness_m>0.0375</thickness_m>
      <flexural_strength_Pa>30000</flexural_strength_Pa>
      <compressive_strength_Pa>60000</compressive_strength_Pa>
      <youngs_modulus_Pa>6e7</youngs_modulus_Pa>
      <poisson_ratio>0.3</poisson_ratio>
      <breakable>true</breakable>
      <!-- the paper's fracture thresholds (flake area, cleaning edge) are model-scale values: scale 1 -->
      <geometric_scale>1</geometric_scale>
    </ice>
    <fluid>
      <density_kgpm3>1000</density_kgpm3>
    </fluid>
    <contact>
      <ice_ice><static_friction>0.3</static_friction><kinetic_friction>0.25</kinetic_friction></ice_ice>
      <ice_structure><static_friction>0.1</static_friction><kinetic_friction>0.08</kinetic_friction></ice_structure>
      <ice_boundary><static_friction>0.3</static_friction><kinetic_friction>0.25</kinetic_friction></ice_boundary>
    </contact>
    <ice_field kind="dense">
      <x_min_m>8</x_min_m>
      <x_max_m>38</x_max_m>
      <y_min_m>-4.8</y_min_m>
      <y_max_m>4.8</y_max_m>
      <concentration>0.75</concentration>
      <seed>7</seed>
      <d_min_m>0.5</d_min_m>
      <d_max_m>2.0</d_max_m>
      <margin_b_m>0.1</margin_b_m>
    </ice_field>
    <simulation_type kind="towing">
      <towing>
        <speed_mps>0.3</speed_mps>
        <distance_m>8</distance_m>
      </towing>
    </simulation_type>
  </scene>
  <output>
    <directory>icetank-out</directory>
    <snapshot_interval_steps>50</snapshot_interval_steps>
  </output>
</scenario>
