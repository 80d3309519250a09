<!-- pallet_empty: an empty Euro pallet on the floor (1.20 x 0.80 x 0.144 m, EN 13698-1). Lower than the S300s' scan plane
     (0.20 m): the lasers pass over it and only the torso D435 can see it, yet the AIMM's chassis (ground clearance
     0.06 m) cannot pass over it. Deck boards on three stringer rows of blocks, simplified to boxes.
     Frame: origin on the floor at the footprint's centre, x along the 1.2 m side. Collision 2/2. -->
<mujoco model="pallet_empty">
  <asset>
    <material name="pallet_empty_wood" rgba="0.78 0.66 0.48 1" specular="0.05" shininess="0.1"/>
  </asset>
  <worldbody>
    <body name="pallet_empty" pos="0 0 0">
      <geom name="deck" type="box" size="0.60 0.40 0.011" pos="0 0 0.133" mass="14" material="pallet_empty_wood" contype="2" conaffinity="2"/>
      <geom name="stringer_l" type="box" size="0.60 0.05 0.0605" pos="0 0.35 0.0635" mass="3.5" material="pallet_empty_wood" contype="2" conaffinity="2"/>
      <geom name="stringer_c" type="box" size="0.60 0.05 0.0605" pos="0 0 0.0635" mass="3.5" material="pallet_empty_wood" contype="2" conaffinity="2"/>
      <geom name="stringer_r" type="box" size="0.60 0.05 0.0605" pos="0 -0.35 0.0635" mass="3.5" material="pallet_empty_wood" contype="2" conaffinity="2"/>
    </body>
  </worldbody>
</mujoco>
