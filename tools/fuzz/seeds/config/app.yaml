# app
# Playmaker's top-level configuration. A section is either inline or the path of another YAML
# file, relative to this one. Every key is checked: an unknown one is an error with its line.
field: fields/f180_2002.yaml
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
