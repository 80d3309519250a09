<!-- part_5: aluminium pipe coupling, round (paper 002, Sec. 4). Rotationally symmetric about its z axis: two collars
     (r 30 mm, 18 mm long) on a waisted body (r 25 mm, 34 mm), 70 mm long in all, standing on one collar.
     Frame: origin at the centre of the bottom face, z along the axis, resting on z = 0.
     Aluminium (2700 kg/m3); contype = conaffinity = 4. -->
<mujoco model="part_5">
  <asset>
    <material name="part_5_aluminium" rgba="0.66 0.68 0.70 1" specular="0.5" shininess="0.4"/>
  </asset>
  <worldbody>
    <body name="part_5" pos="0 0 0">
      <geom name="collar_bottom" type="cylinder" size="0.030 0.009" pos="0 0 0.009" density="2700" material="part_5_aluminium" contype="4" conaffinity="4"/>
      <geom name="body" type="cylinder" size="0.025 0.017" pos="0 0 0.035" density="2700" material="part_5_aluminium" contype="4" conaffinity="4"/>
      <geom name="collar_top" type="cylinder" size="0.030 0.009" pos="0 0 0.061" density="2700" material="part_5_aluminium" contype="4" conaffinity="4"/>
    </body>
  </worldbody>
</mujoco>
