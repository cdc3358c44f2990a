# dribble
# dribble_to_shoot / region / position, spin_to_region, steal (DribbleConfig).
dribbler: 1.0
max_speed_mps: 0.8              # faster and the dribbler loses the ball on turns
spin_radps: 3.0                 # under the dribbler's 4 rad/s hold limit
shoot_region_samples: 9         # dribble_to_shoot: candidate spots per frame
