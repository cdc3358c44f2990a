# field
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
