1e-300 a
0 b
-1 c
nan d
inf e
0x1p3 f
 3  g  h
4
#
	
