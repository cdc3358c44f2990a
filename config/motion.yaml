# Motion control (src/motion/motion_controller.h): the trapezoidal profile within the robot
# model's limits (config/robots/*.yaml).
position_tolerance_m: 0.003   # arrived: closer than this and slower than 0.05 m/s
angle_tolerance_rad: 0.002
corner_speed_factor: 1.0      # speed through a turn of angle a: max_speed × cos(a) × this
waypoint_reached_m: 0.02      # an intermediate waypoint this close is passed
speed_fraction: 1.0           # of the robot model's limits
accel_fraction: 1.0
fill_wheel_speeds: true
region_brake_fraction: 0.7    # of max_accel, braking toward a defense area's edge (keep-out/keep-in)
region_spin_accel_fraction: 0.0  # near our own area at speed v, turn at most this × max_accel / v rad/s; 0: off (on in config/div_a.yaml)
slow_to_speed_limit: false       # near our own area above a lowered top speed (STOP): slow at max_accel, not at once (on in config/div_a.yaml)
