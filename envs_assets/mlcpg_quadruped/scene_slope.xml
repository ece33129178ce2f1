<mujoco model="mlcpg_quadruped scene: a 12 degree hill">
  <!-- The paper's section 4.2 slope, "approximately 12 degrees", up and down: flat ground to x = 1.0 m, a 12 degree
       ramp 1.5 m long (rising 0.312 m, to x = 2.467 m), a 1.0 m plateau, the same ramp down (to x = 4.934 m), flat
       ground again. The robot starts at x = 0, 0.77 m before the ramp with its fore feet. Boxes 2 m wide, 0.1 m
       thick, their top faces meeting at the edges; bioloco_gym.envs.mlcpg_body.SLOPE_COURSE holds the same numbers. -->
  <include file="mlcpg_quadruped.xml"/>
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
    <geom name="ramp_up" type="box" size="0.75 1 0.05" pos="1.7440 0 0.1070" euler="0 -0.20944 0"
          contype="1" conaffinity="1" rgba="0.6 0.5 0.4 1"/>
    <geom name="plateau" type="box" size="0.5 1 0.05" pos="2.9672 0 0.2619"
          contype="1" conaffinity="1" rgba="0.6 0.5 0.4 1"/>
    <geom name="ramp_down" type="box" size="0.75 1 0.05" pos="4.1904 0 0.1070" euler="0 0.20944 0"
          contype="1" conaffinity="1" rgba="0.6 0.5 0.4 1"/>
  </worldbody>
</mujoco>
