# Helpers shared by the module CMakeLists files.

# PLAYMAKER_STRICT (on in the test preset, so tools/test and CI build with it): the warnings that
# catch a silent narrowing or a shadowed name, as errors, on every library's and the app's own
# sources, the tests' and the benchmarks'. Third-party headers come in as system headers and do
# not count.
# The diagnostics GCC 12 computes in the optimiser stay warnings, not errors: they change with
# inlining and give false positives on std::optional of Eigen types (GCC bug 80635).
set(PLAYMAKER_STRICT_FLAGS -Wconversion -Wsign-conversion -Wshadow -Werror
    -Wno-error=maybe-uninitialized -Wno-error=array-bounds -Wno-error=stringop-overflow
    -Wno-error=restrict)
function(playmaker_strict target)
  if(PLAYMAKER_STRICT)
    target_compile_options(${target} PRIVATE ${PLAYMAKER_STRICT_FLAGS})
  endif()
endfunction()

# playmaker_module(NAME DEPS <targets...>)
# One static library per module, `playmaker_<NAME>`, from src/<NAME>/*.cpp, with the public headers
# under include/playmaker/<NAME>/. DEPS lists the modules (as playmaker_<m>) and packages it uses.
function(playmaker_module name)
  cmake_parse_arguments(ARG "" "" "DEPS;SOURCES" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
  add_library(playmaker_${name} STATIC ${sources} ${ARG_SOURCES})
  target_include_directories(playmaker_${name} PUBLIC ${CMAKE_SOURCE_DIR}/include)
  target_link_libraries(playmaker_${name} PUBLIC ${ARG_DEPS})
  # The generated source_tree.h (PLAYMAKER_SOURCE_DIR, PLAYMAKER_REFERENCE_DIR).
  target_include_directories(playmaker_${name} PUBLIC ${PLAYMAKER_GENERATED_DIR})
  set_property(GLOBAL APPEND PROPERTY PLAYMAKER_LIBRARIES playmaker_${name})
  playmaker_strict(playmaker_${name})
endfunction()

# playmaker_test(NAME LIBS <targets...>)
# One GoogleTest executable per test folder, `test_<NAME>`, from its *_test.cpp files.
function(playmaker_test name)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
  if(NOT sources)
    message(STATUS "tests/${name}: no *_test.cpp yet")
    return()
  endif()
  add_executable(test_${name} ${sources})
  target_link_libraries(test_${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gmock GTest::gtest_main)
  playmaker_strict(test_${name})
  gtest_discover_tests(test_${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()
