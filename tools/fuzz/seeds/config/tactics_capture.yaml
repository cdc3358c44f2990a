# capture
# Getting the ball onto the dribbler, for every ball-handling tactic (CaptureConfig).
dribbler: 1.0
approach_distance_m: 0.1        # behind the contact point before the final approach
final_approach_speed_mps: 0.6   # slow enough that the ball does not bounce off
behind_angle_rad: 0.35
lead_time_s: 0.1                # a moving ball is met this far ahead in time
