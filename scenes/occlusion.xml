<!-- Occlusion: a near post 0.40 m in front of the head hides the object "hidden_ball" from the
     right eye only; the left eye sees it past the post. Both eyes see the cards and the post.
     The eyes turn about their optical centres, so panning an eye never uncovers the ball.
     The post is taller than the view (there is no bounded silhouette to fixate on it), so the
     scene holds five other objects that both eyes see: the first-five-fixations bar of
     `smart eval vergence` asks for five different objects, and before session 14 the scene had
     three (it could not pass however well the loop worked). -->
<mujoco model="occlusion">
  <include file="../models/smart_head.xml"/>
  <asset>
    <texture name="floor_tex" type="2d" builtin="checker" rgb1="0.40 0.42 0.45" rgb2="0.33 0.35 0.38" width="256" height="256"/>
    <material name="floor_mat" texture="floor_tex" texrepeat="10 10"/>
    <texture name="wall_tex" type="2d" builtin="flat" rgb1="0.75 0.75 0.78" width="64" height="64" mark="random" random="0.04" markrgb="0.65 0.65 0.7"/>
    <material name="wall_mat" texture="wall_tex" texrepeat="6 6"/>
    <texture name="card_tex" type="cube" builtin="flat" rgb1="0.95 0.95 0.9" width="16" height="16" mark="random" random="0.35" markrgb="0.05 0.1 0.2"/>
    <!-- 16 texels across the card: at 1.5 m one mark is two pixels wide. With 128 (before session
         14) the marks were a fifth of a pixel, the mipmapped card rendered as flat grey as light
         as the wall, and nothing was left of the texture that makes it a textured card. -->
    <material name="card_mat" texture="card_tex"/>
  </asset>
  <worldbody>
    <light name="ceiling" pos="0.8 0 3" dir="0 0 -1" diffuse="0.7 0.7 0.7" castshadow="false"/>
    <geom name="floor" type="plane" size="6 6 0.1" material="floor_mat"/>
    <geom name="back_wall" type="box" pos="3.0 0 1.5" size="4 1.5 0.05" xyaxes="0 1 0 0 0 1" material="wall_mat"/>
    <!-- The post: its y span [-0.068, -0.020] at x = 0.40 covers the right eye's rays to the ball
         (y in [-0.053, -0.029]) and none of the left eye's (y in [0.029, 0.053]). -->
    <body name="post_1" pos="0.40 -0.044 1.0">
      <geom type="box" size="0.01 0.024 0.6" rgba="0.35 0.25 0.2 1"/>
    </body>
    <body name="hidden_ball" pos="1.20 0 1.20">
      <geom type="sphere" size="0.04" rgba="1.0 0.85 0.0 1"/>
    </body>
    <body name="card_left" pos="1.50 0.45 1.25" euler="0 0 0.291">
      <geom type="box" size="0.003 0.07 0.05" material="card_mat"/>
    </body>
    <body name="card_right" pos="1.00 -0.38 1.10" euler="0 0 -0.363">
      <geom type="box" size="0.003 0.05 0.04" rgba="0.1 0.6 0.9 1"/>
    </body>
    <body name="box_red" pos="2.00 -0.15 1.00" euler="0 0 0.5">
      <geom type="box" size="0.08 0.08 0.08" rgba="0.85 0.1 0.1 1"/>
    </body>
    <!-- Both eyes see these two: the post's shadow on the eyes' rays lies at y < 0. -->
    <body name="cylinder_green" pos="0.85 0.22 1.05">
      <geom type="cylinder" size="0.035 0.06" rgba="0.1 0.7 0.25 1"/>
    </body>
    <body name="box_purple" pos="2.30 0.40 1.35" euler="0 0 0.3">
      <geom type="box" size="0.07 0.07 0.07" rgba="0.55 0.2 0.75 1"/>
    </body>
  </worldbody>
</mujoco>
