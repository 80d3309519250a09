<!-- Dining table (Pascal3D+ class "table").
     Object frame: origin on the floor at the footprint centre, x toward a long side (any side is "front"), y left, z up.
     Top 0.80 m (x) x 1.20 m (y), surface at 0.75 m; legs 0.06 m square. -->
<mujoco model="table">
  <asset>
    <material name="table_top" rgba="0.80 0.64 0.42 1" specular="0.4" shininess="0.5"/>
    <material name="table_leg" rgba="0.52 0.36 0.22 1" specular="0.3" shininess="0.4"/>
  </asset>
  <worldbody>
    <body name="table" pos="0 0 0">
      <!-- top 0.80 (x) x 1.20 (y) x 0.03, surface at 0.75 -->
      <geom name="top" type="box" size="0.4 0.6 0.015" pos="0 0 0.735" material="table_top" contype="2" conaffinity="2" density="700"/>
      <!-- legs 0.06 m square, outer faces 4 cm inside the top edge -->
      <geom name="leg_fl" type="box" size="0.03 0.03 0.3585" pos="0.33 0.53 0.3615" material="table_leg" contype="2" conaffinity="2" density="700"/>
      <geom name="leg_fr" type="box" size="0.03 0.03 0.3585" pos="0.33 -0.53 0.3615" material="table_leg" contype="2" conaffinity="2" density="700"/>
      <geom name="leg_br" type="box" size="0.03 0.03 0.3585" pos="-0.33 -0.53 0.3615" material="table_leg" contype="2" conaffinity="2" density="700"/>
      <geom name="leg_bl" type="box" size="0.03 0.03 0.3585" pos="-0.33 0.53 0.3615" material="table_leg" contype="2" conaffinity="2" density="700"/>
      <!-- apron, z in [0.64, 0.72] -->
      <geom name="apron_front" type="box" size="0.01 0.5 0.04" pos="0.33 0 0.68" material="table_leg" contype="2" conaffinity="2" density="700"/>
      <geom name="apron_back" type="box" size="0.01 0.5 0.04" pos="-0.33 0 0.68" material="table_leg" contype="2" conaffinity="2" density="700"/>
      <geom name="apron_left" type="box" size="0.3 0.01 0.04" pos="0 0.53 0.68" material="table_leg" contype="2" conaffinity="2" density="700"/>
      <geom name="apron_right" type="box" size="0.3 0.01 0.04" pos="0 -0.53 0.68" material="table_leg" contype="2" conaffinity="2" density="700"/>
      <!-- benchmark keypoints, id = order in this file -->
      <site name="kp_foot_fl" pos="0.36 0.56 0.003" size="0.01" group="4" rgba="1 0 0 0"/>
      <site name="kp_foot_fr" pos="0.36 -0.56 0.003" size="0.01" group="4" rgba="1 0 0 0"/>
      <site name="kp_foot_br" pos="-0.36 -0.56 0.003" size="0.01" group="4" rgba="1 0 0 0"/>
      <site name="kp_foot_bl" pos="-0.36 0.56 0.003" size="0.01" group="4" rgba="1 0 0 0"/>
      <site name="kp_top_fl" pos="0.4 0.6 0.75" size="0.01" group="4" rgba="1 0 0 0"/>
      <site name="kp_top_fr" pos="0.4 -0.6 0.75" size="0.01" group="4" rgba="1 0 0 0"/>
      <site name="kp_top_br" pos="-0.4 -0.6 0.75" size="0.01" group="4" rgba="1 0 0 0"/>
      <site name="kp_top_bl" pos="-0.4 0.6 0.75" size="0.01" group="4" rgba="1 0 0 0"/>
    </body>
  </worldbody>
</mujoco>
