# The simulator's settings (include/playmaker/sim/sim_config.h), with their defaults. Every key is
# optional; an unknown key or an out-of-range value is an error naming its line. The robots' own
# limits are in robots/*.yaml, the walls and goals in fields/*.yaml.

physics:
  frame_dt_s: 0.0166666667   # one control and camera frame, 1/60 s
  substeps: 4                # physics steps per frame: 1/240 s each
  velocity_iterations: 8     # Box2D solver iterations
  position_iterations: 3

ball:
  radius_m: 0.0215           # SSL golf ball, 43 mm
  mass_kg: 0.046
  rolling_decel_mps2: 0.4    # constant deceleration on the carpet: stops at v^2 / (2 a)
  sliding_decel_mps2: 0.0    # after a kick until it rolls; 0: no sliding phase
  rolling_speed_ratio: 0.7142857  # a sliding ball rolls from 5/7 of the kick speed
  wall_restitution: 0.6      # bounce off the walls and goal walls
  robot_restitution: 0.4     # bounce off a robot's body (not off a dribbler holding it)
  friction: 0.1              # against walls and robots
  bounce_restitution: 0.5    # a chipped ball's bounce keeps this of its vertical speed ...
  bounce_speed_keep: 0.8     # ... and this of its speed along the floor
  min_bounce_mps: 0.3        # a slower bounce ends the flight: it rolls

robot:
  kicker_zone_depth_m: 0.01          # the ball's surface this close to the front counts as touching
  dribbler_release_distance_m: 0.02  # a held ball pulled further than this is lost
  reach_height_m: 0.03               # kicker and dribbler reach a ball in the air this low
  kick_speed_sigma_mps: 0.0          # spread of the kick speed

camera:
  count: 1                   # 1: above the centre; 2: one over each half
  overlap_m: 0.3             # with two cameras: how far each sees into the other half
  rate_hz: 60.0
  latency_s: 0.0             # capture to delivery; SSL-Vision with our loop is 0.02-0.04 s
  ball_pos_sigma_m: 0.002
  robot_pos_sigma_m: 0.002
  robot_heading_sigma_rad: 0.01
  ball_miss_probability: 0.0   # per ball per frame
  robot_miss_probability: 0.0  # per robot per frame
  occlusion: true            # robots hide the ball from the camera
  height_m: 4.0              # camera above the field

radio:
  command_loss_probability: 0.0  # per robot per frame: the robot keeps its last command

referee:
  enabled: true              # false: no commands, no placement (goals are still listed)
  start_with_kickoff: true   # false: the game starts running (scenarios)
  first_kickoff: blue        # the other team kicks off the second half
  blue_defends_positive_x: false   # in the first half
  swap_sides_at_half_time: true    # the teams change ends for the second half, as in the SSL
  half_length_s: 300.0
  half_time_break_s: 10.0
  stop_s: 2.0                # STOP after a goal or the ball out, before the restart
  prepare_kickoff_s: 3.0     # PREPARE_KICKOFF until NORMAL_START
  no_progress_s: 10.0        # the ball stuck this long: restart at a neutral spot
  no_progress_distance_m: 0.05
  restart_line_distance_m: 0.2  # free kicks after the ball out are this far inside the lines
  placement: teleport        # teleport: the ball is moved to the free kick's spot; robots:
                             # BALL_PLACEMENT for the free kick's team, whose robots carry it
  placement_time_s: 30.0     # robots: past this the placement failed (the rules' 30 s)
