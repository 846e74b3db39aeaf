<!-- A person walking past a cluttered table: a figure of capsules (docs/PURSUIT.md, "gait:") that
     crosses the room 2.6 m away at 1 m/s from the right to 19 degrees left, stands for 1.5 s,
     turns and walks back at 0.7 m/s away from the head to 3.6 m. A vase on the table hides
     its torso for a few tenths of a second on the way out (about 20 degrees to the right) and
     on the way back. The target point is the torso's centre (the body "person"). -->
<mujoco model="walking_person">
  <include file="../models/smart_head.xml"/>
  <custom>
    <text name="trajectory:person" data="0.00 2.600 -2.500 1.250; 0.50 2.600 -2.350 1.250; 1.00 2.600 -1.850 1.250; 1.50 2.600 -1.350 1.250; 2.00 2.600 -0.850 1.250; 2.50 2.600 -0.350 1.250; 3.00 2.600 0.150 1.250; 3.50 2.600 0.650 1.250; 4.00 2.600 0.850 1.250; 4.50 2.600 0.900 1.250; 6.00 2.600 0.900 1.250; 6.60 2.650 0.780 1.250; 7.10 2.765 0.449 1.250; 7.60 2.880 0.119 1.250; 8.10 2.995 -0.212 1.250; 8.60 3.110 -0.542 1.250; 9.10 3.225 -0.873 1.250; 9.60 3.340 -1.203 1.250; 10.20 3.360 -1.260 1.250"/>
    <text name="gait:person" data="stride 1.4 hip 25 knee 40 arm 20"/>
  </custom>
  <asset>
    <texture name="floor_tex" type="2d" builtin="checker" rgb1="0.45 0.42 0.38" rgb2="0.38 0.35 0.32" width="256" height="256"/>
    <material name="floor_mat" texture="floor_tex" texrepeat="10 10"/>
    <texture name="wood_tex" type="cube" builtin="flat" rgb1="0.55 0.40 0.25" width="128" height="128" mark="random" random="0.15" markrgb="0.45 0.30 0.18"/>
    <material name="wood_mat" texture="wood_tex" specular="0.1"/>
    <texture name="wall_tex" type="2d" builtin="flat" rgb1="0.80 0.78 0.72" width="64" height="64" mark="random" random="0.04" markrgb="0.7 0.7 0.65"/>
    <material name="wall_mat" texture="wall_tex" texrepeat="6 6"/>
    <texture name="book_tex" type="cube" builtin="checker" rgb1="0.15 0.25 0.6" rgb2="0.85 0.8 0.2" width="64" height="64"/>
    <material name="book_mat" texture="book_tex"/>
  </asset>
  <default>
    <default class="limb"><geom contype="0" conaffinity="0"/><joint type="hinge" damping="1"/></default>
  </default>
  <worldbody>
    <light name="ceiling" pos="1.5 0 3.2" dir="0 0 -1" diffuse="0.7 0.7 0.7" castshadow="false"/>
    <geom name="floor" type="plane" size="8 8 0.1" material="floor_mat"/>
    <geom name="back_wall" type="box" pos="4.6 0 1.5" size="6 1.5 0.05" xyaxes="0 1 0 0 0 1" material="wall_mat"/>
    <geom name="side_wall_right" type="box" pos="1.8 -4.0 1.5" size="2.8 1.5 0.05" xyaxes="1 0 0 0 0 1" material="wall_mat"/>
    <geom name="side_wall_left" type="box" pos="1.8 4.0 1.5" size="2.8 1.5 0.05" xyaxes="1 0 0 0 0 1" material="wall_mat"/>
    <body name="table_1" pos="0.95 0 0.5">
      <geom type="box" size="0.45 0.7 0.02" pos="0 0 0.48" material="wood_mat"/>
      <geom type="box" size="0.025 0.025 0.24" pos="0.4 0.65 0.23" material="wood_mat"/>
      <geom type="box" size="0.025 0.025 0.24" pos="0.4 -0.65 0.23" material="wood_mat"/>
    </body>
    <body name="mug_red" pos="0.70 0.18 1.045"><geom type="cylinder" size="0.035 0.045" rgba="0.85 0.12 0.10 1"/></body>
    <body name="fruit_orange" pos="0.80 -0.12 1.04"><geom type="sphere" size="0.04" rgba="1.0 0.55 0.05 1"/></body>
    <body name="book_1" pos="0.90 0.40 1.02" euler="0 0 -0.3"><geom type="box" size="0.11 0.08 0.02" material="book_mat"/></body>
    <body name="bottle_green" pos="1.10 0.05 1.10">
      <geom type="cylinder" size="0.03 0.1" rgba="0.1 0.5 0.2 1"/>
      <geom type="cylinder" size="0.012 0.03" pos="0 0 0.13" rgba="0.1 0.5 0.2 1"/>
    </body>
    <body name="vase_white" pos="1.20 -0.42 1.22"><geom type="cylinder" size="0.05 0.22" rgba="0.88 0.88 0.92 1"/></body>
    <body name="person" mocap="true" pos="2.6 -2.5 1.25">
      <geom name="torso" type="capsule" fromto="0 0 -0.22 0 0 0.18" size="0.16" rgba="0.75 0.15 0.15 1"/>
      <geom name="head" type="sphere" pos="0 0 0.42" size="0.11" rgba="0.85 0.65 0.50 1"/>
      <body name="person_thigh_l" pos="0 0.09 -0.32" childclass="limb">
        <joint name="person_hip_l" axis="0 -1 0"/>
        <geom type="capsule" fromto="0 0 0 0 0 -0.42" size="0.065" rgba="0.15 0.18 0.35 1"/>
        <body name="person_shin_l" pos="0 0 -0.42">
          <joint name="person_knee_l" axis="0 1 0"/>
          <geom type="capsule" fromto="0 0 0 0 0 -0.40" size="0.055" rgba="0.15 0.18 0.35 1"/>
        </body>
      </body>
      <body name="person_thigh_r" pos="0 -0.09 -0.32" childclass="limb">
        <joint name="person_hip_r" axis="0 -1 0"/>
        <geom type="capsule" fromto="0 0 0 0 0 -0.42" size="0.065" rgba="0.15 0.18 0.35 1"/>
        <body name="person_shin_r" pos="0 0 -0.42">
          <joint name="person_knee_r" axis="0 1 0"/>
          <geom type="capsule" fromto="0 0 0 0 0 -0.40" size="0.055" rgba="0.15 0.18 0.35 1"/>
        </body>
      </body>
      <body name="person_arm_l" pos="0 0.22 0.14" childclass="limb">
        <joint name="person_shoulder_l" axis="0 -1 0"/>
        <geom type="capsule" fromto="0 0 0 0 0 -0.55" size="0.045" rgba="0.75 0.15 0.15 1"/>
      </body>
      <body name="person_arm_r" pos="0 -0.22 0.14" childclass="limb">
        <joint name="person_shoulder_r" axis="0 -1 0"/>
        <geom type="capsule" fromto="0 0 0 0 0 -0.55" size="0.045" rgba="0.75 0.15 0.15 1"/>
      </body>
    </body>
  </worldbody>
</mujoco>
