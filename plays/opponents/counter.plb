# Opponent: the counter-attack. In defense two forwards stay up in their half, wide, with only a
# ball-winner and one blocker beside the goalie; once the ball is won, the break: shoot from
# 0.7 m out, a follower behind the ball, two blockers back. The project's restarts.
#
# Against plays/naive.plb over 20 seeded matches (ends changed at half time):
#   playmaker league --teams plays/opponents/counter.plb plays/naive.plb --matches 20 --jobs 2
#   counter 88 - 54 naive; won 14, drawn 2, lost 4 (with issue 17's tactics: 92 - 77; 11, 1, 8;
#   with the kick at the area's edge and the nearer spot it then needed, counter_attack.ply:
#   172 - 101; 18, 0, 2).
# plays/main.plb against it over 40 (README.md beside this file):
#   playmaker league --teams plays/main.plb plays/opponents/counter.plb --matches 40 --jobs 2
#   main 278 - 188 counter; main won 32, drawn 1, lost 7 (with issue 17's tactics: 302 - 193;
#   30, 2, 8).
# Tried (10 seeds unless said): the first form's attack had the forwards at the far post and in
# front of the goal with one blocker home: 55 - 83 over 20 (5 won, 12 lost). Its blocker
# centred, the attack with a far-post rebounder and two blockers: 29 - 31. Two blockers and two
# forwards with nobody at the ball: 9 - 40. Forwards at x 0.1-0.4 m: 21 - 29; a goal-side marker
# on their follower in place of the blocker: 27 - 46. Forwards central (x 0.3-0.7 m, |y|
# 0.25 m) with o_dribble_shoot: 51 - 23. With o_dribble_shoot (spot 0.7 m from their goal line,
# not a fast break) for counter_attack: 55 - 24, and 112 - 46 over 20 (16 won, 1 lost): stronger
# against naive, but the same attack as the press; the fast break is this team's own.
robots 5

1	counter_defense
1	counter_attack

# Restarts: the project's.
1	../s_our_kickoff
1	../s_their_kickoff
1	../s_our_freekick
1	../s_their_freekick
1	../s_our_penalty
1	../s_their_penalty
