# Scenario 1 of the paper (Fig. 7): a 5100 x 2100 mm arena with two obstacles
# between q0 and qf. "The robot starts at the initial configuration q0 (upper
# left corner heading to the south) and must go to the final configuration qf
# (lower right corner heading to the south)" - qf faces the south wall, since
# "the goal configuration was chosen to be near a wall or corner, facing the
# wall". The first obstacle hangs from the north wall, so the robot drives
# south, turns east and passes under it; the second rises from the south wall,
# so the robot "must turn to overcome the second" (go north round it) before
# coming down to qf. The figure is not to scale in the text we have: sizes are
# ours, chosen so both gaps (900 mm) fit the 300 mm robot comfortably.
# Frame: x east, y north, origin at the inner lower-left corner; mm, degrees
# (0 = east, 90 = north, -90 = south).
name: scenario1
robot: ../robots/p3dx.yaml
arena:
  width_mm: 5100
  height_mm: 2100
  wall_thickness_mm: 100
obstacles:
  - name: first_obstacle     # from the north wall down to y = 900
    box: {center_mm: [1700, 1500], size_mm: [400, 1200]}
  - name: second_obstacle    # from the south wall up to y = 1200
    box: {center_mm: [3400, 600], size_mm: [400, 1200]}
start_poses:
  q0: {x_mm: 400, y_mm: 1700, theta_deg: -90}
start_regions:
  # "varying the robot's initial coordinates and initial heading (but the
  # robot is never placed while directly facing a wall)"
  - name: around_q0
    x_mm: [300, 700]
    y_mm: [1300, 1800]
    theta_deg: [-135, -45]
goal:
  pose: {x_mm: 4700, y_mm: 450, theta_deg: -90}
  position_tolerance_mm: 250
  heading_tolerance_deg: 30
# The route the careful operator drives (scripted teaching and evaluation;
# the learner never sees it): south past the first obstacle, east under it,
# north between the two, east over the second, south to qf.
route:
  loop: false
  waypoints_mm: [[400, 1700], [400, 450], [2550, 450], [2550, 1650], [4700, 1650], [4700, 450]]
