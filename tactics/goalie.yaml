# goalie (GoalieConfig).
depth_m: 0.11                  # the goalie line from the goal line (robot centre): radius + 0.02 m, the nearest the solid goal lets navigation reach
shot_speed_mps: 0.5             # a ball faster than this toward the goal is a shot
post_margin_m: 0.0              # lateral range: the goal width grown by this
clear_kick_speed_mps: 4.0       # a still ball in our defense area is cleared at this speed
