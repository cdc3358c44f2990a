# Playmaker's main playbook for the 2002 F180 field (2800 x 2400 mm, we attack +x).
# weight name: the play is <name>.ply beside this file. All weights start equal; adaptation
# changes them during a game.
#
# One general attack and one general defense, and a play for every restart. The situational
# plays (passes, deflections, dribbles, screens, corner and press defenses) are in
# extended.plb: with today's pass, deflection and dribble tactics they lose to the simple
# plays. Seeded main-vs-naive matches of 2 x 5 min, goals for-against: extended.plb without the
# general plays 26-36 over 10 matches; with them 13-32 over 10, and 40-65 over 20 with the
# situational plays at weight 0.2 (they still took most selections). This playbook, in the
# acceptance test (tests/scenarios/matches): 48-36 over its 20 matches (11 won, 7 lost),
# 104-84 over 40 (20 won, 14 lost), 208-163 over 80 (39 won, 29 lost). Every variant tried
# with fewer than two robots at home (a rebound position, a second follower, a midfielder) or
# with shoot for active_def conceded more; so did moving the defense's follower to 0.25 or 0.55 m.

# General plays
1	o_shoot_support
1	d_block_three

# Special plays
1	s_our_kickoff
1	s_their_kickoff
1	s_our_freekick
1	s_our_freekick_pass
1	s_their_freekick
1	s_our_penalty
1	s_their_penalty
