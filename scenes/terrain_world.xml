<!-- Ground that is not one plane: a 10 degree ramp rising to a 1 m terrace, a flight of three
     0.15 m steps, and a flat yard where the actors move. Not one of the paper's worlds. -->
<mujoco model="terrain_world">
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
    <geom name="ground" type="plane" size="14 10 0.1" material="grid"/>
    <geom name="wall_north" type="box" pos="0 10 1.25" size="14 0.1 1.25" rgba="0.7 0.7 0.72 1"/>
    <geom name="wall_east" type="box" pos="14 0 1.25" size="0.1 10 1.25" rgba="0.7 0.7 0.72 1"/>
    <!-- ramp: a solid block tilted 10 degrees whose top rises from the ground at x = 5 to 1 m at
         x = 10.7 (its sides are walls), then a solid 1 m terrace -->
    <geom name="ground_ramp" type="box" pos="7.85 -5.5 -0.008" size="2.9 2.5 0.5" euler="0 -10 0" rgba="0.5 0.5 0.45 1"/>
    <geom name="ground_terrace" type="box" pos="12.35 -5.5 0.5" size="1.65 2.5 0.5" rgba="0.5 0.5 0.45 1"/>
    <!-- three steps rising towards +y on the north side -->
    <geom name="ground_step1" type="box" pos="3 6.0 0.075" size="3 0.5 0.075" rgba="0.5 0.5 0.45 1"/>
    <geom name="ground_step2" type="box" pos="3 7.0 0.15" size="3 0.5 0.15" rgba="0.5 0.5 0.45 1"/>
    <geom name="ground_step3" type="box" pos="3 8.25 0.225" size="3 0.75 0.225" rgba="0.5 0.5 0.45 1"/>
    <geom name="crate" type="box" pos="-2 -4 0.5" size="0.5 0.5 0.5" rgba="0.75 0.55 0.3 1"/>
    <geom name="pillar" type="cylinder" pos="1 3.5 1.5" size="0.25 1.5" rgba="0.6 0.6 0.65 1"/>
  </worldbody>
</mujoco>
