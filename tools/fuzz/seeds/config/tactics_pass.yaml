# pass
# pass <role> (tactics_config.h PassConfig).
arrival_speed_mps: 1.2          # the ball reaches the receiver at about this speed
min_kick_speed_mps: 1.5
max_kick_speed_mps: 4.0
aim_tolerance_rad: 0.04
lateral_tolerance_m: 0.015
lead_m: 0.0                     # aim this far beyond the receiver's front
