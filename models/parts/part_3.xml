<!-- part_3: steel flanged bushing (paper 002, Sec. 4). Rotationally symmetric about its z axis: a flange disc
     (r 35 mm, 8 mm thick) under a sleeve (r 22 mm, 45 mm long) with a chamfer ring (r 20 mm, 3 mm) on top.
     Frame: origin at the centre of the flange's bottom face, z along the axis, resting on z = 0.
     Steel (7850 kg/m3); contype = conaffinity = 4.
     Material `part_3_steel`: turned, not polished. Glossy (specular, shininess) but reflectance 0: at a ToF camera's
     850 nm a turned face (Ra >= 0.4 um) keeps no mirror component (Rayleigh: exp(-(4 pi Ra / lambda)^2) ~ 0), so the
     specular depth model leaves it to the ordinary depth noise; only part_4 is polished. -->
<mujoco model="part_3">
  <asset>
    <material name="part_3_steel" rgba="0.42 0.44 0.47 1" specular="0.6" shininess="0.6"/>
  </asset>
  <worldbody>
    <body name="part_3" pos="0 0 0">
      <geom name="flange" type="cylinder" size="0.035 0.004" pos="0 0 0.004" density="7850" material="part_3_steel" contype="4" conaffinity="4"/>
      <geom name="sleeve" type="cylinder" size="0.022 0.0225" pos="0 0 0.0305" density="7850" material="part_3_steel" contype="4" conaffinity="4"/>
      <geom name="chamfer" type="cylinder" size="0.020 0.0015" pos="0 0 0.0545" density="7850" material="part_3_steel" contype="4" conaffinity="4"/>
    </body>
  </worldbody>
</mujoco>
