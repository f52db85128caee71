# Not one of the paper's experiments: two walkers whose paths cross in front of the drone, and a
# third who walks to and fro and stops three times (a stopped walker is not a moving obstacle).
# Walker 2 sets off 0.8 s after walker 1: starting together, they walked through each other where
# their paths cross (the world refuses routes that do).
name: crossing_stop_go
scene: ../scenes/table2_world.xml
duration: 20.0
timestep: 0.005
seed: 1
moving_threshold: 0.2
sensor:
  preset: paper
drone:
  speed: 1.0
  altitude: 2.0
  path: [[-11, 0], [9, 0]]
actors:
  - id: 1
    type: pedestrian
    height: 1.74
    motion: {type: waypoints, points: [[0, -4], [6, 4], [0, -4]], speed: 1.3, mode: loop}
  - id: 2
    type: pedestrian
    height: 1.81
    motion: {type: waypoints, points: [[7, -4], [-1, 3], [7, -4]], speed: 1.6, mode: loop, pauses: [[0, 0.8]]}
  - id: 3
    type: pedestrian
    height: 1.68
    motion:
      type: waypoints
      points: [[-6, 1.0], [4, 1.0]]
      speed: 1.2
      mode: back_and_forth
      pauses: [[3, 2.0], [9, 1.5], [15, 2.0]]
scoring:
  max_dist: 1.0
  min_visible_points: 5
# ctest regression (tests/regression): this seed and duration must stay at or above these
# figures, set just below what the code reached when they were checked in (paper, then dynobs).
regression:
  {duration: 10, seed: 1, mota_min: 0.78, dynobs: {mota_min: 0.91}}
