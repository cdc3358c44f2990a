# A Division B robot of today (SSL rules: at most 180 mm across and 150 mm high; kicks at most
# 6.5 m/s). Limits are what the motors reach with margin; the simulator enforces them. Division B
# robots are typically a little slower than the top Division A ones: 3 m/s at 3.5 m/s².
radius_m: 0.09
front_distance_m: 0.075
height_m: 0.145
mass_kg: 2.5
max_speed_mps: 3.0
max_accel_mps2: 3.5
max_angular_speed_radps: 10.0
max_angular_accel_radps2: 40.0
# Under the rules' 6.5 m/s with margin for the kicker's spread (sim.robot.kick_speed_sigma_mps).
max_kick_speed_mps: 6.2
kick_cooldown_s: 0.3
# A chip kicker: 45 degrees up at up to 5.0 m/s lands 2.5 m away (v^2 / g), over a robot
# from about 0.3 m on; the first bounce keeps half its vertical speed (sim.yaml ball).
max_chip_speed_mps: 5.0
chip_angle_deg: 45.0
dribbler_hold_force_n: 0.8
dribbler_max_turn_radps: 5.0
wheel_angles_deg: [60, 135, 225, 300]
wheel_radius_m: 0.029
wheel_distance_m: 0.081
