# A robot drives onto the ball and kicks it into the +x goal (yellow's: blue scores).
name: kick-at-goal
description: blue 0 kicks from 0.5 m in front of the yellow goal
duration_s: 1.5
ball: {pos_m: [0.6, 0.1], vel_mps: [0.0, 0.0]}
robots:
  - {team: blue, id: 0, pos_m: [0.3, 0.1], theta_deg: 0}
  - {team: yellow, id: 4, pos_m: [1.3, 0.25], theta_deg: 180}
commands:
  - {t_s: 0.0, team: blue, id: 0, vel_robot_mps: [1.0, 0.0], kick_speed_mps: 4.0}
  - {t_s: 0.5, team: blue, id: 0, vel_robot_mps: [0.0, 0.0]}
expect: {goals_blue: 1, goals_yellow: 0}
