# The app: command line and the wiring of the seams. `playmaker_app` holds everything but main()
# so that tests and benchmarks can run the same controller and match code.
file(GLOB app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/experiment/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/render/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/view/*.cpp)
list(REMOVE_ITEM app_sources ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
get_property(module_libs GLOBAL PROPERTY PLAYMAKER_LIBRARIES)
add_library(playmaker_app STATIC ${app_sources})
target_include_directories(playmaker_app PUBLIC ${CMAKE_SOURCE_DIR}/include ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(playmaker_app PUBLIC ${module_libs} CLI11::CLI11 Threads::Threads)
# `playmaker render` draws with cairo (PNG and SVG surfaces; Debian's libcairo2-dev).
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo cairo-svg)
target_link_libraries(playmaker_app PUBLIC PkgConfig::CAIRO)
# The live view's HTTP and WebSocket server (`playmaker sim --view`; Debian's libcivetweb-dev).
# Found by hand: the package's CMake config also names the civetweb program, which Debian ships
# apart, and fails without it.
find_path(CIVETWEB_INCLUDE_DIR civetweb.h REQUIRED)
find_library(CIVETWEB_LIBRARY civetweb REQUIRED)
target_include_directories(playmaker_app SYSTEM PUBLIC ${CIVETWEB_INCLUDE_DIR})
target_link_libraries(playmaker_app PUBLIC ${CIVETWEB_LIBRARY})

playmaker_strict(playmaker_app)

add_executable(playmaker main.cpp)
playmaker_strict(playmaker)
target_link_libraries(playmaker PRIVATE playmaker_app)
set_target_properties(playmaker PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PLAYMAKER_BIN_DIR})

# The live view's page beside the executable, where default_web_root() looks first: copied at build
# time, so that a build folder (or a copy of its playmaker with web/) serves the page it was built
# with. An install puts it under share/playmaker/web/view.
file(GLOB view_web_files CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/web/view/*)
set(view_web_copies)
foreach(file ${view_web_files})
  get_filename_component(name ${file} NAME)
  set(copy ${PLAYMAKER_BIN_DIR}/web/view/${name})
  add_custom_command(OUTPUT ${copy} COMMAND ${CMAKE_COMMAND} -E copy_if_different ${file} ${copy}
                     DEPENDS ${file} VERBATIM)
  list(APPEND view_web_copies ${copy})
endforeach()
add_custom_target(playmaker_view_web ALL DEPENDS ${view_web_copies})
add_dependencies(playmaker playmaker_view_web)
install(TARGETS playmaker RUNTIME DESTINATION bin)
install(DIRECTORY ${CMAKE_SOURCE_DIR}/web/view/ DESTINATION share/playmaker/web/view)
