# The tests read back PNGs and videos directly (the product goes through vision/media.h).
playmaker_test(app LIBS playmaker_app opencv_imgcodecs opencv_videoio)
# calibrate_camera_cli_test runs the real binary.
target_compile_definitions(test_app PRIVATE PLAYMAKER_BINARY="$<TARGET_FILE:playmaker>")
add_dependencies(test_app playmaker)

# `playmaker experiment` run from outside: its files, their formats and its exit codes.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME experiment.cli COMMAND Python3::Interpreter
                                     ${CMAKE_CURRENT_SOURCE_DIR}/experiment_cli_test.py
                                     $<TARGET_FILE:playmaker>)
set_tests_properties(experiment.cli PROPERTIES TIMEOUT 600)

# `playmaker league` from outside: its three files agree, shards merge into the whole league, the
# number of jobs changes nothing, bad input exits 2. Run from the source tree (plays/ by name).
add_test(NAME league.cli COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/league_cli_test.py
                                 $<TARGET_FILE:playmaker> ${PROJECT_SOURCE_DIR})
set_tests_properties(league.cli PROPERTIES TIMEOUT 300)

# `playmaker sim --log` and `playmaker log info` from outside: the container by its layout.
add_test(NAME log.cli COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/log_cli_test.py
                              $<TARGET_FILE:playmaker>)
set_tests_properties(log.cli PROPERTIES TIMEOUT 600)

# `playmaker render` from outside: the PNG, SVG and video it writes, its messages, exit codes.
add_test(NAME render.cli COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/render_cli_test.py
                                 $<TARGET_FILE:playmaker>)
set_tests_properties(render.cli PROPERTIES TIMEOUT 600)

# `playmaker calibrate-colors` from outside: overlaps reported, per-class margins, nothing written
# on an error.
add_test(NAME calibrate_colors.cli
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/calibrate_colors_cli_test.py
                 $<TARGET_FILE:playmaker>)
set_tests_properties(calibrate_colors.cli PROPERTIES TIMEOUT 120)

# `playmaker check` from outside: --field's warnings at line:column, and the plain summary as before.
add_test(NAME check.cli COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_cli_test.py
                                $<TARGET_FILE:playmaker> ${PROJECT_SOURCE_DIR})
set_tests_properties(check.cli PROPERTIES TIMEOUT 120)

# `playmaker sim --division` and `--robots` from outside: the team size each gives, the playbook's
# `robots` line checked, a wrong division refused.
add_test(NAME sim.cli COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/sim_cli_test.py
                              $<TARGET_FILE:playmaker>)
set_tests_properties(sim.cli PROPERTIES TIMEOUT 300)

# Every play of the division playbook lints clean on each division's field, and the 2002 plays
# on theirs (`playmaker check --field`: nothing off the field or in a defense area its tactic
# may not enter).
foreach(field div_b div_a)
  add_test(NAME check.field.${field}
           COMMAND playmaker check --field ${PROJECT_SOURCE_DIR}/config/fields/${field}.yaml
                   ${PROJECT_SOURCE_DIR}/plays/divisions)
  set_tests_properties(check.field.${field} PROPERTIES PASS_REGULAR_EXPRESSION
                                                       "no errors on ssl-[a-z-]+: 0 warnings")
endforeach()
add_test(NAME check.field.f180_2002
         COMMAND playmaker check --field ${PROJECT_SOURCE_DIR}/config/fields/f180_2002.yaml
                 ${PROJECT_SOURCE_DIR}/plays/main.plb ${PROJECT_SOURCE_DIR}/plays/extended.plb
                 ${PROJECT_SOURCE_DIR}/plays/situational.plb ${PROJECT_SOURCE_DIR}/plays/naive.plb
                 ${PROJECT_SOURCE_DIR}/plays/opponents)
set_tests_properties(check.field.f180_2002 PROPERTIES PASS_REGULAR_EXPRESSION
                                                      "no errors on f180-2002: 0 warnings")

# Issue 17: each benchmark opponent (plays/opponents/) beats naive.plb over 20 seeded matches of
# `playmaker league`: about 80 full matches, 3-6 minutes on two cores. Label `league`, which
# tools/test leaves out of the default suite: `ctest -L league`.
add_test(NAME opponents.beat_naive
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/opponents_league_test.py
                 $<TARGET_FILE:playmaker> ${PROJECT_SOURCE_DIR})
set_tests_properties(opponents.beat_naive PROPERTIES TIMEOUT 3600 LABELS league)

# Issue 20: Division A's main playbook beats the division's naive over 240 seeded matches, its
# goal difference's 95 % interval above zero (20 or 60 are noise there; the script says why):
# about 19 minutes on two cores, label `league` as above.
add_test(NAME divisions.a_beats_naive
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/division_a_league_test.py
                 $<TARGET_FILE:playmaker> ${PROJECT_SOURCE_DIR})
set_tests_properties(divisions.a_beats_naive PROPERTIES TIMEOUT 3600 LABELS league)
