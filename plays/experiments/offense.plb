# The paper's four offensive plays (Table 2), for the adaptation experiment (Figure 1): two
# attackers against one defender running x_def_block, x_def_active_def or x_def_brick.
1	x_shoot_aim_rebound
1	x_shoot_noaim_rebound
1	x_shoot_aim_screen
1	x_shoot_noaim_screen
