<!-- The paper's Figure 4b world: a long wall with a walker going back and forth along it and one
     static obstacle. -->
<mujoco model="wall_world">
  <visual>
    <headlight ambient="0.45 0.45 0.45" diffuse="0.5 0.5 0.5"/>
    <quality shadowsize="0"/>
  </visual>
  <asset>
    <texture name="grid" type="2d" builtin="checker" rgb1="0.42 0.45 0.40" rgb2="0.36 0.39 0.35" width="256" height="256"/>
    <material name="grid" texture="grid" texrepeat="10 6" reflectance="0"/>
  </asset>
  <worldbody>
    <light pos="0 0 12" dir="0 0 -1" directional="true" castshadow="false"/>
    <geom name="ground" type="plane" size="10 6 0.1" material="grid"/>
    <geom name="wall" type="box" pos="1 4.0 1.25" size="8 0.15 1.25" rgba="0.72 0.72 0.75 1"/>
    <geom name="obstacle" type="box" pos="3.0 -1.0 0.9" size="0.5 0.5 0.9" rgba="0.75 0.55 0.3 1"/>
  </worldbody>
</mujoco>
