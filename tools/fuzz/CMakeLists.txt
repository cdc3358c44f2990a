# libFuzzer targets (PLAYMAKER_FUZZ, clang; `tools/test --fuzz`): every tools/fuzz/fuzz_*.cpp is
# one executable, build-fuzz/fuzz_<name>, linked with all module libraries (fuzz_config also with
# the app's, for the top-level config). Its seeds are in tools/fuzz/seeds/<name>/.
get_property(module_libs GLOBAL PROPERTY PLAYMAKER_LIBRARIES)
file(GLOB fuzzers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
foreach(src ${fuzzers})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE ${module_libs})
  if(name STREQUAL "fuzz_config")
    target_link_libraries(${name} PRIVATE playmaker_app)
  endif()
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PLAYMAKER_BIN_DIR})
endforeach()
