# Test world: a 4000 x 3000 mm box with one 400 x 400 mm obstacle centred at
# (3000, 1500), for hand-computed ray casts.
name: box_with_obstacle
robot: ../../../robots/p3dx.yaml
arena:
  width_mm: 4000
  height_mm: 3000
obstacles:
  - name: block
    box: {center_mm: [3000, 1500], size_mm: [400, 400]}
  - name: triangle
    polygon_mm: [[1000, 2500], [1400, 2500], [1200, 2900]]
start_poses:
  west: {x_mm: 1500, y_mm: 1500, theta_deg: 0}
  inside_block: {x_mm: 3000, y_mm: 1500, theta_deg: 0}
goal:
  pose: {x_mm: 3500, y_mm: 500, theta_deg: 0}
  position_tolerance_mm: 200
  heading_tolerance_deg: 30
