<!-- tool_trolley: a workshop tool trolley parked in an aisle: a 0.80 x 0.50 m top tray at 0.85-0.90 m and a shelf at
     0.25-0.28 m on four 30 mm legs. In the S300s' scan plane (0.20 m) only the four legs appear, 0.74 x 0.44 m apart;
     the torso D435 sees the trays as well. Frame: origin on the floor at the footprint's centre. Collision 2/2. -->
<mujoco model="tool_trolley">
  <asset>
    <material name="tool_trolley_paint" rgba="0.75 0.12 0.10 1" specular="0.4" shininess="0.5"/>
    <material name="tool_trolley_steel" rgba="0.45 0.46 0.48 1" specular="0.5" shininess="0.6"/>
  </asset>
  <worldbody>
    <body name="tool_trolley" pos="0 0 0">
      <geom name="top" type="box" size="0.40 0.25 0.025" pos="0 0 0.875" mass="8" material="tool_trolley_paint" contype="2" conaffinity="2"/>
      <geom name="shelf" type="box" size="0.40 0.25 0.015" pos="0 0 0.265" mass="5" material="tool_trolley_paint" contype="2" conaffinity="2"/>
      <geom name="leg_fl" type="box" size="0.015 0.015 0.4235" pos="0.37 0.22 0.4265" mass="1" material="tool_trolley_steel" contype="2" conaffinity="2"/>
      <geom name="leg_fr" type="box" size="0.015 0.015 0.4235" pos="0.37 -0.22 0.4265" mass="1" material="tool_trolley_steel" contype="2" conaffinity="2"/>
      <geom name="leg_bl" type="box" size="0.015 0.015 0.4235" pos="-0.37 0.22 0.4265" mass="1" material="tool_trolley_steel" contype="2" conaffinity="2"/>
      <geom name="leg_br" type="box" size="0.015 0.015 0.4235" pos="-0.37 -0.22 0.4265" mass="1" material="tool_trolley_steel" contype="2" conaffinity="2"/>
      <geom name="handle" type="cylinder" size="0.012 0.22" pos="-0.46 0 0.95" zaxis="0 1 0" mass="0.5" material="tool_trolley_steel" contype="2" conaffinity="2"/>
    </body>
  </worldbody>
</mujoco>
