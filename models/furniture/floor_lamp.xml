<!-- Floor lamp (clutter, no keypoints): thin pole with a drum shade.
     Object frame: origin on the floor under the pole, z up. Base radius 0.15 m, shade radius 0.20 m, top at 1.71 m. -->
<mujoco model="floor_lamp">
  <asset>
    <material name="floor_lamp_metal" rgba="0.15 0.15 0.16 1" specular="0.7" shininess="0.7"/>
    <material name="floor_lamp_shade" rgba="0.96 0.90 0.74 1" specular="0.05" emission="0.3"/>
  </asset>
  <worldbody>
    <body name="floor_lamp" pos="0 0 0">
      <geom name="base" type="cylinder" size="0.15 0.012" pos="0 0 0.015" material="floor_lamp_metal" contype="2" conaffinity="2" density="3000"/>
      <geom name="pole" type="cylinder" size="0.012 0.715" pos="0 0 0.742" material="floor_lamp_metal" contype="2" conaffinity="2" density="2700"/>
      <geom name="shade" type="cylinder" size="0.20 0.13" pos="0 0 1.58" material="floor_lamp_shade" contype="2" conaffinity="2" density="50"/>
    </body>
  </worldbody>
</mujoco>
