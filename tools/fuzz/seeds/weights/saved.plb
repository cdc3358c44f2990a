# Learned weights, saved at STOP
# 2026-12-16
1	o_shoot_support
2.5000000000000004	o_dribble_shoot
0.018315638888734179	d_deep
