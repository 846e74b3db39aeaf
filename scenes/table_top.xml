<!-- Cluttered table top: a counter-height table (top at 1.0 m) 0.5-1.4 m in front of the head,
     mugs, fruit, boxes, a book and two frontoparallel cards, in front of a wall. -->
<mujoco model="table_top">
  <include file="../models/smart_head.xml"/>
  <asset>
    <texture name="floor_tex" type="2d" builtin="checker" rgb1="0.45 0.42 0.38" rgb2="0.38 0.35 0.32" width="256" height="256"/>
    <material name="floor_mat" texture="floor_tex" texrepeat="10 10"/>
    <texture name="wood_tex" type="cube" builtin="flat" rgb1="0.55 0.40 0.25" width="128" height="128" mark="random" random="0.15" markrgb="0.45 0.30 0.18"/>
    <material name="wood_mat" texture="wood_tex" specular="0.1"/>
    <texture name="wall_tex" type="2d" builtin="flat" rgb1="0.80 0.78 0.72" width="64" height="64" mark="random" random="0.04" markrgb="0.7 0.7 0.65"/>
    <material name="wall_mat" texture="wall_tex" texrepeat="6 6"/>
    <texture name="card_noise_tex" type="cube" builtin="flat" rgb1="0.9 0.9 0.85" width="128" height="128" mark="random" random="0.35" markrgb="0.1 0.1 0.15"/>
    <material name="card_noise_mat" texture="card_noise_tex"/>
    <texture name="book_tex" type="cube" builtin="checker" rgb1="0.15 0.25 0.6" rgb2="0.85 0.8 0.2" width="64" height="64"/>
    <material name="book_mat" texture="book_tex"/>
  </asset>
  <worldbody>
    <light name="ceiling" pos="0.8 0 3" dir="0 0 -1" diffuse="0.7 0.7 0.7" castshadow="false"/>
    <geom name="floor" type="plane" size="6 6 0.1" material="floor_mat"/>
    <geom name="back_wall" type="box" pos="2.6 0 1.5" size="4 1.5 0.05" xyaxes="0 1 0 0 0 1" material="wall_mat"/>
    <body name="table_1" pos="0.95 0 0.5">
      <geom type="box" size="0.5 0.6 0.02" pos="0 0 0.48" material="wood_mat"/>
      <geom type="box" size="0.025 0.025 0.24" pos="0.45 0.55 0.23" material="wood_mat"/>
      <geom type="box" size="0.025 0.025 0.24" pos="0.45 -0.55 0.23" material="wood_mat"/>
    </body>
    <body name="mug_red" pos="0.62 0.10 1.045">
      <geom type="cylinder" size="0.035 0.045" rgba="0.85 0.12 0.10 1"/>
      <geom type="capsule" fromto="0 0.044 0.022 0 0.044 -0.022" size="0.007" rgba="0.85 0.12 0.10 1"/>
    </body>
    <body name="mug_blue" pos="0.95 -0.22 1.045">
      <geom type="cylinder" size="0.035 0.045" rgba="0.12 0.25 0.85 1"/>
    </body>
    <body name="fruit_orange" pos="0.75 -0.08 1.04">
      <geom type="sphere" size="0.04" rgba="1.0 0.55 0.05 1"/>
    </body>
    <body name="fruit_apple" pos="1.10 0.20 1.04">
      <geom type="sphere" size="0.04" rgba="0.45 0.8 0.15 1"/>
    </body>
    <body name="box_cereal" pos="1.25 -0.02 1.12" euler="0 0 0.35">
      <geom type="box" size="0.03 0.09 0.12" rgba="0.95 0.85 0.2 1"/>
    </body>
    <body name="book_1" pos="0.85 0.32 1.02" euler="0 0 -0.3">
      <geom type="box" size="0.11 0.08 0.02" material="book_mat"/>
    </body>
    <body name="bottle_green" pos="1.05 -0.38 1.10">
      <geom type="cylinder" size="0.03 0.1" rgba="0.1 0.5 0.2 1"/>
      <geom type="cylinder" size="0.012 0.03" pos="0 0 0.13" rgba="0.1 0.5 0.2 1"/>
    </body>
    <!-- Frontoparallel targets: faces normal to the line of sight from the head. -->
    <body name="card_textured" pos="0.80 0.16 1.16" euler="0 0 0.197">
      <geom type="box" size="0.003 0.05 0.04" material="card_noise_mat"/>
    </body>
    <body name="card_plain" pos="1.30 -0.30 1.20" euler="0 0 -0.2268">
      <geom type="box" size="0.003 0.06 0.045" rgba="0.9 0.2 0.6 1"/>
    </body>
  </worldbody>
</mujoco>
