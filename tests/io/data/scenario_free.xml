<?xml version="1.0"?>
<!-- Free running with a constant thrust and a level ice sheet. -->
<scenario>
  <scene>
    <vessel>
      <builtin_hull type="box"/>
      <initial_position_m x="10" y="0" z="0"/>
    </vessel>
    <ice><thickness_m>0.5</thickness_m></ice>
    <ice_field kind="level"><x_min_m>30</x_min_m><x_max_m>100</x_max_m></ice_field>
    <simulation_type kind="free_running">
      <thrust_force_N x="1e6" y="0" z="0"/>
      <thrust_torque_Nm x="0" y="0" z="1e5"/>
    </simulation_type>
  </scene>
</scenario>
