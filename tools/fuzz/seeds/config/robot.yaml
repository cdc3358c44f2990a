# robot
# Our robot model. Limits are what the motors reach with margin; the simulator enforces them.
radius_m: 0.09
front_distance_m: 0.07
height_m: 0.15
mass_kg: 2.4
max_speed_mps: 2.0
max_accel_mps2: 3.0
max_angular_speed_radps: 8.0
max_angular_accel_radps2: 30.0
max_kick_speed_mps: 6.0
kick_cooldown_s: 0.3
dribbler_hold_force_n: 0.6
dribbler_max_turn_radps: 4.0
wheel_angles_deg: [60, 135, 225, 300]
wheel_radius_m: 0.025
wheel_distance_m: 0.08
