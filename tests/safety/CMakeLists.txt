# Black-box tests of the real `playmaker run` process (CTest label `safety`): a pty as the radio,
# loopback multicast for SSL-Vision and the game controller. They link only the codecs they speak.
add_executable(test_safety support.cpp competition_safety_test.cpp frame_budget_test.cpp)
playmaker_strict(test_safety)
target_link_libraries(test_safety PRIVATE playmaker_io playmaker_play GTest::gtest GTest::gtest_main)
target_compile_definitions(test_safety PRIVATE PLAYMAKER_BINARY="$<TARGET_FILE:playmaker>")
add_dependencies(test_safety playmaker)
# RUN_SERIAL: the frame-time figures are about the process, not about the tests beside it.
gtest_discover_tests(test_safety DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300 LABELS safety RUN_SERIAL TRUE)
