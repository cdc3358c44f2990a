# Playmaker's extended playbook for the 2002 F180 field (2800 x 2400 mm, we attack +x): the
# situational plays as well as main.plb's. Not our match playbook yet: in 40 seeded matches
# against naive.plb it went 112-88 with 13 lost (o_dribble_shoot's earlier, wider region), where
# main.plb went 187-83 with 6 lost (the
# situational plays take selections from o_dribble_shoot and most of them shoot at once); kept
# for work on the pass and deflection tactics, and for the adaptation experiments.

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
