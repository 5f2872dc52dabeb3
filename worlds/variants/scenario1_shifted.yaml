# A variant of scenario 1 for measuring on layouts the models were not tuned
# on (issue 17): the arena is 500 mm longer (5600 mm) and both obstacles sit
# elsewhere (the first 300 mm, the second 500 mm further east); the gaps stay
# 900 mm. Same robot, start region and kind of goal (facing the south wall).
name: scenario1_shifted
robot: ../../robots/p3dx.yaml
arena:
  width_mm: 5600
  height_mm: 2100
  wall_thickness_mm: 100
obstacles:
  - name: first_obstacle     # from the north wall down to y = 900, x 1800..2200
    box: {center_mm: [2000, 1500], size_mm: [400, 1200]}
  - name: second_obstacle    # from the south wall up to y = 1200, x 3700..4100
    box: {center_mm: [3900, 600], size_mm: [400, 1200]}
start_poses:
  q0: {x_mm: 400, y_mm: 1700, theta_deg: -90}
start_regions:
  - name: around_q0
    x_mm: [300, 700]
    y_mm: [1300, 1800]
    theta_deg: [-135, -45]
goal:
  pose: {x_mm: 5200, y_mm: 450, theta_deg: -90}
  position_tolerance_mm: 250
  heading_tolerance_deg: 30
# South, east under the first obstacle, north midway between the two, east
# over the second, south to qf.
route:
  loop: false
  waypoints_mm: [[400, 1700], [400, 450], [2950, 450], [2950, 1650], [5200, 1650], [5200, 450]]
