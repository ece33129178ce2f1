<mujoco model="ubot scene: a 40 mm step">
  <!-- The first feature of the paper's course (section V, Table II: a step crossed by the flexor reflex): a step up 40 mm
       high whose face stands at x = 0.6 m, 10 m wide (a veering robot cannot walk round it), running on to x = 3 m. The robot starts at x = 0 (its head 0.44 m
       from the face). bioloco_gym.envs.ubot_body.STEP_COURSE holds the same numbers. The robot is included by name. -->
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
    <geom name="step" type="box" size="1.2 5 0.02" pos="1.8 0 0.02" contype="1" conaffinity="1" rgba="0.6 0.5 0.4 1"/>
  </worldbody>
</mujoco>
