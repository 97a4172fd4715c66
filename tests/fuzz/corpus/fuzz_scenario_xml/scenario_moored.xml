<?xml version="1.0"?>
<!-- A moored cylinder with one spring and one catenary line, and a free-running variant's thrust in
     scenario_free.xml. -->
<scenario>
  <simulation><steps>5</steps></simulation>
  <scene>
    <vessel>
      <builtin_hull type="cylinder" radius_m="10" draft_m="8"/>
      <initial_position_m x="50" y="0" z="0"/>
    </vessel>
    <simulation_type kind="moored">
      <mooring>
        <line>
          <anchor_m x="-100" y="0" z="-50"/>
          <fairlead_body_m x="-10" y="0" z="-5"/>
          <stiffness_Npm>1e5</stiffness_Npm>
          <pretension_N>2e5</pretension_N>
        </line>
        <line>
          <anchor_m x="200" y="0" z="-50"/>
          <fairlead_body_m x="10" y="0" z="-5"/>
          <model>catenary</model>
          <weight_per_length_Npm>800</weight_per_length_Npm>
          <length_m>300</length_m>
        </line>
      </mooring>
    </simulation_type>
  </scene>
</scenario>
