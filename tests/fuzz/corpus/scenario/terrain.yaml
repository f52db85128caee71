# Not one of the paper's experiments: ground that is not one plane (a 10 degree ramp up to a
# terrace, three steps) around a yard where two walkers and a cuboid move.
name: terrain
scene: ../scenes/terrain_world.xml
duration: 20.0
timestep: 0.005
seed: 1
moving_threshold: 0.2
sensor:
  preset: paper
drone:
  speed: 1.0
  altitude: 2.0
  path: [[-10, 0], [10, 0]]
actors:
  - {id: 1, type: pedestrian, height: 1.75, motion: {type: random_walk, region: [[-8, -8], [3, 4]], speed: [0.8, 1.4]}}
  - {id: 2, type: pedestrian, height: 1.70, motion: {type: random_walk, region: [[-8, -8], [3, 4]], speed: [0.6, 1.1]}}
  - id: 3
    type: cuboid
    size: [1.0, 0.8, 1.2]
    motion: {type: waypoints, points: [[-6, 2], [2, 2]], speed: 1.0, mode: back_and_forth}
scoring:
  max_dist: 1.0
  min_visible_points: 5
# ctest regression (tests/regression): this seed and duration must stay at or above these
# figures, set just below what the code reached when they were checked in (paper, then dynobs).
regression:
  {duration: 10, seed: 1, mota_min: 0.69, dynobs: {mota_min: 0.88}}
