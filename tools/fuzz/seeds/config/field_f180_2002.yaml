# field
# The 2002 F180 field the CMDragons plays were written for (CMDragons'02 constants.h, via
# play-language-facts.md §1.3): walls at the lines, as in that era.
name: f180-2002
length_m: 2.8
width_m: 2.4
goal_width_m: 0.6
goal_depth_m: 0.18
defense_depth_m: 0.225
defense_width_m: 1.0
boundary_width_m: 0.0
center_circle_radius_m: 0.23
penalty_mark_distance_m: 0.45
