# The simulator: Box2D physics, camera model, auto-referee, scenarios. Depends on core alone
# (DESIGN.md §2); never on the strategy modules.
playmaker_module(sim DEPS playmaker_core box2d::box2d)

# The camera-image renderer (sim/render/, core and OpenCV only), and the glue that runs its
# images through the real vision (sim/vision/, after the vision module).
add_subdirectory(render)
add_subdirectory(vision)
