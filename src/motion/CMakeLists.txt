playmaker_module(motion DEPS playmaker_core)
