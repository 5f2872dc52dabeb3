# A variant of scenario 2 for measuring on layouts the models were not tuned
# on (issue 17): a 6000 x 2400 mm arena and a longer, thicker central obstacle
# (3000 x 800 mm), so both corridors are 800 mm wide and the goal corridor
# east of the obstacle is 1500 mm. Same robot and kind of start and goal.
name: scenario2_wide
robot: ../../robots/p3dx.yaml
arena:
  width_mm: 6000
  height_mm: 2400
  wall_thickness_mm: 100
obstacles:
  - name: central_obstacle   # x 1500..4500, y 800..1600
    box: {center_mm: [3000, 1200], size_mm: [3000, 800]}
start_poses:
  q0: {x_mm: 450, y_mm: 400, theta_deg: 0}
start_regions:
  - name: around_q0
    x_mm: [300, 800]
    y_mm: [300, 600]
    theta_deg: [-30, 45]
goal:
  pose: {x_mm: 5550, y_mm: 1950, theta_deg: 90}
  position_tolerance_mm: 250
  heading_tolerance_deg: 30
# The lower corridor, then north to qf.
route:
  loop: false
  waypoints_mm: [[450, 400], [5550, 400], [5550, 1950]]
