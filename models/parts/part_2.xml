<!-- part_2: plastic housing block with a boss (paper 002, Sec. 4). Not symmetric: a 120 x 80 x 45 mm POM block, a
     cylindrical boss (r 18 mm, 25 mm high) off-centre on its top and a mounting lug on its -y side.
     Frame: origin at the bottom centre of the footprint (block and lug), resting on z = 0.
     POM (1410 kg/m3); contype = conaffinity = 4. -->
<mujoco model="part_2">
  <asset>
    <material name="part_2_pom" rgba="0.16 0.17 0.19 1" specular="0.3" shininess="0.4"/>
    <material name="part_2_pom_boss" rgba="0.20 0.21 0.23 1" specular="0.35" shininess="0.45"/>
  </asset>
  <worldbody>
    <body name="part_2" pos="0 0 0">
      <geom name="block" type="box" size="0.06 0.04 0.0225" pos="0 0.01 0.0225" density="1410" material="part_2_pom" contype="4" conaffinity="4"/>
      <geom name="boss" type="cylinder" size="0.018 0.0125" pos="0.028 0.022 0.0575" density="1410" material="part_2_pom_boss" contype="4" conaffinity="4"/>
      <geom name="lug" type="box" size="0.02 0.01 0.005" pos="-0.03 -0.04 0.005" density="1410" material="part_2_pom" contype="4" conaffinity="4"/>
    </body>
  </worldbody>
</mujoco>
