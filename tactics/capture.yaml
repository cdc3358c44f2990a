# Getting the ball onto the dribbler, for every ball-handling tactic (CaptureConfig).
dribbler: 1.0
approach_distance_m: 0.1        # behind the contact point before the final approach
final_approach_speed_mps: 0.6   # slow enough that the ball does not bounce off
behind_angle_rad: 0.35
lead_time_s: 0.1                # a moving ball is met this far ahead in time
intercept_beyond_m: 0.3         # ... within reach + this; farther, at its interception point
meet_coming_ball_mps: 0.0       # no kick: a ball this fast rolling at the robot is met facing it (0: off; CaptureConfig says why off)
# Without a kick order (steal, dribbling): the tolerances of lining up and of giving up.
aim_tolerance_scale: 2.0        # times common.heading_tolerance_rad
lateral_tolerance_m: 0.03
abort_heading_rad: 0.4
abort_lateral_m: 0.06
# The ball skill's phase changes (skills.h BallSkill::next_phase), for every kick too.
final_entry_tolerance_scale: 2.0  # the final approach starts within this multiple of the tolerances
final_entry_past_contact_m: 0.01  # ... with the centre at most this past the contact point
final_entry_slack_m: 0.05         # ... and at most this behind the approach point
final_abort_reach_fraction: 0.5   # given up nearer the ball than this fraction of the reach
final_abort_slack_m: 0.15         # ... or this farther back than the approach point
push_past_contact_m: 0.01       # unarmed: aim this past the contact point (onto the dribbler)
kick_through_m: 0.05            # armed: aim this past the ball (the kicker fires on contact)
on_front_tolerance_m: 0.03      # the ball within this of the front's middle is held
corner_back_out_m: 0.3          # a ball deep in a corner: taken on the dribbler, the robot backs out with it (target this far behind)
corner_back_out_speed_mps: 0.25 # ... at most this fast, so that the dribbler keeps it
corner_back_out_s: 1.2          # ... for this long (the camera often loses the ball behind the robot there)
# A ball pinned on a wall (CaptureConfig's comment): the robot farther from it yields, a ball held
# facing the wall is backed out with. Both off: with them a pinned ball gets out in 99 of 100
# trials (45 without), but matches open up (about 400 goals in 40 against the press instead of
# 250) and main.plb no longer beat the press: 207 - 203 over seeds 1-40 and 175 - 205 over 41-80
# with them, 152 - 115 and 136 - 113 without (either alone: 220 - 226, 133 - 165).
wall_yield_gap_m: 0.02          # a still ball on a wall, an opponent's body on our contact point (two radii + this) and nearer the ball:
wall_yield_after_s: 0.3         # ... after this long jammed there,
wall_yield_s: 0.0               # ... stand back for this long (0: never yield),
wall_yield_back_m: 0.2          # ... this far behind the approach point,
wall_yield_contest_s: 1.0       # ... then contest it again for at least this long
wall_back_out: false            # a ball held facing a wall without a kick and stuck there: backed out with, as in a corner
wall_back_out_after_s: 0.5      # ... once it has not moved for this long
