<!-- part_1: aluminium L-bracket (paper 002, Sec. 4: a part on the workstation whose 6D pose the AIMM estimates from
     RGB-D before touching its centroid). Not symmetric: a 100 x 60 x 8 mm base leg, a 60 x 8 x 72 mm upright leg at
     its -x end, and a diagonal brace (4 x 8 mm) between them on the +y side only.
     Frame: origin at the bottom centre of the footprint (x along the base leg, z up), resting on z = 0.
     Aluminium (2700 kg/m3); contype = conaffinity = 4 (the gripper's fingers). -->
<mujoco model="part_1">
  <asset>
    <material name="part_1_aluminium" rgba="0.74 0.76 0.79 1" specular="0.5" shininess="0.5"/>
  </asset>
  <worldbody>
    <body name="part_1" pos="0 0 0">
      <geom name="base_leg" type="box" size="0.05 0.03 0.004" pos="0 0 0.004" density="2700" material="part_1_aluminium" contype="4" conaffinity="4"/>
      <geom name="upright_leg" type="box" size="0.004 0.03 0.036" pos="-0.046 0 0.044" density="2700" material="part_1_aluminium" contype="4" conaffinity="4"/>
      <!-- diagonal brace from the upright down to the base leg at 45 deg, on the +y side -->
      <geom name="gusset" type="box" size="0.028 0.002 0.004" pos="-0.022 0.026 0.030" euler="0 45 0" density="2700" material="part_1_aluminium" contype="4" conaffinity="4"/>
    </body>
  </worldbody>
</mujoco>
