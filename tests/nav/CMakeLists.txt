playmaker_test(nav LIBS playmaker_nav playmaker_nav_testing)
# The exact visibility-graph planner the ERRT tests compare against.
target_sources(test_nav PRIVATE visibility_graph.cpp)
