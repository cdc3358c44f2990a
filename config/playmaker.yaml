# Playmaker's top-level configuration. A section is either inline or the path of another YAML
# file, relative to this one. Every key is checked: an unknown one is an error with its line.
field: fields/f180_2002.yaml
robot: robots/f180.yaml
team:
  color: blue
  defends_positive_x: false
  robot_ids: [0, 1, 2, 3, 4]
  goalie_id: 4
