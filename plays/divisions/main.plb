# Playmaker's main playbook for Divisions A and B (6 robots on 9 x 6 m, 11 on 12 x 9 m; we
# attack +x): main.plb's plays in field lengths (plays/README.md), so that one playbook plays
# both fields. Its one attack carries the ball until its shot beats the keeper (o_dribble_shoot,
# with executor.opportunism_min_shot_lead_s and shoot.aim: lead in config/div_*.yaml); its
# defense and its own free kick are naive's (naive_block, s_our_freekick_home), its restarts
# otherwise main.plb's. The four-role plays leave the robots beyond them (one in Division B, six
# in A, the goalie apart) to the division configuration's extra_robot_tactics (config/div_b.yaml,
# config/div_a.yaml).
#
# Against plays/divisions/naive.plb (shoot at once from anywhere; the same defense), today:
#   Division A, seeds 1-240: **111 - 70**, won 72, drawn 127, lost 41; goal difference a match
#     +0.17, 95 % interval +0.06 to +0.28 (seeds 1-120 56 - 35, 121-240 55 - 35);
#       playmaker league --division a --teams plays/divisions/main.plb plays/divisions/naive.plb \
#         --matches 240        (ctest -L league: divisions.a_beats_naive, about 19 minutes)
#     seeds 1-20 (the suite's gate, DivisionWins.DivisionAMainBeatsNaive): **12 - 4**, won 7,
#     lost 4.
#   Division B, seeds 1-60: **105 - 19**, won 40, drawn 18, lost 2 (playmaker league --division b
#     ... --matches 60); seeds 1-20 (DivisionWins.DivisionBMainBeatsNaive): **43 - 7**, won 14,
#     lost 0.
#
# Session 18: without o_deflect_five (the five-role deflection across their defense area with
# three at home, `offense their_side`). Over seeds 1-120 in Division A it had been 44 - 34 with it
# and 56 - 35 without; 121-240 46 - 42 and 55 - 35; Division B's 20 went from 23 - 5 (won 13,
# lost 3) to 43 - 7, its 60 from 52 - 16 to 105 - 19. What the logs said (playmaker report on
# seeds 1-20, Division A): o_dribble_shoot scored 7 goals in 3875 s of play, o_deflect_five 2 in
# 1785 s, naive_shoot 4 in 5632 s; none of our free kicks scored (568 of them, 516 s). Also
# tried this session, seeds 1-120 in Division A, and not kept: our free kick as a pass to a
# receiver 0.7-1.3 m inside the ball that then dribbles to shoot (keeping the ball instead of
# shooting at the keeper from anywhere): 42 - 62, so most of our free kicks, taken in our half,
# are better kicked long; a fifth role in o_dribble_shoot waiting for the rebound on the far side
# of their area (position_for_rebound): 37 - 40.
#
# The history below is of the playbook as it was (with o_deflect_five, and before session 17 with
# o_shoot_support), kept for what was tried.
#
# Session 17, last: without o_shoot_support (an immediate shot from anywhere, naive's way), so
# that every attack carries the ball until its shot beats the keeper: Division A seeds 1-240
# **90 - 76** (won 57, drawn 137, lost 46; 1-20 **9 - 4**, won 6 lost 2; 1-60 20 - 14; 61-120
# 24 - 20; 121-240 46 - 42) against 73 - 78 with it (below); Division B's 20 **23 - 5** (won
# 13, lost 3) against 19 - 6. Within the noise over 240, but ahead in every slice.
#
# Session 17: the shot (tactics, not plays) aims where the ball beats the keeper by the most, at
# 6 m/s (config/div_*.yaml shoot.aim: lead), and a dribble gives way to the opportunist's shot
# only when that shot beats the keeper (executor.opportunism_min_shot_lead_s: 0). Division A
# (playmaker league --division a --matches 120): seeds 1-20 **7 - 6** (won 4, drawn 12, lost 4;
# the suite's gate, DivisionWins.DivisionAMainBeatsNaive), 1-60 **26 - 18** (won 17, lost 10;
# ctest -L league), 61-120 16 - 17, 121-240 31 - 43 (won 22, lost 34): over 240 seeds 73 - 78,
# so main does not beat naive in Division A beyond the gate's seeds. With the aim alone (no lead gate)
# 13 - 15 over 1-60 and 17 - 20 over 61-120; before both, 20 - 15 and 22 - 19 (6 - 10 over 1-20).
# Division B, 20 matches (the gate): **19 - 6** (won 8, lost 2); seeds 1-60 52 - 16 (won 25,
# lost 7). The playbook is unchanged.
#
# Since session 15 its defense is naive's (naive_block: one at the ball, two blockers, one on the
# goal's line; it also plays their kickoffs and free kicks beside s_their_freekick) and its free
# kick is naive's way (s_our_freekick_home: shoot at once, one for the loose ball, two blockers at
# home) instead of d_block_three, s_our_freekick and s_our_freekick_pass. Found by taking naive
# and adding main's parts one at a time, 60 matches each in Division A (playmaker league
# --division a --matches 60, seeds 1-60): naive + our restart plays 14 - 21 (won 9, lost 15);
# + only s_their_freekick 19 - 17 (11, 11); + only our two free kicks 15 - 21 (10, 15); our
# o_shoot_support and d_block_three with our restarts 18 - 34. Our free kicks sent two robots
# toward their area and kept one at home; the counter after the shot is the likely cost (not
# traced). With both
# changes: 18 - 13 (won 13, lost 7); with them and the keeper keeping 0.5 m from the ball in a
# STOP (tactics common.goalie_keeps_stop_clearance, on in the divisions: Division B's gate had a
# keeper 0.35 m from the ball through an 8 s STOP with this playbook) **20 - 15, won 14, drawn
# 35, lost 11** (ctest -L league: divisions.a_beats_naive); seeds 61-120 (--seed 61) 22 - 19 (won
# 13, drawn 36, lost 11): a thin win, but two of two. Over seeds 1-20 alone 6 - 10 (won 4,
# lost 7), seeds 1-10 5 - 4 (3, 2): the 20-match gate is still noise here. Division B, 20
# matches (the gate): **13 - 3, won 6, lost 0**, 0 defense-area frames, 0 STOP distance (17 - 8,
# won 8, lost 2 before the keeper's clearance, with its one STOP-distance episode). Before this
# change the numbers below.
#
# Against plays/divisions/naive.plb (ours blue in odd seeds, yellow in even), with issue 17's
# goalie clear through the widest gap (tactics/goalie.yaml clear_aim: open), the ball got out of a
# corner on the dribbler, and in Division A targets 0.12 m off the defense areas
# (config/div_a.yaml: at 0.05 two of the ten matches had a robot's centre inside its own area):
#   Division B, 20 matches: main 12 - 6 naive; won 8, lost 3; 0 defense-area frames (6 of a robot
#     pushed in, counted apart), 0 safety violations (the issue's bar: more goals, at most a
#     quarter lost), with nav.yaml's failed-goal hold; 13 - 9, won 6, lost 4 before it.
#   Division A, 10 matches (the suite): 5 - 9 naive, won 2, lost 3, 0 defense-area frames, with
#     nav.yaml's failed-goal hold and the brake toward our area first at speed (config/div_a.yaml);
#     seeds 1-60 (playmaker league --division a --matches 40 --seed 21, and 20 from seed 1):
#     18 - 36 (seeds 1-20 7 - 16). Before those: the suite 4 - 2, won 3, lost 1; seeds 1-60
#     17 - 30 (seeds 1-20 7 - 4). Configurations of the same tree went between 2 - 17 and 8 - 10
#     over seeds 1-20 (config/div_a.yaml): main does not beat naive here, and 20 matches cannot
#     tell such configurations apart.
# Before those three: B 10 - 7, won 7, lost 5; A 4 - 6 (20 matches 8 - 12), won 1, lost 3.
#   ctest --test-dir build-test -L divisions  (tests/scenarios/matches/division_wins_test.cpp)
# Goals are about one a match and a seed's result swings by a goal with any change, so a
# difference of three or four goals over 20 matches is within the noise: in the tree before the
# kickoff rule the same playbook went B 13 - 12 (won 5, lost 5, 17 defense-area frames in seed 3,
# an active_def robot routed through our area's edge under STOP) and A 4 - 4 (won 2, lost 1).
# Ten-role versions of the general plays for Division A (roles 6-10: a second attacker, a second
# follower, a sweeper, a third blocker, a far-side wing; in defense two markers for the first
# two) did worse: B 9 - 11 (won 4, lost 8), A 6 - 11 (won 2, lost 5).
#
# Variants tried over the same seeds (B: 20 matches, A: 10):
#   without o_deflect_five (the playbook before): B 9 - 12, won 4 lost 7; A 5 - 8, won 2 lost 2.
#   + s_our_freekick_deflect (the free kick in their half passed to a deflector): B 11 - 12, won
#     4 lost 5.
#   the same with o_deflect_five at weight 2: B 9 - 17, won 3 lost 8.
#   d_block_point (five-role defense: a point defender and a follower for the third blocker)
#     instead of d_block_three: B 11 - 12, won 6 lost 6; A 5 - 8, won 2 lost 4.
#   o_deflect_five with a follower for its third blocker, + the free-kick deflection: B 11 - 14,
#     won 4 lost 6.
#   Division A only (10 matches, PLAYMAKER_MATCH_PLAYBOOK=<variant> on the DISABLED_ gate, each a
#   separate playbook of main.plb's plays with the one change; none met the bar, so the playbook
#   stays as it is and the variants are not kept):
#   o_shoot_support and o_dribble_shoot with ROLES 5-6 waiting for the rebound at the corners of
#     their defense area (ball side, far side), in place of the midfield wings of extra_robot_
#     tactics: 5 - 7, won 3 lost 5.
#   the same with ROLES 7-10 the extras' two blockers and two midfield wings (ten roles, the two
#     deep wings become the rebounders): 4 - 3, won 3 lost 2, but 2 defense-area frames (a naive
#     blocker cutting our area's corner under STOP), so not the bar; over 20 matches
#     (PLAYMAKER_MATCHES=20) 5 - 14, won 3 lost 9, 16 defense-area frames, where this playbook
#     goes 8 - 12, won 2 lost 7, 3 defense-area frames (seeds 11-20: 4 - 6 against 1 - 11): the
#     4 - 3 was the seeds. With config/div_a.yaml's nav obstacles.defense_area_margin_m at 0.06
#     (0.02 in nav.yaml; both teams) the ten-role playbook went 10 - 10, won 3 lost 3, 0 frames;
#     at 0.04, 5 - 13, won 1 lost 5; this playbook at 0.06, 5 - 13, won 1 lost 7.
#   s_their_freekick + a third blocker on the ball's line (dd + 600 to dd + 1400) and a marker on
#     the opponent closest to our shot line: 1 - 12, won 1 lost 8.
#   d_block_three + a second follower on the ball's inner side and a marker on the opponent
#     closest to our shot line: 1 - 11, won 0 lost 6 (21 defense-area frames).
#   + s_our_freekick_deflect: 2 - 7, won 1 lost 5 (15 defense-area frames).
#   d_block_three with the six others upfield as outlets (ten roles: two blockers at our goal, not
#     four): 2 - 12, won 1 lost 8; with their free kick the same way as well: 6 - 17, won 2 lost 5.
#   What these say: the goals rendered (seeds 2-4, 8-10) came from scrambles at the corners of
#   the defense areas, with about 60 free kicks a match between them; moving any robot from where
#   the four-role plays and the extras put it let in more, in attack as in defense, and the ten-
#   role defense (fewer at our goal) as much as the six-role one (more there). But ten matches
#   are few here: this playbook's 4 - 6 over seeds 1-10 is 4 - 6 again over seeds 11-20, the
#   ten-role attack's 4 - 3 became 1 - 11, so a variant that passes on the ten seeds needs the
#   twenty (PLAYMAKER_MATCHES=20) before it is believed. The defense-area frames in A are either
#   team's robots cutting the corner of their own area on the way to a target beside it (naive's
#   defend_point in seed 16 of the twenty); that is the tactics' and the planner's, not the plays'.
#   Over seeds 1-60 (playmaker league --division a --matches 60), against this playbook's
#   18 - 36: without the free-kick plays (s_our_freekick, s_our_freekick_pass, s_their_freekick;
#   the general plays left to the restarts, as naive's are) 6 - 40, won 2 lost 29; their free
#   kick contested (an active_def at the ball's 0.5 m, two blockers and a goal-side marker, in
#   place of the two markers) 16 - 48, won 9 lost 27. The restarts are half the game here (about
#   60 free kicks a match), and naive shoots far more often: over seeds 1-7, 87 shots on target
#   by naive_shoot against 20 by our three attacks and 22 by our free kicks.
#   (before this work) dribble_to_shoot spot at their_defense - 200: B 8 - 9; at - 1300: 4 - 10;
#     at - 2200: 3 - 6; a far-post attacker for a blocker: 4 - 8 and 9 - 9; a deflection play with
#     one blocker at home: 18 - 16, won 6 lost 10.
robots 6-11

# General plays
1	o_dribble_shoot
1	naive_block

# Special plays
1	s_our_kickoff
1	s_their_kickoff
1	s_our_freekick_home
1	s_their_freekick
1	../s_our_penalty
1	../s_their_penalty
