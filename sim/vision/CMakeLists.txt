# playmaker_sim_vision: the simulator's rendered camera run through the real vision pipeline
# (include/playmaker/sim_vision/rendered_vision.h, header only). A library of its own so that
# neither the renderer (core and OpenCV) nor the simulator's headers depend on vision.
add_library(playmaker_sim_vision INTERFACE)
target_include_directories(playmaker_sim_vision INTERFACE ${CMAKE_SOURCE_DIR}/include)
target_link_libraries(playmaker_sim_vision INTERFACE playmaker_sim_render playmaker_vision)
set_property(GLOBAL APPEND PROPERTY PLAYMAKER_LIBRARIES playmaker_sim_vision)
