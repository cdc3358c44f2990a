# Playmaker's main playbook for the 2002 F180 field (2800 x 2400 mm, we attack +x).
# weight name: the play is <name>.ply beside this file. All weights start equal; adaptation
# changes them during a game.
#
# Two general attacks, a defense in two parts, and a play for every restart. Both attacks carry
# the ball to where the goal is open before shooting (o_dribble_shoot); they differ in the second
# robot, a follower behind the ball for the loose ball and the rebound (o_dribble_shoot) or a
# screen on the defender nearest the shot line (o_dribble_screen); adaptation chooses between
# them during a game. The defense presses high (d_high_press: one at the ball, two marking the
# opponents nearest it ball-side, one blocker) and drops into a low block when the ball is deep
# in our half (d_low_block: a goal-side marker and two blockers). The situational plays (passes,
# deflections, corners) and the earlier general plays (o_shoot_support, an immediate shot;
# d_block_three, two blockers and a follower everywhere) are in extended.plb.
#
# Against the five benchmark opponents over 40 seeded matches each (plays/opponents/README.md has
# the tables and the commands; issue 17) this playbook wins more than it loses against every one,
# its goal difference positive outside its 95 % interval against all five: naive 326-159 (35
# won, 3 lost, +4.17 ± 1.08 a match), press 152-115 (22 won, 10 lost, +0.93 ± 0.62), deep_block
# 312-249 (24 won, 11 lost, +1.57 ± 1.20), counter 205-116 (29 won, 6 lost), passing 232-98 (39
# won, 1 lost); the last three as changed to beat naive again after the kick below.
# That is with kicks at a ball beside their defense area taken at the area's margin
# (tactics/common kick_at_area_edge); before it, naive 214-112, press 118-99 (+0.47 ± 0.66, an
# interval reaching below zero), deep_block 255-184, counter 172-60, passing 196-91. The earlier
# playbook (o_shoot_support, o_dribble_shoot, d_block_three) lost to the press 118-202 (6 won,
# 31 lost) with the tactics before it.
# Seeded main-vs-naive matches of 2 x 5 min with the teams changing ends at half time, goals
# for-against (tests/scenarios/matches runs the first 20): 166-90 over those 20 (16 won, 2 lost);
# 115-53 (16 won, 1 lost) before the kick at the area's edge; the earlier playbook 104-40 (15
# won, 2 lost) with issue 17's goalie clear, corner ball and credit of shots on target, 74-41 (15
# won, 4 lost) before them.
#
# History of the earlier playbook, for the next person: before the controllers read their
# detections as sent (issue 15) it went 109-35 over those 20 (17 won, none lost), 205-72 over 40
# (32 won, 5 lost); with o_dribble_shoot's region wider, to the corners of their defense area,
# 92-37 (3 lost) and 187-83 (6 lost). Without o_dribble_shoot: 48-39 (8 won, 7 lost), 98-87
# over 40 (16 won, 16 lost); 95 % of o_shoot_support's shots met a closed goal. Every variant
# tried with fewer than two robots at home (a rebound position, a second follower, a midfielder)
# or with shoot for active_def conceded more; so did moving the defense's follower to 0.25 or
# 0.55 m. Tried for the press, not kept (40 seeds against it unless said): d_block_three beside
# the two press plays, 50-94 over 20 (adaptation kept d_block_three, which the press plays' own
# DONE aborted at the zone's edge put at a disadvantage); the same with d_block_three split into
# the press's two zones, 105-155; the press plays with o_shoot_support and o_dribble_shoot,
# 33-47 over 20; with o_shoot_support and o_dribble_screen, 40-58 over 20; with o_dribble_screen
# alone, 100-87 (19 won, 14 lost); both defenses (d_block_three split into the zones beside the
# press plays) with this playbook's attacks, 139-169.

# General plays
1	o_dribble_shoot
1	o_dribble_screen
1	d_high_press
1	d_low_block

# Special plays
1	s_our_kickoff
1	s_their_kickoff
1	s_our_freekick
1	s_our_freekick_pass
1	s_their_freekick
1	s_our_penalty
1	s_their_penalty
