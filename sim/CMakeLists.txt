# The simulator: Box2D physics, camera model, auto-referee, scenarios. Depends on core alone
# (DESIGN.md §2); never on the strategy modules.
playmaker_module(sim DEPS playmaker_core box2d::box2d)

# The camera-image renderer lives in sim/render/ when it is there.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/render/CMakeLists.txt)
  add_subdirectory(render)
endif()
