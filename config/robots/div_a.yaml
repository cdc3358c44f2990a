# A Division A robot of today (SSL rules: at most 180 mm across and 150 mm high; kicks at most
# 6.5 m/s). Limits are what the motors reach with margin; the simulator enforces them. The top
# Division A teams drive at 3.5-4 m/s and accelerate at 4-5 m/s²; we model 3.5 m/s at 4 m/s².
radius_m: 0.09
front_distance_m: 0.075
height_m: 0.145
mass_kg: 2.6
max_speed_mps: 3.5
max_accel_mps2: 4.0
max_angular_speed_radps: 12.0
max_angular_accel_radps2: 50.0
# Under the rules' 6.5 m/s with margin for the kicker's spread (sim.robot.kick_speed_sigma_mps).
max_kick_speed_mps: 6.2
kick_cooldown_s: 0.25
# A chip kicker: 45 degrees up at up to 5.5 m/s lands 3.1 m away (v^2 / g), over a robot
# from about 0.3 m on; the first bounce keeps half its vertical speed (sim.yaml ball).
max_chip_speed_mps: 5.5
chip_angle_deg: 45.0
dribbler_hold_force_n: 1.0
dribbler_max_turn_radps: 6.0
wheel_angles_deg: [57, 135, 225, 303]
wheel_radius_m: 0.029
wheel_distance_m: 0.082
