<!-- sarbot skid-steer ground robot, RobuDem-like: 1.2 m x 0.8 m, four driven wheels, stereo rig on a mast.
     SI units, radians; base_link: x forward, y left, z up, origin at the chassis centre at axle height.
     The stereo cameras here are placeholders: sarbot.sim sets their pose and field of view from the
     camera config after compiling (left camera = reference, right camera at -y by the baseline). -->
<mujoco model="sarbot_skidsteer">
  <default>
    <default class="robot">
      <geom contype="2" conaffinity="1" condim="3" friction="1.0 0.02 0.001" group="1"/>
      <joint damping="0.2" armature="0.02"/>
      <default class="wheel">
        <geom type="sphere" size="0.22" rgba="0.08 0.08 0.08 1" friction="1.0 0.02 0.001" mass="4"/>
      </default>
      <default class="wheel_visual">
        <geom type="cylinder" size="0.22 0.07" contype="0" conaffinity="0" rgba="0.12 0.12 0.12 1" mass="0" zaxis="0 1 0"/>
      </default>
      <default class="drive">
        <velocity kv="40" ctrlrange="-12 12" forcerange="-120 120"/>
      </default>
    </default>
  </default>

  <worldbody>
    <body name="base_link" pos="0 0 0.22" childclass="robot">
      <freejoint name="root"/>
      <inertial pos="0 0 0.08" mass="90" diaginertia="4.5 9 11"/>
      <geom name="chassis" type="box" size="0.6 0.25 0.14" pos="0 0 0.16" rgba="0.9 0.45 0.08 1" mass="0"/>
      <geom name="deck" type="box" size="0.45 0.22 0.04" pos="-0.05 0 0.33" rgba="0.25 0.25 0.27 1" mass="0"/>
      <geom name="bumper" type="box" size="0.03 0.36 0.05" pos="0.62 0 0.10" rgba="0.15 0.15 0.15 1" mass="0"/>
      <geom name="mast" type="cylinder" size="0.03 0.2" pos="0.42 0 0.57" rgba="0.2 0.2 0.2 1" mass="0"/>
      <geom name="camera_bar" type="box" size="0.04 0.11 0.025" pos="0.44 0 0.78" rgba="0.1 0.1 0.1 1" mass="0" contype="0" conaffinity="0"/>
      <camera name="left" pos="0.48 0.06 0.78" xyaxes="0 -1 0 0.257 0 0.966" fovy="52"/>
      <camera name="right" pos="0.48 -0.06 0.78" xyaxes="0 -1 0 0.257 0 0.966" fovy="52"/>
      <site name="gps" pos="-0.3 0 0.45" size="0.02"/>
      <site name="imu" pos="0 0 0.1" size="0.02"/>
      <body name="wheel_fl" pos="0.3 0.33 0">
        <joint name="wheel_fl" type="hinge" axis="0 1 0"/>
        <geom class="wheel"/>
        <geom class="wheel_visual"/>
      </body>
      <body name="wheel_fr" pos="0.3 -0.33 0">
        <joint name="wheel_fr" type="hinge" axis="0 1 0"/>
        <geom class="wheel"/>
        <geom class="wheel_visual"/>
      </body>
      <body name="wheel_rl" pos="-0.3 0.33 0">
        <joint name="wheel_rl" type="hinge" axis="0 1 0"/>
        <geom class="wheel"/>
        <geom class="wheel_visual"/>
      </body>
      <body name="wheel_rr" pos="-0.3 -0.33 0">
        <joint name="wheel_rr" type="hinge" axis="0 1 0"/>
        <geom class="wheel"/>
        <geom class="wheel_visual"/>
      </body>
    </body>
  </worldbody>

  <actuator>
    <velocity name="wheel_fl" joint="wheel_fl" class="drive"/>
    <velocity name="wheel_fr" joint="wheel_fr" class="drive"/>
    <velocity name="wheel_rl" joint="wheel_rl" class="drive"/>
    <velocity name="wheel_rr" joint="wheel_rr" class="drive"/>
  </actuator>

  <sensor>
    <framepos name="gps_pos" objtype="site" objname="gps"/>
    <framequat name="base_quat" objtype="body" objname="base_link"/>
    <gyro name="gyro" site="imu"/>
    <velocimeter name="velocity" site="imu"/>
  </sensor>
</mujoco>
