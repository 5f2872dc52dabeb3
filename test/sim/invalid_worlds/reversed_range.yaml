name: reversed_range
robot: ../../../robots/p3dx.yaml
arena: {width_mm: 5100, height_mm: 2100}
start_poses:
  q0: {x_mm: 400, y_mm: 1700, theta_deg: -90}
start_regions:
  - name: backwards
    x_mm: [300, 700]
    y_mm: [1800, 1300]    # line 9: min above max
    theta_deg: [-135, -45]
goal:
  pose: {x_mm: 4700, y_mm: 450, theta_deg: -90}
  position_tolerance_mm: 250
  heading_tolerance_deg: 30
