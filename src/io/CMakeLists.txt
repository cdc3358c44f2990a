playmaker_module(io DEPS playmaker_core)
