# The single defender of the Table 2 experiment: block.
1	x_def_block
