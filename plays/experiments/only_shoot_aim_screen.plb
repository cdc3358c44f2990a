# One offensive play of Table 2 alone (a fixed strategy, for its row of the table).
1	x_shoot_aim_screen
