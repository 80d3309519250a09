<!-- Office swivel chair (Keypoint-5 class "swivel chair").
     Object frame: origin on the floor under the gas spring, x toward the seat front, y left, z up.
     Seat 0.50 x 0.50 m, top at 0.48 m; backrest top at 1.00 m; five-spoke star base, caster rims at r = 0.341 m. -->
<mujoco model="swivel_chair">
  <asset>
    <material name="swivel_chair_plastic" rgba="0.08 0.08 0.09 1" specular="0.4" shininess="0.5"/>
    <material name="swivel_chair_rubber" rgba="0.03 0.03 0.03 1" specular="0.1"/>
    <material name="swivel_chair_chrome" rgba="0.72 0.73 0.76 1" specular="0.9" shininess="0.9" reflectance="0.1"/>
    <material name="swivel_chair_fabric" rgba="0.10 0.22 0.50 1" specular="0.05" shininess="0.1"/>
  </asset>
  <worldbody>
    <body name="swivel_chair" pos="0 0 0">
      <!-- five-spoke star base, spokes at 36 + 72k deg (two toward the front, one straight back) -->
      <geom name="hub" type="cylinder" size="0.045 0.03" pos="0 0 0.095" material="swivel_chair_plastic" contype="2" conaffinity="2" density="1100"/>
      <geom name="spoke_0" type="capsule" size="0.016" fromto="0.0243 0.0176 0.095 0.2346 0.1705 0.078" material="swivel_chair_plastic" contype="2" conaffinity="2" density="1100"/>
      <geom name="caster_stem_0" type="cylinder" size="0.009 0.014" pos="0.2427 0.1763 0.068" material="swivel_chair_chrome" contype="2" conaffinity="2" density="7800"/>
      <geom name="caster_hood_0" type="box" size="0.022 0.02 0.008" pos="0.2484 0.1805 0.056" euler="0 0 36" material="swivel_chair_plastic" contype="2" conaffinity="2" density="1100"/>
      <geom name="caster_0" type="cylinder" size="0.026 0.013" pos="0.2548 0.1852 0.029" zaxis="-0.5878 0.809 0" material="swivel_chair_rubber" contype="2" conaffinity="2" density="1200"/>
      <geom name="spoke_1" type="capsule" size="0.016" fromto="-0.0093 0.0285 0.095 -0.0896 0.2758 0.078" material="swivel_chair_plastic" contype="2" conaffinity="2" density="1100"/>
      <geom name="caster_stem_1" type="cylinder" size="0.009 0.014" pos="-0.0927 0.2853 0.068" material="swivel_chair_chrome" contype="2" conaffinity="2" density="7800"/>
      <geom name="caster_hood_1" type="box" size="0.022 0.02 0.008" pos="-0.0949 0.292 0.056" euler="0 0 108" material="swivel_chair_plastic" contype="2" conaffinity="2" density="1100"/>
      <geom name="caster_1" type="cylinder" size="0.026 0.013" pos="-0.0973 0.2996 0.029" zaxis="-0.9511 -0.309 0" material="swivel_chair_rubber" contype="2" conaffinity="2" density="1200"/>
      <geom name="spoke_2" type="capsule" size="0.016" fromto="-0.03 0 0.095 -0.29 0 0.078" material="swivel_chair_plastic" contype="2" conaffinity="2" density="1100"/>
      <geom name="caster_stem_2" type="cylinder" size="0.009 0.014" pos="-0.3 0 0.068" material="swivel_chair_chrome" contype="2" conaffinity="2" density="7800"/>
      <geom name="caster_hood_2" type="box" size="0.022 0.02 0.008" pos="-0.307 0 0.056" euler="0 0 180" material="swivel_chair_plastic" contype="2" conaffinity="2" density="1100"/>
      <geom name="caster_2" type="cylinder" size="0.026 0.013" pos="-0.315 0 0.029" zaxis="0 -1 0" material="swivel_chair_rubber" contype="2" conaffinity="2" density="1200"/>
      <geom name="spoke_3" type="capsule" size="0.016" fromto="-0.0093 -0.0285 0.095 -0.0896 -0.2758 0.078" material="swivel_chair_plastic" contype="2" conaffinity="2" density="1100"/>
      <geom name="caster_stem_3" type="cylinder" size="0.009 0.014" pos="-0.0927 -0.2853 0.068" material="swivel_chair_chrome" contype="2" conaffinity="2" density="7800"/>
      <geom name="caster_hood_3" type="box" size="0.022 0.02 0.008" pos="-0.0949 -0.292 0.056" euler="0 0 252" material="swivel_chair_plastic" contype="2" conaffinity="2" density="1100"/>
      <geom name="caster_3" type="cylinder" size="0.026 0.013" pos="-0.0973 -0.2996 0.029" zaxis="0.9511 -0.309 0" material="swivel_chair_rubber" contype="2" conaffinity="2" density="1200"/>
      <geom name="spoke_4" type="capsule" size="0.016" fromto="0.0243 -0.0176 0.095 0.2346 -0.1705 0.078" material="swivel_chair_plastic" contype="2" conaffinity="2" density="1100"/>
      <geom name="caster_stem_4" type="cylinder" size="0.009 0.014" pos="0.2427 -0.1763 0.068" material="swivel_chair_chrome" contype="2" conaffinity="2" density="7800"/>
      <geom name="caster_hood_4" type="box" size="0.022 0.02 0.008" pos="0.2484 -0.1805 0.056" euler="0 0 324" material="swivel_chair_plastic" contype="2" conaffinity="2" density="1100"/>
      <geom name="caster_4" type="cylinder" size="0.026 0.013" pos="0.2548 -0.1852 0.029" zaxis="0.5878 0.809 0" material="swivel_chair_rubber" contype="2" conaffinity="2" density="1200"/>
      <!-- gas spring: black cover then chrome piston -->
      <geom name="column_cover" type="cylinder" size="0.03 0.09" pos="0 0 0.215" material="swivel_chair_plastic" contype="2" conaffinity="2" density="1100"/>
      <geom name="column" type="cylinder" size="0.02 0.06" pos="0 0 0.34" material="swivel_chair_chrome" contype="2" conaffinity="2" density="7800"/>
      <geom name="mechanism" type="box" size="0.11 0.1 0.015" pos="-0.01 0 0.385" material="swivel_chair_plastic" contype="2" conaffinity="2" density="1500"/>
      <!-- seat cushion 0.50 x 0.50, top at 0.48 -->
      <geom name="seat" type="box" size="0.25 0.25 0.04" pos="0 0 0.44" material="swivel_chair_fabric" contype="2" conaffinity="2" density="120"/>
      <!-- back support bar and backrest 0.46 wide, z in [0.55, 1.00] -->
      <geom name="back_bar_h" type="capsule" size="0.015" fromto="-0.10 0 0.385 -0.29 0 0.385" material="swivel_chair_chrome" contype="2" conaffinity="2" density="7800"/>
      <geom name="back_bar_v" type="capsule" size="0.015" fromto="-0.29 0 0.385 -0.29 0 0.70" material="swivel_chair_chrome" contype="2" conaffinity="2" density="7800"/>
      <geom name="back" type="box" size="0.03 0.23 0.225" pos="-0.25 0 0.775" material="swivel_chair_fabric" contype="2" conaffinity="2" density="150"/>
      <!-- armrests -->
      <geom name="arm_bar_l" type="capsule" size="0.012" fromto="-0.02 0.1 0.385 -0.02 0.275 0.385" material="swivel_chair_plastic" contype="2" conaffinity="2" density="1100"/>
      <geom name="arm_post_l" type="capsule" size="0.012" fromto="-0.02 0.275 0.385 -0.02 0.275 0.64" material="swivel_chair_plastic" contype="2" conaffinity="2" density="1100"/>
      <geom name="arm_pad_l" type="box" size="0.11 0.035 0.0125" pos="-0.02 0.275 0.6525" material="swivel_chair_plastic" contype="2" conaffinity="2" density="600"/>
      <geom name="arm_bar_r" type="capsule" size="0.012" fromto="-0.02 -0.1 0.385 -0.02 -0.275 0.385" material="swivel_chair_plastic" contype="2" conaffinity="2" density="1100"/>
      <geom name="arm_post_r" type="capsule" size="0.012" fromto="-0.02 -0.275 0.385 -0.02 -0.275 0.64" material="swivel_chair_plastic" contype="2" conaffinity="2" density="1100"/>
      <geom name="arm_pad_r" type="box" size="0.11 0.035 0.0125" pos="-0.02 -0.275 0.6525" material="swivel_chair_plastic" contype="2" conaffinity="2" density="600"/>
      <!-- benchmark keypoints, id = order in this file: caster k = outer rim of caster k at 36 + 72k deg -->
      <site name="kp_caster_0" pos="0.2759 0.2004 0.029" size="0.01" group="4" rgba="1 0 0 0"/>
      <site name="kp_caster_1" pos="-0.1054 0.3243 0.029" size="0.01" group="4" rgba="1 0 0 0"/>
      <site name="kp_caster_2" pos="-0.341 0 0.029" size="0.01" group="4" rgba="1 0 0 0"/>
      <site name="kp_caster_3" pos="-0.1054 -0.3243 0.029" size="0.01" group="4" rgba="1 0 0 0"/>
      <site name="kp_caster_4" pos="0.2759 -0.2004 0.029" size="0.01" group="4" rgba="1 0 0 0"/>
      <site name="kp_seat_fl" pos="0.25 0.25 0.48" size="0.01" group="4" rgba="1 0 0 0"/>
      <site name="kp_seat_fr" pos="0.25 -0.25 0.48" size="0.01" group="4" rgba="1 0 0 0"/>
      <site name="kp_seat_br" pos="-0.25 -0.25 0.48" size="0.01" group="4" rgba="1 0 0 0"/>
      <site name="kp_seat_bl" pos="-0.25 0.25 0.48" size="0.01" group="4" rgba="1 0 0 0"/>
      <site name="kp_back_tl" pos="-0.25 0.23 1" size="0.01" group="4" rgba="1 0 0 0"/>
      <site name="kp_back_tr" pos="-0.25 -0.23 1" size="0.01" group="4" rgba="1 0 0 0"/>
    </body>
  </worldbody>
</mujoco>
