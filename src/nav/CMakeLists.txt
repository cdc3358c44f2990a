playmaker_module(nav DEPS playmaker_core)
