# Pioneer P3DX as the paper describes it: a 30 x 30 cm differential robot with
# an URG laser sweeping 160 degrees in front (161 one-degree beams, integer mm,
# 20..3995 mm, farther reads 3995, 10 scans/s).
# Limits and accelerations are MobileSim's p3dx model (1.0 m/s, ~100 deg/s,
# 0.3 / 0.6 m/s^2, ~100 deg/s^2). This file is the one source of these numbers
# for the simulator, the policy and the ROS nodes.
name: p3dx
mass_kg: 9.0
footprint:
  length_mm: 300   # along x (forward)
  width_mm: 300    # along y (left)
limits:
  max_trans_mm_s: 1000
  max_rot_deg_s: 100
  trans_accel_mm_s2: 300
  trans_decel_mm_s2: 600
  rot_accel_deg_s2: 100
  rot_decel_deg_s2: 100
# The laser's pose on the robot is read from this URDF (joint base_link -> laser).
urdf: ../urdf/p3dx.urdf
base_frame: base_link
laser:
  frame: laser
  beams: 161
  first_beam_deg: -80
  beam_step_deg: 1
  min_range_mm: 20
  max_range_mm: 3995
  rate_hz: 10
  noise_stddev_mm: 0        # Gaussian range noise (seeded); 0 = off
  dropout_probability: 0    # chance a beam reads 0 (URG error code); 0 = off
# The base driver's ARCOS client protocol (docs/arcos_protocol.md): ARIA's
# params/p3dx-sh.p, the P3-DX with the ARCOS firmware on its H8S controller
# (ARIA's older params/p3dx.p, DistConvFactor 0.485, is for the P2OS controller).
arcos:
  angle_conv_factor: 0.001534   # rad per angular unit (2 pi / 4096)
  dist_conv_factor: 1.0         # mm per position counter unit
  vel_conv_factor: 1.0          # mm/s per wheel velocity unit
  range_conv_factor: 1.0        # mm per sonar range unit
  diff_conv_factor: 0.0056      # rad/s per mm/s of (right - left) / 2, older firmware only
  vel2_divisor: 20              # mm/s per VEL2 unit
  class: Pioneer                # SYNC2 reply's class and subclass
  subclass: p3dx-sh
  # SonarUnit lines of p3dx-sh.p: [x_mm, y_mm, heading_deg] of transducers 0..15
  sonars:
    - [69, 136, 90]
    - [114, 119, 50]
    - [148, 78, 30]
    - [166, 27, 10]
    - [166, -27, -10]
    - [148, -78, -30]
    - [114, -119, -50]
    - [69, -136, -90]
    - [-157, -136, -90]
    - [-203, -119, -130]
    - [-237, -78, -150]
    - [-255, -27, -170]
    - [-255, 27, 170]
    - [-237, 78, 150]
    - [-203, 119, 130]
    - [-157, 136, 90]
