# Navigation: ERRT path planning (src/nav/path_planner.h) and the obstacles it avoids
# (src/nav/obstacles.h). Defaults are CMDragons'02's (play-language-facts.md §1.11).
errt:
  max_nodes: 400             # tree size limit per attempt
  waypoint_cache_size: 100   # points remembered from earlier plans
  p_goal: 0.15               # extend toward the goal
  p_waypoint: 0.75           # extend toward a cached waypoint (else a random point)
  step_m: 0.1                # extension length
  max_extend_attempts: 1200  # per tree, failed extensions included
  # In a game the path is planned again every frame and refreshed every 15, so the extra trees
  # that make one single-shot plan near-optimal (the code's defaults, which tests/nav and
  # BM_ErrtPlan measure: 4 quality retries, 2 failure retries, 1200 attempts) are mostly wasted
  # there and make a frame's worst case (BM_Tick/5v5's 99th percentile) several milliseconds.
  retry_extend_attempts: 400  # the same for the retries
  reuse_previous_path: true
  reuse_goal_tolerance_m: 0.1
  refresh_period_frames: 15  # while reusing, plan afresh this often and switch if much shorter
  switch_gain: 0.1           # "much shorter": by this fraction
  smoothing_passes: 3
  quality_ratio: 1.25        # re-plan paths longer than this × the straight-line distance...
  quality_retries: 1         # ...up to this many times, keeping the shortest
  failure_retries: 1         # no path: this many more trees sampling along the obstacles
  failed_goal_replan_frames: 6  # an unreachable goal: search again every this many frames, follow the partial path between
  own_speed_margin_s: 0.02   # our speed × this widens every circle obstacle...
  max_own_speed_margin_m: 0.04  # ...up to this
  # The retries' sampler (path_planner.h says how each was set): a sample that is not the goal is
  # a narrow gap with probability p_gap, else just outside an obstacle with p_boundary, else
  # uniform.
  p_gap: 0.4
  p_boundary: 0.5
  boundary_offset_steps: 0.5  # a boundary sample lies up to this × step_m outside its obstacle
  max_gap_m: 0.3              # gaps narrower than this are sampled
  max_idle_attempts: 100      # a tree gives up after this many attempts in a row add no node...
  max_idle_attempts_informed: 50  # ...or this many when it only looks for a shorter path
obstacles:
  robot_speed_margin_s: 0.05      # another robot's speed × this widens its circle...
  max_robot_speed_margin_m: 0.1   # ...up to this
  ball_radius_m: 0.0215
  ball_margin_m: 0.03
  defense_area_margin_m: 0.02
  boundary_margin_m: 0.005  # robot centres stay radius + this inside the walls, close enough to play a wall ball (at most tactics/common.yaml wall_clearance_m)
