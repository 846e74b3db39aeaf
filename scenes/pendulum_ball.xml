<!-- A ball swinging on a pendulum-like path in front of a speckled wall: pivot 1 m above eye
     height at 1.5 m, 12 degree swing at 0.5 Hz (about 8 degrees of azimuth either side, up to
     26 degree/s), rising 2 cm at the ends of its arc. Two still objects beside it. The path is a
     mocap body's keyframes (custom text trajectory:ball_swing, docs/PURSUIT.md), 40 per period,
     written by the formula above: t, x, y = sin(th), z = 2.2 - cos(th), th = 12 deg sin(pi t). -->
<mujoco model="pendulum_ball">
  <include file="../models/smart_head.xml"/>
  <custom>
    <text name="trajectory:ball_swing" data="loop 0.0000 1.5000 0.0000 1.2000; 0.0500 1.5000 0.0328 1.2005; 0.1000 1.5000 0.0647 1.2021; 0.1500 1.5000 0.0949 1.2045; 0.2000 1.5000 0.1228 1.2076; 0.2500 1.5000 0.1476 1.2109; 0.3000 1.5000 0.1686 1.2143; 0.3500 1.5000 0.1855 1.2174; 0.4000 1.5000 0.1979 1.2198; 0.4500 1.5000 0.2054 1.2213; 0.5000 1.5000 0.2079 1.2219; 0.5500 1.5000 0.2054 1.2213; 0.6000 1.5000 0.1979 1.2198; 0.6500 1.5000 0.1855 1.2174; 0.7000 1.5000 0.1686 1.2143; 0.7500 1.5000 0.1476 1.2109; 0.8000 1.5000 0.1228 1.2076; 0.8500 1.5000 0.0949 1.2045; 0.9000 1.5000 0.0647 1.2021; 0.9500 1.5000 0.0328 1.2005; 1.0000 1.5000 0.0000 1.2000; 1.0500 1.5000 -0.0328 1.2005; 1.1000 1.5000 -0.0647 1.2021; 1.1500 1.5000 -0.0949 1.2045; 1.2000 1.5000 -0.1228 1.2076; 1.2500 1.5000 -0.1476 1.2109; 1.3000 1.5000 -0.1686 1.2143; 1.3500 1.5000 -0.1855 1.2174; 1.4000 1.5000 -0.1979 1.2198; 1.4500 1.5000 -0.2054 1.2213; 1.5000 1.5000 -0.2079 1.2219; 1.5500 1.5000 -0.2054 1.2213; 1.6000 1.5000 -0.1979 1.2198; 1.6500 1.5000 -0.1855 1.2174; 1.7000 1.5000 -0.1686 1.2143; 1.7500 1.5000 -0.1476 1.2109; 1.8000 1.5000 -0.1228 1.2076; 1.8500 1.5000 -0.0949 1.2045; 1.9000 1.5000 -0.0647 1.2021; 1.9500 1.5000 -0.0328 1.2005; 2.0000 1.5000 -0.0000 1.2000"/>
  </custom>
  <asset>
    <texture name="floor_tex" type="2d" builtin="checker" rgb1="0.42 0.42 0.40" rgb2="0.36 0.36 0.34" width="256" height="256"/>
    <material name="floor_mat" texture="floor_tex" texrepeat="10 10"/>
    <texture name="wall_tex" type="2d" builtin="flat" rgb1="0.7 0.72 0.75" width="64" height="64" mark="random" random="0.04" markrgb="0.6 0.62 0.65"/>
    <material name="wall_mat" texture="wall_tex" texrepeat="6 6"/>
  </asset>
  <worldbody>
    <light name="ceiling" pos="1 0 4" dir="0 0 -1" diffuse="0.7 0.7 0.7" castshadow="false"/>
    <geom name="floor" type="plane" size="8 8 0.1" material="floor_mat"/>
    <geom name="back_wall" type="box" pos="4.0 0 1.5" size="6 1.5 0.05" xyaxes="0 1 0 0 0 1" material="wall_mat"/>
    <body name="ball_swing" mocap="true" pos="1.5 0 1.2"><geom type="sphere" size="0.05" rgba="0.95 0.45 0.05 1"/></body>
    <body name="box_blue" pos="2.2 0.75 0.9"><geom type="box" size="0.08 0.08 0.08" rgba="0.15 0.3 0.85 1"/></body>
    <body name="cylinder_green" pos="2.6 -0.8 1.0"><geom type="cylinder" size="0.06 0.12" rgba="0.2 0.7 0.25 1"/></body>
  </worldbody>
</mujoco>
