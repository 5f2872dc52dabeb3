# Scenario 2 of the paper (Fig. 8): a 5100 x 2100 mm arena with one central
# obstacle. "The robot starts at q0 (lower left corner heading to the east)
# and must arrive at qf (upper right corner heading to the north). There are
# two ways to arrive (going below or above the central obstacle)"; learning
# always takes the lower way. qf faces the north wall ("the goal configuration
# was chosen to be near a wall or corner, facing the wall"). Obstacle size is
# ours: both corridors are 700 mm wide.
# Frame: x east, y north, origin at the inner lower-left corner; mm, degrees.
name: scenario2
robot: ../robots/p3dx.yaml
arena:
  width_mm: 5100
  height_mm: 2100
  wall_thickness_mm: 100
obstacles:
  - name: central_obstacle   # y from 700 to 1400: lower and upper corridors of 700 mm
    box: {center_mm: [2550, 1050], size_mm: [2200, 700]}
start_poses:
  q0: {x_mm: 450, y_mm: 400, theta_deg: 0}
start_regions:
  - name: around_q0
    x_mm: [300, 800]
    y_mm: [300, 600]
    theta_deg: [-30, 45]
goal:
  pose: {x_mm: 4700, y_mm: 1650, theta_deg: 90}
  position_tolerance_mm: 250
  heading_tolerance_deg: 30
# The route the careful operator drives (scripted teaching and evaluation;
# the learner never sees it): the lower corridor (the paper's operator always
# took it), then north to qf.
route:
  loop: false
  waypoints_mm: [[450, 400], [4700, 375], [4700, 1650]]
