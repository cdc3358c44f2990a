# field
# SSL Division A (ssl-protocols.md "Field sizes"): 12 × 9 m playing area. The rules allow 0.6 m
# behind the goal lines; we model one boundary width of 0.3 m all round.
name: ssl-div-a
length_m: 12.0
width_m: 9.0
goal_width_m: 1.8
goal_depth_m: 0.18
defense_depth_m: 1.8
defense_width_m: 3.6
boundary_width_m: 0.3
center_circle_radius_m: 0.5
penalty_mark_distance_m: 8.0
