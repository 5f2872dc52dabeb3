name: missing_robot_file
robot: ../../../robots/no_such_robot.yaml   # line 2: file does not exist
arena: {width_mm: 5100, height_mm: 2100}
start_poses:
  q0: {x_mm: 400, y_mm: 1700, theta_deg: -90}
goal:
  pose: {x_mm: 4700, y_mm: 450, theta_deg: -90}
  position_tolerance_mm: 250
  heading_tolerance_deg: 30
