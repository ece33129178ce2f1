<mujoco model="ubot scene: the course">
  <!-- The paper's course in one (section V, Fig. 13, Table II; its dimensions are not given, the door and deformation
       are not modelled): the step scene's 40 mm step from x = 0.6 m to 1.4 m (10 m wide; down again at its end), the
       slope scene's 15 degree hill (10 m wide here) from x = 1.9 m (plateau 2.6727-3.1727 m, down to 3.9455 m), the obstacle
       scene's wall across the path at x = 4.6455 m from y = -1.0 to 0.15 m. bioloco_gym.envs.ubot_body.COURSE holds
       the same numbers. The robot is included by name. -->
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
    <geom name="step" type="box" size="0.4 5 0.02" pos="1.0 0 0.02" contype="1" conaffinity="1" rgba="0.6 0.5 0.4 1"/>
    <geom name="ramp_up" type="box" size="0.4 5 0.05" pos="2.29931 0 0.05523" euler="0 -0.26180 0"
          contype="1" conaffinity="1" rgba="0.6 0.5 0.4 1"/>
    <geom name="plateau" type="box" size="0.25 5 0.05" pos="2.92274 0 0.15706"
          contype="1" conaffinity="1" rgba="0.6 0.5 0.4 1"/>
    <geom name="ramp_down" type="box" size="0.4 5 0.05" pos="3.54617 0 0.05523" euler="0 0.26180 0"
          contype="1" conaffinity="1" rgba="0.6 0.5 0.4 1"/>
    <geom name="wall" type="box" size="0.025 0.575 0.15" pos="4.6705 -0.425 0.15" contype="1" conaffinity="1"
          rgba="0.7 0.3 0.3 1"/>
  </worldbody>
</mujoco>
