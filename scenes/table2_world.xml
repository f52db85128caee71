<!-- The paper's Figure 4a world: open ground with fixed static boxes and pillars that occlude the
     walkers, inside a walled 26 x 18 m yard. Actors and the drone are added by the scenario. -->
<mujoco model="table2_world">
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
    <!-- yard walls -->
    <geom name="wall_north" type="box" pos="0 9 1.25" size="13 0.1 1.25" rgba="0.7 0.7 0.72 1"/>
    <geom name="wall_south" type="box" pos="0 -9 1.25" size="13 0.1 1.25" rgba="0.7 0.7 0.72 1"/>
    <geom name="wall_east" type="box" pos="13 0 1.25" size="0.1 9 1.25" rgba="0.7 0.7 0.72 1"/>
    <geom name="wall_west" type="box" pos="-13 0 1.25" size="0.1 9 1.25" rgba="0.7 0.7 0.72 1"/>
    <!-- static obstacles among the walkers -->
    <geom name="box1" type="box" pos="1.0 2.6 1.0" size="0.5 0.5 1.0" rgba="0.75 0.55 0.3 1"/>
    <geom name="box2" type="box" pos="3.5 -2.4 0.75" size="0.6 0.4 0.75" rgba="0.75 0.55 0.3 1" euler="0 0 20"/>
    <geom name="box3" type="box" pos="6.5 1.2 1.0" size="0.5 0.7 1.0" rgba="0.75 0.55 0.3 1"/>
    <geom name="box4" type="box" pos="-1.5 -3.5 0.6" size="0.6 0.6 0.6" rgba="0.75 0.55 0.3 1"/>
    <geom name="box5" type="box" pos="9.0 -3.0 1.2" size="0.5 0.5 1.2" rgba="0.75 0.55 0.3 1" euler="0 0 -30"/>
    <geom name="box6" type="box" pos="-4.0 4.0 1.0" size="0.8 0.5 1.0" rgba="0.75 0.55 0.3 1"/>
    <geom name="pillar1" type="cylinder" pos="4.5 3.8 1.5" size="0.25 1.5" rgba="0.6 0.6 0.65 1"/>
    <geom name="pillar2" type="cylinder" pos="0.0 -1.2 1.5" size="0.2 1.5" rgba="0.6 0.6 0.65 1"/>
    <geom name="pillar3" type="cylinder" pos="8.0 4.5 1.5" size="0.3 1.5" rgba="0.6 0.6 0.65 1"/>
  </worldbody>
</mujoco>
