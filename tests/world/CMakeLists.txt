# The world model's tests. They track the simulator's camera against its truth (sim_world.h, and
# sim_tracking_test.cpp), so they need the simulator library.
playmaker_test(world LIBS playmaker_world playmaker_sim)
