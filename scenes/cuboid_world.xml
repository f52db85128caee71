<!-- The paper's Figure 5 world: open ground with a few static boxes; moving cuboids are added by the
     scenario. -->
<mujoco model="cuboid_world">
  <visual>
    <headlight ambient="0.45 0.45 0.45" diffuse="0.5 0.5 0.5"/>
    <quality shadowsize="0"/>
  </visual>
  <asset>
    <texture name="grid" type="2d" builtin="checker" rgb1="0.42 0.45 0.40" rgb2="0.36 0.39 0.35" width="256" height="256"/>
    <material name="grid" texture="grid" texrepeat="13 9" reflectance="0"/>
  </asset>
  <worldbody>
    <light pos="0 0 12" dir="0 0 -1" directional="true" castshadow="false"/>
    <geom name="ground" type="plane" size="13 9 0.1" material="grid"/>
    <geom name="wall_north" type="box" pos="0 9 1.25" size="13 0.1 1.25" rgba="0.7 0.7 0.72 1"/>
    <geom name="wall_east" type="box" pos="13 0 1.25" size="0.1 9 1.25" rgba="0.7 0.7 0.72 1"/>
    <geom name="box1" type="box" pos="2.0 3.5 1.0" size="0.5 0.5 1.0" rgba="0.75 0.55 0.3 1"/>
    <geom name="box2" type="box" pos="6.0 -3.0 0.75" size="0.6 0.6 0.75" rgba="0.75 0.55 0.3 1"/>
    <geom name="pillar1" type="cylinder" pos="8.5 2.5 1.5" size="0.25 1.5" rgba="0.6 0.6 0.65 1"/>
  </worldbody>
</mujoco>
