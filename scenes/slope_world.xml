<!-- A slope falling away at 8 degrees with a few rocks on it and nothing that moves: the stand-in
     for real AVIA frames from a static sensor pitched down over sloped terrain. -->
<mujoco model="slope_world">
  <visual>
    <headlight ambient="0.45 0.45 0.45" diffuse="0.5 0.5 0.5"/>
    <quality shadowsize="0"/>
  </visual>
  <asset>
    <texture name="grid" type="2d" builtin="checker" rgb1="0.45 0.42 0.36" rgb2="0.40 0.37 0.31" width="256" height="256"/>
    <material name="grid" texture="grid" texrepeat="12 10" reflectance="0"/>
  </asset>
  <worldbody>
    <light pos="0 0 12" dir="0 0 -1" directional="true" castshadow="false"/>
    <!-- z = -tan(8 deg) x: the ground falls away in +x -->
    <geom name="ground" type="plane" size="16 12 0.1" euler="0 8 0" material="grid"/>
    <geom name="rock1" type="box" pos="5 -1.5 -0.42" size="0.6 0.5 0.4" euler="0 8 25" rgba="0.5 0.48 0.45 1"/>
    <geom name="rock2" type="ellipsoid" pos="8 2 -0.92" size="0.8 0.6 0.45" euler="0 8 0" rgba="0.5 0.48 0.45 1"/>
    <geom name="rock3" type="box" pos="10.5 -3 -1.25" size="0.4 0.4 0.35" euler="0 8 -15" rgba="0.5 0.48 0.45 1"/>
    <geom name="post" type="cylinder" pos="6.5 3.5 0.35" size="0.08 1.25" rgba="0.6 0.6 0.65 1"/>
  </worldbody>
</mujoco>
