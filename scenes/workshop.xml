<!-- Industrial workshop for the autonomous industrial mobile manipulator of paper 002 (Sec. 2-4): the robot drives the
     aisles on its laser map, docks on the ArUco marker of a charging station, calibrates its wrist camera on a
     chessboard and touches the centroid of parts lying on a workstation table beside the dock. Scene contract:
     docs/mobile_manipulator_design.md; names, extents and aisle widths: models/README.md.
     World frame: origin at the floor centre, z up; the floor spans x in [-10, 10], y in [-7.5, 7.5] (20 m x 15 m),
     walls 4.0 m high (no ceiling: the hall's roof is far above, out of every view).
     Layout (aisles 2 m or wider between any two obstacles that a 1.2 x 0.8 m base must pass between):
       -x wall: dock_station (y = 3, facing +x), part_table beside it (+y), charging_station (y = 0.8), tool cabinets
       (y -4..-1)
       +y wall: rack_north (x -6..6), +x wall: bench_east (y 2..5), -y wall: rack_south (x -4..8)
       island: back-to-back racks (x -1.5..4.5, y -1.1..1.1), bench_island (x 1..3, y -4.2..-3.2)
       columns: 0.4 m square at (-4.5, +-1.5) and (7, +-1.5)
     Collision: floor contype = conaffinity = 1 (the wheels), walls 3/3, racks, benches, columns, the dock and the table
     2/2 (the robot's base and torso), decoration (floor paint, marker and chessboard prints) 0/0. Parts are models
     (models/parts/, 4/4) that the composer adds as static objects. -->
<mujoco model="workshop">
  <option timestep="0.002" integrator="implicit"/>
  <!-- room for the contacts of a robot composed at the origin (inside the island rack) before a seed places it -->
  <size nconmax="1000" njmax="4000"/>
  <!-- MuJoCo scales map/znear and map/zfar by the model extent; fixing the extent at 1 makes them metres. -->
  <statistic extent="1" center="0 0 1"/>
  <visual>
    <global offwidth="640" offheight="480"/>
    <quality shadowsize="0"/>
    <map znear="0.01" zfar="50"/>
    <headlight ambient="0.30 0.30 0.30" diffuse="0.20 0.20 0.20" specular="0 0 0"/>
  </visual>
  <asset>
    <!-- power-floated concrete: flat grey with sparse darker and lighter speckles; one repeat is 2 m -->
    <texture name="workshop_concrete_tex" type="2d" builtin="flat" rgb1="0.56 0.56 0.55" mark="random" random="0.03"
             markrgb="0.47 0.47 0.46" width="512" height="512"/>
    <material name="workshop_concrete" texture="workshop_concrete_tex" texrepeat="10 7.5" specular="0.1" shininess="0.2"/>
    <!-- the printed targets (models/textures/, written by tests/sim/make_workshop_textures.cc) -->
    <texture name="workshop_marker_tex" type="2d" file="../models/textures/aruco_4x4_50_id7.png"/>
    <texture name="workshop_charging_marker_tex" type="2d" file="../models/textures/aruco_4x4_50_id8.png"/>
    <material name="workshop_charging_marker" texture="workshop_charging_marker_tex" texrepeat="1 1" specular="0" shininess="0" emission="0.3"/>
    <material name="workshop_marker" texture="workshop_marker_tex" texrepeat="1 1" specular="0" shininess="0" emission="0.3"/>
    <texture name="workshop_chessboard_tex" type="2d" file="../models/textures/chessboard_9x6.png"/>
    <material name="workshop_chessboard" texture="workshop_chessboard_tex" texrepeat="1 1" specular="0" shininess="0" emission="0.3"/>
    <material name="workshop_wall" rgba="0.80 0.80 0.78 1" specular="0"/>
    <material name="workshop_wall_band" rgba="0.36 0.45 0.52 1" specular="0"/>
    <material name="workshop_column" rgba="0.70 0.70 0.68 1" specular="0.05"/>
    <material name="workshop_column_guard" rgba="0.95 0.75 0.05 1" specular="0.2"/>
    <material name="workshop_paint_yellow" rgba="0.92 0.76 0.08 1" specular="0.1"/>
    <material name="workshop_paint_black" rgba="0.08 0.08 0.08 1" specular="0.1"/>
    <material name="workshop_rack_upright" rgba="0.13 0.30 0.62 1" specular="0.3" shininess="0.4"/>
    <material name="workshop_rack_beam" rgba="0.92 0.45 0.08 1" specular="0.3" shininess="0.4"/>
    <material name="workshop_rack_deck" rgba="0.55 0.57 0.58 1" specular="0.2"/>
    <material name="workshop_pallet" rgba="0.68 0.53 0.33 1" specular="0.05"/>
    <material name="workshop_carton" rgba="0.72 0.58 0.40 1" specular="0.05"/>
    <material name="workshop_carton_dark" rgba="0.55 0.42 0.27 1" specular="0.05"/>
    <material name="workshop_crate_blue" rgba="0.15 0.35 0.70 1" specular="0.2"/>
    <material name="workshop_wrap" rgba="0.82 0.84 0.86 1" specular="0.5" shininess="0.6"/>
    <material name="workshop_bench_frame" rgba="0.30 0.34 0.38 1" specular="0.3" shininess="0.4"/>
    <material name="workshop_bench_top" rgba="0.66 0.55 0.40 1" specular="0.1"/>
    <material name="workshop_table_top" rgba="0.48 0.52 0.56 1" specular="0.2" shininess="0.3"/>
    <material name="workshop_cabinet" rgba="0.78 0.18 0.14 1" specular="0.3" shininess="0.4"/>
    <material name="workshop_vice" rgba="0.20 0.30 0.25 1" specular="0.4" shininess="0.5"/>
    <material name="workshop_dock" rgba="0.22 0.23 0.25 1" specular="0.3" shininess="0.4"/>
    <material name="workshop_dock_face" rgba="0.85 0.85 0.83 1" specular="0.1"/>
    <material name="workshop_dock_contact" rgba="0.75 0.60 0.25 1" specular="0.8" shininess="0.8"/>
    <material name="workshop_dock_led" rgba="0.1 0.9 0.2 1" emission="0.9"/>
    <material name="workshop_stand" rgba="0.25 0.25 0.27 1" specular="0.3"/>
  </asset>
  <worldbody>
    <geom name="floor" type="plane" size="10 7.5 0.1" material="workshop_concrete" contype="1" conaffinity="1"/>
    <!-- walls: 0.2 m thick, just outside the floor, 4 m high, with a painted band up to 1.2 m (visual, 1 mm proud) -->
    <geom name="wall_px" type="box" size="0.1 7.7 2" pos="10.1 0 2" material="workshop_wall" contype="3" conaffinity="3"/>
    <geom name="wall_nx" type="box" size="0.1 7.7 2" pos="-10.1 0 2" material="workshop_wall" contype="3" conaffinity="3"/>
    <geom name="wall_py" type="box" size="10.2 0.1 2" pos="0 7.6 2" material="workshop_wall" contype="3" conaffinity="3"/>
    <geom name="wall_ny" type="box" size="10.2 0.1 2" pos="0 -7.6 2" material="workshop_wall" contype="3" conaffinity="3"/>
    <geom name="band_px" type="box" size="0.001 7.5 0.6" pos="9.999 0 0.6" material="workshop_wall_band" contype="0" conaffinity="0"/>
    <geom name="band_nx" type="box" size="0.001 7.5 0.6" pos="-9.999 0 0.6" material="workshop_wall_band" contype="0" conaffinity="0"/>
    <geom name="band_py" type="box" size="10 0.001 0.6" pos="0 7.499 0.6" material="workshop_wall_band" contype="0" conaffinity="0"/>
    <geom name="band_ny" type="box" size="10 0.001 0.6" pos="0 -7.499 0.6" material="workshop_wall_band" contype="0" conaffinity="0"/>
    <!-- columns, with yellow impact guards at the foot -->
    <geom name="column_0" type="box" size="0.2 0.2 2" pos="-4.5 1.5 2" material="workshop_column" contype="2" conaffinity="2"/>
    <geom name="column_1" type="box" size="0.2 0.2 2" pos="-4.5 -1.5 2" material="workshop_column" contype="2" conaffinity="2"/>
    <geom name="column_2" type="box" size="0.2 0.2 2" pos="7 1.5 2" material="workshop_column" contype="2" conaffinity="2"/>
    <geom name="column_3" type="box" size="0.2 0.2 2" pos="7 -1.5 2" material="workshop_column" contype="2" conaffinity="2"/>
    <geom name="column_0_guard" type="box" size="0.205 0.205 0.4" pos="-4.5 1.5 0.4" material="workshop_column_guard" contype="0" conaffinity="0"/>
    <geom name="column_1_guard" type="box" size="0.205 0.205 0.4" pos="-4.5 -1.5 0.4" material="workshop_column_guard" contype="0" conaffinity="0"/>
    <geom name="column_2_guard" type="box" size="0.205 0.205 0.4" pos="7 1.5 0.4" material="workshop_column_guard" contype="0" conaffinity="0"/>
    <geom name="column_3_guard" type="box" size="0.205 0.205 0.4" pos="7 -1.5 0.4" material="workshop_column_guard" contype="0" conaffinity="0"/>
    <!-- floor paint (visual, 3 mm): yellow aisle lines along the racks and the docking bay's outline -->
    <geom name="paint_north" type="box" size="6 0.05 0.0015" pos="0 6.1 0.0015" material="workshop_paint_yellow" contype="0" conaffinity="0"/>
    <geom name="paint_south" type="box" size="6 0.05 0.0015" pos="2 -6.1 0.0015" material="workshop_paint_yellow" contype="0" conaffinity="0"/>
    <geom name="paint_island_n" type="box" size="3.2 0.05 0.0015" pos="1.5 1.3 0.0015" material="workshop_paint_yellow" contype="0" conaffinity="0"/>
    <geom name="paint_island_s" type="box" size="3.2 0.05 0.0015" pos="1.5 -1.3 0.0015" material="workshop_paint_yellow" contype="0" conaffinity="0"/>
    <geom name="paint_dock_l" type="box" size="0.9 0.04 0.0015" pos="-8.8 2.45 0.0015" material="workshop_paint_yellow" contype="0" conaffinity="0"/>
    <geom name="paint_dock_r" type="box" size="0.9 0.04 0.0015" pos="-8.8 3.55 0.0015" material="workshop_paint_yellow" contype="0" conaffinity="0"/>
    <geom name="paint_dock_end" type="box" size="0.04 0.59 0.0015" pos="-7.9 3 0.0015" material="workshop_paint_yellow" contype="0" conaffinity="0"/>
    <!-- pallet racks: blue uprights (bays of 3 m), orange beams at 1.1 and 2.2 m, steel mesh decks, pallets with loads
         (cartons, a blue crate, stretch-wrapped stacks) on the floor and on each level -->
    <geom name="rack_north_upright_0f" type="box" size="0.04 0.04 1.5" pos="-5.96 6.34 1.5" material="workshop_rack_upright" contype="2" conaffinity="2"/>
    <geom name="rack_north_upright_0b" type="box" size="0.04 0.04 1.5" pos="-5.96 7.36 1.5" material="workshop_rack_upright" contype="2" conaffinity="2"/>
    <geom name="rack_north_upright_1f" type="box" size="0.04 0.04 1.5" pos="-2.98 6.34 1.5" material="workshop_rack_upright" contype="2" conaffinity="2"/>
    <geom name="rack_north_upright_1b" type="box" size="0.04 0.04 1.5" pos="-2.98 7.36 1.5" material="workshop_rack_upright" contype="2" conaffinity="2"/>
    <geom name="rack_north_upright_2f" type="box" size="0.04 0.04 1.5" pos="0 6.34 1.5" material="workshop_rack_upright" contype="2" conaffinity="2"/>
    <geom name="rack_north_upright_2b" type="box" size="0.04 0.04 1.5" pos="0 7.36 1.5" material="workshop_rack_upright" contype="2" conaffinity="2"/>
    <geom name="rack_north_upright_3f" type="box" size="0.04 0.04 1.5" pos="2.98 6.34 1.5" material="workshop_rack_upright" contype="2" conaffinity="2"/>
    <geom name="rack_north_upright_3b" type="box" size="0.04 0.04 1.5" pos="2.98 7.36 1.5" material="workshop_rack_upright" contype="2" conaffinity="2"/>
    <geom name="rack_north_upright_4f" type="box" size="0.04 0.04 1.5" pos="5.96 6.34 1.5" material="workshop_rack_upright" contype="2" conaffinity="2"/>
    <geom name="rack_north_upright_4b" type="box" size="0.04 0.04 1.5" pos="5.96 7.36 1.5" material="workshop_rack_upright" contype="2" conaffinity="2"/>
    <geom name="rack_north_beam_1f" type="box" size="5.92 0.025 0.06" pos="0 6.35 1.04" material="workshop_rack_beam" contype="2" conaffinity="2"/>
    <geom name="rack_north_beam_1b" type="box" size="5.92 0.025 0.06" pos="0 7.35 1.04" material="workshop_rack_beam" contype="2" conaffinity="2"/>
    <geom name="rack_north_deck_1" type="box" size="5.92 0.49 0.01" pos="0 6.85 1.11" material="workshop_rack_deck" contype="2" conaffinity="2"/>
    <geom name="rack_north_beam_2f" type="box" size="5.92 0.025 0.06" pos="0 6.35 2.14" material="workshop_rack_beam" contype="2" conaffinity="2"/>
    <geom name="rack_north_beam_2b" type="box" size="5.92 0.025 0.06" pos="0 7.35 2.14" material="workshop_rack_beam" contype="2" conaffinity="2"/>
    <geom name="rack_north_deck_2" type="box" size="5.92 0.49 0.01" pos="0 6.85 2.21" material="workshop_rack_deck" contype="2" conaffinity="2"/>
    <geom name="rack_north_pallet_0" type="box" size="0.55 0.4 0.072" pos="-5.19 6.85 0.072" material="workshop_pallet" contype="2" conaffinity="2"/>
    <geom name="rack_north_load_0" type="box" size="0.5 0.36 0.3" pos="-5.19 6.85 0.444" material="workshop_carton" contype="2" conaffinity="2"/>
    <geom name="rack_north_pallet_1" type="box" size="0.55 0.4 0.072" pos="-3.81 6.85 0.072" material="workshop_pallet" contype="2" conaffinity="2"/>
    <geom name="rack_north_load_1" type="box" size="0.5 0.36 0.38" pos="-3.81 6.85 0.524" material="workshop_carton_dark" contype="2" conaffinity="2"/>
    <geom name="rack_north_pallet_2" type="box" size="0.55 0.4 0.072" pos="-2.19 6.85 0.072" material="workshop_pallet" contype="2" conaffinity="2"/>
    <geom name="rack_north_load_2" type="box" size="0.5 0.36 0.25" pos="-2.19 6.85 0.394" material="workshop_carton" contype="2" conaffinity="2"/>
    <geom name="rack_north_pallet_3" type="box" size="0.55 0.4 0.072" pos="-0.81 6.85 0.072" material="workshop_pallet" contype="2" conaffinity="2"/>
    <geom name="rack_north_load_3" type="box" size="0.5 0.36 0.34" pos="-0.81 6.85 0.484" material="workshop_wrap" contype="2" conaffinity="2"/>
    <geom name="rack_north_pallet_4" type="box" size="0.55 0.4 0.072" pos="0.81 6.85 0.072" material="workshop_pallet" contype="2" conaffinity="2"/>
    <geom name="rack_north_load_4" type="box" size="0.5 0.36 0.2" pos="0.81 6.85 0.344" material="workshop_carton_dark" contype="2" conaffinity="2"/>
    <geom name="rack_north_pallet_5" type="box" size="0.55 0.4 0.072" pos="5.19 6.85 0.072" material="workshop_pallet" contype="2" conaffinity="2"/>
    <geom name="rack_north_load_5" type="box" size="0.5 0.36 0.25" pos="5.19 6.85 0.394" material="workshop_carton" contype="2" conaffinity="2"/>
    <geom name="rack_north_pallet_6" type="box" size="0.55 0.4 0.072" pos="-5.19 6.85 1.192" material="workshop_pallet" contype="2" conaffinity="2"/>
    <geom name="rack_north_load_6" type="box" size="0.5 0.36 0.38" pos="-5.19 6.85 1.644" material="workshop_crate_blue" contype="2" conaffinity="2"/>
    <geom name="rack_north_pallet_7" type="box" size="0.55 0.4 0.072" pos="-3.81 6.85 1.192" material="workshop_pallet" contype="2" conaffinity="2"/>
    <geom name="rack_north_load_7" type="box" size="0.5 0.36 0.25" pos="-3.81 6.85 1.514" material="workshop_carton" contype="2" conaffinity="2"/>
    <geom name="rack_north_pallet_8" type="box" size="0.55 0.4 0.072" pos="-2.19 6.85 1.192" material="workshop_pallet" contype="2" conaffinity="2"/>
    <geom name="rack_north_load_8" type="box" size="0.5 0.36 0.34" pos="-2.19 6.85 1.604" material="workshop_carton" contype="2" conaffinity="2"/>
    <geom name="rack_north_pallet_9" type="box" size="0.55 0.4 0.072" pos="2.19 6.85 1.192" material="workshop_pallet" contype="2" conaffinity="2"/>
    <geom name="rack_north_load_9" type="box" size="0.5 0.36 0.38" pos="2.19 6.85 1.644" material="workshop_wrap" contype="2" conaffinity="2"/>
    <geom name="rack_north_pallet_10" type="box" size="0.55 0.4 0.072" pos="3.81 6.85 1.192" material="workshop_pallet" contype="2" conaffinity="2"/>
    <geom name="rack_north_load_10" type="box" size="0.5 0.36 0.25" pos="3.81 6.85 1.514" material="workshop_carton_dark" contype="2" conaffinity="2"/>
    <geom name="rack_north_pallet_11" type="box" size="0.55 0.4 0.072" pos="5.19 6.85 1.192" material="workshop_pallet" contype="2" conaffinity="2"/>
    <geom name="rack_north_load_11" type="box" size="0.5 0.36 0.34" pos="5.19 6.85 1.604" material="workshop_crate_blue" contype="2" conaffinity="2"/>
    <geom name="rack_north_pallet_12" type="box" size="0.55 0.4 0.072" pos="-5.19 6.85 2.292" material="workshop_pallet" contype="2" conaffinity="2"/>
    <geom name="rack_north_load_12" type="box" size="0.5 0.36 0.25" pos="-5.19 6.85 2.614" material="workshop_wrap" contype="2" conaffinity="2"/>
    <geom name="rack_north_pallet_13" type="box" size="0.55 0.4 0.072" pos="-0.81 6.85 2.292" material="workshop_pallet" contype="2" conaffinity="2"/>
    <geom name="rack_north_load_13" type="box" size="0.5 0.36 0.3" pos="-0.81 6.85 2.664" material="workshop_carton" contype="2" conaffinity="2"/>
    <geom name="rack_north_pallet_14" type="box" size="0.55 0.4 0.072" pos="0.81 6.85 2.292" material="workshop_pallet" contype="2" conaffinity="2"/>
    <geom name="rack_north_load_14" type="box" size="0.5 0.36 0.38" pos="0.81 6.85 2.744" material="workshop_carton" contype="2" conaffinity="2"/>
    <geom name="rack_north_pallet_15" type="box" size="0.55 0.4 0.072" pos="2.19 6.85 2.292" material="workshop_pallet" contype="2" conaffinity="2"/>
    <geom name="rack_north_load_15" type="box" size="0.5 0.36 0.25" pos="2.19 6.85 2.614" material="workshop_carton_dark" contype="2" conaffinity="2"/>
    <geom name="rack_north_pallet_16" type="box" size="0.55 0.4 0.072" pos="3.81 6.85 2.292" material="workshop_pallet" contype="2" conaffinity="2"/>
    <geom name="rack_north_load_16" type="box" size="0.5 0.36 0.34" pos="3.81 6.85 2.704" material="workshop_carton" contype="2" conaffinity="2"/>
    <geom name="rack_north_pallet_17" type="box" size="0.55 0.4 0.072" pos="5.19 6.85 2.292" material="workshop_pallet" contype="2" conaffinity="2"/>
    <geom name="rack_north_load_17" type="box" size="0.5 0.36 0.2" pos="5.19 6.85 2.564" material="workshop_wrap" contype="2" conaffinity="2"/>
    <geom name="rack_south_upright_0f" type="box" size="0.04 0.04 1.5" pos="-3.96 -7.36 1.5" material="workshop_rack_upright" contype="2" conaffinity="2"/>
    <geom name="rack_south_upright_0b" type="box" size="0.04 0.04 1.5" pos="-3.96 -6.34 1.5" material="workshop_rack_upright" contype="2" conaffinity="2"/>
    <geom name="rack_south_upright_1f" type="box" size="0.04 0.04 1.5" pos="-0.98 -7.36 1.5" material="workshop_rack_upright" contype="2" conaffinity="2"/>
    <geom name="rack_south_upright_1b" type="box" size="0.04 0.04 1.5" pos="-0.98 -6.34 1.5" material="workshop_rack_upright" contype="2" conaffinity="2"/>
    <geom name="rack_south_upright_2f" type="box" size="0.04 0.04 1.5" pos="2 -7.36 1.5" material="workshop_rack_upright" contype="2" conaffinity="2"/>
    <geom name="rack_south_upright_2b" type="box" size="0.04 0.04 1.5" pos="2 -6.34 1.5" material="workshop_rack_upright" contype="2" conaffinity="2"/>
    <geom name="rack_south_upright_3f" type="box" size="0.04 0.04 1.5" pos="4.98 -7.36 1.5" material="workshop_rack_upright" contype="2" conaffinity="2"/>
    <geom name="rack_south_upright_3b" type="box" size="0.04 0.04 1.5" pos="4.98 -6.34 1.5" material="workshop_rack_upright" contype="2" conaffinity="2"/>
    <geom name="rack_south_upright_4f" type="box" size="0.04 0.04 1.5" pos="7.96 -7.36 1.5" material="workshop_rack_upright" contype="2" conaffinity="2"/>
    <geom name="rack_south_upright_4b" type="box" size="0.04 0.04 1.5" pos="7.96 -6.34 1.5" material="workshop_rack_upright" contype="2" conaffinity="2"/>
    <geom name="rack_south_beam_1f" type="box" size="5.92 0.025 0.06" pos="2 -7.35 1.04" material="workshop_rack_beam" contype="2" conaffinity="2"/>
    <geom name="rack_south_beam_1b" type="box" size="5.92 0.025 0.06" pos="2 -6.35 1.04" material="workshop_rack_beam" contype="2" conaffinity="2"/>
    <geom name="rack_south_deck_1" type="box" size="5.92 0.49 0.01" pos="2 -6.85 1.11" material="workshop_rack_deck" contype="2" conaffinity="2"/>
    <geom name="rack_south_beam_2f" type="box" size="5.92 0.025 0.06" pos="2 -7.35 2.14" material="workshop_rack_beam" contype="2" conaffinity="2"/>
    <geom name="rack_south_beam_2b" type="box" size="5.92 0.025 0.06" pos="2 -6.35 2.14" material="workshop_rack_beam" contype="2" conaffinity="2"/>
    <geom name="rack_south_deck_2" type="box" size="5.92 0.49 0.01" pos="2 -6.85 2.21" material="workshop_rack_deck" contype="2" conaffinity="2"/>
    <geom name="rack_south_pallet_0" type="box" size="0.55 0.4 0.072" pos="-3.19 -6.85 0.072" material="workshop_pallet" contype="2" conaffinity="2"/>
    <geom name="rack_south_load_0" type="box" size="0.5 0.36 0.3" pos="-3.19 -6.85 0.444" material="workshop_carton" contype="2" conaffinity="2"/>
    <geom name="rack_south_pallet_1" type="box" size="0.55 0.4 0.072" pos="-1.81 -6.85 0.072" material="workshop_pallet" contype="2" conaffinity="2"/>
    <geom name="rack_south_load_1" type="box" size="0.5 0.36 0.38" pos="-1.81 -6.85 0.524" material="workshop_carton_dark" contype="2" conaffinity="2"/>
    <geom name="rack_south_pallet_2" type="box" size="0.55 0.4 0.072" pos="-0.19 -6.85 0.072" material="workshop_pallet" contype="2" conaffinity="2"/>
    <geom name="rack_south_load_2" type="box" size="0.5 0.36 0.25" pos="-0.19 -6.85 0.394" material="workshop_carton" contype="2" conaffinity="2"/>
    <geom name="rack_south_pallet_3" type="box" size="0.55 0.4 0.072" pos="1.19 -6.85 0.072" material="workshop_pallet" contype="2" conaffinity="2"/>
    <geom name="rack_south_load_3" type="box" size="0.5 0.36 0.34" pos="1.19 -6.85 0.484" material="workshop_wrap" contype="2" conaffinity="2"/>
    <geom name="rack_south_pallet_4" type="box" size="0.55 0.4 0.072" pos="2.81 -6.85 0.072" material="workshop_pallet" contype="2" conaffinity="2"/>
    <geom name="rack_south_load_4" type="box" size="0.5 0.36 0.2" pos="2.81 -6.85 0.344" material="workshop_carton_dark" contype="2" conaffinity="2"/>
    <geom name="rack_south_pallet_5" type="box" size="0.55 0.4 0.072" pos="7.19 -6.85 0.072" material="workshop_pallet" contype="2" conaffinity="2"/>
    <geom name="rack_south_load_5" type="box" size="0.5 0.36 0.25" pos="7.19 -6.85 0.394" material="workshop_carton" contype="2" conaffinity="2"/>
    <geom name="rack_south_pallet_6" type="box" size="0.55 0.4 0.072" pos="-3.19 -6.85 1.192" material="workshop_pallet" contype="2" conaffinity="2"/>
    <geom name="rack_south_load_6" type="box" size="0.5 0.36 0.38" pos="-3.19 -6.85 1.644" material="workshop_crate_blue" contype="2" conaffinity="2"/>
    <geom name="rack_south_pallet_7" type="box" size="0.55 0.4 0.072" pos="-1.81 -6.85 1.192" material="workshop_pallet" contype="2" conaffinity="2"/>
    <geom name="rack_south_load_7" type="box" size="0.5 0.36 0.25" pos="-1.81 -6.85 1.514" material="workshop_carton" contype="2" conaffinity="2"/>
    <geom name="rack_south_pallet_8" type="box" size="0.55 0.4 0.072" pos="-0.19 -6.85 1.192" material="workshop_pallet" contype="2" conaffinity="2"/>
    <geom name="rack_south_load_8" type="box" size="0.5 0.36 0.34" pos="-0.19 -6.85 1.604" material="workshop_carton" contype="2" conaffinity="2"/>
    <geom name="rack_south_pallet_9" type="box" size="0.55 0.4 0.072" pos="4.19 -6.85 1.192" material="workshop_pallet" contype="2" conaffinity="2"/>
    <geom name="rack_south_load_9" type="box" size="0.5 0.36 0.38" pos="4.19 -6.85 1.644" material="workshop_wrap" contype="2" conaffinity="2"/>
    <geom name="rack_south_pallet_10" type="box" size="0.55 0.4 0.072" pos="5.81 -6.85 1.192" material="workshop_pallet" contype="2" conaffinity="2"/>
    <geom name="rack_south_load_10" type="box" size="0.5 0.36 0.25" pos="5.81 -6.85 1.514" material="workshop_carton_dark" contype="2" conaffinity="2"/>
    <geom name="rack_south_pallet_11" type="box" size="0.55 0.4 0.072" pos="7.19 -6.85 1.192" material="workshop_pallet" contype="2" conaffinity="2"/>
    <geom name="rack_south_load_11" type="box" size="0.5 0.36 0.34" pos="7.19 -6.85 1.604" material="workshop_crate_blue" contype="2" conaffinity="2"/>
    <geom name="rack_south_pallet_12" type="box" size="0.55 0.4 0.072" pos="-3.19 -6.85 2.292" material="workshop_pallet" contype="2" conaffinity="2"/>
    <geom name="rack_south_load_12" type="box" size="0.5 0.36 0.25" pos="-3.19 -6.85 2.614" material="workshop_wrap" contype="2" conaffinity="2"/>
    <geom name="rack_south_pallet_13" type="box" size="0.55 0.4 0.072" pos="1.19 -6.85 2.292" material="workshop_pallet" contype="2" conaffinity="2"/>
    <geom name="rack_south_load_13" type="box" size="0.5 0.36 0.3" pos="1.19 -6.85 2.664" material="workshop_carton" contype="2" conaffinity="2"/>
    <geom name="rack_south_pallet_14" type="box" size="0.55 0.4 0.072" pos="2.81 -6.85 2.292" material="workshop_pallet" contype="2" conaffinity="2"/>
    <geom name="rack_south_load_14" type="box" size="0.5 0.36 0.38" pos="2.81 -6.85 2.744" material="workshop_carton" contype="2" conaffinity="2"/>
    <geom name="rack_south_pallet_15" type="box" size="0.55 0.4 0.072" pos="4.19 -6.85 2.292" material="workshop_pallet" contype="2" conaffinity="2"/>
    <geom name="rack_south_load_15" type="box" size="0.5 0.36 0.25" pos="4.19 -6.85 2.614" material="workshop_carton_dark" contype="2" conaffinity="2"/>
    <geom name="rack_south_pallet_16" type="box" size="0.55 0.4 0.072" pos="5.81 -6.85 2.292" material="workshop_pallet" contype="2" conaffinity="2"/>
    <geom name="rack_south_load_16" type="box" size="0.5 0.36 0.34" pos="5.81 -6.85 2.704" material="workshop_carton" contype="2" conaffinity="2"/>
    <geom name="rack_south_pallet_17" type="box" size="0.55 0.4 0.072" pos="7.19 -6.85 2.292" material="workshop_pallet" contype="2" conaffinity="2"/>
    <geom name="rack_south_load_17" type="box" size="0.5 0.36 0.2" pos="7.19 -6.85 2.564" material="workshop_wrap" contype="2" conaffinity="2"/>
    <geom name="rack_island_n_upright_0f" type="box" size="0.04 0.04 1.5" pos="-1.46 0.04 1.5" material="workshop_rack_upright" contype="2" conaffinity="2"/>
    <geom name="rack_island_n_upright_0b" type="box" size="0.04 0.04 1.5" pos="-1.46 1.06 1.5" material="workshop_rack_upright" contype="2" conaffinity="2"/>
    <geom name="rack_island_n_upright_1f" type="box" size="0.04 0.04 1.5" pos="1.5 0.04 1.5" material="workshop_rack_upright" contype="2" conaffinity="2"/>
    <geom name="rack_island_n_upright_1b" type="box" size="0.04 0.04 1.5" pos="1.5 1.06 1.5" material="workshop_rack_upright" contype="2" conaffinity="2"/>
    <geom name="rack_island_n_upright_2f" type="box" size="0.04 0.04 1.5" pos="4.46 0.04 1.5" material="workshop_rack_upright" contype="2" conaffinity="2"/>
    <geom name="rack_island_n_upright_2b" type="box" size="0.04 0.04 1.5" pos="4.46 1.06 1.5" material="workshop_rack_upright" contype="2" conaffinity="2"/>
    <geom name="rack_island_n_beam_1f" type="box" size="2.92 0.025 0.06" pos="1.5 0.05 1.04" material="workshop_rack_beam" contype="2" conaffinity="2"/>
    <geom name="rack_island_n_beam_1b" type="box" size="2.92 0.025 0.06" pos="1.5 1.05 1.04" material="workshop_rack_beam" contype="2" conaffinity="2"/>
    <geom name="rack_island_n_deck_1" type="box" size="2.92 0.49 0.01" pos="1.5 0.55 1.11" material="workshop_rack_deck" contype="2" conaffinity="2"/>
    <geom name="rack_island_n_beam_2f" type="box" size="2.92 0.025 0.06" pos="1.5 0.05 2.14" material="workshop_rack_beam" contype="2" conaffinity="2"/>
    <geom name="rack_island_n_beam_2b" type="box" size="2.92 0.025 0.06" pos="1.5 1.05 2.14" material="workshop_rack_beam" contype="2" conaffinity="2"/>
    <geom name="rack_island_n_deck_2" type="box" size="2.92 0.49 0.01" pos="1.5 0.55 2.21" material="workshop_rack_deck" contype="2" conaffinity="2"/>
    <geom name="rack_island_n_pallet_0" type="box" size="0.55 0.4 0.072" pos="-0.69 0.55 0.072" material="workshop_pallet" contype="2" conaffinity="2"/>
    <geom name="rack_island_n_load_0" type="box" size="0.5 0.36 0.3" pos="-0.69 0.55 0.444" material="workshop_carton" contype="2" conaffinity="2"/>
    <geom name="rack_island_n_pallet_1" type="box" size="0.55 0.4 0.072" pos="0.69 0.55 0.072" material="workshop_pallet" contype="2" conaffinity="2"/>
    <geom name="rack_island_n_load_1" type="box" size="0.5 0.36 0.38" pos="0.69 0.55 0.524" material="workshop_carton_dark" contype="2" conaffinity="2"/>
    <geom name="rack_island_n_pallet_2" type="box" size="0.55 0.4 0.072" pos="2.31 0.55 0.072" material="workshop_pallet" contype="2" conaffinity="2"/>
    <geom name="rack_island_n_load_2" type="box" size="0.5 0.36 0.25" pos="2.31 0.55 0.394" material="workshop_carton" contype="2" conaffinity="2"/>
    <geom name="rack_island_n_pallet_3" type="box" size="0.55 0.4 0.072" pos="3.69 0.55 0.072" material="workshop_pallet" contype="2" conaffinity="2"/>
    <geom name="rack_island_n_load_3" type="box" size="0.5 0.36 0.34" pos="3.69 0.55 0.484" material="workshop_wrap" contype="2" conaffinity="2"/>
    <geom name="rack_island_n_pallet_4" type="box" size="0.55 0.4 0.072" pos="-0.69 0.55 1.192" material="workshop_pallet" contype="2" conaffinity="2"/>
    <geom name="rack_island_n_load_4" type="box" size="0.5 0.36 0.38" pos="-0.69 0.55 1.644" material="workshop_crate_blue" contype="2" conaffinity="2"/>
    <geom name="rack_island_n_pallet_5" type="box" size="0.55 0.4 0.072" pos="0.69 0.55 1.192" material="workshop_pallet" contype="2" conaffinity="2"/>
    <geom name="rack_island_n_load_5" type="box" size="0.5 0.36 0.25" pos="0.69 0.55 1.514" material="workshop_carton" contype="2" conaffinity="2"/>
    <geom name="rack_island_n_pallet_6" type="box" size="0.55 0.4 0.072" pos="2.31 0.55 1.192" material="workshop_pallet" contype="2" conaffinity="2"/>
    <geom name="rack_island_n_load_6" type="box" size="0.5 0.36 0.34" pos="2.31 0.55 1.604" material="workshop_carton" contype="2" conaffinity="2"/>
    <geom name="rack_island_n_pallet_7" type="box" size="0.55 0.4 0.072" pos="-0.69 0.55 2.292" material="workshop_pallet" contype="2" conaffinity="2"/>
    <geom name="rack_island_n_load_7" type="box" size="0.5 0.36 0.25" pos="-0.69 0.55 2.614" material="workshop_wrap" contype="2" conaffinity="2"/>
    <geom name="rack_island_n_pallet_8" type="box" size="0.55 0.4 0.072" pos="3.69 0.55 2.292" material="workshop_pallet" contype="2" conaffinity="2"/>
    <geom name="rack_island_n_load_8" type="box" size="0.5 0.36 0.3" pos="3.69 0.55 2.664" material="workshop_carton" contype="2" conaffinity="2"/>
    <geom name="rack_island_s_upright_0f" type="box" size="0.04 0.04 1.5" pos="-1.46 -1.06 1.5" material="workshop_rack_upright" contype="2" conaffinity="2"/>
    <geom name="rack_island_s_upright_0b" type="box" size="0.04 0.04 1.5" pos="-1.46 -0.04 1.5" material="workshop_rack_upright" contype="2" conaffinity="2"/>
    <geom name="rack_island_s_upright_1f" type="box" size="0.04 0.04 1.5" pos="1.5 -1.06 1.5" material="workshop_rack_upright" contype="2" conaffinity="2"/>
    <geom name="rack_island_s_upright_1b" type="box" size="0.04 0.04 1.5" pos="1.5 -0.04 1.5" material="workshop_rack_upright" contype="2" conaffinity="2"/>
    <geom name="rack_island_s_upright_2f" type="box" size="0.04 0.04 1.5" pos="4.46 -1.06 1.5" material="workshop_rack_upright" contype="2" conaffinity="2"/>
    <geom name="rack_island_s_upright_2b" type="box" size="0.04 0.04 1.5" pos="4.46 -0.04 1.5" material="workshop_rack_upright" contype="2" conaffinity="2"/>
    <geom name="rack_island_s_beam_1f" type="box" size="2.92 0.025 0.06" pos="1.5 -1.05 1.04" material="workshop_rack_beam" contype="2" conaffinity="2"/>
    <geom name="rack_island_s_beam_1b" type="box" size="2.92 0.025 0.06" pos="1.5 -0.05 1.04" material="workshop_rack_beam" contype="2" conaffinity="2"/>
    <geom name="rack_island_s_deck_1" type="box" size="2.92 0.49 0.01" pos="1.5 -0.55 1.11" material="workshop_rack_deck" contype="2" conaffinity="2"/>
    <geom name="rack_island_s_beam_2f" type="box" size="2.92 0.025 0.06" pos="1.5 -1.05 2.14" material="workshop_rack_beam" contype="2" conaffinity="2"/>
    <geom name="rack_island_s_beam_2b" type="box" size="2.92 0.025 0.06" pos="1.5 -0.05 2.14" material="workshop_rack_beam" contype="2" conaffinity="2"/>
    <geom name="rack_island_s_deck_2" type="box" size="2.92 0.49 0.01" pos="1.5 -0.55 2.21" material="workshop_rack_deck" contype="2" conaffinity="2"/>
    <geom name="rack_island_s_pallet_0" type="box" size="0.55 0.4 0.072" pos="-0.69 -0.55 0.072" material="workshop_pallet" contype="2" conaffinity="2"/>
    <geom name="rack_island_s_load_0" type="box" size="0.5 0.36 0.3" pos="-0.69 -0.55 0.444" material="workshop_carton" contype="2" conaffinity="2"/>
    <geom name="rack_island_s_pallet_1" type="box" size="0.55 0.4 0.072" pos="0.69 -0.55 0.072" material="workshop_pallet" contype="2" conaffinity="2"/>
    <geom name="rack_island_s_load_1" type="box" size="0.5 0.36 0.38" pos="0.69 -0.55 0.524" material="workshop_carton_dark" contype="2" conaffinity="2"/>
    <geom name="rack_island_s_pallet_2" type="box" size="0.55 0.4 0.072" pos="2.31 -0.55 0.072" material="workshop_pallet" contype="2" conaffinity="2"/>
    <geom name="rack_island_s_load_2" type="box" size="0.5 0.36 0.25" pos="2.31 -0.55 0.394" material="workshop_carton" contype="2" conaffinity="2"/>
    <geom name="rack_island_s_pallet_3" type="box" size="0.55 0.4 0.072" pos="3.69 -0.55 0.072" material="workshop_pallet" contype="2" conaffinity="2"/>
    <geom name="rack_island_s_load_3" type="box" size="0.5 0.36 0.34" pos="3.69 -0.55 0.484" material="workshop_wrap" contype="2" conaffinity="2"/>
    <geom name="rack_island_s_pallet_4" type="box" size="0.55 0.4 0.072" pos="-0.69 -0.55 1.192" material="workshop_pallet" contype="2" conaffinity="2"/>
    <geom name="rack_island_s_load_4" type="box" size="0.5 0.36 0.38" pos="-0.69 -0.55 1.644" material="workshop_crate_blue" contype="2" conaffinity="2"/>
    <geom name="rack_island_s_pallet_5" type="box" size="0.55 0.4 0.072" pos="0.69 -0.55 1.192" material="workshop_pallet" contype="2" conaffinity="2"/>
    <geom name="rack_island_s_load_5" type="box" size="0.5 0.36 0.25" pos="0.69 -0.55 1.514" material="workshop_carton" contype="2" conaffinity="2"/>
    <geom name="rack_island_s_pallet_6" type="box" size="0.55 0.4 0.072" pos="2.31 -0.55 1.192" material="workshop_pallet" contype="2" conaffinity="2"/>
    <geom name="rack_island_s_load_6" type="box" size="0.5 0.36 0.34" pos="2.31 -0.55 1.604" material="workshop_carton" contype="2" conaffinity="2"/>
    <geom name="rack_island_s_pallet_7" type="box" size="0.55 0.4 0.072" pos="-0.69 -0.55 2.292" material="workshop_pallet" contype="2" conaffinity="2"/>
    <geom name="rack_island_s_load_7" type="box" size="0.5 0.36 0.25" pos="-0.69 -0.55 2.614" material="workshop_wrap" contype="2" conaffinity="2"/>
    <geom name="rack_island_s_pallet_8" type="box" size="0.55 0.4 0.072" pos="3.69 -0.55 2.292" material="workshop_pallet" contype="2" conaffinity="2"/>
    <geom name="rack_island_s_load_8" type="box" size="0.5 0.36 0.3" pos="3.69 -0.55 2.664" material="workshop_carton" contype="2" conaffinity="2"/>
    <!-- benches: steel frames with hardwood tops at 0.90 m -->
    <geom name="bench_east_top" type="box" size="0.375 1.5 0.025" pos="9.575 3.5 0.875" material="workshop_bench_top" contype="2" conaffinity="2"/>
    <geom name="bench_east_body" type="box" size="0.35 1.45 0.4" pos="9.6 3.5 0.45" material="workshop_bench_frame" contype="2" conaffinity="2"/>
    <geom name="bench_east_vice" type="box" size="0.08 0.1 0.06" pos="9.35 2.4 0.96" material="workshop_vice" contype="2" conaffinity="2"/>
    <geom name="bench_east_box" type="box" size="0.2 0.15 0.1" pos="9.6 4.3 1.0" material="workshop_cabinet" contype="2" conaffinity="2"/>
    <geom name="bench_island_top" type="box" size="1.0 0.5 0.025" pos="2 -3.7 0.875" material="workshop_bench_top" contype="2" conaffinity="2"/>
    <geom name="bench_island_leg_0" type="box" size="0.03 0.03 0.425" pos="1.05 -3.25 0.425" material="workshop_bench_frame" contype="2" conaffinity="2"/>
    <geom name="bench_island_leg_1" type="box" size="0.03 0.03 0.425" pos="2.95 -3.25 0.425" material="workshop_bench_frame" contype="2" conaffinity="2"/>
    <geom name="bench_island_leg_2" type="box" size="0.03 0.03 0.425" pos="1.05 -4.15 0.425" material="workshop_bench_frame" contype="2" conaffinity="2"/>
    <geom name="bench_island_leg_3" type="box" size="0.03 0.03 0.425" pos="2.95 -4.15 0.425" material="workshop_bench_frame" contype="2" conaffinity="2"/>
    <geom name="bench_island_shelf" type="box" size="0.97 0.47 0.015" pos="2 -3.7 0.2" material="workshop_bench_frame" contype="2" conaffinity="2"/>
    <geom name="bench_island_vice" type="box" size="0.08 0.1 0.06" pos="1.3 -3.4 0.96" material="workshop_vice" contype="2" conaffinity="2"/>
    <geom name="bench_island_crate" type="box" size="0.2 0.15 0.08" pos="2.5 -3.8 0.98" material="workshop_crate_blue" contype="2" conaffinity="2"/>
    <geom name="bench_west_top" type="box" size="0.375 1.5 0.025" pos="-9.575 -2.5 0.875" material="workshop_bench_top" contype="2" conaffinity="2"/>
    <geom name="bench_west_cabinet_0" type="box" size="0.35 0.7 0.425" pos="-9.6 -3.25 0.425" material="workshop_cabinet" contype="2" conaffinity="2"/>
    <geom name="bench_west_cabinet_1" type="box" size="0.35 0.7 0.425" pos="-9.6 -1.75 0.425" material="workshop_bench_frame" contype="2" conaffinity="2"/>
    <geom name="bench_west_board" type="box" size="0.01 1.4 0.5" pos="-9.985 -2.5 1.6" material="workshop_bench_frame" contype="0" conaffinity="0"/>

    <!-- charging / docking station against the -x wall, facing +x. Box 0.30 deep x 0.60 wide x 0.80 high; the ArUco marker
         (DICT_4X4_50 id 7, black square 0.15 m in a 0.20 m white print) on its front face at 0.35 m, 1 mm proud.
         The plane's xyaxes put the image's right edge at +y: the marker reads the right way round from the room. -->
    <body name="dock_station" pos="-9.85 3 0">
      <geom name="housing" type="box" size="0.15 0.3 0.4" pos="0 0 0.4" material="workshop_dock" contype="2" conaffinity="2"/>
      <!-- a body of its own without collidable geoms: MuJoCo 2.2's broadphase pairs every collidable body holding a
           plane with every other body, which overflows its pair buffer with the AIMM in the scene -->
      <body name="marker_print">
        <geom name="marker" type="plane" size="0.1 0.1 0.01" pos="0.151 0 0.35" xyaxes="0 1 0 0 0 1" material="workshop_marker" contype="0" conaffinity="0"/>
      </body>
      <geom name="contact_l" type="box" size="0.005 0.04 0.02" pos="0.155 0.12 0.15" material="workshop_dock_contact" contype="0" conaffinity="0"/>
      <geom name="contact_r" type="box" size="0.005 0.04 0.02" pos="0.155 -0.12 0.15" material="workshop_dock_contact" contype="0" conaffinity="0"/>
      <geom name="led" type="box" size="0.005 0.05 0.01" pos="0.155 0 0.72" material="workshop_dock_led" contype="0" conaffinity="0"/>
      <!-- marker frame: x to the marker's right seen from the room (+y), y up, z out of the face (+x) -->
      <site name="dock_marker" pos="0.151 0 0.35" xyaxes="0 1 0 0 0 1" size="0.01" rgba="1 0 0 0" group="4"/>
      <!-- docked base: the AIMM's docking camera (0.631 m ahead of its base origin) 0.40 m from the marker -->
      <site name="dock_pose" pos="1.182 0 0" xyaxes="-1 0 0 0 -1 0" size="0.01" rgba="1 0 0 0" group="4"/>
    </body>

    <!-- charging station in the west bay between the tool cabinets (y <= -1.05) and the workstation (y >= 2.7): the same
         housing and print with marker id 8. Its approach is clear for the docking envelope of paper 002 Sec. 4 (starts
         at +-50 deg from its normal, the docking camera up to 2 m from the marker, the base behind it). -->
    <body name="charging_station" pos="-9.85 0.8 0">
      <geom name="charging_housing" type="box" size="0.15 0.3 0.4" pos="0 0 0.4" material="workshop_dock" contype="2" conaffinity="2"/>
      <body name="charging_marker_print">
        <geom name="charging_marker" type="plane" size="0.1 0.1 0.01" pos="0.151 0 0.35" xyaxes="0 1 0 0 0 1" material="workshop_charging_marker" contype="0" conaffinity="0"/>
      </body>
      <geom name="charging_contact_l" type="box" size="0.005 0.04 0.02" pos="0.155 0.12 0.15" material="workshop_dock_contact" contype="0" conaffinity="0"/>
      <geom name="charging_contact_r" type="box" size="0.005 0.04 0.02" pos="0.155 -0.12 0.15" material="workshop_dock_contact" contype="0" conaffinity="0"/>
      <geom name="charging_led" type="box" size="0.005 0.05 0.01" pos="0.155 0 0.72" material="workshop_dock_led" contype="0" conaffinity="0"/>
      <site name="charging_marker" pos="0.151 0 0.35" xyaxes="0 1 0 0 0 1" size="0.01" rgba="1 0 0 0" group="4"/>
      <site name="charging_pose" pos="1.182 0 0" xyaxes="-1 0 0 0 -1 0" size="0.01" rgba="1 0 0 0" group="4"/>
    </body>

    <!-- workstation table for the parts, on the docked robot's front-right (+y): 1.2 (x) x 0.8 (y) m, top at 0.80 m, its
         near edge (y = 3.70) 0.30 m from the docked base's side (y = 3.40) -->
    <body name="part_table" pos="-9.25 4.1 0">
      <geom name="top" type="box" size="0.6 0.4 0.02" pos="0 0 0.78" material="workshop_table_top" contype="2" conaffinity="2"/>
      <geom name="leg_0" type="box" size="0.025 0.025 0.38" pos="0.55 0.35 0.38" material="workshop_bench_frame" contype="2" conaffinity="2"/>
      <geom name="leg_1" type="box" size="0.025 0.025 0.38" pos="-0.55 0.35 0.38" material="workshop_bench_frame" contype="2" conaffinity="2"/>
      <geom name="leg_2" type="box" size="0.025 0.025 0.38" pos="0.55 -0.35 0.38" material="workshop_bench_frame" contype="2" conaffinity="2"/>
      <geom name="leg_3" type="box" size="0.025 0.025 0.38" pos="-0.55 -0.35 0.38" material="workshop_bench_frame" contype="2" conaffinity="2"/>
      <geom name="shelf" type="box" size="0.57 0.37 0.01" pos="0 0 0.15" material="workshop_bench_frame" contype="2" conaffinity="2"/>
      <site name="part_table_top" pos="0 0 0.8" size="0.01" rgba="1 0 0 0" group="4"/>
    </body>

    <!-- chessboard calibration target on a stand at the table's +x end: 9 x 6 inner corners, 0.03 m squares, printed
         0.36 x 0.27 m (with a one-square white border) on a backing board inclined 40 deg to the table, facing the robot
         side (-y) and up. Body frame world-aligned at the stand's foot; board face centre at (0, -0.05, 0.117) in it,
         board axes: right = +x, up the slope = (0, cos 40, sin 40), normal = (0, -sin 40, cos 40). -->
    <body name="chessboard" pos="-8.87 4.15 0.8">
      <geom name="foot" type="box" size="0.15 0.11 0.004" pos="0 -0.07 0.004" material="workshop_stand" contype="2" conaffinity="2"/>
      <geom name="ledge" type="box" size="0.19 0.015 0.008" pos="0 -0.165 0.016" material="workshop_stand" contype="2" conaffinity="2"/>
      <geom name="post" type="box" size="0.015 0.015 0.075" pos="0 0.03 0.083" material="workshop_stand" contype="2" conaffinity="2"/>
      <geom name="backing" type="box" size="0.19 0.145 0.005" pos="0 -0.04614 0.11240" xyaxes="1 0 0 0 0.766044 0.642788" material="workshop_stand" contype="2" conaffinity="2"/>
      <!-- a body of its own without collidable geoms: MuJoCo 2.2's broadphase pairs every collidable body holding a
           plane with every other body, which overflows its pair buffer with the AIMM in the scene -->
      <body name="chessboard_print">
        <geom name="print" type="plane" size="0.18 0.135 0.01" pos="0 -0.05 0.117" xyaxes="1 0 0 0 0.766044 0.642788" material="workshop_chessboard" contype="0" conaffinity="0"/>
      </body>
      <!-- the first inner corner findChessboardCorners returns for a view from the front (image up = up the slope):
           the top-left one, 2 squares in from the print's left and top edges; x along the first row (to the board's
           right), y along the first column (down the slope), z = x cross y (into the board) -->
      <site name="chessboard_origin" pos="-0.12 0.0074533 0.1652091" xyaxes="1 0 0 0 -0.766044 -0.642788" size="0.005" rgba="1 0 0 0" group="4"/>
    </body>

    <!-- even, shadowless lighting (directional lights are not blocked by anything): four diagonal lights, so every wall
         and both sides of each rack get two of them, a weak one from above, and the headlight -->
    <light name="workshop_light_top" directional="true" pos="0 0 6" dir="0 0 -1" diffuse="0.20 0.20 0.20" specular="0.1 0.1 0.1" castshadow="false"/>
    <light name="workshop_light_pxpy" directional="true" pos="0 0 6" dir="0.6 0.6 -0.6" diffuse="0.22 0.22 0.22" specular="0 0 0" castshadow="false"/>
    <light name="workshop_light_pxny" directional="true" pos="0 0 6" dir="0.6 -0.6 -0.6" diffuse="0.22 0.22 0.22" specular="0 0 0" castshadow="false"/>
    <light name="workshop_light_nxpy" directional="true" pos="0 0 6" dir="-0.6 0.6 -0.6" diffuse="0.22 0.22 0.22" specular="0 0 0" castshadow="false"/>
    <light name="workshop_light_nxny" directional="true" pos="0 0 6" dir="-0.6 -0.6 -0.6" diffuse="0.22 0.22 0.22" specular="0 0 0" castshadow="false"/>

    <!-- overview: 16 m up beyond the -y wall (there is no ceiling), looking down at (0, 0.2, 0) -->
    <camera name="overview" pos="0 -10.5 16" xyaxes="1 0 0 0 0.831250 0.555899" fovy="55"/>
    <!-- 1.5 m in front of the station face, at the marker's height, looking straight at it (-x) -->
    <camera name="dock_view" pos="-8.2 3 0.35" xyaxes="0 1 0 0 0 1" fovy="30"/>
    <!-- 0.6 m along the chessboard's normal from its centre, looking straight at it, image x = board right -->
    <camera name="chessboard_view" pos="-8.87 3.71431 1.37662" xyaxes="1 0 0 0 0.766044 0.642788" fovy="45"/>
    <!-- above the table's near edge, looking down at 45 deg at the parts' half of the table, (-9.5, 4.1, 0.8) -->
    <camera name="part_table_view" pos="-9.5 3.62 1.28" xyaxes="1 0 0 0 0.707107 0.707107" fovy="50"/>
    <!-- from the table's far side (+y), looking down at the parts' area (-9.5, 4.05, 0.82) past the docked robot's arm -->
    <camera name="part_touch_view" pos="-9.5 4.9 1.2" xyaxes="-1 0 0 0 -0.408 0.913" fovy="45"/>
  </worldbody>
</mujoco>
