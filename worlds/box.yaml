# A plain 4000 x 3000 mm box with no obstacles, for tests and quick checks:
# distances to the walls are easy to compute by hand.
name: box
robot: ../robots/p3dx.yaml
arena:
  width_mm: 4000
  height_mm: 3000
start_poses:
  centre: {x_mm: 2000, y_mm: 1500, theta_deg: 0}
start_regions:
  - name: anywhere
    x_mm: [500, 3500]
    y_mm: [500, 2500]
    theta_deg: [-180, 180]
goal:
  pose: {x_mm: 3500, y_mm: 1500, theta_deg: 0}
  position_tolerance_mm: 200
  heading_tolerance_deg: 30
