# A robot takes the ball on its dribbler, turns half a circle at the dribbler's turn limit
# (4 rad/s) and kicks it back the way it came, into the -x goal.
name: dribble-turn
duration_s: 3.0
ball: {pos_m: [0.0, 0.0]}
robots:
  - {team: yellow, id: 2, pos_m: [-0.25, 0.0], theta_deg: 0}
commands:
  - {t_s: 0.0, team: yellow, id: 2, vel_robot_mps: [0.3, 0.0], dribbler: 1.0}
  - {t_s: 0.5, team: yellow, id: 2, angular_radps: 4.0, dribbler: 1.0}
  - {t_s: 1.285, team: yellow, id: 2, dribbler: 1.0}
  - {t_s: 1.6, team: yellow, id: 2, kick_speed_mps: 5.0}
expect: {goals_blue: 0, goals_yellow: 1}
