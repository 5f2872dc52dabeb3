# A variant of scenario 1 for measuring on a layout the models were not tuned
# on (issue 17), made for the stop diagnosis of docs/models.md ("Undecided
# cells and holds"): the arena is 6400 mm long and a third obstacle hangs from
# the north wall, so the route turns north and south between obstacles twice
# and ends facing the east wall instead of the south wall. The gaps stay
# 900 mm (under the first and third obstacles, over the second); between the
# second and third obstacles the way down is 1200 mm wide. Same robot and start
# region as scenario 1.
name: scenario1_slalom
robot: ../../robots/p3dx.yaml
arena:
  width_mm: 6400
  height_mm: 2100
  wall_thickness_mm: 100
obstacles:
  - name: first_obstacle     # from the north wall down to y = 900, x 1500..1900
    box: {center_mm: [1700, 1500], size_mm: [400, 1200]}
  - name: second_obstacle    # from the south wall up to y = 1200, x 3200..3600
    box: {center_mm: [3400, 600], size_mm: [400, 1200]}
  - name: third_obstacle     # from the north wall down to y = 900, x 4800..5200
    box: {center_mm: [5000, 1500], size_mm: [400, 1200]}
start_poses:
  q0: {x_mm: 400, y_mm: 1700, theta_deg: -90}
start_regions:
  - name: around_q0
    x_mm: [300, 700]
    y_mm: [1300, 1800]
    theta_deg: [-135, -45]
goal:
  pose: {x_mm: 5950, y_mm: 450, theta_deg: 0}
  position_tolerance_mm: 250
  heading_tolerance_deg: 30
# South, east under the first obstacle, north between the first two, east over
# the second, south between the last two, east under the third to qf.
route:
  loop: false
  waypoints_mm: [[400, 1700], [400, 450], [2550, 450], [2550, 1650], [4200, 1650], [4200, 450], [5950, 450]]
