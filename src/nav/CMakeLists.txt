playmaker_module(nav DEPS playmaker_core)
# Test support, not part of the controller: random planning scenes for the planner's tests, the
# allocation guard and the benchmarks (src/nav/testing/, include/playmaker/nav/testing/).
add_library(playmaker_nav_testing STATIC testing/random_scene.cpp)
target_link_libraries(playmaker_nav_testing PUBLIC playmaker_nav)
playmaker_strict(playmaker_nav_testing)
