name: missing_tolerance
robot: ../../../robots/p3dx.yaml
arena: {width_mm: 5100, height_mm: 2100}
start_poses:
  q0: {x_mm: 400, y_mm: 1700, theta_deg: -90}
goal:   # no heading_tolerance_deg; reported at the block, whose first key is on line 7
  pose: {x_mm: 4700, y_mm: 450, theta_deg: -90}
  position_tolerance_mm: 250
