# pass <role> (tactics_config.h PassConfig).
arrival_speed_mps: 1.2          # the ball reaches the receiver at about this speed
min_kick_speed_mps: 1.5
max_kick_speed_mps: 4.0
aim_tolerance_rad: 0.04
lateral_tolerance_m: 0.015
lead_m: 0.0                     # aim this far beyond the receiver's front
# Waiting for the lane in normal play (PassConfig says how and what it measured; 0: kick at once).
max_wait_s: 2.0                 # hold the ball at most this long for a safe lane
safe_lead_s: 0.1                # kick once the ball is this far ahead of every opponent
opponent_reaction_s: 0.1        # opponents start this late after the kick (one on the lane: at once)
# Chipping over an opponent on the way, where the robot has a chipper (robots/*.yaml).
chip_over_blockers: true        # a pass not safe flat is chipped over the opponent on its way (where the robot has a chipper)
chip_clearance_m: 0.15          # the ball this far above the opponents' tops (margin for the kick-speed spread)
chip_max_beyond_m: 0.5          # landing at most this far past the aim point
