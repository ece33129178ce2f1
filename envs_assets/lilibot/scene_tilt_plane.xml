<mujoco model="lilibot scene: tiltable plane">
  <!-- A 1.2 m square board on a mocap body; the env sets its pitch and roll from a schedule each tick
       (the paper's tiltable plane, Fig. 11). A floor lies 0.3 m below in case the robot slides off. -->
  <include file="lilibot.xml"/>
  <option timestep="0.0025" integrator="implicitfast" cone="pyramidal"/>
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
    <geom name="floor" type="plane" pos="0 0 -0.3" size="0 0 0.05" material="grid" contype="1" conaffinity="1"/>
    <body name="tilt_plane" mocap="true" pos="0 0 0">
      <geom name="tilt_plane" type="box" size="0.6 0.6 0.01" pos="0 0 -0.01" rgba="0.55 0.5 0.4 1"
            contype="1" conaffinity="1"/>
    </body>
  </worldbody>
</mujoco>
