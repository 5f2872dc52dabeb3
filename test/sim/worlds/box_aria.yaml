# Test world: worlds/box.yaml with ARIA's full-size P3DX (511 x 425 mm).
name: box_aria
robot: ../../../robots/p3dx_aria.yaml
arena:
  width_mm: 4000
  height_mm: 3000
start_poses:
  centre: {x_mm: 2000, y_mm: 1500, theta_deg: 0}
goal:
  pose: {x_mm: 3500, y_mm: 1500, theta_deg: 0}
  position_tolerance_mm: 200
  heading_tolerance_deg: 30
