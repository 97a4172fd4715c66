<?xml version="1.0"?>
<!-- A vessel from OBJ files beside this scenario (paths relative to this file's directory). -->
<scenario>
  <simulation><steps>10</steps></simulation>
  <scene>
    <vessel>
      <fluid_mesh>l_prism.obj</fluid_mesh>
      <collision_mesh>two_pieces.obj</collision_mesh>
      <scale>2</scale>
      <initial_position_m x="20" y="0" z="-0.5"/>
    </vessel>
  </scene>
</scenario>
