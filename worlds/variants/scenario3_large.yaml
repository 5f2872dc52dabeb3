# A variant of scenario 3 (wall following, the wall on the robot's left) for
# measuring on layouts the models were not tuned on (issue 17): a 6000 x
# 3000 mm arena, so the straights are longer and the lap is 14.4 m.
name: scenario3_large
robot: ../../robots/p3dx.yaml
arena:
  width_mm: 6000
  height_mm: 3000
  wall_thickness_mm: 100
start_poses:
  q0: {x_mm: 3500, y_mm: 450, theta_deg: 180}
start_regions:
  - name: along_south_wall
    x_mm: [2000, 5000]
    y_mm: [350, 700]
    theta_deg: [160, 200]
goal:
  pose: {x_mm: 3500, y_mm: 450, theta_deg: 180}
  position_tolerance_mm: 300
  heading_tolerance_deg: 30
  min_travel_mm: 12000       # about 5/6 of a lap, as scenario 3's 9000 mm of its 10.8 m
# Clockwise lap 450 mm from the walls, from q0.
route:
  loop: true
  waypoints_mm: [[3500, 450], [450, 450], [450, 2550], [5550, 2550], [5550, 450]]
