# Simulator-level scenarios. support/: the tactics' minimal closed loop (tactic_loop.h).
add_library(playmaker_scenario_support STATIC support/tactic_loop.cpp)
target_link_libraries(playmaker_scenario_support PUBLIC playmaker_tactics playmaker_sim)
playmaker_test(scenarios LIBS playmaker_scenario_support)
