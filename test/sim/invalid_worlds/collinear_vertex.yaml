# A vertex on the edge between its neighbours: Box2D's hull drops it.
name: collinear_vertex
robot: ../../../robots/p3dx.yaml
arena: {width_mm: 5100, height_mm: 2100}
obstacles:
  - name: flat
    polygon_mm: [[2000, 1000], [2200, 999.9999], [2400, 1000], [2400, 1400], [2000, 1400]]  # line 7
start_poses:
  q0: {x_mm: 400, y_mm: 1700, theta_deg: -90}
goal:
  pose: {x_mm: 4700, y_mm: 450, theta_deg: -90}
  position_tolerance_mm: 250
  heading_tolerance_deg: 30
