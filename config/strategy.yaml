# Strategy: play selection, the play executor, credit and adaptation (exec/strategy_config.h).
# Every number is the CMDragons 2002 value (play-language-facts.md §1.8-§1.9) unless it says
# otherwise. Tactic settings are tactic lines of the play language (plays/README.md).

executor:
  assignment: greedy            # greedy (CMDragons) | optimal (Hungarian within priority tiers)
  optimal_tier_ends: [1]        # optimal: role 1 alone, then the other roles together
  role_switching: true          # PLAYEXEC_ROLE_SWITCHING: reassign every frame...
  role_switch_bias_s: 0.3       # ...with this bias toward the current holder
  fixed_roles: false            # PLAYEXEC_FIXED_ROLES: static roles from FIXEDROLES
  opportunism: true             # PLAYEXEC_OPPORTUNISM
  opportunism_time_s: 0.5       # a robot that can shoot (offense) / clear (defense) within this
  opportunism_bias_s: 0.2       # hysteresis for the current opportunist
  opportunism_min_open_angle_rad: 0.1  # ours: a pass or dribble gives way to the shot only at a goal this open (0: always, 2002)
  # opportunism_min_shot_lead_s: 0.0  # ... and only to a shot that beats the keeper by this (evaluation.h best_shot); unset here, set in the divisions
  offense_opportunity: "shoot A"
  defense_opportunity: "clear"
  goalie_tactic: "goalie"
  # Robots beyond the play's roles (ours, not 2002's: CMDragons always had exactly 4 + goalie).
  extra_robot_tactics: ["block 400 1000 1", "block 400 1000 -1", "position {-700 600}", "position {-700 -600}"]
  default_timeout_s: 25.0       # TIMEOUT when a play gives none; counted only while running
  map_done_outcomes: true       # 2002: DONE succeeded -> completed, failed -> aborted
  end_on_sequence_completion: false  # 2002: a completed sequence keeps running
  goalie_stops_on_neutral_restart: true

credit:
  credit_min_runtime_s: 1.0       # CREDIT_MIN_RUNTIME
  responsible_min_runtime_s: 2.0  # RESPONSIBLE_MIN_RUNTIME
  responsible_max_runtime_s: 4.0  # RESPONSIBLE_MAX_RUNTIME
  shot_on_target_completes: true  # ours (2002: false): an abort after a shot on target is completed (plays/README.md, Outcomes)
  shot_min_speed_mps: 1.0         # a slower ball is no shot

adaptation:
  enabled: true                 # PLAYBOOK_ADAPT_WEIGHTS
  rule: competition             # competition (C_o multipliers) | normalized (paper section 4)
  c_succeeded: 4.0
  c_completed: 1.3333333333333333
  c_aborted: 0.75
  c_failed: 0.25
  normalized_factor: 2.0        # w*2/Pr on success, w*Pr/2 on failure
  min_probability: 1.0e-9
  min_weight: 1.0e-4            # ours: the range of each group's best weight, kept by rescaling
  max_weight: 1.0e4             #   the group by a power of two (play/adaptation.h); not a clamp
  min_relative_weight: 1.0e-4   # ours: the floor at selection, relative to the best candidate

# Learned weights (.plb), saved atomically on Stop/Halt and at exit, loaded at start. Empty: off.
# The app sets one path per team.
weights_path: ""
load_weights_at_start: true
