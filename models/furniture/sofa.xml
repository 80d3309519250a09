<!-- Three-seat sofa (Keypoint-5 / Pascal3D+ class "sofa").
     Object frame: origin on the floor at the footprint centre, x toward the seat front, y left, z up.
     Footprint 0.90 m (x) x 1.90 m (y); seat top 0.45 m, arm tops 0.62 m, back top 0.85 m. -->
<mujoco model="sofa">
  <asset>
    <material name="sofa_fabric" rgba="0.33 0.42 0.38 1" specular="0.05" shininess="0.1"/>
    <material name="sofa_cushion" rgba="0.45 0.55 0.50 1" specular="0.05" shininess="0.1"/>
    <material name="sofa_wood" rgba="0.20 0.12 0.07 1" specular="0.3" shininess="0.4"/>
  </asset>
  <worldbody>
    <body name="sofa" pos="0 0 0">
      <!-- feet: 0.05 m square, inset 3 cm from the corners -->
      <geom name="foot_fl" type="box" size="0.025 0.025 0.04" pos="0.395 0.895 0.043" material="sofa_wood" contype="2" conaffinity="2" density="700"/>
      <geom name="foot_fr" type="box" size="0.025 0.025 0.04" pos="0.395 -0.895 0.043" material="sofa_wood" contype="2" conaffinity="2" density="700"/>
      <geom name="foot_br" type="box" size="0.025 0.025 0.04" pos="-0.395 -0.895 0.043" material="sofa_wood" contype="2" conaffinity="2" density="700"/>
      <geom name="foot_bl" type="box" size="0.025 0.025 0.04" pos="-0.395 0.895 0.043" material="sofa_wood" contype="2" conaffinity="2" density="700"/>
      <!-- upholstered frame: plinth under the seat, two arms (top 0.62), full-width back (top 0.85) -->
      <geom name="plinth" type="box" size="0.45 0.77 0.1085" pos="0 0 0.1915" material="sofa_fabric" contype="2" conaffinity="2" density="80"/>
      <geom name="arm_l" type="box" size="0.45 0.09 0.2685" pos="0 0.86 0.3515" material="sofa_fabric" contype="2" conaffinity="2" density="80"/>
      <geom name="arm_r" type="box" size="0.45 0.09 0.2685" pos="0 -0.86 0.3515" material="sofa_fabric" contype="2" conaffinity="2" density="80"/>
      <geom name="back" type="box" size="0.1 0.95 0.275" pos="-0.35 0 0.575" material="sofa_fabric" contype="2" conaffinity="2" density="80"/>
      <!-- three seat cushions (top 0.45) and three back cushions -->
      <geom name="seat_cushion_0" type="box" size="0.35 0.2547 0.075" pos="0.1 0.5133 0.375" material="sofa_cushion" contype="2" conaffinity="2" density="30"/>
      <geom name="seat_cushion_1" type="box" size="0.35 0.2547 0.075" pos="0.1 0 0.375" material="sofa_cushion" contype="2" conaffinity="2" density="30"/>
      <geom name="seat_cushion_2" type="box" size="0.35 0.2547 0.075" pos="0.1 -0.5133 0.375" material="sofa_cushion" contype="2" conaffinity="2" density="30"/>
      <geom name="back_cushion_0" type="box" size="0.07 0.2547 0.175" pos="-0.18 0.5133 0.625" material="sofa_cushion" contype="2" conaffinity="2" density="30"/>
      <geom name="back_cushion_1" type="box" size="0.07 0.2547 0.175" pos="-0.18 0 0.625" material="sofa_cushion" contype="2" conaffinity="2" density="30"/>
      <geom name="back_cushion_2" type="box" size="0.07 0.2547 0.175" pos="-0.18 -0.5133 0.625" material="sofa_cushion" contype="2" conaffinity="2" density="30"/>
      <!-- benchmark keypoints, id = order in this file; arm "b" points are where the arm top meets the back -->
      <site name="kp_foot_fl" pos="0.42 0.92 0.003" size="0.01" group="4" rgba="1 0 0 0"/>
      <site name="kp_foot_fr" pos="0.42 -0.92 0.003" size="0.01" group="4" rgba="1 0 0 0"/>
      <site name="kp_foot_br" pos="-0.42 -0.92 0.003" size="0.01" group="4" rgba="1 0 0 0"/>
      <site name="kp_foot_bl" pos="-0.42 0.92 0.003" size="0.01" group="4" rgba="1 0 0 0"/>
      <site name="kp_seat_fl" pos="0.45 0.768 0.45" size="0.01" group="4" rgba="1 0 0 0"/>
      <site name="kp_seat_fr" pos="0.45 -0.768 0.45" size="0.01" group="4" rgba="1 0 0 0"/>
      <site name="kp_arm_fl" pos="0.45 0.86 0.62" size="0.01" group="4" rgba="1 0 0 0"/>
      <site name="kp_arm_fr" pos="0.45 -0.86 0.62" size="0.01" group="4" rgba="1 0 0 0"/>
      <site name="kp_arm_br" pos="-0.25 -0.86 0.62" size="0.01" group="4" rgba="1 0 0 0"/>
      <site name="kp_arm_bl" pos="-0.25 0.86 0.62" size="0.01" group="4" rgba="1 0 0 0"/>
      <site name="kp_back_tl" pos="-0.35 0.95 0.85" size="0.01" group="4" rgba="1 0 0 0"/>
      <site name="kp_back_tr" pos="-0.35 -0.95 0.85" size="0.01" group="4" rgba="1 0 0 0"/>
    </body>
  </worldbody>
</mujoco>
