# Division B: six robots a side on the 9 × 6 m field (`playmaker sim --division b`,
# `playmaker run --config config/div_b.yaml`). Everything not set here is config/playmaker.yaml's.
base: playmaker.yaml
field: fields/div_b.yaml
robot: robots/div_b.yaml
team:
  robot_ids: [0, 1, 2, 3, 4, 5]
  goalie_id: 5
world:
  # The 2002 numbers scaled with the field's half-length (0.4 m of 1.4 m): 1.3 m of 4.5 m.
  predicates:
    side_x_m: 1.3
    opponents_our_side_x_m: 1.3
    ball_dead_band_m: 0.15
strategy:
  credit:
    # 2002's credit for now (plays/README.md, Outcomes): here our attacks shoot on target about
    # once a match, and the shot credit reshuffled Division B's 20 seeded matches from 10 - 7
    # (won 7, lost 5) to 9 - 12 (won 5, lost 7), within the few goals of noise but under the
    # gate. To be measured over more matches with the league.
    shot_on_target_completes: false
  executor:
    # As in Division A (config/div_a.yaml): the dribble shoots only when its shot beats the keeper.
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
tactics_overrides:
  shoot:
    # At the keeper's slowest point at 6 m/s, as in Division A (config/div_a.yaml): the 20 seeded
    # matches went 19 - 6 (won 8, lost 2) with it, 13 - 3 (won 6, lost 0) before.
    aim: lead
    kick_speed_mps: 6.0
  common:
    kickoff_keep_own_half: true  # today's rule: the whole body in our half until the kick
    goalie_keeps_stop_clearance: true  # today's rule: the keeper too keeps 0.5 m from the ball in a STOP
    kick_at_area_edge: false  # with it main went 7 - 15 over the 20 seeded matches (an early turn limit on; config/div_a.yaml)
playbook: ../plays/divisions/main.plb
