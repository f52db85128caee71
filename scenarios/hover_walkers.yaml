# Held out (2026-12-25): written as a new user would and never used to choose a parameter. The
# drone all but hovers (0.01 m/s) 2.5 m up at the edge of the Table 2 yard and watches three
# walkers. Reported on seeds 6-10 (README, Results).
name: hover_walkers
scene: ../scenes/table2_world.xml
duration: 20.0
timestep: 0.005
seed: 1
moving_threshold: 0.2
sensor: {preset: paper}
drone: {speed: 0.01, altitude: 2.5, path: [[-9, 0], [-8.9, 0]]}
actors:
  - {id: 1, type: pedestrian, height: 1.75, motion: {type: random_walk, region: [[-6, -6], [3, 6]], speed: [0.6, 1.2]}}
  - {id: 2, type: pedestrian, height: 1.68, motion: {type: random_walk, region: [[-6, -6], [3, 6]], speed: [1.0, 1.6]}}
  - {id: 3, type: pedestrian, height: 1.82, motion: {type: waypoints, points: [[-5.3, -5], [-5.3, 5]], speed: 1.1, mode: back_and_forth}}
scoring: {max_dist: 1.0, min_visible_points: 5}
# ctest regression (tests/regression): this seed and duration must stay at or above these
# figures, set just below what the code reached when they were checked in (paper, then dynobs).
regression:
  {duration: 10, seed: 1, mota_min: 0.93, dynobs: {mota_min: 0.98}}
