# Table 3 / Figure 4b: one pedestrian walking back and forth along a wall at 1.5 m/s, with one
# static obstacle. The drone approaches the wall slowly (0.4 m/s, so it is still flying when the run
# ends) with the walker's whole beat inside its field of view; the position and velocity estimates
# of the walker's track are scored against ground truth.
name: table3_wall_walker
scene: ../scenes/wall_world.xml
duration: 20.0
timestep: 0.005
seed: 1
sensor:
  preset: paper
drone:
  speed: 0.4
  altitude: 1.8
  path: [[1, -8], [1, -1.5]]
actors:
  - id: 1
    type: pedestrian
    height: 1.75
    motion: {type: waypoints, points: [[-4, 3.0], [6, 3.0]], speed: 1.5, mode: back_and_forth}
scoring:
  max_dist: 1.0
  min_visible_points: 5
# ctest regression (tests/regression): this seed and duration must stay at or above these
# figures, set just below what the code reached when they were checked in.
regression:
  {duration: 10, seed: 1, mota_min: 0.85, position_error_max: 0.13, velocity_error_max: 0.16, dynobs: {mota_min: 0.93, position_error_max: 0.12, velocity_error_max: 0.24}}
