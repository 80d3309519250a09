<!-- Autonomous industrial mobile manipulator (AIMM) of paper 002 (SHERLOCK, Sec. 2.1, Fig. 1): a four-module swerve-drive
     base (eight motors, 2 m/s software limit), a torso column at the front with 0.67 m of lift and +-350 deg of rotation
     carrying two UR10 (CB3) arms, a Schunk DPG-100-like pneumatic parallel gripper with an Azure-Kinect-like ToF camera on
     the right arm, a RealSense D435 on the torso, an IDS uEye docking camera and two Sick S300 scanners at diagonal
     corners. Names and frames: docs/mobile_manipulator_design.md ("Model contract"); models/README.md, "robots/aimm.xml".
     The paper gives no dimensions; the numbers below are ours, typical of such platforms.
     Frame: origin on the floor at the centre of the footprint (site `base`, the odometry frame), x forward, y left, z up.
     Body `aimm`, free joint `root`; it drives physically on its four wheel contacts.
     Base: chassis 1.20 x 0.80 m, deck top 0.506 m, ground clearance 0.06 m. Below the upper shell (z 0.25-0.50) a centre
     block, a spine to each end and an end bumper leave four wheel wells open to the sides. Mass 352.8 kg in all (100 kg
     battery low in the centre block); CoM (0.083, -0.005, 0.50) in the arms' zero pose.
     Swerve modules fl / fr / rl / rr at (+-0.45, +-0.28): body and hinge `steer_<m>` (axis z through the wheel centre,
     +-270 deg, armature 0.1, damping 40), child body `wheel_<m>` with hinge `drive_<m>` (axis = the module's y, so a
     positive rate rolls the wheel toward the module's +x), wheel r 0.10, half-width 0.035. Contact geom `tyre_<m>`: an
     ellipsoid 0.10 x 0.10 x 0.035 (group 3, hidden), 1/1, condim 3, friction 1: one contact point under the wheel, as a
     crowned tyre has (a flat cylinder touches at both rim edges and scrubs every turn); `tread_<m>` is its visual
     cylinder. Site `wheel_<m>` = wheel centre on the steer body: x = rolling direction, y = axle. A steered wheel sweeps
     r 0.106 about its axis, at least 1.9 cm inside the well's walls.
     Torso: fixed lower column (x 0.22-0.48, z 0.50-0.95); body `torso_column` (slide `torso_lift`, 0 to 0.67 m) and body
     `torso_shoulder` (hinge `torso_rotate`, +-350 deg, axis at x = 0.35) with the shoulder block (z 1.02-1.28 at lift 0).
     Arms: UR10 DH (d1 0.1273, a2 -0.612, a3 -0.5723, d4 0.163941, d5 0.1157, d6 0.0922; alpha pi/2, 0, 0, pi/2, -pi/2,
     0), built as ur5.xml is: body `<s>_ur10` = DH frame 0, body k at A_{k-1}(q = 0) with its hinge about local z, fixed
     flange body `<s>_tool0` = DH frame 6. Masses 7.1 / 12.7 / 4.27 / 2.0 / 2.0 / 0.365 kg (+ 4.0 kg base), UR's published
     centres of mass moved into the bodies, solid-cylinder inertias. Bases on wedges at the block's sides, (0.05, -+0.17,
     0.17) in `torso_shoulder` (world (0.40, -+0.17, 1.15) at lift 0), z axes horizontal 30 deg forward of -+y; the right
     arm's y axis is up, the left's down, so both zero poses stretch backward over the deck, mirrored. Joints +-360 deg
     (MJCF degrees; compiled ranges in rad). Links visual only (0/0). The right arm reaches a table top 0.8 m high 0.6 to
     1.0 m ahead of the front face with the tool pointing down, torso down and straight.
     Gripper on `right_tool0`: tool changer (z 0-0.025), housing 100 x 130 mm (z 0.025-0.12), bodies and slides
     `right_finger_a` (+y) / `right_finger_b` (-y), 0 (closed: pad faces 1 mm off the centre plane) to 0.05 m each;
     fingers and pads 4/4 (stiff contacts, solref 0.004) to z 0.22; site `right_tcp` at (0, 0, 0.22), midway between the
     fingertips, axes = tool0's. Left arm: a flange cap and site `left_flange` (= tool0).
     Cameras (MuJoCo convention: looks along -z, y up; each has a site `<name>_optical` at the same point in the OpenCV
     optical convention, z forward, x right, y down):
       `torso_d435`  on the lower column's front face at (0.495, 0, 0.90), 30 deg below the horizon, image right = -y;
                     fovy 42.6 (D435 colour, 640 x 480: fx = fy = 615.6 px). Sees the floor from 1.2 m ahead, not the base.
       `docking_cam` at the base front centre (0.631, 0, 0.40), level along +x; fovy 45 (IDS uEye, meant for 640 x 512 or
                     1280 x 1024 at 20 Hz: fy = 256 / tan(22.5 deg) = 618 px at 512 rows). Sees only what is ahead.
       `wrist_tof`   on a bracket on the gripper's +x side, at (0.10, 0, 0.10) in `right_tool0`, looking along tool z,
                     image up = -tool x (toward the fingers); fovy 65 (Azure Kinect NFOV unbinned, 640 x 576: fx = fy =
                     452 px; the real 75 deg width is 70.6 here). The open fingers stay just above the top edge
                     (36.9 deg off axis at their tips, the half-height is 32.5).
     Lasers: sites `laser_front` (0.625, 0.425, 0.20), 0 bearing at yaw +45 deg, and `laser_rear` (-0.625, -0.425, 0.20),
     -135 deg (Sick S300: 270 deg at 0.5 deg, 0-30 m; x = 0 bearing, z up); together 360 deg. Each sits in a housing body
     `<site>_mount` 2.5 cm proud of the chassis faces, so the scan plane passes outside the chassis and the wheel wells;
     cast rays with bodyexclude = that body.
     Sites `dock_connector` (0.60, 0, 0.32): the charging plate on the front face, x out of the face, z up.
     Collision: tyres 1/1 (floor, walls); chassis, bumpers, column, torso, mounts, laser and camera housings 2/2 (walls 3/3,
     racks and workstations 2/2; never the floor); arm links and gripper housing visual only (0/0); fingers 4/4 (parts).
     Angles in MJCF degrees. No default classes; names local; materials prefixed aimm_. -->
