# Held out (2026-12-25): written as a new user would and never used to choose a parameter. Two
# walkers and a cuboid in the Table 2 yard; the drone crosses it diagonally, faster (1.5 m/s) and
# lower (1.6 m) than the paper's flight. Reported on seeds 6-10 (README, Results).
name: mixed_diag
scene: ../scenes/table2_world.xml
duration: 20.0
timestep: 0.005
seed: 1
moving_threshold: 0.2
sensor: {preset: paper}
drone: {speed: 1.5, altitude: 1.6, path: [[-10, -7], [9, 7]]}
actors:
  - {id: 1, type: pedestrian, height: 1.72, motion: {type: random_walk, region: [[-8, -8], [8, 8]], speed: [0.8, 1.3]}}
  - {id: 2, type: pedestrian, height: 1.64, motion: {type: random_walk, region: [[-8, -8], [8, 8]], speed: [0.5, 0.9]}}
  - {id: 3, type: cuboid, size: [0.8, 0.8, 1.0], motion: {type: waypoints, points: [[-4, 5], [4, 5]], speed: 1.2, mode: back_and_forth}}
scoring: {max_dist: 1.0, min_visible_points: 5}
# ctest regression (tests/regression): this seed and duration must stay at or above these
# figures, set just below what the code reached when they were checked in (paper, then dynobs).
regression:
  {duration: 10, seed: 1, mota_min: 0.57, dynobs: {mota_min: 0.62}}
