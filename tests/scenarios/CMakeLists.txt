# Simulator-level scenarios, all on the match runner's own harness (src/app/harness.h). support/:
# what a scenario is set up from (scenario_setup.h) and a whole match checked every frame
# (checked_match.h).
add_library(playmaker_scenario_support STATIC support/scenario_setup.cpp support/checked_match.cpp)
playmaker_strict(playmaker_scenario_support)
target_include_directories(playmaker_scenario_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(playmaker_scenario_support PUBLIC playmaker_tactics playmaker_sim
                      playmaker_app GTest::gtest)
playmaker_test(scenarios LIBS playmaker_scenario_support opencv_imgcodecs)

# The 20-match acceptance run: its own executable and CTest label (`ctest -L matches`): about a
# minute, 11 under the sanitizers (hence the longer timeout).
add_executable(test_scenario_matches matches/playbook_wins_test.cpp)
playmaker_strict(test_scenario_matches)
target_link_libraries(test_scenario_matches PRIVATE playmaker_scenario_support GTest::gtest
                      GTest::gtest_main)
gtest_discover_tests(test_scenario_matches DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 1800 LABELS
                     matches)

# The safety invariants of the matches under the realistic simulation preset (issue 13): its own
# executable and CTest label (`ctest -L realism`): about 50 s of CPU on two threads.
add_executable(test_scenario_realism matches/realism_safety_test.cpp)
playmaker_strict(test_scenario_realism)
target_link_libraries(test_scenario_realism PRIVATE playmaker_scenario_support GTest::gtest
                      GTest::gtest_main)
gtest_discover_tests(test_scenario_realism DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 1800 LABELS
                     realism)

# Issue 20: the division playbooks against the division's naive opponent, six and eleven a side
# (`ctest -L divisions`).
add_executable(test_scenario_divisions matches/division_wins_test.cpp)
playmaker_strict(test_scenario_divisions)
target_link_libraries(test_scenario_divisions PRIVATE playmaker_scenario_support GTest::gtest
                      GTest::gtest_main)
gtest_discover_tests(test_scenario_divisions DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 2400 LABELS
                     divisions)
