<mujoco model="ubot scene: a 15 degree hill">
  <!-- Uphill and downhill of the paper's course (section V, Table II: crossed by attitude adjustment; the seed gives no
       angle): flat ground to x = 0.6 m, a 15 degree ramp 0.8 m long (rising 0.2071 m, to x = 1.3727 m), a 0.5 m
       plateau, the same ramp down (to x = 2.6455 m), flat ground again. Boxes 2 m wide, 0.1 m thick, their top faces
       meeting at the edges; bioloco_gym.envs.ubot_body.SLOPE_COURSE holds the same numbers. The robot is included by name. -->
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
    <geom name="ramp_up" type="box" size="0.4 1 0.05" pos="0.99931 0 0.05523" euler="0 -0.26180 0"
          contype="1" conaffinity="1" rgba="0.6 0.5 0.4 1"/>
    <geom name="plateau" type="box" size="0.25 1 0.05" pos="1.62274 0 0.15706"
          contype="1" conaffinity="1" rgba="0.6 0.5 0.4 1"/>
    <geom name="ramp_down" type="box" size="0.4 1 0.05" pos="2.24617 0 0.05523" euler="0 0.26180 0"
          contype="1" conaffinity="1" rgba="0.6 0.5 0.4 1"/>
  </worldbody>
</mujoco>
