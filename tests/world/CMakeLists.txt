# The world model's tests, with the simulator's camera detections tracked against its truth
# (sim_tracking_test.cpp).
playmaker_test(world LIBS playmaker_world playmaker_sim)
