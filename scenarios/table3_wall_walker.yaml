# Table 3 / Figure 4b: one pedestrian walking back and forth along a wall at 1.5 m/s, with one
# static obstacle; the drone approaches at 1 m/s and its position and velocity estimates are scored.
name: table3_wall_walker
scene: ../scenes/wall_world.xml
duration: 20.0
timestep: 0.005
seed: 1
sensor:
  preset: paper
drone:
  speed: 1.0
  altitude: 1.8
  path: [[-9, 0], [-1, 0]]
actors:
  - id: 1
    type: pedestrian
    height: 1.75
    motion: {type: waypoints, points: [[-4, 3.0], [6, 3.0]], speed: 1.5, mode: back_and_forth}
scoring:
  max_dist: 1.0
  min_visible_points: 5
