<mujoco model="pneumatic quadruped scene: treadmill">
  <!-- The pneumatic quadruped on a treadmill. The belt is a long box on a slide joint driven by a stiff velocity
       servo whose command the env sets from the belt schedule; it runs towards -x under the robot. The robot's
       file adds the suspension strings and their anchors. -->
  <include file="pneumatic_quadruped.xml"/>
  <option timestep="0.001" integrator="implicitfast" cone="pyramidal"/>
  <!-- The 500 m belt would set the model extent, and with it the near clipping plane (2.5 m): the robot would not
       render. The statistic fixes the extent to the robot's scale. -->
  <statistic center="0 0 0.2" extent="1"/>
  <visual>
    <global offwidth="640" offheight="480"/>
    <headlight ambient="0.4 0.4 0.4" diffuse="0.6 0.6 0.6"/>
  </visual>
  <asset>
    <texture name="belt" type="2d" builtin="checker" rgb1="0.15 0.15 0.15" rgb2="0.3 0.3 0.3" width="64" height="64"/>
    <material name="belt" texture="belt" texrepeat="2000 8" reflectance="0"/>
  </asset>
  <worldbody>
    <light pos="0 0 3" dir="0 0 -1" directional="true"/>
    <geom name="floor" type="plane" pos="0 0 -0.05" size="0 0 0.05" rgba="0.5 0.55 0.6 1" contype="1" conaffinity="1"/>
    <body name="belt" pos="0 0 0">
      <joint name="belt" type="slide" axis="1 0 0" damping="0"/>
      <geom name="belt" type="box" size="250 0.4 0.01" pos="240 0 -0.01" material="belt" mass="20"
            contype="1" conaffinity="1" friction="1.0 0.02 0.001"/>
    </body>
  </worldbody>
  <actuator>
    <velocity name="belt" joint="belt" kv="20000" ctrlrange="-3 3"/>
  </actuator>
</mujoco>
