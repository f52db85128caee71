# Not one of the paper's experiments: a fast cuboid (2.5 m/s) lapping a rectangle and a slow one
# (0.4 m/s) creeping back and forth beside the drone's path.
name: cuboids_fast_slow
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
    size: [0.8, 0.8, 1.2]
    motion: {type: waypoints, points: [[3, -1], [7, -1], [7, 1.5], [3, 1.5]], speed: 2.5, mode: loop}
  - id: 2
    type: cuboid
    size: [1.2, 0.6, 1.0]
    motion: {type: waypoints, points: [[-3, -4], [-3, -1.2]], speed: 0.4, mode: back_and_forth}
scoring:
  max_dist: 1.0
  min_visible_points: 5
# ctest regression (tests/regression): this seed and duration must stay at or above these
# figures, set just below what the code reached when they were checked in (paper, then dynobs).
regression:
  {duration: 10, seed: 1, mota_min: 0.86, dynobs: {mota_min: 0.94}}
