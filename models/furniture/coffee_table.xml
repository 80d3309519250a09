<!-- Coffee table (clutter, no keypoints): a low occluder.
     Object frame: origin on the floor at the footprint centre, x toward a long side, y left, z up.
     Top 0.55 m (x) x 1.00 m (y), surface at 0.42 m; lower shelf at 0.12 m. -->
<mujoco model="coffee_table">
  <asset>
    <material name="coffee_table_top" rgba="0.30 0.19 0.11 1" specular="0.5" shininess="0.6"/>
    <material name="coffee_table_metal" rgba="0.12 0.12 0.12 1" specular="0.6" shininess="0.6"/>
    <material name="coffee_table_paper" rgba="0.90 0.35 0.25 1" specular="0.2"/>
  </asset>
  <worldbody>
    <body name="coffee_table" pos="0 0 0">
      <geom name="top" type="box" size="0.275 0.5 0.015" pos="0 0 0.405" material="coffee_table_top" contype="2" conaffinity="2" density="700"/>
      <geom name="leg_fl" type="box" size="0.0225 0.0225 0.1935" pos="0.235 0.46 0.1965" material="coffee_table_metal" contype="2" conaffinity="2" density="2700"/>
      <geom name="leg_fr" type="box" size="0.0225 0.0225 0.1935" pos="0.235 -0.46 0.1965" material="coffee_table_metal" contype="2" conaffinity="2" density="2700"/>
      <geom name="leg_br" type="box" size="0.0225 0.0225 0.1935" pos="-0.235 -0.46 0.1965" material="coffee_table_metal" contype="2" conaffinity="2" density="2700"/>
      <geom name="leg_bl" type="box" size="0.0225 0.0225 0.1935" pos="-0.235 0.46 0.1965" material="coffee_table_metal" contype="2" conaffinity="2" density="2700"/>
      <geom name="shelf" type="box" size="0.2125 0.4375 0.009" pos="0 0 0.109" material="coffee_table_top" contype="2" conaffinity="2" density="700"/>
      <geom name="magazine" type="box" size="0.105 0.14 0.0025" pos="0.055 0.24 0.4225" material="coffee_table_paper" contype="2" conaffinity="2" density="800"/>
    </body>
  </worldbody>
</mujoco>
