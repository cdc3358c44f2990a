# Playmaker's extended playbook for the 2002 F180 field (2800 x 2400 mm, we attack +x): main.plb
# with the earlier main's general plays beside its own, for adaptation to choose from during a
# game: three attacks (o_dribble_shoot and o_dribble_screen, main's; o_shoot_support, an
# immediate shot) and two defenses for each zone of the press (main's d_high_press and
# d_low_block; d_block_high and d_block_low, d_block_three's two blockers and a follower, split
# at the press's zones so that both defenses end alike and are weighed on equal terms).
#
# Over 40 seeded matches against each benchmark opponent (issue 17; plays/opponents/README.md):
# naive 222-97 (34 won, 3 lost; main.plb 214-112), press 148-183 (14 won, 25 lost; main 118-99),
# deep_block 259-173 (28 won, 8 lost; main 255-184), counter 247-148 (29 won, 8 lost; main
# 172-60), passing 245-105 (33 won, 4 lost; main 196-91): better than main.plb's goal difference
# against three, within the intervals; it loses to the press, which main beats.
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
