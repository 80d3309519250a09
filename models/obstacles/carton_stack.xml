<!-- carton_stack: two cartons left in an aisle (paper 002, Sec. 2.1.1: obstacles absent from the recorded map that the
     navigation must avoid). A 0.60 x 0.40 x 0.45 m carton with a 0.50 x 0.36 x 0.40 m one on top: 0.85 m tall, above
     the S300s' scan plane (0.20 m), so both the lasers and the torso D435 see it.
     Frame: origin on the floor at the footprint's centre. Collision 2/2 (the robot's chassis). -->
<mujoco model="carton_stack">
  <asset>
    <material name="carton_stack_carton" rgba="0.72 0.55 0.36 1" specular="0.05" shininess="0.1"/>
    <material name="carton_stack_tape" rgba="0.80 0.70 0.45 1" specular="0.2" shininess="0.3"/>
  </asset>
  <worldbody>
    <body name="carton_stack" pos="0 0 0">
      <geom name="lower" type="box" size="0.30 0.20 0.2235" pos="0 0 0.2265" mass="9" material="carton_stack_carton" contype="2" conaffinity="2"/>
      <geom name="upper" type="box" size="0.25 0.18 0.20" pos="0.02 -0.01 0.65" mass="6" material="carton_stack_carton" contype="2" conaffinity="2"/>
      <geom name="tape" type="box" size="0.251 0.03 0.201" pos="0.02 -0.01 0.65" mass="0.01" material="carton_stack_tape" contype="0" conaffinity="0"/>
    </body>
  </worldbody>
</mujoco>
