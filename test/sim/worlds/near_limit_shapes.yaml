# Obstacles just inside the bounds of ObstacleShapeProblem (world.h): the
# loader accepts them, so Box2D must build and step them without aborting.
name: near_limit_shapes
robot: ../../../robots/p3dx.yaml
arena: {width_mm: 5100, height_mm: 2100, wall_thickness_mm: 10}
obstacles:
  - name: thin_box          # 10 mm wide: the narrowest accepted
    box: {center_mm: [2500, 1000], size_mm: [10, 400], theta_deg: 17}
  - name: small_triangle    # a 15 x 15 mm right triangle: area 112.5 mm^2
    polygon_mm: [[3000, 1000], [3015, 1000], [3000, 1015]]
  - name: octagon_far       # far from the origin, where float keeps ~0.06 mm
    polygon_mm: [[5000, 2000], [5040, 2000], [5060, 2020], [5060, 2060], [5040, 2080], [5000, 2080], [4980, 2060], [4980, 2020]]
start_poses:
  q0: {x_mm: 400, y_mm: 1700, theta_deg: -90}
goal:
  pose: {x_mm: 4700, y_mm: 450, theta_deg: -90}
  position_tolerance_mm: 250
  heading_tolerance_deg: 30
