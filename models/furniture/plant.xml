<!-- Potted plant (clutter, no keypoints).
     Object frame: origin on the floor under the pot centre, z up. Pot radius 0.175 m, foliage to about 1.25 m, radius up to about 0.42 m. -->
<mujoco model="plant">
  <asset>
    <material name="plant_pot" rgba="0.72 0.36 0.22 1" specular="0.1"/>
    <material name="plant_soil" rgba="0.22 0.15 0.10 1"/>
    <material name="plant_stem" rgba="0.35 0.25 0.12 1"/>
    <material name="plant_leaf_0" rgba="0.16 0.48 0.18 1" specular="0.2"/>
    <material name="plant_leaf_1" rgba="0.24 0.58 0.22 1" specular="0.2"/>
  </asset>
  <worldbody>
    <body name="plant" pos="0 0 0">
      <geom name="pot" type="cylinder" size="0.16 0.16" pos="0 0 0.163" material="plant_pot" contype="2" conaffinity="2" density="700"/>
      <geom name="pot_rim" type="cylinder" size="0.175 0.02" pos="0 0 0.313" material="plant_pot" contype="2" conaffinity="2" density="1500"/>
      <geom name="soil" type="cylinder" size="0.15 0.005" pos="0 0 0.335" material="plant_soil" contype="2" conaffinity="2" density="1200"/>
      <geom name="stem" type="capsule" size="0.02" fromto="0 0 0.33 0 0 0.80" material="plant_stem" contype="2" conaffinity="2" density="700"/>
      <geom name="leaves_0" type="ellipsoid" size="0.1923 0.1313 0.0826" pos="0.1525 -0.0242 0.7665" euler="0 0 -9.0081" material="plant_leaf_0" contype="2" conaffinity="2" density="25"/>
      <geom name="leaves_1" type="ellipsoid" size="0.1664 0.1498 0.0988" pos="0.1511 0.1046 0.7167" euler="0 0 34.6925" material="plant_leaf_1" contype="2" conaffinity="2" density="25"/>
      <geom name="leaves_2" type="ellipsoid" size="0.1605 0.1317 0.1147" pos="-0.061 0.1344 0.8876" euler="0 0 114.4238" material="plant_leaf_0" contype="2" conaffinity="2" density="25"/>
      <geom name="leaves_3" type="ellipsoid" size="0.1545 0.1379 0.1036" pos="-0.1579 0.0734 0.9021" euler="0 0 155.0826" material="plant_leaf_1" contype="2" conaffinity="2" density="25"/>
      <geom name="leaves_4" type="ellipsoid" size="0.1831 0.1359 0.1152" pos="-0.0976 -0.0334 0.9895" euler="0 0 198.8824" material="plant_leaf_0" contype="2" conaffinity="2" density="25"/>
      <geom name="leaves_5" type="ellipsoid" size="0.2061 0.1222 0.1174" pos="-0.0184 -0.1912 0.7777" euler="0 0 264.5041" material="plant_leaf_1" contype="2" conaffinity="2" density="25"/>
      <geom name="leaves_6" type="ellipsoid" size="0.1652 0.1483 0.0974" pos="0.086 -0.0682 0.6612" euler="0 0 321.5959" material="plant_leaf_0" contype="2" conaffinity="2" density="25"/>
      <geom name="leaves_top" type="ellipsoid" size="0.14 0.14 0.15" pos="0 0 1.10" material="plant_leaf_0" contype="2" conaffinity="2" density="25"/>
    </body>
  </worldbody>
</mujoco>