<mujoco model="aimm">
  <asset>
    <material name="aimm_body" rgba="0.93 0.93 0.91 1" specular="0.3" shininess="0.4"/>
    <material name="aimm_accent" rgba="0.90 0.45 0.08 1" specular="0.3" shininess="0.4"/>
    <material name="aimm_dark" rgba="0.13 0.13 0.14 1" specular="0.3"/>
    <material name="aimm_battery" rgba="0.2 0.3 0.2 1"/>
    <material name="aimm_rubber" rgba="0.05 0.05 0.05 1" specular="0.1"/>
    <material name="aimm_hub" rgba="0.55 0.56 0.58 1" specular="0.6" shininess="0.7"/>
    <material name="aimm_steel" rgba="0.62 0.63 0.66 1" specular="0.7" shininess="0.7"/>
    <material name="aimm_column" rgba="0.30 0.32 0.35 1" specular="0.4" shininess="0.5"/>
    <material name="aimm_ur_link" rgba="0.75 0.76 0.78 1" specular="0.35" shininess="0.4"/>
    <material name="aimm_ur_cap" rgba="0.22 0.27 0.35 1" specular="0.3" shininess="0.4"/>
    <material name="aimm_gripper" rgba="0.45 0.55 0.70 1" specular="0.5" shininess="0.6"/>
    <material name="aimm_sick" rgba="0.95 0.80 0.10 1" specular="0.3"/>
    <material name="aimm_glass" rgba="0.01 0.01 0.02 1" specular="0.9" shininess="0.9"/>
    <material name="aimm_d435" rgba="0.55 0.56 0.58 1" specular="0.6" shininess="0.6"/>
    <material name="aimm_contact" rgba="0.80 0.60 0.20 1" specular="0.8" shininess="0.8"/>
  </asset>
  <worldbody>
    <body name="aimm" pos="0 0 0">
      <freejoint name="root"/>
      <!-- chassis: the upper shell (z 0.25-0.50) spans the whole footprint; below it (z 0.06-0.25) a centre block between
        the axles, a spine to each end between the wheel wells and an end bumper, so each wheel well (open to the side)
        leaves >= 1.9 cm round the circle a steered wheel sweeps (r 0.106 about its steer axis) -->
      <geom name="chassis_upper" type="box" size="0.6 0.4 0.125" pos="0 0 0.375" material="aimm_body" contype="2" conaffinity="2" mass="55"/>
      <geom name="deck" type="box" size="0.595 0.395 0.004" pos="0 0 0.502" material="aimm_dark" contype="2" conaffinity="2" mass="3"/>
      <geom name="stripe_left" type="box" size="0.6 0.002 0.02" pos="0 0.401 0.44" material="aimm_accent" contype="0" conaffinity="0" mass="0.01"/>
      <geom name="stripe_right" type="box" size="0.6 0.002 0.02" pos="0 -0.401 0.44" material="aimm_accent" contype="0" conaffinity="0" mass="0.01"/>
      <geom name="chassis_centre" type="box" size="0.32 0.4 0.095" pos="0 0 0.155" material="aimm_body" contype="2" conaffinity="2" mass="12"/>
      <geom name="spine_front" type="box" size="0.1275 0.16 0.095" pos="0.4475 0 0.155" material="aimm_body" contype="2" conaffinity="2" mass="3"/>
      <geom name="spine_rear" type="box" size="0.1275 0.16 0.095" pos="-0.4475 0 0.155" material="aimm_body" contype="2" conaffinity="2" mass="3"/>
      <geom name="bumper_front" type="box" size="0.0125 0.4 0.095" pos="0.5875 0 0.155" material="aimm_dark" contype="2" conaffinity="2" mass="2"/>
      <geom name="bumper_rear" type="box" size="0.0125 0.4 0.095" pos="-0.5875 0 0.155" material="aimm_dark" contype="2" conaffinity="2" mass="2"/>
      <!-- LiFePO4 battery pack, 100 kg, low in the centre block (inside it: no contacts of its own) -->
      <geom name="battery" type="box" size="0.28 0.3 0.07" pos="0 0 0.15" material="aimm_battery" contype="0" conaffinity="0" mass="100"/>
      <!-- docking: charging connector plate (front face centre, z 0.29-0.35) and the IDS uEye above it (lens at z 0.40) -->
      <geom name="dock_plate" type="box" size="0.01 0.08 0.03" pos="0.61 0 0.32" material="aimm_dark" contype="2" conaffinity="2" mass="0.4"/>
      <geom name="dock_contact_left" type="box" size="0.003 0.012 0.012" pos="0.623 0.04 0.32" material="aimm_contact" contype="0" conaffinity="0" mass="0.01"/>
      <geom name="dock_contact_right" type="box" size="0.003 0.012 0.012" pos="0.623 -0.04 0.32" material="aimm_contact" contype="0" conaffinity="0" mass="0.01"/>
      <geom name="docking_cam_housing" type="box" size="0.01 0.0175 0.0175" pos="0.61 0 0.4" material="aimm_d435" contype="2" conaffinity="2" mass="0.2"/>
      <geom name="docking_cam_lens" type="cylinder" size="0.014" fromto="0.62 0 0.4 0.63 0 0.4" material="aimm_glass" contype="2" conaffinity="2" mass="0.05"/>
      <site name="base" pos="0 0 0" size="0.02" group="4" rgba="0 1 0 0"/>
      <site name="dock_connector" pos="0.6 0 0.32" size="0.02" group="4" rgba="0 1 0 0"/>
      <!-- docking_cam: level along +x (image right = -y); docking_cam_optical: OpenCV optical frame at the same point -->
      <camera name="docking_cam" pos="0.631 0 0.4" xyaxes="0 -1 0 0 0 1" fovy="45"/>
      <site name="docking_cam_optical" pos="0.631 0 0.4" xyaxes="0 -1 0 0 0 -1" size="0.01" group="4" rgba="0 1 0 0"/>
      <!-- fixed lower torso column on the deck front (x 0.22-0.48, z 0.50-0.95); the D435 on its front face at z 0.90,
        30 deg down: optical centre (0.495, 0, 0.90) -->
      <geom name="column_base" type="box" size="0.13 0.13 0.225" pos="0.35 0 0.725" material="aimm_column" contype="2" conaffinity="2" mass="25"/>
      <geom name="torso_d435_housing" type="box" size="0.0125 0.045 0.0125" pos="0.4832 0 0.9063" euler="0 30 0" material="aimm_d435" contype="2" conaffinity="2" mass="0.072"/>
      <camera name="torso_d435" pos="0.495 0 0.9" xyaxes="0 -1 0 0.5 0 0.866025" fovy="42.6"/>
      <site name="torso_d435_optical" pos="0.495 0 0.9" xyaxes="0 -1 0 -0.5 0 -0.866025" size="0.01" group="4" rgba="0 1 0 0"/>
      <!-- Sick S300 scanners at diagonal corners, proud of the chassis by 2.5 cm each way; the scan plane (z 0.20) passes
        outside the chassis faces and the wheel wells. Each housing is a body of its own so that a ray cast from its
        site can leave it out (mj_ray bodyexclude). Site x = 0 bearing, z up. -->
      <body name="laser_front_mount" pos="0.625 0.425 0.2" euler="0 0 45">
        <geom name="laser_front_housing" type="box" size="0.05 0.05 0.06" pos="-0.005 0 0.055" material="aimm_sick" mass="0.8" contype="2" conaffinity="2"/>
        <geom name="laser_front_foot" type="box" size="0.05 0.05 0.02" pos="-0.005 0 -0.045" material="aimm_sick" mass="0.3" contype="2" conaffinity="2"/>
        <geom name="laser_front_window" type="cylinder" size="0.048 0.025" pos="0 0 0" material="aimm_glass" mass="0.1" contype="2" conaffinity="2"/>
        <site name="laser_front" pos="0 0 0" size="0.02" group="4" rgba="1 1 0 0"/>
      </body>
      <body name="laser_rear_mount" pos="-0.625 -0.425 0.2" euler="0 0 -135">
        <geom name="laser_rear_housing" type="box" size="0.05 0.05 0.06" pos="-0.005 0 0.055" material="aimm_sick" mass="0.8" contype="2" conaffinity="2"/>
        <geom name="laser_rear_foot" type="box" size="0.05 0.05 0.02" pos="-0.005 0 -0.045" material="aimm_sick" mass="0.3" contype="2" conaffinity="2"/>
        <geom name="laser_rear_window" type="cylinder" size="0.048 0.025" pos="0 0 0" material="aimm_glass" mass="0.1" contype="2" conaffinity="2"/>
        <site name="laser_rear" pos="0 0 0" size="0.02" group="4" rgba="1 1 0 0"/>
      </body>
      <!-- swerve modules: steer hinge through the wheel centre (zero scrub radius); site wheel_<m> = wheel centre, x = the
        rolling direction, y = the axle; tyre r 0.10, half-width 0.035 -->
      <body name="steer_fl" pos="0.45 0.28 0.1">
        <joint name="steer_fl" type="hinge" axis="0 0 1" limited="true" range="-270 270" armature="0.1" damping="40"/>
        <geom name="steer_fl_ring" type="cylinder" size="0.075 0.02" pos="0 0 0.13" material="aimm_dark" mass="3" contype="0" conaffinity="0"/>
        <geom name="steer_fl_fork_l" type="box" size="0.035 0.005 0.07" pos="0 0.05 0.06" material="aimm_dark" mass="1.5" contype="0" conaffinity="0"/>
        <geom name="steer_fl_fork_r" type="box" size="0.035 0.005 0.07" pos="0 -0.05 0.06" material="aimm_dark" mass="1.5" contype="0" conaffinity="0"/>
        <site name="wheel_fl" pos="0 0 0" size="0.02" group="4" rgba="0 1 0 0"/>
        <body name="wheel_fl" pos="0 0 0">
          <joint name="drive_fl" type="hinge" axis="0 1 0" armature="0.05" damping="0.05"/>
          <geom name="tread_fl" type="cylinder" size="0.1 0.035" zaxis="0 1 0" material="aimm_rubber" mass="3.5" contype="0" conaffinity="0"/>
          <geom name="tyre_fl" type="ellipsoid" size="0.1 0.1 0.035" zaxis="0 1 0" group="3" material="aimm_rubber" contype="1" conaffinity="1" condim="3" friction="1 0.005 0.0001" mass="0.01"/>
          <geom name="hub_fl" type="cylinder" size="0.06 0.037" zaxis="0 1 0" material="aimm_hub" mass="0.5" contype="0" conaffinity="0"/>
          <geom name="hub_fl_mark" type="box" size="0.05 0.0375 0.008" material="aimm_dark" mass="0.01" contype="0" conaffinity="0"/>
        </body>
      </body>
      <body name="steer_fr" pos="0.45 -0.28 0.1">
        <joint name="steer_fr" type="hinge" axis="0 0 1" limited="true" range="-270 270" armature="0.1" damping="40"/>
        <geom name="steer_fr_ring" type="cylinder" size="0.075 0.02" pos="0 0 0.13" material="aimm_dark" mass="3" contype="0" conaffinity="0"/>
        <geom name="steer_fr_fork_l" type="box" size="0.035 0.005 0.07" pos="0 0.05 0.06" material="aimm_dark" mass="1.5" contype="0" conaffinity="0"/>
        <geom name="steer_fr_fork_r" type="box" size="0.035 0.005 0.07" pos="0 -0.05 0.06" material="aimm_dark" mass="1.5" contype="0" conaffinity="0"/>
        <site name="wheel_fr" pos="0 0 0" size="0.02" group="4" rgba="0 1 0 0"/>
        <body name="wheel_fr" pos="0 0 0">
          <joint name="drive_fr" type="hinge" axis="0 1 0" armature="0.05" damping="0.05"/>
          <geom name="tread_fr" type="cylinder" size="0.1 0.035" zaxis="0 1 0" material="aimm_rubber" mass="3.5" contype="0" conaffinity="0"/>
          <geom name="tyre_fr" type="ellipsoid" size="0.1 0.1 0.035" zaxis="0 1 0" group="3" material="aimm_rubber" contype="1" conaffinity="1" condim="3" friction="1 0.005 0.0001" mass="0.01"/>
          <geom name="hub_fr" type="cylinder" size="0.06 0.037" zaxis="0 1 0" material="aimm_hub" mass="0.5" contype="0" conaffinity="0"/>
          <geom name="hub_fr_mark" type="box" size="0.05 0.0375 0.008" material="aimm_dark" mass="0.01" contype="0" conaffinity="0"/>
        </body>
      </body>
      <body name="steer_rl" pos="-0.45 0.28 0.1">
        <joint name="steer_rl" type="hinge" axis="0 0 1" limited="true" range="-270 270" armature="0.1" damping="40"/>
        <geom name="steer_rl_ring" type="cylinder" size="0.075 0.02" pos="0 0 0.13" material="aimm_dark" mass="3" contype="0" conaffinity="0"/>
        <geom name="steer_rl_fork_l" type="box" size="0.035 0.005 0.07" pos="0 0.05 0.06" material="aimm_dark" mass="1.5" contype="0" conaffinity="0"/>
        <geom name="steer_rl_fork_r" type="box" size="0.035 0.005 0.07" pos="0 -0.05 0.06" material="aimm_dark" mass="1.5" contype="0" conaffinity="0"/>
        <site name="wheel_rl" pos="0 0 0" size="0.02" group="4" rgba="0 1 0 0"/>
        <body name="wheel_rl" pos="0 0 0">
          <joint name="drive_rl" type="hinge" axis="0 1 0" armature="0.05" damping="0.05"/>
          <geom name="tread_rl" type="cylinder" size="0.1 0.035" zaxis="0 1 0" material="aimm_rubber" mass="3.5" contype="0" conaffinity="0"/>
          <geom name="tyre_rl" type="ellipsoid" size="0.1 0.1 0.035" zaxis="0 1 0" group="3" material="aimm_rubber" contype="1" conaffinity="1" condim="3" friction="1 0.005 0.0001" mass="0.01"/>
          <geom name="hub_rl" type="cylinder" size="0.06 0.037" zaxis="0 1 0" material="aimm_hub" mass="0.5" contype="0" conaffinity="0"/>
          <geom name="hub_rl_mark" type="box" size="0.05 0.0375 0.008" material="aimm_dark" mass="0.01" contype="0" conaffinity="0"/>
        </body>
      </body>
      <body name="steer_rr" pos="-0.45 -0.28 0.1">
        <joint name="steer_rr" type="hinge" axis="0 0 1" limited="true" range="-270 270" armature="0.1" damping="40"/>
        <geom name="steer_rr_ring" type="cylinder" size="0.075 0.02" pos="0 0 0.13" material="aimm_dark" mass="3" contype="0" conaffinity="0"/>
        <geom name="steer_rr_fork_l" type="box" size="0.035 0.005 0.07" pos="0 0.05 0.06" material="aimm_dark" mass="1.5" contype="0" conaffinity="0"/>
        <geom name="steer_rr_fork_r" type="box" size="0.035 0.005 0.07" pos="0 -0.05 0.06" material="aimm_dark" mass="1.5" contype="0" conaffinity="0"/>
        <site name="wheel_rr" pos="0 0 0" size="0.02" group="4" rgba="0 1 0 0"/>
        <body name="wheel_rr" pos="0 0 0">
          <joint name="drive_rr" type="hinge" axis="0 1 0" armature="0.05" damping="0.05"/>
          <geom name="tread_rr" type="cylinder" size="0.1 0.035" zaxis="0 1 0" material="aimm_rubber" mass="3.5" contype="0" conaffinity="0"/>
          <geom name="tyre_rr" type="ellipsoid" size="0.1 0.1 0.035" zaxis="0 1 0" group="3" material="aimm_rubber" contype="1" conaffinity="1" condim="3" friction="1 0.005 0.0001" mass="0.01"/>
          <geom name="hub_rr" type="cylinder" size="0.06 0.037" zaxis="0 1 0" material="aimm_hub" mass="0.5" contype="0" conaffinity="0"/>
          <geom name="hub_rr_mark" type="box" size="0.05 0.0375 0.008" material="aimm_dark" mass="0.01" contype="0" conaffinity="0"/>
        </body>
      </body>
      <!-- torso lift: inner column (0.20 x 0.20, 0.72 long) sliding out of the lower column, 0 to 0.67 m -->
      <body name="torso_column" pos="0.35 0 0.95">
        <joint name="torso_lift" type="slide" axis="0 0 1" limited="true" range="0 0.67" armature="20" damping="15000"/>
        <geom name="torso_inner_column" type="box" size="0.1 0.1 0.36" pos="0 0 -0.33" material="aimm_steel" contype="2" conaffinity="2" mass="15"/>
        <!-- torso rotation stage and the shoulder block (z 0.04-0.30 above the stage) carrying both arms -->
        <body name="torso_shoulder" pos="0 0 0.03">
          <joint name="torso_rotate" type="hinge" axis="0 0 1" limited="true" range="-350 350" armature="5" damping="1000"/>
          <geom name="torso_turntable" type="cylinder" size="0.12 0.02" pos="0 0 0.02" material="aimm_dark" contype="2" conaffinity="2" mass="5"/>
          <geom name="shoulder_block" type="box" size="0.12 0.14 0.13" pos="0 0 0.17" material="aimm_body" contype="2" conaffinity="2" mass="15"/>
          <geom name="shoulder_band" type="box" size="0.121 0.141 0.015" pos="0 0 0.27" material="aimm_accent" contype="0" conaffinity="0" mass="0.01"/>
          <!-- arm mounts: wedges on the block sides; arm base z axes horizontal, 30 deg forward of the block's +-y -->
          <geom name="mount_right" type="box" size="0.1 0.1 0.02" pos="0.04 -0.1527 0.17" xyaxes="0.866025 0.5 0 0 0 1" material="aimm_column" contype="2" conaffinity="2" mass="1"/>
          <geom name="mount_left" type="box" size="0.1 0.1 0.02" pos="0.04 0.1527 0.17" xyaxes="-0.866025 0.5 0 0 0 1" material="aimm_column" contype="2" conaffinity="2" mass="1"/>
          <!-- right UR10: DH frame 0 at (0.05, -0.17, 0.17), z = (0.5, -0.866, 0), y up -->
          <body name="right_ur10" pos="0.05 -0.17 0.17" xyaxes="0.866025 0.5 0 0 0 1">
            <inertial pos="0 0 0.02" mass="4.0" diaginertia="0.0113 0.0113 0.0181"/>
            <geom name="right_base_mount" type="cylinder" size="0.095 0.005" pos="0 0 0.005" material="aimm_ur_link" contype="0" conaffinity="0"/>
            <geom name="right_base_housing" type="cylinder" size="0.08 0.012" pos="0 0 0.022" material="aimm_ur_link" contype="0" conaffinity="0"/>
            <geom name="right_base_cap" type="cylinder" size="0.0805 0.003" pos="0 0 0.037" material="aimm_ur_cap" contype="0" conaffinity="0"/>
            <!-- body 1 = DH frame 0 rotated by q1 -->
            <body name="right_shoulder_link" pos="0 0 0">
              <joint name="right_shoulder_pan" type="hinge" pos="0 0 0" axis="0 0 1" limited="true" range="-360 360" armature="0.2" damping="100"/>
              <!-- COM: UR (0.021, 0, 0.027) in frame 1 -> (0.021, -0.027, 0.1273) here -->
              <inertial pos="0.021 -0.027 0.1273" mass="7.1" diaginertia="0.029154 0.029154 0.019969"/>
              <geom name="right_pan_housing" type="cylinder" size="0.075" fromto="0 0 0.04 0 0 0.1273" material="aimm_ur_link" contype="0" conaffinity="0"/>
              <geom name="right_lift_housing" type="cylinder" size="0.075" fromto="0 0.075 0.1273 0 -0.10 0.1273" material="aimm_ur_link" contype="0" conaffinity="0"/>
              <geom name="right_lift_cap" type="cylinder" size="0.073" fromto="0 0.088 0.1273 0 0.075 0.1273" material="aimm_ur_cap" contype="0" conaffinity="0"/>
              <!-- body 2 at A_1(0): d1 = 0.1273, alpha1 = pi/2 -->
              <body name="right_upper_arm_link" pos="0 0 0.1273" quat="0.7071067811865476 0.7071067811865476 0 0">
                <joint name="right_shoulder_lift" type="hinge" pos="0 0 0" axis="0 0 1" limited="true" range="-360 360" armature="0.2" damping="100"/>
                <!-- COM: UR (0.38, 0, 0.158) in frame 2 -> (-0.232, 0, 0.158) here; tube along x -->
                <inertial pos="-0.232 0 0.158" mass="12.7" diaginertia="0.0229 0.4078 0.4078"/>
                <geom name="right_shoulder_housing" type="cylinder" size="0.075" fromto="0 0 0.10 0 0 0.285" material="aimm_ur_link" contype="0" conaffinity="0"/>
                <geom name="right_shoulder_cap" type="cylinder" size="0.073" fromto="0 0 0.285 0 0 0.298" material="aimm_ur_cap" contype="0" conaffinity="0"/>
                <geom name="right_upper_arm_tube" type="cylinder" size="0.06" fromto="-0.03 0 0.220941 -0.585 0 0.220941" material="aimm_ur_link" contype="0" conaffinity="0"/>
                <geom name="right_elbow_outer_housing" type="cylinder" size="0.062" fromto="-0.612 0 0.125 -0.612 0 0.28" material="aimm_ur_link" contype="0" conaffinity="0"/>
                <geom name="right_elbow_outer_cap" type="cylinder" size="0.06" fromto="-0.612 0 0.28 -0.612 0 0.292" material="aimm_ur_cap" contype="0" conaffinity="0"/>
                <!-- body 3 at A_2(0): a2 = -0.612 -->
                <body name="right_forearm_link" pos="-0.612 0 0">
                  <joint name="right_elbow" type="hinge" pos="0 0 0" axis="0 0 1" limited="true" range="-360 360" armature="0.2" damping="60"/>
                  <!-- COM: UR (0.24, 0, 0.068) in frame 3 -> (-0.3323, 0, 0.068) here -->
                  <inertial pos="-0.3323 0 0.068" mass="4.27" diaginertia="0.00432 0.1187 0.1187"/>
                  <geom name="right_elbow_inner_housing" type="cylinder" size="0.062" fromto="0 0 -0.005 0 0 0.125" material="aimm_ur_link" contype="0" conaffinity="0"/>
                  <geom name="right_elbow_inner_cap" type="cylinder" size="0.06" fromto="0 0 -0.017 0 0 -0.005" material="aimm_ur_cap" contype="0" conaffinity="0"/>
                  <geom name="right_forearm_tube" type="cylinder" size="0.045" fromto="-0.03 0 0.049041 -0.54 0 0.049041" material="aimm_ur_link" contype="0" conaffinity="0"/>
                  <geom name="right_wrist_1_housing" type="cylinder" size="0.046" fromto="-0.5723 0 0.0 -0.5723 0 0.10" material="aimm_ur_link" contype="0" conaffinity="0"/>
                  <geom name="right_wrist_1_cap" type="cylinder" size="0.044" fromto="-0.5723 0 -0.01 -0.5723 0 0.0" material="aimm_ur_cap" contype="0" conaffinity="0"/>
                  <!-- body 4 at A_3(0): a3 = -0.5723 -->
                  <body name="right_wrist_1_link" pos="-0.5723 0 0">
                    <joint name="right_wrist_1" type="hinge" pos="0 0 0" axis="0 0 1" limited="true" range="-360 360" armature="0.1" damping="10"/>
                    <!-- COM: UR (0, 0.007, 0.018) in frame 4 -> (0, -0.018, 0.170941) here -->
                    <inertial pos="0 -0.018 0.170941" mass="2.0" diaginertia="0.00341 0.00341 0.002025"/>
                    <geom name="right_wrist_1_body" type="cylinder" size="0.046" fromto="0 0 0.10 0 0 0.163941" material="aimm_ur_link" contype="0" conaffinity="0"/>
                    <geom name="right_wrist_2_motor" type="cylinder" size="0.046" fromto="0 0.046 0.163941 0 -0.04 0.163941" material="aimm_ur_link" contype="0" conaffinity="0"/>
                    <geom name="right_wrist_2_cap" type="cylinder" size="0.044" fromto="0 0.057 0.163941 0 0.046 0.163941" material="aimm_ur_cap" contype="0" conaffinity="0"/>
                    <!-- body 5 at A_4(0): d4 = 0.163941, alpha4 = pi/2 -->
                    <body name="right_wrist_2_link" pos="0 0 0.163941" quat="0.7071067811865476 0.7071067811865476 0 0">
                      <joint name="right_wrist_2" type="hinge" pos="0 0 0" axis="0 0 1" limited="true" range="-360 360" armature="0.1" damping="10"/>
                      <!-- COM: UR (0, 0.007, 0.018) in frame 5 -> (0, 0.018, 0.1087) here -->
                      <inertial pos="0 0.018 0.1087" mass="2.0" diaginertia="0.00341 0.00341 0.002025"/>
                      <geom name="right_wrist_2_body" type="cylinder" size="0.046" fromto="0 0 0.04 0 0 0.1157" material="aimm_ur_link" contype="0" conaffinity="0"/>
                      <geom name="right_wrist_3_motor" type="cylinder" size="0.046" fromto="0 -0.046 0.1157 0 0.04 0.1157" material="aimm_ur_link" contype="0" conaffinity="0"/>
                      <geom name="right_wrist_3_cap" type="cylinder" size="0.044" fromto="0 -0.057 0.1157 0 -0.046 0.1157" material="aimm_ur_cap" contype="0" conaffinity="0"/>
                      <!-- body 6 at A_5(0): d5 = 0.1157, alpha5 = -pi/2 -->
                      <body name="right_wrist_3_link" pos="0 0 0.1157" quat="0.7071067811865476 -0.7071067811865476 0 0">
                        <joint name="right_wrist_3" type="hinge" pos="0 0 0" axis="0 0 1" limited="true" range="-360 360" armature="0.1" damping="10"/>
                        <!-- COM: UR (0, 0, -0.026) in frame 6 -> (0, 0, 0.0662) here -->
                        <inertial pos="0 0 0.0662" mass="0.365" diaginertia="0.000233 0.000233 0.00037"/>
                        <geom name="right_wrist_3_body" type="cylinder" size="0.046" fromto="0 0 0.04 0 0 0.072" material="aimm_ur_link" contype="0" conaffinity="0"/>
                        <geom name="right_wrist_3_ring" type="cylinder" size="0.0465" fromto="0 0 0.072 0 0 0.082" material="aimm_ur_cap" contype="0" conaffinity="0"/>
                        <geom name="right_flange" type="cylinder" size="0.0315" fromto="0 0 0.082 0 0 0.0922" material="aimm_steel" contype="0" conaffinity="0"/>
                        <!-- DH frame 6 at A_6(0): d6 = 0.0922 -->
                        <body name="right_tool0" pos="0 0 0.0922">
                          <!-- pneumatic tool changer (z 0-0.025) and Schunk DPG-100-like housing (z 0.025-0.12, 100 x 130 mm) -->
                          <geom name="right_tool_changer" type="cylinder" size="0.045 0.0125" pos="0 0 0.0125" material="aimm_steel" mass="0.4" contype="0" conaffinity="0"/>
                          <geom name="right_gripper_housing" type="box" size="0.05 0.065 0.0475" pos="0 0 0.0725" material="aimm_gripper" mass="1.4" contype="0" conaffinity="0"/>
                          <!-- Azure-Kinect-like ToF on a bracket on the housing's +x side: lens at (0.10, 0, 0.10), looking along tool z -->
                          <geom name="right_tof_bracket" type="box" size="0.02 0.03 0.005" pos="0.065 0 0.04" material="aimm_dark" mass="0.05" contype="0" conaffinity="0"/>
                          <geom name="right_tof_housing" type="box" size="0.02 0.051 0.0315" pos="0.10 0 0.0685" material="aimm_dark" mass="0.44" contype="0" conaffinity="0"/>
                          <geom name="right_tof_glass" type="box" size="0.018 0.045 0.0005" pos="0.10 0 0.0995" material="aimm_glass" mass="0.001" contype="0" conaffinity="0"/>
                          <!-- wrist_tof: MuJoCo camera (looks along its -z = tool z; image up = -tool x, toward the fingers, so they
                            stay above the top edge); site wrist_tof_optical: the same point in the OpenCV optical frame -->
                          <camera name="wrist_tof" pos="0.10 0 0.1" xyaxes="0 -1 0 -1 0 0" fovy="65"/>
                          <site name="wrist_tof_optical" pos="0.10 0 0.1" xyaxes="0 -1 0 1 0 0" size="0.01" group="4" rgba="0 1 0 0"/>
                          <!-- TCP: midway between the fingertips, axes = tool0's (z along the approach, fingers move along +-y) -->
                          <site name="right_tcp" pos="0 0 0.22" size="0.01" group="4" rgba="1 0 0 0"/>
                          <!-- finger a: slides along +y from closed (0: pad face 1 mm off the centre plane) to 0.05 m open -->
                          <body name="right_finger_a" pos="0 0 0.12">
                            <joint name="right_finger_a" type="slide" axis="0 1 0" limited="true" range="0 0.05" armature="0.05" damping="1000"/>
                            <geom name="right_jaw_a" type="box" size="0.016 0.015 0.008" pos="0 0.016 0.008" material="aimm_steel" mass="0.08" contype="0" conaffinity="0"/>
                            <geom name="right_finger_a" type="box" size="0.01 0.006 0.05" pos="0 0.011 0.05" material="aimm_gripper" contype="4" conaffinity="4" condim="4" friction="1 0.02 0.001" solref="0.004 1" solimp="0.95 0.99 0.001" mass="0.06"/>
                            <geom name="right_pad_a" type="box" size="0.01 0.002 0.025" pos="0 0.003 0.075" material="aimm_rubber" contype="4" conaffinity="4" condim="4" friction="1.2 0.02 0.001" solref="0.004 1" solimp="0.95 0.99 0.001" mass="0.01"/>
                          </body>
                          <!-- finger b: slides along -y from closed (0: pad face 1 mm off the centre plane) to 0.05 m open -->
                          <body name="right_finger_b" pos="0 0 0.12">
                            <joint name="right_finger_b" type="slide" axis="0 -1 0" limited="true" range="0 0.05" armature="0.05" damping="1000"/>
                            <geom name="right_jaw_b" type="box" size="0.016 0.015 0.008" pos="0 -0.016 0.008" material="aimm_steel" mass="0.08" contype="0" conaffinity="0"/>
                            <geom name="right_finger_b" type="box" size="0.01 0.006 0.05" pos="0 -0.011 0.05" material="aimm_gripper" contype="4" conaffinity="4" condim="4" friction="1 0.02 0.001" solref="0.004 1" solimp="0.95 0.99 0.001" mass="0.06"/>
                            <geom name="right_pad_b" type="box" size="0.01 0.002 0.025" pos="0 -0.003 0.075" material="aimm_rubber" contype="4" conaffinity="4" condim="4" friction="1.2 0.02 0.001" solref="0.004 1" solimp="0.95 0.99 0.001" mass="0.01"/>
                          </body>
                        </body>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
          <!-- left UR10: DH frame 0 at (0.05, 0.17, 0.17), z = (0.5, 0.866, 0), y down (the zero pose mirrors the right arm) -->
          <body name="left_ur10" pos="0.05 0.17 0.17" xyaxes="0.866025 -0.5 0 0 0 -1">
            <inertial pos="0 0 0.02" mass="4.0" diaginertia="0.0113 0.0113 0.0181"/>
            <geom name="left_base_mount" type="cylinder" size="0.095 0.005" pos="0 0 0.005" material="aimm_ur_link" contype="0" conaffinity="0"/>
            <geom name="left_base_housing" type="cylinder" size="0.08 0.012" pos="0 0 0.022" material="aimm_ur_link" contype="0" conaffinity="0"/>
            <geom name="left_base_cap" type="cylinder" size="0.0805 0.003" pos="0 0 0.037" material="aimm_ur_cap" contype="0" conaffinity="0"/>
            <!-- body 1 = DH frame 0 rotated by q1 -->
            <body name="left_shoulder_link" pos="0 0 0">
              <joint name="left_shoulder_pan" type="hinge" pos="0 0 0" axis="0 0 1" limited="true" range="-360 360" armature="0.2" damping="100"/>
              <!-- COM: UR (0.021, 0, 0.027) in frame 1 -> (0.021, -0.027, 0.1273) here -->
              <inertial pos="0.021 -0.027 0.1273" mass="7.1" diaginertia="0.029154 0.029154 0.019969"/>
              <geom name="left_pan_housing" type="cylinder" size="0.075" fromto="0 0 0.04 0 0 0.1273" material="aimm_ur_link" contype="0" conaffinity="0"/>
              <geom name="left_lift_housing" type="cylinder" size="0.075" fromto="0 0.075 0.1273 0 -0.10 0.1273" material="aimm_ur_link" contype="0" conaffinity="0"/>
              <geom name="left_lift_cap" type="cylinder" size="0.073" fromto="0 0.088 0.1273 0 0.075 0.1273" material="aimm_ur_cap" contype="0" conaffinity="0"/>
              <!-- body 2 at A_1(0): d1 = 0.1273, alpha1 = pi/2 -->
              <body name="left_upper_arm_link" pos="0 0 0.1273" quat="0.7071067811865476 0.7071067811865476 0 0">
                <joint name="left_shoulder_lift" type="hinge" pos="0 0 0" axis="0 0 1" limited="true" range="-360 360" armature="0.2" damping="100"/>
                <!-- COM: UR (0.38, 0, 0.158) in frame 2 -> (-0.232, 0, 0.158) here; tube along x -->
                <inertial pos="-0.232 0 0.158" mass="12.7" diaginertia="0.0229 0.4078 0.4078"/>
                <geom name="left_shoulder_housing" type="cylinder" size="0.075" fromto="0 0 0.10 0 0 0.285" material="aimm_ur_link" contype="0" conaffinity="0"/>
                <geom name="left_shoulder_cap" type="cylinder" size="0.073" fromto="0 0 0.285 0 0 0.298" material="aimm_ur_cap" contype="0" conaffinity="0"/>
                <geom name="left_upper_arm_tube" type="cylinder" size="0.06" fromto="-0.03 0 0.220941 -0.585 0 0.220941" material="aimm_ur_link" contype="0" conaffinity="0"/>
                <geom name="left_elbow_outer_housing" type="cylinder" size="0.062" fromto="-0.612 0 0.125 -0.612 0 0.28" material="aimm_ur_link" contype="0" conaffinity="0"/>
                <geom name="left_elbow_outer_cap" type="cylinder" size="0.06" fromto="-0.612 0 0.28 -0.612 0 0.292" material="aimm_ur_cap" contype="0" conaffinity="0"/>
                <!-- body 3 at A_2(0): a2 = -0.612 -->
                <body name="left_forearm_link" pos="-0.612 0 0">
                  <joint name="left_elbow" type="hinge" pos="0 0 0" axis="0 0 1" limited="true" range="-360 360" armature="0.2" damping="60"/>
                  <!-- COM: UR (0.24, 0, 0.068) in frame 3 -> (-0.3323, 0, 0.068) here -->
                  <inertial pos="-0.3323 0 0.068" mass="4.27" diaginertia="0.00432 0.1187 0.1187"/>
                  <geom name="left_elbow_inner_housing" type="cylinder" size="0.062" fromto="0 0 -0.005 0 0 0.125" material="aimm_ur_link" contype="0" conaffinity="0"/>
                  <geom name="left_elbow_inner_cap" type="cylinder" size="0.06" fromto="0 0 -0.017 0 0 -0.005" material="aimm_ur_cap" contype="0" conaffinity="0"/>
                  <geom name="left_forearm_tube" type="cylinder" size="0.045" fromto="-0.03 0 0.049041 -0.54 0 0.049041" material="aimm_ur_link" contype="0" conaffinity="0"/>
                  <geom name="left_wrist_1_housing" type="cylinder" size="0.046" fromto="-0.5723 0 0.0 -0.5723 0 0.10" material="aimm_ur_link" contype="0" conaffinity="0"/>
                  <geom name="left_wrist_1_cap" type="cylinder" size="0.044" fromto="-0.5723 0 -0.01 -0.5723 0 0.0" material="aimm_ur_cap" contype="0" conaffinity="0"/>
                  <!-- body 4 at A_3(0): a3 = -0.5723 -->
                  <body name="left_wrist_1_link" pos="-0.5723 0 0">
                    <joint name="left_wrist_1" type="hinge" pos="0 0 0" axis="0 0 1" limited="true" range="-360 360" armature="0.1" damping="10"/>
                    <!-- COM: UR (0, 0.007, 0.018) in frame 4 -> (0, -0.018, 0.170941) here -->
                    <inertial pos="0 -0.018 0.170941" mass="2.0" diaginertia="0.00341 0.00341 0.002025"/>
                    <geom name="left_wrist_1_body" type="cylinder" size="0.046" fromto="0 0 0.10 0 0 0.163941" material="aimm_ur_link" contype="0" conaffinity="0"/>
                    <geom name="left_wrist_2_motor" type="cylinder" size="0.046" fromto="0 0.046 0.163941 0 -0.04 0.163941" material="aimm_ur_link" contype="0" conaffinity="0"/>
                    <geom name="left_wrist_2_cap" type="cylinder" size="0.044" fromto="0 0.057 0.163941 0 0.046 0.163941" material="aimm_ur_cap" contype="0" conaffinity="0"/>
                    <!-- body 5 at A_4(0): d4 = 0.163941, alpha4 = pi/2 -->
                    <body name="left_wrist_2_link" pos="0 0 0.163941" quat="0.7071067811865476 0.7071067811865476 0 0">
                      <joint name="left_wrist_2" type="hinge" pos="0 0 0" axis="0 0 1" limited="true" range="-360 360" armature="0.1" damping="10"/>
                      <!-- COM: UR (0, 0.007, 0.018) in frame 5 -> (0, 0.018, 0.1087) here -->
                      <inertial pos="0 0.018 0.1087" mass="2.0" diaginertia="0.00341 0.00341 0.002025"/>
                      <geom name="left_wrist_2_body" type="cylinder" size="0.046" fromto="0 0 0.04 0 0 0.1157" material="aimm_ur_link" contype="0" conaffinity="0"/>
                      <geom name="left_wrist_3_motor" type="cylinder" size="0.046" fromto="0 -0.046 0.1157 0 0.04 0.1157" material="aimm_ur_link" contype="0" conaffinity="0"/>
                      <geom name="left_wrist_3_cap" type="cylinder" size="0.044" fromto="0 -0.057 0.1157 0 -0.046 0.1157" material="aimm_ur_cap" contype="0" conaffinity="0"/>
                      <!-- body 6 at A_5(0): d5 = 0.1157, alpha5 = -pi/2 -->
                      <body name="left_wrist_3_link" pos="0 0 0.1157" quat="0.7071067811865476 -0.7071067811865476 0 0">
                        <joint name="left_wrist_3" type="hinge" pos="0 0 0" axis="0 0 1" limited="true" range="-360 360" armature="0.1" damping="10"/>
                        <!-- COM: UR (0, 0, -0.026) in frame 6 -> (0, 0, 0.0662) here -->
                        <inertial pos="0 0 0.0662" mass="0.365" diaginertia="0.000233 0.000233 0.00037"/>
                        <geom name="left_wrist_3_body" type="cylinder" size="0.046" fromto="0 0 0.04 0 0 0.072" material="aimm_ur_link" contype="0" conaffinity="0"/>
                        <geom name="left_wrist_3_ring" type="cylinder" size="0.0465" fromto="0 0 0.072 0 0 0.082" material="aimm_ur_cap" contype="0" conaffinity="0"/>
                        <geom name="left_flange" type="cylinder" size="0.0315" fromto="0 0 0.082 0 0 0.0922" material="aimm_steel" contype="0" conaffinity="0"/>
                        <!-- DH frame 6 at A_6(0): d6 = 0.0922 -->
                        <body name="left_tool0" pos="0 0 0.0922">
                          <!-- no tool: a flange cap -->
                          <site name="left_flange" pos="0 0 0" size="0.01" group="4" rgba="1 0 0 0"/>
                          <geom name="left_flange_cap" type="cylinder" size="0.0315 0.006" pos="0 0 0.006" material="aimm_dark" mass="0.1" contype="0" conaffinity="0"/>
                        </body>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <!-- Actuators (ctrl in SI: rad, rad/s, m). Swerve steering: position servos, kp 30000 N m/rad on a module of 0.115
       kg m^2 (armature 0.1 = the steering gearbox) with 40 N m s/rad joint damping: a 5 rad/s ramp is tracked with a
       lag of (40 x 5 + tyre scrub) / kp, about 0.4 deg. Drive: velocity servos on the wheel rate (rad/s), kv 20 N m s,
       +-70 N m per wheel (4 x 700 N = 8 m/s^2 on 350 kg; friction 1 allows 9.8), ctrlrange +-25 rad/s = 2.5 m/s
       (control/ limits to 2 m/s). Torso: lift kp 1e6 N/m (the ~103 kg it carries sag 1 mm), +-4000 N, damping
       1.5e4 N s/m: about 0.2 m/s; rotation kp 2e4 N m/rad, +-600 N m, about 0.6 rad/s. Arms: position servos like
       ur5.xml, kp 2e4 / 2e4 / 1e4 / 2e3 / 2e3 / 2e3 N m/rad, torque limited to twice UR10's rated 330 / 330 / 150 /
       56 / 56 / 56 N m; no gravity compensation. Fingers: kp 1e4 N/m, +-300 N, 1000 N s/m damping: 0.1 s time constant. -->
  <actuator>
    <position name="steer_fl" joint="steer_fl" kp="30000" ctrllimited="true" ctrlrange="-4.712389 4.712389" forcelimited="true" forcerange="-500 500"/>
    <position name="steer_fr" joint="steer_fr" kp="30000" ctrllimited="true" ctrlrange="-4.712389 4.712389" forcelimited="true" forcerange="-500 500"/>
    <position name="steer_rl" joint="steer_rl" kp="30000" ctrllimited="true" ctrlrange="-4.712389 4.712389" forcelimited="true" forcerange="-500 500"/>
    <position name="steer_rr" joint="steer_rr" kp="30000" ctrllimited="true" ctrlrange="-4.712389 4.712389" forcelimited="true" forcerange="-500 500"/>
    <velocity name="drive_fl" joint="drive_fl" kv="20" ctrllimited="true" ctrlrange="-25 25" forcelimited="true" forcerange="-70 70"/>
    <velocity name="drive_fr" joint="drive_fr" kv="20" ctrllimited="true" ctrlrange="-25 25" forcelimited="true" forcerange="-70 70"/>
    <velocity name="drive_rl" joint="drive_rl" kv="20" ctrllimited="true" ctrlrange="-25 25" forcelimited="true" forcerange="-70 70"/>
    <velocity name="drive_rr" joint="drive_rr" kv="20" ctrllimited="true" ctrlrange="-25 25" forcelimited="true" forcerange="-70 70"/>
    <position name="torso_lift" joint="torso_lift" kp="1000000" ctrllimited="true" ctrlrange="0 0.67" forcelimited="true" forcerange="-4000 4000"/>
    <position name="torso_rotate" joint="torso_rotate" kp="20000" ctrllimited="true" ctrlrange="-6.108652 6.108652" forcelimited="true" forcerange="-600 600"/>
    <position name="left_shoulder_pan" joint="left_shoulder_pan" kp="20000" ctrllimited="true" ctrlrange="-6.3 6.3" forcelimited="true" forcerange="-660 660"/>
    <position name="left_shoulder_lift" joint="left_shoulder_lift" kp="20000" ctrllimited="true" ctrlrange="-6.3 6.3" forcelimited="true" forcerange="-660 660"/>
    <position name="left_elbow" joint="left_elbow" kp="10000" ctrllimited="true" ctrlrange="-6.3 6.3" forcelimited="true" forcerange="-300 300"/>
    <position name="left_wrist_1" joint="left_wrist_1" kp="2000" ctrllimited="true" ctrlrange="-6.3 6.3" forcelimited="true" forcerange="-112 112"/>
    <position name="left_wrist_2" joint="left_wrist_2" kp="2000" ctrllimited="true" ctrlrange="-6.3 6.3" forcelimited="true" forcerange="-112 112"/>
    <position name="left_wrist_3" joint="left_wrist_3" kp="2000" ctrllimited="true" ctrlrange="-6.3 6.3" forcelimited="true" forcerange="-112 112"/>
    <position name="right_shoulder_pan" joint="right_shoulder_pan" kp="20000" ctrllimited="true" ctrlrange="-6.3 6.3" forcelimited="true" forcerange="-660 660"/>
    <position name="right_shoulder_lift" joint="right_shoulder_lift" kp="20000" ctrllimited="true" ctrlrange="-6.3 6.3" forcelimited="true" forcerange="-660 660"/>
    <position name="right_elbow" joint="right_elbow" kp="10000" ctrllimited="true" ctrlrange="-6.3 6.3" forcelimited="true" forcerange="-300 300"/>
    <position name="right_wrist_1" joint="right_wrist_1" kp="2000" ctrllimited="true" ctrlrange="-6.3 6.3" forcelimited="true" forcerange="-112 112"/>
    <position name="right_wrist_2" joint="right_wrist_2" kp="2000" ctrllimited="true" ctrlrange="-6.3 6.3" forcelimited="true" forcerange="-112 112"/>
    <position name="right_wrist_3" joint="right_wrist_3" kp="2000" ctrllimited="true" ctrlrange="-6.3 6.3" forcelimited="true" forcerange="-112 112"/>
    <position name="right_finger_a" joint="right_finger_a" kp="10000" ctrllimited="true" ctrlrange="0 0.05" forcelimited="true" forcerange="-300 300"/>
    <position name="right_finger_b" joint="right_finger_b" kp="10000" ctrllimited="true" ctrlrange="0 0.05" forcelimited="true" forcerange="-300 300"/>
  </actuator>
</mujoco>
