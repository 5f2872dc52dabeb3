# A variant of scenario 2 whose walls do not all meet at right angles, for
# checking what the wall compass (config_side, WallAlignedOdometry) does
# there: the central obstacle is a parallelogram whose west and east ends
# lean at 60 degrees, and a wedge cuts the upper-left corner with a wall at
# 30 degrees, in view of the start region. Otherwise scenario 2: the lower
# and upper corridors of 700 mm, the same start region and goal.
name: scenario2_oblique
robot: ../../robots/p3dx.yaml
arena:
  width_mm: 5100
  height_mm: 2100
  wall_thickness_mm: 100
obstacles:
  - name: central_obstacle   # y 700..1400; its ends at 60 deg: x 1250..3450 at y 700, 1654..3854 at y 1400
    polygon_mm: [[1250, 700], [3450, 700], [3854, 1400], [1654, 1400]]
  - name: corner_wedge       # the wall from (0, 1500) to (1039, 2100): 30 deg
    polygon_mm: [[0, 1500], [1039, 2100], [0, 2100]]
start_poses:
  q0: {x_mm: 450, y_mm: 400, theta_deg: 0}
start_regions:
  - name: around_q0
    x_mm: [300, 800]
    y_mm: [300, 600]
    theta_deg: [-30, 45]
goal:
  pose: {x_mm: 4700, y_mm: 1650, theta_deg: 90}
  position_tolerance_mm: 250
  heading_tolerance_deg: 30
# East along the lower corridor, north past the obstacle's leaning east end, to qf.
route:
  loop: false
  waypoints_mm: [[450, 400], [4700, 375], [4700, 1650]]
