<mujoco model="ubot scene: a wall open on the left">
  <!-- The obstacle of the paper's course (section V, Table II: avoided by turning on the infrared sensors): a wall 0.3 m
       high whose near face stands across the path at x = 1.2 m, from y = -1.0 m to y = 0.15 m; the way on is to its
       left (y > 0.15 m). The robot starts at x = 0, y = 0 heading along x. bioloco_gym.envs.ubot_body.OBSTACLE_COURSE
       holds the same numbers. The robot is included by name. -->
  <include file="ubot.xml"/>
  <option timestep="0.002" integrator="implicitfast" cone="pyramidal"/>
  <visual>
    <global offwidth="640" offheight="480"/>
    <headlight ambient="0.4 0.4 0.4" diffuse="0.6 0.6 0.6"/>
  </visual>
  <asset>
    <texture name="grid" type="2d" builtin="checker" rgb1="0.2 0.3 0.4" rgb2="0.3 0.4 0.5" width="256" height="256"/>
    <material name="grid" texture="grid" texrepeat="8 8" reflectance="0.1"/>
  </asset>
  <worldbody>
    <light pos="0 0 3" dir="0 0 -1" directional="true"/>
    <geom name="floor" type="plane" size="0 0 0.05" material="grid" contype="1" conaffinity="1"/>
    <geom name="wall" type="box" size="0.025 0.575 0.15" pos="1.225 -0.425 0.15" contype="1" conaffinity="1" rgba="0.7 0.3 0.3 1"/>
  </worldbody>
</mujoco>
