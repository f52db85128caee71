# Not one of the paper's experiments: ten walkers on random walks across a plaza, the drone
# crossing it diagonally.
name: crowd
scene: ../scenes/plaza_world.xml
duration: 20.0
timestep: 0.005
seed: 1
moving_threshold: 0.2
sensor:
  preset: paper
drone:
  speed: 1.0
  altitude: 2.2
  path: [[-12, -4], [12, 4]]
actors:
  - {id: 1, type: pedestrian, height: 1.72, motion: {type: random_walk, region: [[-9, -8], [9, 8]], speed: [0.6, 1.0]}}
  - {id: 2, type: pedestrian, height: 1.80, motion: {type: random_walk, region: [[-9, -8], [9, 8]], speed: [0.8, 1.4]}}
  - {id: 3, type: pedestrian, height: 1.65, motion: {type: random_walk, region: [[-9, -8], [9, 8]], speed: [1.0, 1.6]}}
  - {id: 4, type: pedestrian, height: 1.76, motion: {type: random_walk, region: [[-9, -8], [0, 8]], speed: [0.6, 1.2]}}
  - {id: 5, type: pedestrian, height: 1.84, motion: {type: random_walk, region: [[0, -8], [9, 8]], speed: [0.6, 1.2]}}
  - {id: 6, type: pedestrian, height: 1.70, motion: {type: random_walk, region: [[-9, -8], [9, 0]], speed: [1.2, 1.8]}}
  - {id: 7, type: pedestrian, height: 1.62, motion: {type: random_walk, region: [[-9, 0], [9, 8]], speed: [0.5, 0.9]}}
  - {id: 8, type: pedestrian, height: 1.78, motion: {type: random_walk, region: [[-6, -6], [6, 6]], speed: [0.8, 1.3]}}
  - {id: 9, type: pedestrian, height: 1.74, motion: {type: random_walk, region: [[-9, -8], [9, 8]], speed: [0.7, 1.1], dwell: [0, 2]}}
  - {id: 10, type: pedestrian, height: 1.69, motion: {type: random_walk, region: [[-9, -8], [9, 8]], speed: [1.0, 1.5], dwell: [0, 1.5]}}
scoring:
  max_dist: 1.0
  min_visible_points: 5
# ctest regression (tests/regression): this seed and duration must stay at or above these
# figures, set just below what the code reached when they were checked in (paper, then dynobs).
regression:
  {duration: 10, seed: 1, mota_min: 0.86, dynobs: {mota_min: 0.83}}
