# robot
radius_m: .nan
max_speed_mps: .inf
wheel_angles_deg: [.NaN, -.inf, 3e400]
