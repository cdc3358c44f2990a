# dribble_to_shoot / region / position, spin_to_region, steal (DribbleConfig).
dribbler: 1.0
max_speed_mps: 0.8              # faster and the dribbler loses the ball on turns
spin_radps: 3.0                 # under the dribbler's 4 rad/s hold limit
shoot_region_samples: 9         # dribble_to_shoot: candidate spots per frame
held_turn_step_rad: 0.15        # heading target this far ahead with the ball held: peak 3 rad/s at 30 rad/s^2
face_goal_within_m: 0.15        # face the carry direction until the ball is this near the goal point
spin_within_m: 0.3              # spin_to_region: spin when the ball is this near the centre
