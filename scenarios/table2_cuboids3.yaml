# Figure 5b: three cuboids of different sizes moving at different velocities.
# Cuboid 2 bounces in a region clear of box2 and pillar1, and cuboid 3's loop passes 0.45 m east
# of pillar1: until 2026-12-25 their routes went through both (the world now refuses that).
name: table2_cuboids3
scene: ../scenes/cuboid_world.xml
duration: 20.0
timestep: 0.005
seed: 1
sensor:
  preset: paper
drone:
  speed: 1.0
  altitude: 2.0
  path: [[-11, 0], [8, 0]]
actors:
  - id: 1
    type: cuboid
    size: [1.0, 0.8, 1.4]
    motion: {type: waypoints, points: [[1, -4], [1, 4]], speed: 1.0, mode: back_and_forth}
  - id: 2
    type: cuboid
    size: [0.6, 0.6, 1.8]
    motion: {type: constant_velocity, start: [5, 2], velocity: [0.8, -1.1], region: [[3.5, -2.0], [7.6, 4.1]]}
  - id: 3
    type: cuboid
    size: [1.5, 1.0, 0.9]
    motion: {type: waypoints, points: [[-3, 5], [9.7, 5], [9.7, -5], [-3, -5]], speed: 1.5, mode: loop}
scoring:
  max_dist: 1.0
  min_visible_points: 5
# ctest regression (tests/regression): this seed and duration must stay at or above these
# figures, set just below what the code reached when they were checked in. 14 s takes in cuboid 3
# passing behind pillar1 (10-13 s), where dynobs needs shadow_merge (88.1 % without it).
regression:
  {duration: 14, seed: 1, mota_min: 0.72, min_matches: 220, dynobs: {mota_min: 0.92, min_matches: 260}}
