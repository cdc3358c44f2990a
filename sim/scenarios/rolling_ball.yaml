# A ball rolled along the field stops where v^2 / (2 a) says: 2 m/s at 0.4 m/s^2 is 5 m.
name: rolling-ball
field: ../../config/fields/div_b.yaml
duration_s: 6.0
sim:
  referee: {enabled: false}
ball: {pos_m: [-3.0, 0.5], vel_mps: [2.0, 0.0]}
expect: {ball_final_pos_m: [2.0, 0.5], ball_final_tolerance_m: 0.1}
