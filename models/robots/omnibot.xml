<!-- Omnibot: Nexus-style three-wheel omni-directional base with the Tripous chair attachment (paper Sec. IV).
     Frame: origin on the floor under the centre, x toward wheel 0, y left, z up. Deck radius 0.16 m, top at 0.165 m
     (Tripous plate and arms to 0.170 m); omni wheels radius 0.05 m at r = 0.15 m, 0 / 120 / 240 deg.
     Fits inside the chair's 0.38 m leg square (chair.xml) when both frames coincide. -->
<mujoco model="omnibot">
  <asset>
    <material name="omnibot_body" rgba="0.18 0.18 0.20 1" specular="0.4" shininess="0.5"/>
    <material name="omnibot_metal" rgba="0.70 0.71 0.74 1" specular="0.8" shininess="0.8"/>
    <material name="omnibot_wheel" rgba="0.05 0.05 0.05 1" specular="0.2"/>
    <material name="omnibot_led" rgba="0.0 0.85 1.0 1" emission="0.8"/>
    <material name="omnibot_grip" rgba="1.0 0.45 0.0 1" specular="0.2"/>
    <material name="omnibot_sonar" rgba="0.10 0.30 0.75 1" specular="0.3"/>
  </asset>
  <worldbody>
    <body name="omnibot" pos="0 0 0">
      <!-- chassis: motor block (r 0.11, z 0.03-0.105) under the round deck (r 0.16, z 0.105-0.165) -->
      <geom name="chassis" type="cylinder" size="0.11 0.0375" pos="0 0 0.0675" material="omnibot_body" contype="2" conaffinity="2" mass="1.6"/>
      <geom name="deck" type="cylinder" size="0.16 0.03" pos="0 0 0.135" material="omnibot_body" contype="2" conaffinity="2" mass="1.4"/>
      <!-- ARGB LED strip around the bottom of the deck (paper Sec. IV-A iii) -->
      <geom name="led_ring" type="cylinder" size="0.162 0.005" pos="0 0 0.113" material="omnibot_led" contype="2" conaffinity="2" mass="0.05"/>
      <!-- three omni wheels, radius 0.05, axles radial, wheel i at 120 i deg -->
      <geom name="wheel_0_geom" type="cylinder" size="0.05 0.015" pos="0.15 0 0.05" zaxis="1 0 0" material="omnibot_wheel" contype="2" conaffinity="2" mass="0.25"/>
      <geom name="wheel_0_plate" type="cylinder" size="0.036 0.0155" pos="0.15 0 0.05" zaxis="1 0 0" material="omnibot_metal" contype="2" conaffinity="2" mass="0.05"/>
      <geom name="motor_0" type="cylinder" size="0.018 0.03" pos="0.105 0 0.05" zaxis="1 0 0" material="omnibot_metal" contype="2" conaffinity="2" mass="0.15"/>
      <geom name="wheel_1_geom" type="cylinder" size="0.05 0.015" pos="-0.075 0.129904 0.05" zaxis="-0.5 0.866025 0" material="omnibot_wheel" contype="2" conaffinity="2" mass="0.25"/>
      <geom name="wheel_1_plate" type="cylinder" size="0.036 0.0155" pos="-0.075 0.129904 0.05" zaxis="-0.5 0.866025 0" material="omnibot_metal" contype="2" conaffinity="2" mass="0.05"/>
      <geom name="motor_1" type="cylinder" size="0.018 0.03" pos="-0.0525 0.090933 0.05" zaxis="-0.5 0.866025 0" material="omnibot_metal" contype="2" conaffinity="2" mass="0.15"/>
      <geom name="wheel_2_geom" type="cylinder" size="0.05 0.015" pos="-0.075 -0.129904 0.05" zaxis="-0.5 -0.866025 0" material="omnibot_wheel" contype="2" conaffinity="2" mass="0.25"/>
      <geom name="wheel_2_plate" type="cylinder" size="0.036 0.0155" pos="-0.075 -0.129904 0.05" zaxis="-0.5 -0.866025 0" material="omnibot_metal" contype="2" conaffinity="2" mass="0.05"/>
      <geom name="motor_2" type="cylinder" size="0.018 0.03" pos="-0.0525 -0.090933 0.05" zaxis="-0.5 -0.866025 0" material="omnibot_metal" contype="2" conaffinity="2" mass="0.15"/>
      <geom name="sonar_0" type="box" size="0.008 0.03 0.012" pos="0.055 0.095263 0.075" euler="0 0 60" material="omnibot_sonar" contype="2" conaffinity="2" mass="0.02"/>
      <geom name="sonar_1" type="box" size="0.008 0.03 0.012" pos="-0.11 0 0.075" euler="0 0 180" material="omnibot_sonar" contype="2" conaffinity="2" mass="0.02"/>
      <geom name="sonar_2" type="box" size="0.008 0.03 0.012" pos="0.055 -0.095263 0.075" euler="0 0 300" material="omnibot_sonar" contype="2" conaffinity="2" mass="0.02"/>
      <!-- Tripous attachment (paper Sec. IV, Fig. 4): arm roots at 45 + 120 k deg on the top plate; each arm bends
           toward one chair leg (front-left 45, back-left 135, front-right -45 deg) and ends in a vertical gripper
           pad centred at 0.12 m, 1 cm from the leg's inner corner; everything stays inside |x|, |y| <= 0.186 m. -->
      <geom name="tripous_plate" type="cylinder" size="0.07 0.0025" pos="0 0 0.1675" material="omnibot_metal" contype="2" conaffinity="2" mass="0.15"/>
      <geom name="arm_0_upper" type="capsule" size="0.008" fromto="0.035355 0.035355 0.162 0.120208 0.120208 0.162" material="omnibot_metal" contype="2" conaffinity="2" mass="0.06"/>
      <geom name="arm_0_lower" type="capsule" size="0.008" fromto="0.120208 0.120208 0.162 0.16617 0.16617 0.125" material="omnibot_metal" contype="2" conaffinity="2" mass="0.03"/>
      <geom name="arm_0_grip" type="cylinder" size="0.01 0.03" pos="0.175999 0.175999 0.12" material="omnibot_grip" contype="2" conaffinity="2" mass="0.03"/>
      <geom name="arm_1_upper" type="capsule" size="0.008" fromto="-0.048296 0.012941 0.162 -0.120208 0.120208 0.162" material="omnibot_metal" contype="2" conaffinity="2" mass="0.06"/>
      <geom name="arm_1_lower" type="capsule" size="0.008" fromto="-0.120208 0.120208 0.162 -0.16617 0.16617 0.125" material="omnibot_metal" contype="2" conaffinity="2" mass="0.03"/>
      <geom name="arm_1_grip" type="cylinder" size="0.01 0.03" pos="-0.175999 0.175999 0.12" material="omnibot_grip" contype="2" conaffinity="2" mass="0.03"/>
      <geom name="arm_2_upper" type="capsule" size="0.008" fromto="0.012941 -0.048296 0.162 0.120208 -0.120208 0.162" material="omnibot_metal" contype="2" conaffinity="2" mass="0.06"/>
      <geom name="arm_2_lower" type="capsule" size="0.008" fromto="0.120208 -0.120208 0.162 0.16617 -0.16617 0.125" material="omnibot_metal" contype="2" conaffinity="2" mass="0.03"/>
      <geom name="arm_2_grip" type="cylinder" size="0.01 0.03" pos="0.175999 -0.175999 0.12" material="omnibot_grip" contype="2" conaffinity="2" mass="0.03"/>
      <!-- wheel_i: wheel centre (z = 0.05 = wheel radius), z axis along the axle (radially out) -->
      <site name="wheel_0" pos="0.15 0 0.05" zaxis="1 0 0" size="0.01" group="4" rgba="0 1 0 0"/>
      <site name="wheel_1" pos="-0.075 0.129904 0.05" zaxis="-0.5 0.866025 0" size="0.01" group="4" rgba="0 1 0 0"/>
      <site name="wheel_2" pos="-0.075 -0.129904 0.05" zaxis="-0.5 -0.866025 0" size="0.01" group="4" rgba="0 1 0 0"/>
      <site name="grip_0" pos="0.175999 0.175999 0.12" size="0.01" group="4" rgba="0 1 0 0"/>
      <site name="grip_1" pos="-0.175999 0.175999 0.12" size="0.01" group="4" rgba="0 1 0 0"/>
      <site name="grip_2" pos="0.175999 -0.175999 0.12" size="0.01" group="4" rgba="0 1 0 0"/>
      <!-- where a carried chair's origin goes: the chair frame coincides with the robot frame -->
      <site name="payload" pos="0 0 0" size="0.01" group="4" rgba="0 1 0 0"/>
    </body>
  </worldbody>
</mujoco>
