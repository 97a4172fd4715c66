<?xml version="1.0"?>
<!-- Every element of the scenario format with a non-default value (tests/io/test_scenario_reader.cpp checks
     each one; docs/scenario.md shows the same file as its complete example). -->
<scenario>
  <description>Model-scale towing test in broken ice: every element set</description>
  <simulation>
    <threads>2</threads>
    <time_step_s>0.005</time_step_s>
    <duration_s>20</duration_s>
    <solver>apgd</solver>
    <solver_tolerance>1e-3</solver_tolerance>
    <solver_hull_tolerance>0.02</solver_hull_tolerance>
    <solver_max_iterations>250</solver_max_iterations>
    <solver_reference_speed_mps>0.4</solver_reference_speed_mps>
    <split_impulse_iterations>12</split_impulse_iterations>
    <seed>42</seed>
    <friction>pyramid</friction>
    <vessel_constraints>mass_splitting</vessel_constraints>
    <split_impulse_beta0>0.6</split_impulse_beta0>
    <broad_phase_cells_per_extent>3</broad_phase_cells_per_extent>
    <broad_phase_big_floe_factor>5</broad_phase_big_floe_factor>
    <broad_phase_cell_table>sorted</broad_phase_cell_table>
    <broad_phase_margin_per_extent>0.004</broad_phase_margin_per_extent>
  </simulation>
  <scene>
    <vessel>
      <fluid_mesh>meshes/hull_fluid.obj</fluid_mesh>
      <collision_mesh>meshes/hull_pieces.obj</collision_mesh>
      <scale>0.025</scale>
      <mass_kg>120.5</mass_kg>
      <center_of_gravity_m x="0.1" y="0" z="-0.05"/>
      <inertia_kgm2 xx="10" yy="40" zz="45" xy="0.5" xz="-0.2" yz="0.1"/>
      <initial_position_m x="5" y="0.5" z="-0.02"/>
      <initial_rpy_rad roll="0.01" pitch="-0.02" yaw="0.03"/>
      <initial_velocity_mps x="0.2" y="0" z="0"/>
      <initial_angular_velocity_radps x="0" y="0" z="0.001"/>
    </vessel>
    <tank>
      <length_m>80</length_m>
      <width_m>10</width_m>
      <depth_m>2.5</depth_m>
      <walls>false</walls>
    </tank>
    <gravity_mps2 x="0" y="0" z="-9.80665"/>
    <ice>
      <density_kgpm3>910</density_kgpm3>
      <thickness_m dist="normal" mean="0.03" std="0.003" min="0.02" max="0.05"/>
      <flexural_strength_Pa dist="lognormal" median="30000" sigma="0.2"/>
      <compressive_strength_Pa dist="uniform" min="60000" max="100000"/>
      <youngs_modulus_Pa>5e7</youngs_modulus_Pa>
      <poisson_ratio>0.33</poisson_ratio>
      <breakable>false</breakable>
      <breakable_length_ratio>15</breakable_length_ratio>
      <split_length_factor>2.5</split_length_factor>
      <narrowness_ratio>4</narrowness_ratio>
      <geometric_scale>0.025</geometric_scale>
      <crushing_area_model>paper</crushing_area_model>
    </ice>
    <fluid>
      <density_kgpm3>1000</density_kgpm3>
      <form_drag_coefficient>0.9</form_drag_coefficient>
      <skin_drag_coefficient>0.001</skin_drag_coefficient>
      <angular_drag_coefficient>0.2</angular_drag_coefficient>
      <angular_drag_model>catto</angular_drag_model>
      <current_mps x="-0.1" y="0.02" z="0"/>
      <current_turn_rate_radps>0.001</current_turn_rate_radps>
      <ice_initial_velocity_mps x="-0.05" y="0" z="0"/>
    </fluid>
    <contact>
      <ice_ice><static_friction>0.35</static_friction><kinetic_friction>0.3</kinetic_friction><restitution>0.1</restitution></ice_ice>
      <ice_structure><static_friction>0.06</static_friction><kinetic_friction>0.05</kinetic_friction><restitution>0.2</restitution></ice_structure>
      <ice_boundary><static_friction>0.5</static_friction><kinetic_friction>0.4</kinetic_friction><restitution>0.3</restitution></ice_boundary>
    </contact>
    <ice_field kind="random">
      <x_min_m>10</x_min_m>
      <x_max_m>70</x_max_m>
      <y_min_m>-4</y_min_m>
      <y_max_m>4.5</y_max_m>
      <concentration>0.6</concentration>
      <seed>7</seed>
      <shape>rectangular</shape>
      <d_min_m>0.2</d_min_m>
      <d_max_m>0.8</d_max_m>
      <n_size>4</n_size>
      <d_lim>2.5</d_lim>
      <n_ver>9</n_ver>
      <t_m>0.05</t_m>
      <n_fails>500</n_fails>
      <j_pos>0.2</j_pos>
      <j_rot>0.3</j_rot>
      <n_expand>5</n_expand>
      <n_trials>32</n_trials>
      <margin_b_m>0.5</margin_b_m>
      <grid_jitter>0.2</grid_jitter>
      <size_law>lognormal</size_law>
      <size_exponent>2.5</size_exponent>
      <size_median_m>0.4</size_median_m>
      <size_sigma>0.3</size_sigma>
      <level_thickness_slope>0.01</level_thickness_slope>
    </ice_field>
    <simulation_type kind="towing">
      <towing>
        <speed_mps>0.25</speed_mps>
        <distance_m>15</distance_m>
        <stop_time_s>3</stop_time_s>
        <joint_height_m>0.1</joint_height_m>
        <carriage_height_m>1.5</carriage_height_m>
      </towing>
    </simulation_type>
    <full_scale>
      <lambda>40</lambda>
      <water_density_kgpm3>1030</water_density_kgpm3>
    </full_scale>
  </scene>
  <output>
    <directory>out/towing</directory>
    <csv_file>loads.csv</csv_file>
    <hdf5_file></hdf5_file>
    <digits>8</digits>
    <channels>contact_load joint_load pose</channels>
    <snapshot_interval_steps>50</snapshot_interval_steps>
    <console_interval_steps>100</console_interval_steps>
    <vessel_contacts_every_step>true</vessel_contacts_every_step>
    <checkpoint_file>checkpoint.ckpt</checkpoint_file>
    <checkpoint_interval_wall_s>1800</checkpoint_interval_wall_s>
    <checkpoint_interval_sim_s>0</checkpoint_interval_sim_s>
  </output>
</scenario>
