<!-- Dining chair (Keypoint-5 / Pascal3D+ class "chair").
     Object frame: origin on the floor at the centre of the footprint, x toward the seat front, y left, z up.
     Seat 0.45 x 0.45 m, top at 0.45 m; back top at 0.90 m; legs 0.035 m square.
     The four legs leave a 0.38 m x 0.38 m inner clearance and the seat apron is 0.36 m above the floor,
     so the omnibot (models/robots/omnibot.xml) fits under the seat to carry it (paper Sec. IV, Tripous). -->
<mujoco model="chair">
  <asset>
    <material name="chair_wood" rgba="0.55 0.34 0.18 1" specular="0.3" shininess="0.4"/>
    <material name="chair_wood_dark" rgba="0.42 0.25 0.13 1" specular="0.3" shininess="0.4"/>
    <material name="chair_cushion" rgba="0.62 0.12 0.12 1" specular="0.05" shininess="0.1"/>
  </asset>
  <worldbody>
    <body name="chair" pos="0 0 0">
      <!-- legs: 0.035 m square, from z=0.003; rear legs continue up as the back posts -->
      <geom name="leg_fl" type="box" size="0.0175 0.0175 0.2085" pos="0.2075 0.2075 0.2115" material="chair_wood" contype="2" conaffinity="2" density="650"/>
      <geom name="leg_fr" type="box" size="0.0175 0.0175 0.2085" pos="0.2075 -0.2075 0.2115" material="chair_wood" contype="2" conaffinity="2" density="650"/>
      <geom name="leg_br" type="box" size="0.0175 0.0175 0.4485" pos="-0.2075 -0.2075 0.4515" material="chair_wood" contype="2" conaffinity="2" density="650"/>
      <geom name="leg_bl" type="box" size="0.0175 0.0175 0.4485" pos="-0.2075 0.2075 0.4515" material="chair_wood" contype="2" conaffinity="2" density="650"/>
      <!-- apron under the seat: z in [0.36, 0.42], between the legs -->
      <geom name="apron_front" type="box" size="0.01 0.19 0.03" pos="0.2 0 0.39" material="chair_wood_dark" contype="2" conaffinity="2" density="650"/>
      <geom name="apron_back" type="box" size="0.01 0.19 0.03" pos="-0.2 0 0.39" material="chair_wood_dark" contype="2" conaffinity="2" density="650"/>
      <geom name="apron_left" type="box" size="0.19 0.01 0.03" pos="0 0.2 0.39" material="chair_wood_dark" contype="2" conaffinity="2" density="650"/>
      <geom name="apron_right" type="box" size="0.19 0.01 0.03" pos="0 -0.2 0.39" material="chair_wood_dark" contype="2" conaffinity="2" density="650"/>
      <!-- seat board z in [0.42, 0.44] and cushion z in [0.44, 0.45]; the back posts pass through its rear corners -->
      <geom name="seat_board" type="box" size="0.225 0.225 0.01" pos="0 0 0.43" material="chair_wood" contype="2" conaffinity="2" density="650"/>
      <geom name="seat" type="box" size="0.225 0.225 0.005" pos="0 0 0.445" material="chair_cushion" contype="2" conaffinity="2" density="300"/>
      <!-- back: top rail z in [0.82, 0.90], lower rail and three vertical slats between the posts -->
      <geom name="back_top_rail" type="box" size="0.0125 0.19 0.04" pos="-0.2075 0 0.86" material="chair_wood_dark" contype="2" conaffinity="2" density="650"/>
      <geom name="back_low_rail" type="box" size="0.0125 0.19 0.025" pos="-0.2075 0 0.535" material="chair_wood_dark" contype="2" conaffinity="2" density="650"/>
      <geom name="back_slat_l" type="box" size="0.008 0.025 0.1325" pos="-0.2075 0.1 0.6925" material="chair_wood" contype="2" conaffinity="2" density="650"/>
      <geom name="back_slat_c" type="box" size="0.008 0.025 0.1325" pos="-0.2075 0 0.6925" material="chair_wood" contype="2" conaffinity="2" density="650"/>
      <geom name="back_slat_r" type="box" size="0.008 0.025 0.1325" pos="-0.2075 -0.1 0.6925" material="chair_wood" contype="2" conaffinity="2" density="650"/>
      <!-- benchmark keypoints, id = order in this file; the rear seat corners sit where the seat meets the back posts -->
      <site name="kp_foot_fl" pos="0.225 0.225 0.003" size="0.01" group="4" rgba="1 0 0 0"/>
      <site name="kp_foot_fr" pos="0.225 -0.225 0.003" size="0.01" group="4" rgba="1 0 0 0"/>
      <site name="kp_foot_br" pos="-0.225 -0.225 0.003" size="0.01" group="4" rgba="1 0 0 0"/>
      <site name="kp_foot_bl" pos="-0.225 0.225 0.003" size="0.01" group="4" rgba="1 0 0 0"/>
      <site name="kp_seat_fl" pos="0.225 0.225 0.45" size="0.01" group="4" rgba="1 0 0 0"/>
      <site name="kp_seat_fr" pos="0.225 -0.225 0.45" size="0.01" group="4" rgba="1 0 0 0"/>
      <site name="kp_seat_br" pos="-0.19 -0.225 0.45" size="0.01" group="4" rgba="1 0 0 0"/>
      <site name="kp_seat_bl" pos="-0.19 0.225 0.45" size="0.01" group="4" rgba="1 0 0 0"/>
      <site name="kp_back_tl" pos="-0.2075 0.225 0.90" size="0.01" group="4" rgba="1 0 0 0"/>
      <site name="kp_back_tr" pos="-0.2075 -0.225 0.90" size="0.01" group="4" rgba="1 0 0 0"/>
    </body>
  </worldbody>
</mujoco>
