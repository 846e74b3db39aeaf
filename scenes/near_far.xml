<!-- Near and far objects of similar look: five red balls and five textured cards from 0.3 m to
     3 m, each sized to subtend about the same angle (radius = 0.045 x distance), so only depth
     (disparity, vergence) tells them apart. The stereo SM S*exp(-z/tau) should pick the near ones. -->
<mujoco model="near_far">
  <include file="../models/smart_head.xml"/>
  <asset>
    <texture name="floor_tex" type="2d" builtin="checker" rgb1="0.42 0.42 0.40" rgb2="0.36 0.36 0.34" width="256" height="256"/>
    <material name="floor_mat" texture="floor_tex" texrepeat="10 10"/>
    <texture name="wall_tex" type="2d" builtin="flat" rgb1="0.7 0.72 0.75" width="64" height="64" mark="random" random="0.04" markrgb="0.6 0.62 0.65"/>
    <material name="wall_mat" texture="wall_tex" texrepeat="6 6"/>
    <texture name="card_tex" type="cube" builtin="flat" rgb1="0.2 0.5 0.9" width="128" height="128" mark="random" random="0.3" markrgb="0.95 0.95 0.95"/>
    <material name="card_mat" texture="card_tex"/>
  </asset>
  <worldbody>
    <light name="ceiling" pos="1 0 4" dir="0 0 -1" diffuse="0.7 0.7 0.7" castshadow="false"/>
    <geom name="floor" type="plane" size="8 8 0.1" material="floor_mat"/>
    <geom name="back_wall" type="box" pos="4.5 0 1.5" size="6 1.5 0.05" xyaxes="0 1 0 0 0 1" material="wall_mat"/>
    <body name="ball_0.3m" pos="0.300 0.042 1.158"><geom type="sphere" size="0.0135" rgba="0.9 0.15 0.1 1"/></body>
    <body name="ball_0.6m" pos="0.600 -0.150 1.284"><geom type="sphere" size="0.0270" rgba="0.9 0.15 0.1 1"/></body>
    <body name="ball_1.2m" pos="1.200 0.390 1.074"><geom type="sphere" size="0.0540" rgba="0.9 0.15 0.1 1"/></body>
    <body name="ball_2m" pos="2.000 -0.175 1.553"><geom type="sphere" size="0.0900" rgba="0.9 0.15 0.1 1"/></body>
    <body name="ball_3m" pos="3.000 -0.105 0.617"><geom type="sphere" size="0.1350" rgba="0.9 0.15 0.1 1"/></body>
    <!-- Cards face the eyes' midpoint (x = 0.03): yaw = atan2(y, x - 0.03). -->
    <body name="card_0.4m" pos="0.400 -0.130 1.144" euler="0 0 -0.3378"><geom type="box" size="0.002 0.0180 0.0136" material="card_mat"/></body>
    <body name="card_0.8m" pos="0.800 0.199 1.312" euler="0 0 0.2535"><geom type="box" size="0.003 0.0360 0.0272" material="card_mat"/></body>
    <body name="card_1.5m" pos="1.500 -0.211 1.148" euler="0 0 -0.1424"><geom type="box" size="0.003 0.0675 0.0510" material="card_mat"/></body>
    <body name="card_2.5m" pos="2.500 0.219 1.331" euler="0 0 0.0883"><geom type="box" size="0.003 0.1125 0.0850" material="card_mat"/></body>
    <body name="card_3m" pos="3.000 -1.092 1.357" euler="0 0 -0.3523"><geom type="box" size="0.003 0.1350 0.1020" material="card_mat"/></body>
  </worldbody>
</mujoco>
