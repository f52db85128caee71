# Figure 5a: one cuboid moving back and forth across the drone's path.
name: table2_cuboid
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
    size: [1.0, 0.8, 1.4]
    motion: {type: waypoints, points: [[3, -4], [3, 4]], speed: 1.2, mode: back_and_forth}
scoring:
  max_dist: 1.0
  min_visible_points: 5
# ctest regression (tests/regression): this seed and duration must stay at or above these
# figures, set just below what the code reached when they were checked in.
# dynobs 0.85 -> 0.83 with decision.collinear_search_radius (in this seed the cuboid's track holds a
# sliver of the static box it hides behind for 4 frames), then 0.83 -> 0.88 with
# decision.stationary_window, which lets that sliver's track go sooner (dynobs reaches 0.901).
regression:
  {duration: 10, seed: 1, mota_min: 0.53, min_matches: 48, dynobs: {mota_min: 0.91, min_matches: 70}}
