# The situational playbook for the 2002 F180 field (2800 x 2400 mm, we attack +x): the earlier
# main.plb's general plays with every situational play (passes, deflections, corner dribbles,
# screens, corner and press defenses). It was extended.plb until issue 17; it loses in the
# simulator today, and is kept for work on the pass and deflection tactics and for the
# adaptation experiments. Over 40 seeded matches each (issue 17's tactics; the earlier main.plb
# in brackets): naive 137-90, 21 won, 13 lost (207-80); press 121-285, 3 won, 35 lost
# (118-202); deep_block 156-172 (231-142); counter 189-231 (302-193); passing 144-139 (252-111).
# Eleven attacks and seven defenses are more than adaptation sorts out in a ten-minute game,
# and most of the situational attacks shoot at once.

# Offensive plays
1	o_shoot_support
1	o_dribble_shoot
1	o_shoot_rebound
1	o_shoot_screen
1	o_quick_shot
1	o_three_screen
1	o_corner_dribble
1	o_corner_pass
1	o_pass_shoot
1	o_deflect
1	o_midfield_dribble

# Defensive plays
1	d_block_three
1	d_two_block
1	d_deep
1	d_corner
1	d_mark_forwards
1	d_cross
1	d_press

# Special plays
1	s_our_kickoff
1	s_their_kickoff
1	s_our_freekick
1	s_our_freekick_pass
1	s_their_freekick
1	s_our_penalty
1	s_their_penalty
