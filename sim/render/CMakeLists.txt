# playmaker_sim_render: the simulator's rendered overhead camera. Depends on core and OpenCV only.
# Added by sim/CMakeLists.txt (add_subdirectory(render)).
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(playmaker_sim_render STATIC ${sources})
playmaker_strict(playmaker_sim_render)
target_include_directories(playmaker_sim_render PUBLIC ${CMAKE_SOURCE_DIR}/include)
target_link_libraries(playmaker_sim_render PUBLIC playmaker_core opencv_core opencv_imgproc)
# The app links it for `playmaker sim --vision camera` (and the benchmarks through the app).
set_property(GLOBAL APPEND PROPERTY PLAYMAKER_LIBRARIES playmaker_sim_render)
