# The single defender of the Table 2 experiment: brick.
1	x_def_brick
