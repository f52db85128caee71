# Table 2 / Figure 4a: three pedestrians walking randomly at different speeds among fixed static
# boxes and pillars that occlude them; the drone flies through the yard at 1 m/s.
name: table2_pedestrians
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
    height: 1.72
    motion: {type: random_walk, region: [[-5, -5], [1, 5]], speed: [0.6, 1.0]}
  - id: 2
    type: pedestrian
    height: 1.80
    motion: {type: random_walk, region: [[-1, -5], [5, 5]], speed: [1.0, 1.5]}
  - id: 3
    type: pedestrian
    height: 1.76
    motion: {type: random_walk, region: [[3, -5], [10, 5]], speed: [1.4, 2.0]}
scoring:
  max_dist: 1.0
  min_visible_points: 5
# ctest regression (tests/regression): this seed and duration must stay at or above these
# figures, set just below what the code reached when they were checked in.
regression:
  {duration: 10, seed: 1, mota_min: 0.87, min_matches: 130, dynobs: {mota_min: 0.90, min_matches: 150}}
