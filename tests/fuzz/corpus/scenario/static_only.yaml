# No moving actors: every dynamic track reported here is a false positive.
name: static_only
scene: ../scenes/table2_world.xml
duration: 20.0
timestep: 0.005
seed: 1
sensor:
  preset: paper
drone:
  speed: 1.0
  altitude: 2.0
  path: [[-11, 0], [9, 0]]
actors:
  - id: 1
    type: pedestrian
    height: 1.75
    motion: {type: static, start: [2.5, 0.5], yaw_deg: 90}
scoring:
  max_dist: 1.0
  min_visible_points: 5
# ctest regression (tests/regression): this seed and duration must stay at or above these
# figures, set just below what the code reached when they were checked in.
regression:
  {duration: 10, seed: 1, dynamic_reports_max: 0, dynobs: {dynamic_reports_max: 0}}
