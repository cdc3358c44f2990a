# goalie (GoalieConfig).
depth_m: 0.11                  # the goalie line from the goal line (robot centre): radius + 0.02 m, the nearest the solid goal lets navigation reach
shot_speed_mps: 1.0             # a ball faster than this toward the goal is a shot: the goalie goes to where it crosses; slower, it stays on the ball's line to the goal centre (a slow roll is kicked again before it arrives: seeded matches)
post_margin_m: 0.0              # lateral range: the goal width grown by this
clear_kick_speed_mps: 4.0       # a still ball in our defense area is cleared at this speed
clear_aim: open                 # open: the widest gap between the robots on the far end line (as `clear`); straight: out along the goal centre -> ball line
clear_min_open_angle_rad: 0.05  # narrower than this everywhere: straight out
