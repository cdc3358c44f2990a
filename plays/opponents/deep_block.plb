# Opponent: the deep block. Three robots stay in front of the goal beside the goalie at all
# times, in attack as in defense (two on the shot lines at the edge of the defense area, one on
# the ball's line further out); the fourth challenges for the ball and, once it has it, carries
# it past halfway, to 0.9 m from their goal line, and shoots from long range. The project's
# restarts.
#
# Against plays/naive.plb over 20 seeded matches (ends changed at half time):
#   playmaker league --teams plays/opponents/deep_block.plb plays/naive.plb --matches 20 --jobs 2
#   deep_block 81 - 42 naive; won 12, drawn 4, lost 4. (Its first form; not changed.) With issue
#   17's tactics: 84 - 61; 11, 2, 7. With the kick at the area's edge and the nearer shooting
#   spot it then needed (deep_block_counter.ply): 122 - 91; 13, 2, 5.
# plays/main.plb against it over 40 (README.md beside this file):
#   playmaker league --teams plays/main.plb plays/opponents/deep_block.plb --matches 40 --jobs 2
#   main 223 - 138 deep_block; main won 29, drawn 3, lost 8 (with issue 17's tactics: 231 - 142;
#   28, 5, 7).
robots 5

1	deep_block_defense
1	deep_block_counter

# Restarts: the project's.
1	../s_our_kickoff
1	../s_their_kickoff
1	../s_our_freekick
1	../s_their_freekick
1	../s_our_penalty
1	../s_their_penalty
