# Playmaker's extended playbook for the 2002 F180 field (2800 x 2400 mm, we attack +x): main.plb
# with the earlier main's general plays beside its own, for adaptation to choose from during a
# game: three attacks (o_dribble_shoot and o_dribble_screen, main's; o_shoot_support, an
# immediate shot) and two defenses for each zone of the press (main's d_high_press and
# d_low_block; d_block_high and d_block_low, d_block_three's two blockers and a follower, split
# at the press's zones so that both defenses end alike and are weighed on equal terms).
#
# Over 40 seeded matches against each benchmark opponent (issue 17; plays/opponents/README.md):
# naive 277-169 (33 won, 3 lost; main.plb 326-159), press 191-240 (11 won, 25 lost; main
# 152-115), deep_block 293-242 (24 won, 14 lost; main 312-249), counter 329-225 (33 won, 7 lost;
# main 205-116), passing 305-129 (37 won, 2 lost; main 232-98): a better goal difference than
# main.plb's against counter and passing, worse against the other three, all within the
# intervals; it loses to the press, which main beats. Before the kick at the area's edge
# (tactics/common kick_at_area_edge) it was better than main against naive, deep_block and
# passing.
#
# The situational plays (passes, deflections, corner dribbles, screens, corner and press
# defenses) are in situational.plb, which was this playbook until issue 17: they lose in the
# simulator today.

# General plays
1	o_dribble_shoot
1	o_dribble_screen
1	o_shoot_support
1	d_high_press
1	d_low_block
1	d_block_high
1	d_block_low

# Special plays
1	s_our_kickoff
1	s_their_kickoff
1	s_our_freekick
1	s_our_freekick_pass
1	s_their_freekick
1	s_our_penalty
1	s_their_penalty
