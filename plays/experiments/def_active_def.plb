# The single defender of the Table 2 experiment: active_def.
1	x_def_active_def
