name: box_and_polygon
robot: ../../../robots/p3dx.yaml
arena: {width_mm: 5100, height_mm: 2100}
obstacles:
  - name: both      # line 5: an obstacle is a box or a polygon, not both
    box: {center_mm: [2000, 1000], size_mm: [400, 400]}
    polygon_mm: [[1000, 1000], [2000, 1000], [1500, 1500]]
start_poses:
  q0: {x_mm: 400, y_mm: 1700, theta_deg: -90}
goal:
  pose: {x_mm: 4700, y_mm: 450, theta_deg: -90}
  position_tolerance_mm: 250
  heading_tolerance_deg: 30
