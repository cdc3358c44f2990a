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
# Seeded main-vs-naive matches of 2 x 5 min, goals for-against (tests/scenarios/matches runs
# the first 20). o_shoot_support alone: 48-36 over those 20 (11 won, 7 lost), 104-84 over 40
# (20 won, 14 lost): 95 % of its shots met a closed goal. o_dribble_shoot alone: 113-42 (17 won,
# 1 lost), 235-82 over 40 (36 won, 1 lost). Both, as here: 105-33 over the 20 (19 won, none
# lost), 199-74 over 40 (37 won, 2 lost). Every variant tried with fewer than two robots at home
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
