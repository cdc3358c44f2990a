# Playmaker's main playbook for Divisions A and B (6 robots on 9 x 6 m, 11 on 12 x 9 m; we
# attack +x): main.plb's plays in field lengths (plays/README.md), so that one playbook plays
# both fields. The plays have four roles; the robots beyond them (one in Division B, six in A)
# run the division configuration's extra_robot_tactics (config/div_b.yaml, config/div_a.yaml).
robots 6-11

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
1	../s_our_penalty
1	../s_their_penalty
