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
# acceptance test (tests/scenarios/matches): 50-32 over its 20 matches (12 won, 5 lost),
# 101-71 over 40 (21 won, 13 lost).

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
