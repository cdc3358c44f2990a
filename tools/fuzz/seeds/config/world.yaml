# world
# The world model (include/playmaker/world/world_config.h documents every key). SI units.
# Defaults suit SSL-Vision-like input: ~2 mm position noise, 0.01 rad heading noise, 60 Hz.

# Capture to the moment a command sent now takes effect (camera + vision + radio + robot).
# CMDragons 2002 used 0.100 s; measure yours by commanding a step and watching the camera.
latency_s: 0.1

robot:
  pos_sigma_m: 0.002
  heading_sigma_rad: 0.01
  accel_sigma_mps2: 4.0
  angular_accel_sigma_radps2: 30.0
  commanded_accel_sigma_mps2: 1.5
  commanded_angular_accel_sigma_radps2: 10.0
  max_substep_s: 0.01
  command_hold_s: 0.25

ball:
  pos_sigma_m: 0.002
  accel_sigma_mps2: 2.0
  rolling_decel_mps2: 0.4
  reset_sigmas: 6.0
  reset_min_jump_m: 0.01
  reset_vel_sigma_mps: 3.0
  radius_m: 0.0215

tracking:
  robot_expiry_s: 1.0
  ball_expiry_s: 1.0
  robot_gate_m: 0.3
  ball_gate_m: 0.3
  max_ball_speed_mps: 8.0
  outlier_persist_frames: 3
  outlier_cluster_m: 0.15
  merge_window_s: 0.008
  merge_radius_m: 0.1
  max_out_of_order_s: 0.05
  dribbler_zone_m: 0.03

referee:
  ball_moved_m: 0.05       # SSL rules: in play once moved 0.05 m
  ready_timeout_s: 10.0
  free_kick_timeout_s: 10.0

# The CMDragons 2002 numbers, made for the 2.8 m x 2.4 m field; scale them for Div A/B.
predicates:
  ball_dead_band_m: 0.1
  side_x_m: 0.4
  possession_radius_m: 0.18
  possession_hysteresis_m: 0.02
  our_possession_s: 0.2
  their_possession_s: 0.3
  corner_margin_m: 0.09
  opponents_our_side_x_m: 0.4
