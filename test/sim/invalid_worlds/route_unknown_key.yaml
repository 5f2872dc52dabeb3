# A misspelt key in the route block.
name: route_unknown_key
robot: ../../../robots/p3dx.yaml
arena: {width_mm: 5100, height_mm: 2100}
obstacles:
  - name: block
    box: {center_mm: [2500, 1000], size_mm: [400, 400]}
start_poses:
  q0: {x_mm: 400, y_mm: 1700, theta_deg: -90}
goal:
  pose: {x_mm: 4700, y_mm: 450, theta_deg: -90}
  position_tolerance_mm: 250
  heading_tolerance_deg: 30
route:
  loop: false
  waypoint_mm: [[400, 1700], [4700, 450]]
