name: bad_time_step
robot: ../../../robots/p3dx.yaml
arena: {width_mm: 5100, height_mm: 2100}
start_poses:
  q0: {x_mm: 400, y_mm: 1700, theta_deg: -90}
goal:
  pose: {x_mm: 4700, y_mm: 450, theta_deg: -90}
  position_tolerance_mm: 250
  heading_tolerance_deg: 30
physics:   # 0.1 s laser period is not a multiple of 0.03 s (line 11)
  time_step_s: 0.03
