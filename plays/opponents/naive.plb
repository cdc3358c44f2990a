# Opponent: naive, today's benchmark (plays/naive.plb, by relative path): one play chases the
# ball and shoots at once with a follower and two blockers, one goes at the ball with three
# between it and the goal. The two plays also answer every restart.
1	../naive_shoot
1	../naive_block
