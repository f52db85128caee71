<!-- A walled 32 x 26 m plaza with four pillars and two benches: room for a crowd. Not one of the
     paper's worlds: it checks the perception on scenes it was not tuned on. -->
<mujoco model="plaza_world">
  <visual>
    <headlight ambient="0.45 0.45 0.45" diffuse="0.5 0.5 0.5"/>
    <quality shadowsize="0"/>
  </visual>
  <asset>
    <texture name="grid" type="2d" builtin="checker" rgb1="0.45 0.43 0.40" rgb2="0.39 0.37 0.35" width="256" height="256"/>
    <material name="grid" texture="grid" texrepeat="16 13" reflectance="0"/>
  </asset>
  <worldbody>
    <light pos="0 0 12" dir="0 0 -1" directional="true" castshadow="false"/>
    <geom name="ground" type="plane" size="16 13 0.1" material="grid"/>
    <geom name="wall_north" type="box" pos="0 13 1.5" size="16 0.15 1.5" rgba="0.7 0.7 0.72 1"/>
    <geom name="wall_south" type="box" pos="0 -13 1.5" size="16 0.15 1.5" rgba="0.7 0.7 0.72 1"/>
    <geom name="wall_east" type="box" pos="16 0 1.5" size="0.15 13 1.5" rgba="0.7 0.7 0.72 1"/>
    <geom name="wall_west" type="box" pos="-16 0 1.5" size="0.15 13 1.5" rgba="0.7 0.7 0.72 1"/>
    <geom name="pillar_ne" type="cylinder" pos="5 5 2.0" size="0.35 2.0" rgba="0.6 0.6 0.65 1"/>
    <geom name="pillar_nw" type="cylinder" pos="-5 5 2.0" size="0.35 2.0" rgba="0.6 0.6 0.65 1"/>
    <geom name="pillar_se" type="cylinder" pos="5 -5 2.0" size="0.35 2.0" rgba="0.6 0.6 0.65 1"/>
    <geom name="pillar_sw" type="cylinder" pos="-5 -5 2.0" size="0.35 2.0" rgba="0.6 0.6 0.65 1"/>
    <geom name="bench_n" type="box" pos="0 7.5 0.25" size="1.5 0.3 0.25" rgba="0.55 0.4 0.3 1"/>
    <geom name="bench_s" type="box" pos="0 -7.5 0.25" size="1.5 0.3 0.25" rgba="0.55 0.4 0.3 1" euler="0 0 10"/>
  </worldbody>
</mujoco>
