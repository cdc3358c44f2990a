# shoot A | N | D <role>, charge_ball (tactics_config.h ShootConfig).
kick_speed_mps: 5.5             # under the robot's 6 m/s and the SSL's 6.5 m/s
aim_tolerance_rad: 0.04         # kick only this close to the aim direction
lateral_tolerance_m: 0.015      # ... with the centre this close to the ball->aim line
abort_heading_rad: 0.2          # give up a kick run past these (hysteresis)
abort_lateral_m: 0.05
approach_distance_m: 0.1        # line up this far behind the contact point
kick_run_speed_mps: 0.8         # the final run into the ball, kicker armed
min_open_angle_rad: 0.02        # narrower than this the goal is closed: shoot at its centre
aim_obstacle_margin_m: 0.03     # robots grown by this for the aim (ball radius + tracking)
aim: widest                     # A's point: widest (the centre of the widest gap, 2002) | lead (most time over the keeper's touch)
lead_edge_margin_rad: 0.05      # lead: this far inside a gap's ends (the kicker's spread)
lead_samples: 16                # lead: points across the goal
lead_reaction_s: 0.05           # lead: opponents start this late after the kick
deflect_kick_speed_mps: 3.5     # shoot D: pass speed at the deflector
charge_aim_tolerance_rad: 0.25   # charge_ball: loose alignment, full speed through the ball
charge_lateral_tolerance_m: 0.05
charge_abort_heading_rad: 0.5
charge_abort_lateral_m: 0.1
kick_again_after_s: 0.5         # shoot/clear/active_def/charge_ball go for the ball again this long after a kick (<0: never)
