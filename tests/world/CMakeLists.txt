# The world model's tests. When the simulator library is there, its camera detections are tracked
# against its truth too (sim_tracking_test.cpp); otherwise that file compiles to nothing.
if(TARGET playmaker_sim)
  playmaker_test(world LIBS playmaker_world playmaker_sim)
  target_compile_definitions(test_world PRIVATE PLAYMAKER_HAVE_SIM=1)
else()
  playmaker_test(world LIBS playmaker_world)
endif()
