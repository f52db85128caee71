# The stand-in for real Livox AVIA frames that defeated the paper's method: a static sensor
# (the drone all but hovering) pitched 25 degrees down over an 8 degree slope with rocks, the
# AVIA's full 240,000 points/s, nothing moving. Every dynamic report is a false positive.
name: tilted_static_avia
scene: ../scenes/slope_world.xml
duration: 10.0
timestep: 0.005
seed: 1
sensor:
  preset: avia
drone:
  speed: 0.01
  altitude: 2.0
  path: [[-1.0, 0], [-0.95, 0]]
  mount: {rpy_deg: [0, 25, 0]}
actors: []
scoring:
  max_dist: 1.0
  min_visible_points: 5
# ctest regression (tests/regression): this seed and duration must stay at or above these
# figures, set just below what the code reached when they were checked in (paper, then dynobs).
regression:
  {duration: 10, seed: 1, dynamic_reports_max: 0, dynobs: {dynamic_reports_max: 0}}
