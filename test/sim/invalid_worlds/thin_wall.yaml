# Walls 1 mm thick abort Box2D like a thin obstacle.
name: thin_wall
robot: ../../../robots/p3dx.yaml
arena: {width_mm: 5100, height_mm: 2100, wall_thickness_mm: 1}
obstacles:
  - name: block
    box: {center_mm: [2000, 1000], size_mm: [600, 600]}
start_poses:
  q0: {x_mm: 400, y_mm: 1700, theta_deg: -90}
goal:
  pose: {x_mm: 4700, y_mm: 450, theta_deg: -90}
  position_tolerance_mm: 250
  heading_tolerance_deg: 30
