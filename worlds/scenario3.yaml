# Scenario 3 of the paper (Fig. 9): a 5100 x 2100 mm arena "without obstacles
# where the robot starts and ends at q0"; the task is to follow the wall, and
# "the robot was only taught how to follow a wall on its left". With the wall
# on the left the robot goes round clockwise: west along the south wall, north
# along the west wall, east along the north wall, south along the east wall.
# q0 is on the south side heading west, 450 mm from the wall. The goal is q0
# itself; it only counts after a lap's worth of driving (min_travel_mm, ours:
# the lap at 450 mm from the walls is about 11 m).
# Frame: x east, y north, origin at the inner lower-left corner; mm, degrees.
name: scenario3
robot: ../robots/p3dx.yaml
arena:
  width_mm: 5100
  height_mm: 2100
  wall_thickness_mm: 100
start_poses:
  q0: {x_mm: 3000, y_mm: 450, theta_deg: 180}
start_regions:
  - name: along_south_wall
    x_mm: [1500, 4000]
    y_mm: [350, 700]
    theta_deg: [160, 200]
goal:
  pose: {x_mm: 3000, y_mm: 450, theta_deg: 180}
  position_tolerance_mm: 300
  heading_tolerance_deg: 30
  min_travel_mm: 9000
# The route the careful operator drives (scripted teaching and evaluation;
# the learner never sees it): a clockwise lap with the wall on the left,
# 450 mm from the walls, from q0.
route:
  loop: true
  waypoints_mm: [[3000, 450], [450, 450], [450, 1650], [4650, 1650], [4650, 450]]
