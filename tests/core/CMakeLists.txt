playmaker_test(core LIBS playmaker_core)
