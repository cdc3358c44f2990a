# Allocation guards: a binary of its own, because counting_new.cpp replaces the global operator
# new and delete for everything linked with it. Not under the sanitizers: they bring their own
# allocator, and what is counted is the optimised build's behaviour.
if(PLAYMAKER_SANITIZE)
  return()
endif()
add_executable(test_alloc counting_new.cpp path_planner_alloc_test.cpp controller_alloc_test.cpp)
playmaker_strict(test_alloc)
target_link_libraries(test_alloc PRIVATE playmaker_nav playmaker_nav_testing playmaker_app GTest::gtest
                      GTest::gtest_main)
gtest_discover_tests(test_alloc DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
