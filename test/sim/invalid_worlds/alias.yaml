# An alias: no world needs one, and aliases multiply on expansion.
name: alias
robot: ../../../robots/p3dx.yaml
arena: {width_mm: 5100, height_mm: 2100}
start_poses:
  q0: &start {x_mm: 400, y_mm: 1700, theta_deg: -90}  # line 6
  q1: *start
goal:
  pose: {x_mm: 4700, y_mm: 450, theta_deg: -90}
  position_tolerance_mm: 250
  heading_tolerance_deg: 30
