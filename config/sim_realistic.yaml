# The realistic simulation preset (`playmaker sim --realism`, issue 13): what a real SSL field does
# to the controller that the ideal defaults of sim.yaml leave out. Read over the configuration's
# own sim section (sim.yaml); keys not named here keep their values there. Every effect is seeded:
# the same seed plays the same match.

robot:
  # A real kicker's ball speed varies from kick to kick: 0.15 m/s is 3 % of a 5 m/s pass.
  kick_speed_sigma_mps: 0.15

camera:
  # Two cameras, as SSL-Vision has them: each over one half and `overlap_m` into the other (a
  # 0.6 m band in the middle where robots and ball are seen twice). Each camera sends its own
  # frames (camera_id 0 for x < 0, 1 for x > 0) with its own frame numbers.
  count: 2
  overlap_m: 0.3
  latency_s: 0.035               # capture to delivery: SSL-Vision, the network and our loop
  ball_miss_probability: 0.05    # per ball per camera frame, on top of occlusion by robots
  robot_miss_probability: 0.03   # per robot per camera frame

radio:
  command_loss_probability: 0.03  # per robot per frame: the robot keeps its last command
