name: p3dx
mass_kg: 9.0
footprint: {length_mm: 300, width_mm: 300}
limits:
  max_trans_mm_s: 1000
  max_rot_deg_s: 300   # line 6: a second max_rot_deg_s below
  max_rot_deg_s: 100   # line 7: the duplicate
  trans_accel_mm_s2: 300
  trans_decel_mm_s2: 600
  rot_accel_deg_s2: 100
  rot_decel_deg_s2: 100
urdf: ../../../urdf/p3dx.urdf
base_frame: base_link
laser: {frame: laser, beams: 161, first_beam_deg: -80, beam_step_deg: 1, min_range_mm: 20,
        max_range_mm: 3995, rate_hz: 10, noise_stddev_mm: 0, dropout_probability: 0}
