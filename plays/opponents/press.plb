# Opponent: the high press. Man-marking: while the ball is out of our half's deep end, one robot
# goes at the ball and two mark the two opponents nearest it ball-side, one blocker beside the
# goalie (../d_high_press); with the ball deep in our half, a goal-side marker on their nearest
# support and two blockers (../d_low_block). Both plays were written here and are main.plb's
# defense now too. Its attack is the project's patient one
# (../o_dribble_shoot: carry the ball to where the goal is open, a follower behind the ball, two
# blockers), and the project's restarts.
#
# Against plays/naive.plb over 20 seeded matches (ends changed at half time):
#   playmaker league --teams plays/opponents/press.plb plays/naive.plb --matches 20 --jobs 2
#   press 115 - 52 naive; won 18, drawn 2, lost 0 (with issue 17's tactics: 136 - 64; 18, 0, 2).
# plays/main.plb against it over 40 (README.md beside this file):
#   playmaker league --teams plays/main.plb plays/opponents/press.plb --matches 40 --jobs 2
#   main 90 - 207 press; main won 5, drawn 2, lost 33 (with issue 17's tactics: 118 - 202;
#   6, 3, 31). Today's main.plb, with this press for its defense and a screening attack beside
#   the same dribble: main 118 - 99 press; main won 20, drawn 9, lost 11.
# Tried (10 seeds unless said): the first form marked every robot: the three opponents beside
# the one at the ball each marked ball-side, nobody at home but the goalie, everywhere on the
# field, with an attack of a dribbler, a follower, a far-post rebounder and one blocker: 47 - 89
# over 20 (3 won, 14 lost; the marking defense let in 55, the one-blocker attack 27). The
# high/low split with that attack: 28 - 31 (5 won, 4 lost). With o_dribble_shoot's two
# blockers: 54 - 23 (8 won, none lost), then the 20 above.
robots 5

1	../d_high_press
1	../d_low_block
1	../o_dribble_shoot

# Restarts: the project's.
1	../s_our_kickoff
1	../s_their_kickoff
1	../s_our_freekick
1	../s_their_freekick
1	../s_our_penalty
1	../s_their_penalty
