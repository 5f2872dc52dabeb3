name: missing_goal
robot: ../../../robots/p3dx.yaml
arena: {width_mm: 5100, height_mm: 2100}
start_poses:
  q0: {x_mm: 400, y_mm: 1700, theta_deg: -90}
