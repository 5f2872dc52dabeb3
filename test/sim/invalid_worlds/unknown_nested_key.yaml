name: unknown_nested_key
robot: ../../../robots/p3dx.yaml
arena: {width_mm: 5100, height_mm: 2100}
start_poses:
  q0: {x_mm: 400, y_mm: 1700, theta_deg: -90}
goal:
  pose: {x_mm: 4700, y_mm: 450, theta_deg: -90,
         z_mm: 10}   # line 8: z_mm is not a key of a pose
  position_tolerance_mm: 250
  heading_tolerance_deg: 30
