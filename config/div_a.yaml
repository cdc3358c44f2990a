# Division A: eleven robots a side on the 12 × 9 m field (`playmaker sim --division a`,
# `playmaker run --config config/div_a.yaml`). Everything not set here is config/playmaker.yaml's.
base: playmaker.yaml
field: fields/div_a.yaml
robot: robots/div_a.yaml
team:
  robot_ids: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
  goalie_id: 10
world:
  # The 2002 numbers scaled with the field's half-length (0.4 m of 1.4 m): 1.7 m of 6 m.
  predicates:
    side_x_m: 1.7
    opponents_our_side_x_m: 1.7
    ball_dead_band_m: 0.15
motion:
  # Near our own area at speed, turn at most max_accel / speed (motion.yaml): eleven robots
  # turning at up to 12 rad/s while they drive at 2-3 m/s along the area's front (blockers
  # following the ball) swept their own-frame velocity through the turn within each frame, the
  # drive shared its grip between that sweep and the brake, and the brake came too late: centres
  # up to 0.1 m inside (seeds 2, 4 and 6 of the division matches once nav.yaml's held
  # unreachable goals were on here). With it, none (tests/scenarios/area_brake_test.cpp has the
  # case, and in it a STOP called on the way that still takes 2 mm in). Slowing to STOP's speed
  # at max_accel near the area (slow_to_speed_limit) closes that too. Against naive over 60
  # matches (seeds 1-60) main went 18 - 36 with it and 18 - 36 without; with neither of these
  # nor the failed-goal hold, 17 - 30 (when it slowed so everywhere, 3 - 12 over seeds 1-20).
  region_spin_accel_fraction: 1.0
  slow_to_speed_limit: true
strategy:
  credit:
    # 2002's credit for now (plays/README.md, Outcomes): here our attacks shoot on target about
    # once a match, and the shot credit reshuffled Division B's 20 seeded matches from 10 - 7
    # (won 7, lost 5) to 9 - 12 (won 5, lost 7), within the few goals of noise but under the
    # gate. To be measured over more matches with the league.
    shot_on_target_completes: false
  executor:
    # A dribble or pass gives way to the opportunist's shot only when that shot beats the keeper
    # (tactics evaluation.h best_shot: the ball's lead over every opponent's touch, at least 0 s).
    # Over seeds 1-120 against naive, with the shot at the keeper's slowest point below: 42 - 35
    # with it, 30 - 35 without it (the open angle alone).
    opportunism_min_shot_lead_s: 0.0
    # The prioritised greedy order is the paper's for five robots; with more, the Hungarian method
    # within priority tiers (role 1 alone, then the rest) gives the least total time.
    assignment: optimal
    optimal_tier_ends: [1]
    # Robots beyond the play's roles: the defaults in field lengths (plays/README.md).
    extra_robot_tactics:
      - "block (dd + 200) (dd + 700) 1"
      - "block (dd + 200) (dd + 700) -1"
      - "position {(-0.45 hl) (0.45 hw)}"
      - "position {(-0.45 hl) (-0.45 hw)}"
      - "position {(0.1 hl) (0.6 hw)}"
      - "position {(0.1 hl) (-0.6 hw)}"
      - "position {(-0.15 hl) 0}"
      - "position {(0.35 hl) (0.3 hw)}"
      - "position {(0.35 hl) (-0.3 hw)}"
tactics_overrides:
  shoot:
    # At the point the keeper is slowest to reach rather than the widest gap's centre, and at
    # 6 m/s (the robot's 6.2 less the kicker's spread, under the rules' 6.5): against a keeper on
    # its line the first kick scores from 3.5 m 40 of 40 times, against 1 of 40 at the gap's
    # centre (tests/scenarios/shoot_test.cpp).
    aim: lead
    kick_speed_mps: 6.0
  common:
    kickoff_keep_own_half: true  # today's rule: the whole body in our half until the kick
    goalie_keeps_stop_clearance: true  # today's rule: the keeper too keeps 0.5 m from the ball in a STOP
    # Targets 0.12 m beyond the body outside a defense area (0.05 on the smaller fields): eleven
    # robots crowd the area's edge at restarts, and the ones pushed or cutting its corner there
    # put a centre inside it at 0.05 (seeds 5 and 10 of the division matches).
    defense_area_margin_m: 0.12
    # Kick runs at a ball beside their area stop at its margin armed on the 2002 field; here it
    # helped naive (which shoots at once) far more than main: over 20 matches main went 2 - 17
    # and 4 - 19 with it, 5 - 12 and 8 - 11 without (Division B: 7 - 15 over its 20 with it).
    kick_at_area_edge: false
playbook: ../plays/divisions/main.plb
