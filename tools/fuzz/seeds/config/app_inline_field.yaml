# app
# Playmaker's top-level configuration. A section is either inline or the path of another YAML
# file, relative to this one. Every key is checked: an unknown one is an error with its line.
field:
  # SSL Division B (ssl-protocols.md "Field sizes"): 9 × 6 m playing area.
  name: ssl-div-b
  length_m: 9.0
  width_m: 6.0
  goal_width_m: 1.0
  goal_depth_m: 0.18
  defense_depth_m: 1.0
  defense_width_m: 2.0
  boundary_width_m: 0.3
  center_circle_radius_m: 0.5
  penalty_mark_distance_m: 6.0

robot: robots/f180.yaml
team:
  color: blue
  defends_positive_x: false
  robot_ids: [0, 1, 2, 3, 4]
  goalie_id: 4
loop:
  vision_timeout_s: 0.25     # no camera frame for this long: every robot stops
  frame_period_s: 0.0166667  # 60 Hz control
world: world.yaml
strategy: strategy.yaml
nav: nav.yaml
motion: motion.yaml
sim: sim.yaml
tactics: ../tactics          # one YAML file per tactic family
playbook: ../plays/main.plb
radio:
  device: /dev/ttyUSB0
  baud: 115200
  protocol: playmaker        # playmaker | cmdragons2002
  reopen_interval_s: 0.5
