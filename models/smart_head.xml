<!--
  SMART-v1.0 active stereo head (paper section 4.1), for MuJoCo 2.2.

  Four DOF: neck_pan, neck_tilt, left_eye_pan, right_eye_pan; each eye pans about its own
  vertical axis, so the eyes verge independently. A 1394 CCD camera with a small lens sits in
  each eye: cameras left_eye / right_eye, 50 deg horizontal field of view at 4:3 (fovy 38.55 deg
  is the vertical field of view MuJoCo expects). Offscreen buffer 640x480; 320x240 is the
  default image and is rendered into a sub-viewport.

  Frames: the head stands at the world origin and looks along +x; +y is to its left, +z up.
  Eyes at z = 1.20 m. Positive pan turns left (about +z); positive neck_tilt pitches the head
  down (about +y). Angles in radians throughout (compiler angle="radian").

  Baseline: the eye bodies are at y = +-0.06 m (0.12 m). The simulator's --baseline option
  moves them at load time (MujocoHead::setBaseline); scenes do not need to change.

  The head's constants that the software reads live in <custom> (one place each):
    smart_encoder_counts_per_rev  counts per output-shaft revolution: a 500-line quadrature
                                  encoder (x4 = 2000 counts per motor turn) behind a 50:1
                                  gearbox = 100000 counts, 0.0036 deg per count.
    smart_velocity_limit          joint speed limits, rad/s, in actuator order.

  A scene is a full MJCF file that includes this one at top level:
    <include file="../models/smart_head.xml"/>
  It must not repeat <compiler>, <option>, <visual> or <statistic>.
-->
<mujoco model="smart_head">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.002" gravity="0 0 -9.81" integrator="Euler"/>
  <!-- Fixed extent so that the depth planes do not depend on the scene: near 0.01 m, far 60 m. -->
  <statistic extent="2" center="1 0 1"/>
  <visual>
    <global offwidth="640" offheight="480"/>
    <quality offsamples="0" shadowsize="1024"/>
    <map znear="0.005" zfar="30"/>
    <headlight ambient="0.35 0.35 0.35" diffuse="0.5 0.5 0.5" specular="0.1 0.1 0.1"/>
  </visual>

  <custom>
    <numeric name="smart_encoder_counts_per_rev" data="100000"/>
    <!-- neck_pan, neck_tilt, left_eye_pan, right_eye_pan -->
    <numeric name="smart_velocity_limit" data="3.0 3.0 8.0 8.0"/>
  </custom>

  <default>
    <default class="smart_head">
      <geom contype="0" conaffinity="0" rgba="0.25 0.27 0.30 1"/>
    </default>
  </default>

  <worldbody>
    <body name="head_base" pos="0 0 1.06" childclass="smart_head">
      <geom name="pedestal" type="cylinder" size="0.05 0.03" pos="0 0 -0.03" mass="2.0"/>
      <body name="neck_pan_link" pos="0 0 0">
        <joint name="neck_pan" type="hinge" axis="0 0 1" range="-1.5708 1.5708"
               damping="2.0" armature="0.05"/>
        <geom name="neck_column" type="box" size="0.03 0.03 0.03" pos="0 0 0.03" mass="0.8"/>
        <body name="neck_tilt_link" pos="0 0 0.08">
          <joint name="neck_tilt" type="hinge" axis="0 1 0" range="-0.6 0.8"
                 damping="4.6" armature="0.05"/>
          <!-- Plate and counterweight put the tilting mass's centre close to the tilt axis, as on
               the real head, so gravity barely loads the position loop. -->
          <geom name="head_plate" type="box" size="0.04 0.10 0.012" pos="-0.015 0 0.03" mass="0.6"/>
          <geom name="tilt_counterweight" type="cylinder" size="0.03 0.015" pos="0 0 -0.045" mass="0.5"/>
          <site name="tilt_site" pos="-0.02 0 0.045" size="0.005"/>
          <body name="left_eye" pos="0.03 0.06 0.06">
            <joint name="left_eye_pan" type="hinge" axis="0 0 1" range="-0.7854 0.7854"
                   damping="0.18" armature="0.001"/>
            <!-- The camera housing lies behind the optical centre so the eye never sees it. -->
            <geom name="left_eye_housing" type="cylinder" size="0.018 0.025" pos="-0.03 0 0"
                  euler="0 1.5708 0" mass="0.15"/>
            <camera name="left_eye" pos="0 0 0" xyaxes="0 -1 0 0 0 1" fovy="38.55"/>
          </body>
          <body name="right_eye" pos="0.03 -0.06 0.06">
            <joint name="right_eye_pan" type="hinge" axis="0 0 1" range="-0.7854 0.7854"
                   damping="0.18" armature="0.001"/>
            <geom name="right_eye_housing" type="cylinder" size="0.018 0.025" pos="-0.03 0 0"
                  euler="0 1.5708 0" mass="0.15"/>
            <camera name="right_eye" pos="0 0 0" xyaxes="0 -1 0 0 0 1" fovy="38.55"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <!-- Position servos, critically damped with the joint damping: eyes about 90 rad/s natural
       frequency (a 10 degree saccade settles in about 60 ms), neck tilt about 43 rad/s. -->
  <actuator>
    <position name="neck_pan" joint="neck_pan" kp="20" ctrlrange="-1.5708 1.5708" forcerange="-6 6"/>
    <position name="neck_tilt" joint="neck_tilt" kp="100" ctrlrange="-0.6 0.8" forcerange="-12 12"/>
    <position name="left_eye_pan" joint="left_eye_pan" kp="8" ctrlrange="-0.7854 0.7854" forcerange="-1 1"/>
    <position name="right_eye_pan" joint="right_eye_pan" kp="8" ctrlrange="-0.7854 0.7854" forcerange="-1 1"/>
  </actuator>

  <sensor>
    <accelerometer name="tilt_sensor" site="tilt_site"/>
    <jointpos name="neck_pan_pos" joint="neck_pan"/>
    <jointpos name="neck_tilt_pos" joint="neck_tilt"/>
    <jointpos name="left_eye_pan_pos" joint="left_eye_pan"/>
    <jointpos name="right_eye_pan_pos" joint="right_eye_pan"/>
  </sensor>
</mujoco>
