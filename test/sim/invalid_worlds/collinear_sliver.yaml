# A near-collinear sliver: 1 m long, 0.00001 mm high (Box2D rounds it onto a line and aborts).
name: collinear_sliver
robot: ../../../robots/p3dx.yaml
arena: {width_mm: 5100, height_mm: 2100}
obstacles:
  - name: needle
    polygon_mm: [[2000, 1000], [3000, 1000], [2500, 1000.00001]]  # line 7
start_poses:
  q0: {x_mm: 400, y_mm: 1700, theta_deg: -90}
goal:
  pose: {x_mm: 4700, y_mm: 450, theta_deg: -90}
  position_tolerance_mm: 250
  heading_tolerance_deg: 30
