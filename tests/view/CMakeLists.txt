# The live view (src/app/view/, web/view/): the server in C++ (test_view), the page in a real
# headless browser (view.browser).
# As playmaker_test() makes the other test executables, with the `view` label on every test.
file(GLOB view_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(test_view ${view_test_sources})
target_link_libraries(test_view PRIVATE playmaker_app GTest::gtest GTest::gmock GTest::gtest_main)
playmaker_strict(test_view)
gtest_discover_tests(test_view DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120 LABELS view)

# The page against a real process, in Debian's chromium driven by puppeteer-core (tools/view-test,
# installed by tools/setup): view.browser.live against `playmaker sim --view`, .replay against
# `playmaker view LOG`. Exit 77, a skip, when node, chromium or puppeteer-core is missing.
find_program(PLAYMAKER_NODE node)
foreach(mode live replay)
  if(PLAYMAKER_NODE)
    add_test(NAME view.browser.${mode}
             COMMAND ${PLAYMAKER_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/view_browser_test.mjs ${mode}
                     $<TARGET_FILE:playmaker> ${CMAKE_SOURCE_DIR}/tools/view-test
                     ${CMAKE_CURRENT_BINARY_DIR})
  else()
    add_test(NAME view.browser.${mode} COMMAND sh -c "echo 'SKIP: node is not installed'; exit 77")
  endif()
  set_tests_properties(view.browser.${mode} PROPERTIES LABELS view SKIP_RETURN_CODE 77 TIMEOUT 120)
endforeach()

# The live view from outside, against real playmaker processes (tests/safety/support.h spawns
# them and speaks SSL-Vision and the game controller on loopback): `playmaker run --view`'s
# WebSocket, and the page's files found beside a copied executable.
add_executable(test_view_process process/run_view_test.cpp process/web_root_test.cpp
                                 ${CMAKE_SOURCE_DIR}/tests/safety/support.cpp)
target_include_directories(test_view_process PRIVATE ${CMAKE_SOURCE_DIR}/tests/safety)
playmaker_strict(test_view_process)
target_link_libraries(test_view_process PRIVATE playmaker_io playmaker_play GTest::gtest
                      GTest::gtest_main)
target_compile_definitions(test_view_process PRIVATE PLAYMAKER_BINARY="$<TARGET_FILE:playmaker>"
                           PLAYMAKER_BINARY_DIR="${PLAYMAKER_BIN_DIR}")
add_dependencies(test_view_process playmaker)
gtest_discover_tests(test_view_process DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120 LABELS view)
