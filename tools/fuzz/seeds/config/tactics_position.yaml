# position
# position_for_* and restart positioning (PositionConfig).
region_samples: 12              # candidate spots per region evaluation
switch_gain: 0.1                # a new spot must score this much better (relative)
kick_behind_m: 0.15             # position_for_kick: this far behind the contact point
penalty_behind_m: 0.45          # position_for_penalty: behind the ball (rule: 0.4 m)
penalty_spacing_m: 0.25
