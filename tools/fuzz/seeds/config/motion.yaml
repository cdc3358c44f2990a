# motion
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
