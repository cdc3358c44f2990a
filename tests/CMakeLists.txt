find_package(GTest REQUIRED)
include(GoogleTest)
# Each tests/<folder>/ with a CMakeLists.txt is one test executable (playmaker_test).
foreach(dir core sim vision world play tactics exec nav motion io app scenarios safety alloc)
  add_subdirectory(${dir})
endforeach()
add_subdirectory(view)

# The module order (DESIGN.md section 2), checked on the source: links and includes. The second
# test checks that the checker catches each kind of mistake.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME layers COMMAND Python3::Interpreter ${CMAKE_SOURCE_DIR}/tools/check_layers.py
                             ${CMAKE_SOURCE_DIR})
add_test(NAME layers.catches_mistakes
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/layers/check_layers_test.py)
set_tests_properties(layers layers.catches_mistakes PROPERTIES LABELS lint)
