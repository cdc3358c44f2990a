# A ball kicked at the touch-line wall on the walled 2002 field bounces back, with noise, latency
# and dropouts in the camera.
name: wall-bounce
duration_s: 2.0
sim:
  camera: {latency_s: 0.033, ball_miss_probability: 0.05, ball_pos_sigma_m: 0.003}
ball: {pos_m: [-0.5, 0.0], vel_mps: [1.0, 3.0]}
robots:
  - {team: blue, id: 1, pos_m: [-1.0, -0.5], theta_deg: 45}
  - {team: yellow, id: 1, pos_m: [0.8, 0.6], theta_deg: -135}
expect: {goals_blue: 0, goals_yellow: 0}
