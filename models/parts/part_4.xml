<!-- part_4: angled steel bracket, polished (paper 002, Sec. 4: the reflective part, whose depth the specular depth
     model corrupts). Not symmetric: a 100 x 50 x 5 mm base plate and a 90 x 50 x 5 mm plate rising at 45 deg from its
     +x end, with two 5 mm ribs in the bend. Material `part_4_steel`: high specular, shininess and reflectance.
     Frame: origin at the bottom centre of the footprint's bounding box, resting on z = 0.
     Steel (7850 kg/m3); contype = conaffinity = 4. -->
<mujoco model="part_4">
  <asset>
    <material name="part_4_steel" rgba="0.80 0.81 0.83 1" specular="1" shininess="1" reflectance="0.6"/>
  </asset>
  <worldbody>
    <body name="part_4" pos="0 0 0">
      <!-- footprint x from -0.0827 (the base plate's -x end) to 0.0827 (the angled plate's top edge: 0.0654 beyond the bend) -->
      <geom name="base_plate" type="box" size="0.05 0.025 0.0025" pos="-0.0327 0 0.0025" density="7850" material="part_4_steel" contype="4" conaffinity="4"/>
      <!-- 90 mm plate, 45 deg up from the base plate's +x end: centre 45 mm along the diagonal from (0.0173, 0, 0.0025) -->
      <geom name="angled_plate" type="box" size="0.045 0.025 0.0025" pos="0.0491 0 0.0343" euler="0 -45 0" density="7850" material="part_4_steel" contype="4" conaffinity="4"/>
      <!-- ribs on the bisector of the bend, 14 mm out from its inner corner -->
      <geom name="rib_l" type="box" size="0.010 0.0025 0.004" pos="0.0302 0.0175 0.0104" euler="0 -22.5 0" density="7850" material="part_4_steel" contype="4" conaffinity="4"/>
      <geom name="rib_r" type="box" size="0.010 0.0025 0.004" pos="0.0302 -0.0175 0.0104" euler="0 -22.5 0" density="7850" material="part_4_steel" contype="4" conaffinity="4"/>
    </body>
  </worldbody>
</mujoco>
