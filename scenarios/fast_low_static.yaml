# Not one of the paper's experiments: nothing moves (one pedestrian stands still) while the drone
# crosses the yard fast and low, 2.5 m/s at 1.2 m. Every dynamic report is a false positive of
# the ego-motion.
name: fast_low_static
scene: ../scenes/table2_world.xml
duration: 8.5
timestep: 0.005
seed: 1
sensor:
  preset: paper
drone:
  speed: 2.5
  altitude: 1.2
  path: [[-11, -0.5], [11, -0.5]]
actors:
  - id: 1
    type: pedestrian
    height: 1.75
    motion: {type: static, start: [2.5, 0.8], yaw_deg: 90}
scoring:
  max_dist: 1.0
  min_visible_points: 5
# ctest regression (tests/regression): at this seed and duration. dynobs made one false dynamic
# report here (a 3 m pole 8 m ahead passed Algorithm 2 in two frames while its track was 0.2 s
# old) until the dynobs tracker stopped applying the paper's centre correction
# (decision.center_correction); the limit now holds it to none.
regression:
  {duration: 10, seed: 1, dynamic_reports_max: 0, dynobs: {dynamic_reports_max: 0}}
