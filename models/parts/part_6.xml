<!-- part_6: round plastic cap (paper 002, Sec. 4). Rotationally symmetric about its z axis: a skirt disc (r 45 mm,
     22 mm high), a top step (r 38 mm, 6 mm) and a grip knob (r 14 mm, 14 mm); no hexagon, so no preferred yaw.
     Frame: origin at the centre of the bottom face, z along the axis, resting on z = 0.
     PA6 (1140 kg/m3); contype = conaffinity = 4. -->
<mujoco model="part_6">
  <asset>
    <material name="part_6_pa" rgba="0.85 0.33 0.08 1" specular="0.3" shininess="0.5"/>
  </asset>
  <worldbody>
    <body name="part_6" pos="0 0 0">
      <geom name="skirt" type="cylinder" size="0.045 0.011" pos="0 0 0.011" density="1140" material="part_6_pa" contype="4" conaffinity="4"/>
      <geom name="step" type="cylinder" size="0.038 0.003" pos="0 0 0.025" density="1140" material="part_6_pa" contype="4" conaffinity="4"/>
      <geom name="knob" type="cylinder" size="0.014 0.007" pos="0 0 0.035" density="1140" material="part_6_pa" contype="4" conaffinity="4"/>
    </body>
  </worldbody>
</mujoco>
