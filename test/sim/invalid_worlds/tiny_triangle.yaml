# A triangle 2 mm across: Box2D welds its vertices and aborts.
name: tiny_triangle
robot: ../../../robots/p3dx.yaml
arena: {width_mm: 5100, height_mm: 2100}
obstacles:
  - name: crumb
    polygon_mm: [[2500, 1000], [2502, 1000], [2501, 1002]]  # line 7
start_poses:
  q0: {x_mm: 400, y_mm: 1700, theta_deg: -90}
goal:
  pose: {x_mm: 4700, y_mm: 450, theta_deg: -90}
  position_tolerance_mm: 250
  heading_tolerance_deg: 30
