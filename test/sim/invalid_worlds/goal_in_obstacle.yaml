# The goal stands inside an obstacle: no run can reach it.
name: goal_in_obstacle
robot: ../../../robots/p3dx.yaml
arena: {width_mm: 5100, height_mm: 2100}
obstacles:
  - name: block
    box: {center_mm: [4600, 500], size_mm: [600, 600]}
start_poses:
  q0: {x_mm: 400, y_mm: 1700, theta_deg: -90}
goal:
  pose: {x_mm: 4700, y_mm: 450, theta_deg: -90}
  position_tolerance_mm: 250
  heading_tolerance_deg: 30
