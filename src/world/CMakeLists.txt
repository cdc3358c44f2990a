playmaker_module(world DEPS playmaker_core)
