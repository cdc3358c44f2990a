# What every tactic shares (tactics_config.h CommonConfig). Metres, seconds, radians.
position_tolerance_m: 0.02      # a position-type tactic is Completed within 20 mm (CMDragons)
heading_tolerance_rad: 0.1      # ... and this of its heading, when it was given one
defense_area_margin_m: 0.05     # field robots' targets this far outside a defense area (beyond the radius)
kick_at_area_edge: true         # a kick run whose target is in their area stops at its margin, still armed
kick_run_edge_slack_m: 0.02     # ... when the front reaches the ball from there within this
goalie_area_margin_m: 0.02      # the goalie's centre this far inside its area's boundary
stop_ball_clearance_m: 0.5      # STOP: SSL rule
stop_max_speed_mps: 1.5         # STOP: SSL rule
ball_rolling_decel_mps2: 0.4    # the simulator's carpet (sim BallConfig)
ball_radius_m: 0.0215
kick_detect_speed_mps: 0.8      # a ball faster than this leaving an armed kicker was kicked
kick_detect_window_s: 0.3         # ... within this long after arming it
ball_still_speed_mps: 0.1       # below this the ball lies still
wall_clearance_m: 0.01          # robot centres stay radius + this from the walls (nav boundary margin 0.005 + tracking)
kickoff_keep_own_half: false    # today's rule for the body at a kickoff (on in config/div_*.yaml; the 2002 matches were measured without it)
goalie_keeps_stop_clearance: false  # the keeper 0.5 m from the ball in a STOP too (on in config/div_*.yaml; off for 2002, TacticsConfig says why)
