playmaker_test(world LIBS playmaker_world)
