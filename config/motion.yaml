# Motion control (include/playmaker/motion/motion_controller.h): time-optimal trapezoidal profiles
# within the robot model's limits (config/robots/).
frame_dt_s: 0.0166667          # the control period a command is held for
speed_fraction: 1.0            # of the robot model's max speed that we plan with
accel_fraction: 0.95           # of its max acceleration: a little authority left to follow
angular_speed_fraction: 1.0
angular_accel_fraction: 0.95
min_corner_speed_fraction: 0.2 # the slowest a path corner is taken, as a fraction of max speed
position_tolerance_m: 0.003    # inside these the robot holds still (no chatter on noise)
heading_tolerance_rad: 0.005
