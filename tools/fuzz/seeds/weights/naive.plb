# The naive opponent: one play that chases the ball and shoots, one that blocks. Used as the
# benchmark opponent in matches.
1	naive_shoot
1	naive_block
