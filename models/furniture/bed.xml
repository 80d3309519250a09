<!-- Double bed (Keypoint-5 class "bed").
     Object frame: origin on the floor at the footprint centre, x toward the foot end, y left, z up; headboard at -x.
     Footprint 2.00 m (x) x 1.40 m (y); mattress top 0.57 m; headboard top 1.00 m. -->
<mujoco model="bed">
  <asset>
    <material name="bed_wood" rgba="0.36 0.22 0.12 1" specular="0.3" shininess="0.4"/>
    <material name="bed_wood_light" rgba="0.50 0.33 0.19 1" specular="0.3" shininess="0.4"/>
    <material name="bed_mattress" rgba="0.93 0.93 0.90 1" specular="0.05"/>
    <material name="bed_duvet" rgba="0.22 0.42 0.66 1" specular="0.05"/>
    <material name="bed_pillow" rgba="0.97 0.96 0.92 1" specular="0.05"/>
  </asset>
  <worldbody>
    <body name="bed" pos="0 0 0">
      <!-- headboard at -x: two posts to 1.00 m and a panel -->
      <geom name="head_post_l" type="box" size="0.03 0.03 0.4985" pos="-0.97 0.67 0.5015" material="bed_wood" contype="2" conaffinity="2" mass="4"/>
      <geom name="head_post_r" type="box" size="0.03 0.03 0.4985" pos="-0.97 -0.67 0.5015" material="bed_wood" contype="2" conaffinity="2" mass="4"/>
      <geom name="headboard" type="box" size="0.02 0.64 0.355" pos="-0.97 0 0.605" material="bed_wood" contype="2" conaffinity="2" mass="12"/>
      <!-- foot-end legs and the frame (z in [0.15, 0.33]) -->
      <geom name="foot_leg_l" type="box" size="0.03 0.03 0.0735" pos="0.97 0.67 0.0765" material="bed_wood" contype="2" conaffinity="2" mass="1"/>
      <geom name="foot_leg_r" type="box" size="0.03 0.03 0.0735" pos="0.97 -0.67 0.0765" material="bed_wood" contype="2" conaffinity="2" mass="1"/>
      <geom name="frame" type="box" size="0.97 0.7 0.09" pos="0.03 0 0.24" material="bed_wood_light" contype="2" conaffinity="2" mass="35"/>
      <!-- mattress (top 0.57), duvet with side flaps, two pillows -->
      <geom name="mattress" type="box" size="0.955 0.68 0.12" pos="0.025 0 0.45" material="bed_mattress" contype="2" conaffinity="2" mass="25"/>
      <geom name="duvet" type="box" size="0.65 0.69 0.015" pos="0.2 0 0.585" material="bed_duvet" contype="2" conaffinity="2" mass="2"/>
      <geom name="duvet_flap_l" type="box" size="0.65 0.005 0.085" pos="0.2 0.685 0.485" material="bed_duvet" contype="2" conaffinity="2" mass="0.3"/>
      <geom name="duvet_flap_r" type="box" size="0.65 0.005 0.085" pos="0.2 -0.685 0.485" material="bed_duvet" contype="2" conaffinity="2" mass="0.3"/>
      <geom name="pillow_l" type="ellipsoid" size="0.15 0.27 0.06" pos="-0.76 0.335 0.62" material="bed_pillow" contype="2" conaffinity="2" mass="0.7"/>
      <geom name="pillow_r" type="ellipsoid" size="0.15 0.27 0.06" pos="-0.76 -0.335 0.62" material="bed_pillow" contype="2" conaffinity="2" mass="0.7"/>
      <!-- benchmark keypoints, id = order in this file; "b" feet are the bottoms of the headboard posts -->
      <site name="kp_foot_fl" pos="1 0.7 0.003" size="0.01" group="4" rgba="1 0 0 0"/>
      <site name="kp_foot_fr" pos="1 -0.7 0.003" size="0.01" group="4" rgba="1 0 0 0"/>
      <site name="kp_foot_br" pos="-1 -0.7 0.003" size="0.01" group="4" rgba="1 0 0 0"/>
      <site name="kp_foot_bl" pos="-1 0.7 0.003" size="0.01" group="4" rgba="1 0 0 0"/>
      <site name="kp_mattress_fl" pos="0.98 0.68 0.57" size="0.01" group="4" rgba="1 0 0 0"/>
      <site name="kp_mattress_fr" pos="0.98 -0.68 0.57" size="0.01" group="4" rgba="1 0 0 0"/>
      <site name="kp_mattress_br" pos="-0.93 -0.68 0.57" size="0.01" group="4" rgba="1 0 0 0"/>
      <site name="kp_mattress_bl" pos="-0.93 0.68 0.57" size="0.01" group="4" rgba="1 0 0 0"/>
      <site name="kp_head_tl" pos="-0.97 0.7 1" size="0.01" group="4" rgba="1 0 0 0"/>
      <site name="kp_head_tr" pos="-0.97 -0.7 1" size="0.01" group="4" rgba="1 0 0 0"/>
    </body>
  </worldbody>
</mujoco>
