# Playmaker's main playbook for the 2002 F180 field (2800 x 2400 mm, we attack +x).
# weight name: the play is <name>.ply beside this file. All weights start equal; adaptation
# changes them during a game.
#
# Two general attacks, one general defense, and a play for every restart. The attacks differ in
# patience: o_shoot_support shoots at once, o_dribble_shoot carries the ball to where the goal
# is open first; adaptation chooses between them during a game. The situational plays (passes,
# deflections, screens, corner and press defenses) are in extended.plb: with today's pass and
# deflection tactics they lose to the simple plays.
#
# Seeded main-vs-naive matches of 2 x 5 min with the teams changing ends at half time, goals
# for-against (tests/scenarios/matches runs the first 20). Today: 104-40 over those 20 (15 won,
# 2 lost), with issue 17's goalie clear through the widest gap, the ball got out of a corner and
# the credit of shots on target (plays/README.md, Outcomes); with the credit alone 77-28 (15 won,
# 3 lost); 74-41 (15 won, 4 lost) before all three. Earlier, before the controllers read their
# detections as sent (issue 15), this playbook: 109-35 over those 20
# (17 won, none lost), 205-72 over 40 (32 won, 5 lost); with o_dribble_shoot's region wider,
# to the corners of their defense area, 92-37 (3 lost) and 187-83 (6 lost). Without o_dribble_shoot: 48-39 (8 won,
# 7 lost), 98-87 over 40 (16 won, 16 lost); 95 % of o_shoot_support's shots met a closed goal.
# Before the ends changed at half time, o_dribble_shoot alone went 235-82 over 40 (36 won,
# 1 lost) and both 199-74 (37 won, 2 lost). Every variant tried with fewer than two robots at home
# (a rebound position, a second follower, a midfielder) or with shoot for active_def conceded
# more; so did moving the defense's follower to 0.25 or 0.55 m.

# General plays
1	o_shoot_support
1	o_dribble_shoot
1	d_block_three

# Special plays
1	s_our_kickoff
1	s_their_kickoff
1	s_our_freekick
1	s_our_freekick_pass
1	s_their_freekick
1	s_our_penalty
1	s_their_penalty
