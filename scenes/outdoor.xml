<!-- Outdoor-like: a gradient sky, a textured grassy ground, trees, rocks, a sign card and a bench
     at 1.5-3 m (trees farther), under a sun. Table 1 counts sky and ground as "not an object". -->
<mujoco model="outdoor">
  <include file="../models/smart_head.xml"/>
  <asset>
    <texture name="sky" type="skybox" builtin="gradient" rgb1="0.55 0.72 0.95" rgb2="0.10 0.25 0.55" width="512" height="512"/>
    <texture name="grass_tex" type="2d" builtin="flat" rgb1="0.25 0.45 0.15" width="512" height="512" mark="random" random="0.25" markrgb="0.35 0.55 0.2"/>
    <material name="grass_mat" texture="grass_tex" texrepeat="20 20"/>
    <texture name="bark_tex" type="cube" builtin="flat" rgb1="0.35 0.22 0.12" width="64" height="64" mark="random" random="0.3" markrgb="0.25 0.15 0.08"/>
    <material name="bark_mat" texture="bark_tex"/>
    <texture name="leaf_tex" type="cube" builtin="flat" rgb1="0.15 0.40 0.12" width="64" height="64" mark="random" random="0.35" markrgb="0.25 0.55 0.15"/>
    <material name="leaf_mat" texture="leaf_tex"/>
    <texture name="rock_tex" type="cube" builtin="flat" rgb1="0.5 0.5 0.48" width="64" height="64" mark="random" random="0.3" markrgb="0.35 0.35 0.33"/>
    <material name="rock_mat" texture="rock_tex"/>
    <texture name="sign_tex" type="cube" builtin="checker" rgb1="0.95 0.95 0.95" rgb2="0.8 0.1 0.1" width="64" height="64"/>
    <material name="sign_mat" texture="sign_tex"/>
  </asset>
  <worldbody>
    <light name="sun" directional="true" pos="0 0 10" dir="0.4 -0.3 -1" diffuse="0.8 0.8 0.75" castshadow="false"/>
    <geom name="ground" type="plane" size="40 40 0.1" material="grass_mat"/>
    <body name="tree_1" pos="6.0 1.8 0">
      <geom type="cylinder" size="0.15 1.5" pos="0 0 1.5" material="bark_mat"/>
      <geom type="sphere" size="1.1" pos="0 0 3.3" material="leaf_mat"/>
    </body>
    <body name="tree_2" pos="9.0 -2.5 0">
      <geom type="cylinder" size="0.18 1.8" pos="0 0 1.8" material="bark_mat"/>
      <geom type="ellipsoid" size="1.2 1.2 1.6" pos="0 0 4.0" material="leaf_mat"/>
    </body>
    <body name="rock_1" pos="2.2 -0.7 0.75"><geom type="ellipsoid" size="0.3 0.25 0.2" material="rock_mat"/></body>
    <body name="rock_2" pos="3.0 0.9 0.9"><geom type="ellipsoid" size="0.25 0.3 0.18" material="rock_mat"/></body>
    <body name="sign_1" pos="2.5 0.1 0">
      <geom type="cylinder" size="0.025 0.55" pos="0 0 0.55" rgba="0.4 0.4 0.4 1"/>
      <geom type="box" size="0.01 0.25 0.18" pos="0 0 1.25" material="sign_mat"/>
    </body>
    <body name="card_sign" pos="1.6 -0.35 1.15" euler="0 0 -0.2152">
      <geom type="box" size="0.004 0.08 0.06" rgba="0.95 0.75 0.1 1"/>
    </body>
    <body name="ball_beach" pos="1.8 0.55 1.1"><geom type="sphere" size="0.09" rgba="0.95 0.3 0.6 1"/></body>
    <body name="bench_1" pos="3.5 -1.6 0">
      <geom type="box" size="0.25 0.8 0.03" pos="0 0 0.45" rgba="0.55 0.35 0.2 1"/>
      <geom type="box" size="0.03 0.8 0.25" pos="0.22 0 0.75" rgba="0.55 0.35 0.2 1"/>
    </body>
  </worldbody>
</mujoco>
