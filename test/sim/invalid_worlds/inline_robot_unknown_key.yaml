name: inline_robot_unknown_key
robot:
  name: small
  mass_kg: 5.0
  footprint: {length_mm: 400, width_mm: 200, height_mm: 300}   # line 5: no height
  limits:
    max_trans_mm_s: 500
    max_rot_deg_s: 90
    trans_accel_mm_s2: 300
    trans_decel_mm_s2: 600
    rot_accel_deg_s2: 100
    rot_decel_deg_s2: 100
  urdf: ../../../urdf/p3dx.urdf
  base_frame: base_link
  laser: {frame: laser, beams: 161, first_beam_deg: -80, beam_step_deg: 1, min_range_mm: 20,
          max_range_mm: 3995, rate_hz: 10, noise_stddev_mm: 0, dropout_probability: 0}
arena: {width_mm: 3000, height_mm: 2000}
start_poses:
  centre: {x_mm: 1500, y_mm: 1000, theta_deg: 0}
goal:
  pose: {x_mm: 2500, y_mm: 1000, theta_deg: 0}
  position_tolerance_mm: 200
  heading_tolerance_deg: 30
