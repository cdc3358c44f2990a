# Opponent: naive, today's benchmark (plays/naive.plb, by relative path): one play chases the
# ball and shoots at once with a follower and two blockers, one goes at the ball with three
# between it and the goal. The two plays also answer every restart.
# plays/main.plb against it over 40 seeded matches (the same as against plays/naive.plb):
#   playmaker league --teams plays/main.plb plays/opponents/naive.plb --matches 40 --jobs 2
#   main 166 - 80 naive; main won 33, drawn 1, lost 6 (with issue 17's tactics: 207 - 80; 31, 5,
#   4).
robots 5
1	../naive_shoot
1	../naive_block
