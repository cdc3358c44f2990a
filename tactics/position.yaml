# position_for_* and restart positioning (PositionConfig).
region_samples: 12              # candidate spots per region evaluation
switch_gain: 0.1                # a new spot must score this much better (relative)
kick_behind_m: 0.15             # position_for_kick: this far behind the contact point
penalty_behind_m: 0.45          # position_for_penalty: behind the ball (rule: 0.4 m)
penalty_spacing_m: 0.25
penalty_side_margin_m: 0.1      # ... centres this far inside the side lines
switch_score_floor: 0.1         # switch_gain is relative to at least this score
# Region scores (radians of open angle; weights turn metres into them).
loose_ball_robot_weight: 0.2    # loose ball: -distance to ball - this * distance to us
rebound_ball_weight_rad_per_m: 0.1
pass_lane_weight_rad_per_m: 0.5 # pass / deflection: + this * lane clearance ...
pass_lane_cap_m: 0.3            # ... counted up to this
blocked_lane_penalty_rad: 1.0   # ... or - this when blocked
deflection_turn_weight: 0.2     # deflection: - this * turn between ball and goal
