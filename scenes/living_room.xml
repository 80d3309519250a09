<!-- Living room for the assistive-furniture scenarios (paper 000, Sec. IV-V): an empty 6 m x 5 m room with one fixed
     Kinect-like camera high in the (-x, -y) corner. Furniture is added by the scene composer from models/.
     World frame: origin at the floor centre, z up; the floor spans x in [-3, 3], y in [-2.5, 2.5]; walls 2.6 m high.
     Collision groups: floor contype=conaffinity=1 (furniture, contype=conaffinity=2, does not touch it);
     walls 3/3 so that furniture cannot pass through them. -->
<mujoco model="living_room">
  <option timestep="0.002"/>
  <!-- Room for the contacts of the keypoint datasets' overlap checks (scenarios/keypoint_dataset/), where a candidate
       pose can put one piece of furniture through another: MuJoCo's default buffers (100 contacts, 500 constraint rows)
       overflow with a warning. -->
  <size nconmax="1000" njmax="5000"/>
  <!-- MuJoCo scales map/znear and map/zfar by the model extent; fixing the extent at 1 makes them metres
       (near 0.01 m, far 50 m) whatever furniture the composer adds. -->
  <statistic extent="1" center="0 0 1"/>
  <visual>
    <global offwidth="640" offheight="480"/>
    <quality shadowsize="0"/>
    <map znear="0.01" zfar="50"/>
    <headlight ambient="0.25 0.25 0.25" diffuse="0.25 0.25 0.25" specular="0 0 0"/>
  </visual>
  <asset>
    <!-- oak planks: each 2 x 2 checker tile covers 1.0 m x 0.4 m, i.e. planks of 0.5 m x 0.2 m with dark joints -->
    <texture name="living_room_floor_tex" type="2d" builtin="checker" rgb1="0.68 0.53 0.36" rgb2="0.60 0.46 0.31"
             mark="edge" markrgb="0.38 0.28 0.18" width="512" height="512"/>
    <material name="living_room_floor" texture="living_room_floor_tex" texrepeat="6 12.5" specular="0.2" shininess="0.3"/>
    <texture name="living_room_accent_tex" type="2d" builtin="gradient" rgb1="0.82 0.88 0.91" rgb2="0.72 0.80 0.85"
             width="256" height="256"/>
    <material name="living_room_accent" texture="living_room_accent_tex" specular="0"/>
    <material name="living_room_wall" rgba="0.92 0.89 0.83 1" specular="0"/>
    <material name="living_room_ceiling" rgba="0.95 0.95 0.94 1" specular="0" emission="0.4"/>
    <material name="living_room_skirting" rgba="0.97 0.97 0.96 1" specular="0.2"/>
    <material name="living_room_door" rgba="0.62 0.47 0.32 1" specular="0.2"/>
    <material name="living_room_window" rgba="0.70 0.85 0.98 1" emission="0.6" specular="0.5"/>
    <material name="living_room_frame" rgba="0.15 0.12 0.10 1" specular="0.3"/>
    <material name="living_room_picture" rgba="0.85 0.55 0.25 1" specular="0.1"/>
  </asset>
  <worldbody>
    <geom name="floor" type="plane" size="3 2.5 0.1" material="living_room_floor" contype="1" conaffinity="1"/>
    <!-- walls: 0.1 m thick, just outside the floor -->
    <geom name="wall_px" type="box" size="0.05 2.6 1.3" pos="3.05 0 1.3" material="living_room_accent" contype="3" conaffinity="3"/>
    <geom name="wall_nx" type="box" size="0.05 2.6 1.3" pos="-3.05 0 1.3" material="living_room_wall" contype="3" conaffinity="3"/>
    <geom name="wall_py" type="box" size="3.1 0.05 1.3" pos="0 2.55 1.3" material="living_room_wall" contype="3" conaffinity="3"/>
    <geom name="wall_ny" type="box" size="3.1 0.05 1.3" pos="0 -2.55 1.3" material="living_room_wall" contype="3" conaffinity="3"/>
    <geom name="ceiling" type="box" size="3.1 2.6 0.05" pos="0 0 2.65" material="living_room_ceiling" contype="0" conaffinity="0"/>
    <!-- skirting boards, door, window and a picture: visual only -->
    <geom name="skirting_px" type="box" size="0.008 2.5 0.04" pos="2.992 0 0.04" material="living_room_skirting" contype="0" conaffinity="0"/>
    <geom name="skirting_nx" type="box" size="0.008 2.5 0.04" pos="-2.992 0 0.04" material="living_room_skirting" contype="0" conaffinity="0"/>
    <geom name="skirting_py" type="box" size="3 0.008 0.04" pos="0 2.492 0.04" material="living_room_skirting" contype="0" conaffinity="0"/>
    <geom name="skirting_ny" type="box" size="3 0.008 0.04" pos="0 -2.492 0.04" material="living_room_skirting" contype="0" conaffinity="0"/>
    <geom name="door" type="box" size="0.012 0.45 1.05" pos="2.99 -1.7 1.05" material="living_room_door" contype="0" conaffinity="0"/>
    <geom name="door_handle" type="capsule" size="0.012 0.06" pos="2.97 -1.36 1.0" zaxis="0 1 0" material="living_room_skirting" contype="0" conaffinity="0"/>
    <geom name="window_frame" type="box" size="0.8 0.012 0.65" pos="0.4 2.493 1.45" material="living_room_skirting" contype="0" conaffinity="0"/>
    <geom name="window" type="box" size="0.74 0.014 0.59" pos="0.4 2.492 1.45" material="living_room_window" contype="0" conaffinity="0"/>
    <geom name="picture_frame" type="box" size="0.012 0.5 0.35" pos="2.992 0.3 1.55" material="living_room_frame" contype="0" conaffinity="0"/>
    <geom name="picture" type="box" size="0.013 0.45 0.30" pos="2.992 0.3 1.55" material="living_room_picture" contype="0" conaffinity="0"/>
    <!-- even, shadowless lighting (directional lights are not blocked by the ceiling): a main light from above,
         a low fill toward the +x / +y walls that the camera sees, a dim back light for
         the -x / -y walls, and the headlight -->
    <light name="sun_main" directional="true" pos="0 0 2.5" dir="0.4 0.3 -1" diffuse="0.45 0.45 0.43" specular="0.1 0.1 0.1" castshadow="false"/>
    <light name="sun_fill" directional="true" pos="0 0 2.5" dir="0.6 0.8 -0.4" diffuse="0.25 0.25 0.26" specular="0 0 0" castshadow="false"/>
    <light name="sun_back" directional="true" pos="0 0 2.5" dir="-0.5 -0.6 -0.6" diffuse="0.15 0.15 0.15" specular="0 0 0" castshadow="false"/>
    <!-- fixed RGB-D camera high in the (-x, -y) corner, looking at (0.6, 0.5, 0.3): yaw 39.6 deg, pitch -24.1 deg -->
    <camera name="kinect" pos="-2.85 -2.35 2.3" xyaxes="0.636881 -0.770962 0 0.314580 0.259870 0.912966" fovy="58"/>
  </worldbody>
</mujoco>
