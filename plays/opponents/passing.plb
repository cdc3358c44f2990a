# Opponent: the passing team. Every attack is a pass and a shot: from our half a pass upfield to
# a receiver who carries it on and shoots (passing_build); in their half the carrier draws the
# defense toward the shooting spot and passes across to the far side for the shot
# (passing_finish); its free kick is the project's pass (../s_our_freekick_pass). Its defense is
# naive's (../naive_block: one at the ball, three between it and the goal), the other restarts
# the project's. The defense was ../d_block_three until issue 17's kick at the area's edge made
# naive stronger: 80 - 96 against naive over 20 (8 won, 11 lost) with it; with main's press
# (../d_high_press, ../d_low_block) 89 - 101 (5 won, 9 lost); with naive's 94 - 87 (10 won, 7
# lost).
#
# Against plays/naive.plb over 20 seeded matches (ends changed at half time):
#   playmaker league --teams plays/opponents/passing.plb plays/naive.plb --matches 20 --jobs 2
#   passing 60 - 42 naive; won 12, drawn 6, lost 2 (with issue 17's tactics: 60 - 53; 9, 5, 6;
#   with the kick at the area's edge and naive's defense, above: 94 - 87; 10, 3, 7; with passes
#   that wait for their lane, tactics/pass.yaml max_wait_s: 85 - 83; 8, 5, 7).
# plays/main.plb against it over 40 (README.md beside this file):
#   playmaker league --teams plays/main.plb plays/opponents/passing.plb --matches 40 --jobs 2
#   main 220 - 95 passing; main won 32, drawn 3, lost 5 (with issue 17's tactics: 252 - 111;
#   33, 2, 5; with passes that wait for their lane: 243 - 108; 34, 3, 3).
# Against plays/opponents/deep_block.plb over 40: 166 - 249, won 11, drawn 4, lost 25 with
#   passes that wait for their lane; 163 - 260, 6, 1, 33 kicking at once.
# Tried (10 seeds unless said): the first form passed from anywhere to a receiver on the far
# side, who shot at once, with ../o_corner_pass: 18 - 46 over 20 (2 won, 16 lost; 4 goals in
# 1614 selections of the pass). The receiver dribbling to shoot after the pass: 9 - 28. The build
# from the back with a dribble to the wing and a cross: 17 - 24; the receiver of the cross
# dribbling on, with o_corner_pass: 19 - 24; a follower for a blocker: 24 - 19. With
# ../o_dribble_shoot in the playbook: 47 - 19, but the dribble scored 36 of the 47 and
# adaptation chose it: not a passing team. Draw and pass across as here: 33 - 27; with two
# blockers for its follower: 25 - 30.
robots 5

1	passing_build
1	passing_finish
1	../naive_block

# Restarts: the project's; the free kick as a pass.
1	../s_our_kickoff
1	../s_their_kickoff
1	../s_our_freekick_pass
1	../s_their_freekick
1	../s_our_penalty
1	../s_their_penalty
