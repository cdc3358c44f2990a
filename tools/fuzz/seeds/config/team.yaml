# team
color: yellow
defends_positive_x: true
robot_ids: [0, 1, 2, 3, 4, 5]
goalie_id: 0
